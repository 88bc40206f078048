#pragma once

// The floor line in the sagittal frame, levelled from the stance footprints of all feet (the
// calibration issue: the calibrated plane's X axis follows the board's rows, which need not
// be parallel to the floor; a 1° tilt over a 0.6 m walk moves the floor 10 mm, more than the
// contact detector's height threshold). A footprint is the median position of a foot over a
// run of frames where it is still. The floor is the lowest line that many footprints share:
// a foot can pause in mid-air (a robot at the top of its swing, a bridged path held by the
// fit's prior) but cannot stand below the floor. So among the lines through pairs of
// footprints, the one with the most footprints within `inlier_m` that has at most 10 % of
// the footprints more than `inlier_m` below it is kept (ties: the lower one), and the line is
// refitted by least squares through its inliers; the others are dropped. The tilt is atan(b), positive when the floor rises
// along the direction of travel. Levelling rotates the sagittal frame by −tilt about the
// line's point at x = 0 and shifts it so the floor is y = 0: X then runs along the floor,
// which is where the paper measures its lengths ("over the progression plane").

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gaitkit {

struct FloorLineOptions {
  double still_speed_m_s = 0.05;  // a foot slower than this is planted...
  // ...or than this fraction of the foot's mean forward speed over the clip, if larger (a
  // fast walker's planted foot rolls faster than a slow one's). 0: the fixed speed only.
  double still_fraction_of_walk = 0.1;
  double min_still_s = 0.04;      // ...for at least this long
  // Fewer than two footprints, or footprints spread along X over less than this, leave the
  // tilt undetermined; the floor is then taken as horizontal.
  double min_span_m = 0.05;
  double inlier_m = 0.003;  // a footprint this close to a candidate line is on it
  // With only 2 footprints the line has no residual; its tilt SD is then taken from this
  // footprint scatter (a footprint median's typical error) instead of reporting 0.
  double footprint_sd_m = 0.001;
  void Check() const;
};

struct FloorLine {
  double height_at_origin_m = 0;  // a: the line's y at x = 0 (before levelling)
  double slope = 0;               // b = dy/dx
  double tilt_sd_rad = 0;         // from the regression's residual scatter (see footprint_sd_m)
  double rms_m = 0;               // footprints' RMS distance from the line
  int footprints = 0;             // used in the fit (after dropping outliers)
  int dropped = 0;                // dropped: off the floor line (mid-air or resting on something)
  bool determined = false;        // false: tilt unknown, taken as 0
  std::string note;               // why not determined

  double TiltRad() const;
  // A point of the sagittal frame in the levelled frame (X along the floor, floor at y = 0).
  Eigen::Vector2d Level(const Eigen::Vector2d& point_m) const;
};

// The still runs of one foot; `observed` (empty: every frame) masks frames where the foot was
// not seen, so a path bridged by the fit's prior makes no footprint.
std::vector<Eigen::Vector2d> StillFootprints(const std::vector<double>& time_s,
                                             const std::vector<Eigen::Vector2d>& foot_m,
                                             const std::vector<bool>& observed,
                                             const FloorLineOptions& options);

FloorLine FitFloorLine(const std::vector<Eigen::Vector2d>& footprints_m,
                       const FloorLineOptions& options);

}  // namespace gaitkit
