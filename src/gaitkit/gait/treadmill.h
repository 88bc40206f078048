#pragma once

// Treadmill trials (DESIGN.md §2, issue 13). On a treadmill the subject stays in view and the
// belt carries every stance foot backward at the belt's speed, so a contact detector that
// looks for a still foot finds none. This step runs before the gait analysis:
//
//  - detection (mode auto): the feet's densest common velocity. Each frame's foot velocity
//    (central differences, observed frames only) votes for every candidate velocity u within
//    `match_speed_m_s` of it; overground the winner is u ≈ 0 (planted feet), on a treadmill it
//    is u ≈ −belt speed (a stance foot riding the belt; a swing foot's velocity changes all
//    the time and spreads its votes). It is a treadmill when the winner is backward and faster
//    than `min_belt_speed_m_s`, and the hip stays in view (its mean speed under half of it);
//  - belt speed: over the frames where a foot moves with the belt (within `match_speed_m_s`
//    of the winner, in runs of at least `min_stance_s`, a fifth trimmed at each end), the
//    median of the foot speed along the belt, with its robust spread (1.4826 × MAD). The belt's
//    direction is the median stance velocity's (it follows an inclined belt). The speed per
//    frame is the running median over `window_s` of that frame's stance samples, so a belt
//    that slips or changes speed mid-trial is followed (a median keeps a step a step);
//  - variation: the largest minus the smallest median over consecutive windows of
//    `variation_window_s`, over the trial's median; past `max_variation` (3 %) a warning;
//  - the belt frame: every foot and hip point moves forward by the belt's displacement since
//    the first frame (x + belt speed × t for a steady belt). There a stance foot is still, so
//    the gait analysis finds contacts, stride length = belt speed × stride time + the hip's
//    forward drift, and velocity is relative to the belt.
// Mode none leaves the paths as they are; mode given uses the stated speed (still measuring
// it, to report beside it and warn past `max_variation` from it).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"
#include "gaitkit/track/marker_row.h"

namespace gaitkit {

enum class TreadmillMode { kAuto, kNone, kGiven };

struct TreadmillOptions {
  TreadmillMode mode = TreadmillMode::kAuto;
  double given_belt_speed_m_s = 0;  // mode given: > 0
  // A foot moving within this of the belt moves with it: the contact detector's stance speed.
  double match_speed_m_s = 0.05;
  // A common foot velocity slower than this is overground stance (a still foot, noise).
  double min_belt_speed_m_s = 0.05;
  double max_search_speed_m_s = 5.0;
  double min_stance_s = 0.04;
  double window_s = 1.0;            // running median of the belt speed
  double variation_window_s = 1.0;  // windows for the variation
  double max_variation = 0.03;
  void Check() const;
};

struct TreadmillEstimate {
  std::string mode = "auto";  // auto, none, given
  bool treadmill = false;     // the paths go to the belt frame
  std::string decision;       // why (or why not) a treadmill
  // Measured from the stance feet (NaN where none moved with a belt).
  double measured_speed_m_s = kNaN;     // median over stance samples
  double measured_speed_sd_m_s = kNaN;  // 1.4826 × MAD of those samples
  double measured_speed_se_m_s = kNaN;  // 1.2533 × sd / √n (the median's standard error)
  double variation = kNaN;              // (largest − smallest window median) / median
  double window_min_m_s = kNaN, window_max_m_s = kNaN;
  int stance_samples = 0;  // foot-frames moving with the belt
  // Used for the belt frame: the measured median, or the given speed.
  double belt_speed_m_s = 0;
  Eigen::Vector2d direction = Eigen::Vector2d(-1, 0);  // unit, the belt's motion (sagittal)
  double hip_speed_m_s = kNaN;  // the hip's mean forward speed before the transform
  std::vector<double> speed_m_s;         // per frame, as used
  std::vector<double> displacement_m;    // per frame, along `direction`, 0 at the first frame
  std::vector<std::string> warnings;
};

// Throws Error for inconsistent input (as AnalyseGait) and for bad options.
TreadmillEstimate EstimateTreadmill(const GaitInput& input, const TreadmillOptions& options);

// The input in the belt frame; unchanged when `estimate.treadmill` is false.
GaitInput ToBeltFrame(const GaitInput& input, const TreadmillEstimate& estimate);

// The densest common velocity of the given per-frame positions (x only; NaN: not seen):
// `velocity_m_s` the winning candidate, `votes` the foot-frames within `match_speed_m_s` of
// it, `votes_at_rest` those within it of zero. Used for the detection and by the fit to
// find the direction of travel on a treadmill, where the markers barely move.
struct CommonVelocity {
  double velocity_m_s = 0;
  int votes = 0, votes_at_rest = 0, samples = 0;
};
CommonVelocity FindCommonVelocity(const std::vector<double>& time_s,
                                  const std::vector<std::vector<double>>& x_m,
                                  double match_speed_m_s, double max_speed_m_s);

// The feet's common velocity along plane X (m/s) straight from the markers, before any fit,
// when it says treadmill (a common velocity faster than the belt minimum, the hip's net speed
// under half of it); 0 otherwise. The trial fit takes its direction of travel from it when the
// markers barely move (TrialFitModel::belt_velocity_m_s).
double MarkerBeltVelocity(const DhChain& chain, const std::vector<MarkerSpec>& markers,
                          const std::vector<MarkerRow>& rows);

}  // namespace gaitkit
