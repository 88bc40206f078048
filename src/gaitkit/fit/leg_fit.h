#pragma once

// The trial-level fit of one leg (DESIGN.md §5, the fit issue): one Ceres problem over the
// whole trial whose unknowns are the three link lengths (shared by all frames), the joint
// angles θ2-θ4 of every frame and the hip position of every frame. Each visible marker pulls
// the chain's prediction toward its measurement (robust Huber loss; gross errors are screened
// out in time before the fit and by their residual after a first solve); a smoothness prior
// (jerk on the angles, acceleration on the hip) carries the leg across occlusion gaps; joint limits
// bound the angles; a segment tag's orientation adds an angle residual.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "gaitkit/geometry/dh_chain.h"

namespace gaitkit {

struct MarkerObservation {
  int frame = 0;                                         // index into the trial's frames
  int chain_frame = 0;                                   // the chain frame the marker sits on
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();    // in that frame's X-Y
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // measured, sagittal frame
  double sigma_m = 0;                                    // 0: the options' marker_sigma_m
  // The tracker's confidence: the probability that the point lies within 2 px of the marker
  // (track/color_marker_tracker.h); NaN when the source gives none (trusted as 1).
  double confidence = 1;
};

struct SegmentAngleObservation {
  int frame = 0;
  int chain_frame = 0;   // hip, knee or ankle frame: the segment's own frame
  double angle_rad = 0;  // absolute, sagittal frame
};

struct LegObservations {
  std::string leg;
  std::vector<double> time_s;              // every frame of the trial, evenly spaced
  std::vector<MarkerObservation> markers;  // visible ones only
  std::vector<SegmentAngleObservation> angles;
};

struct LegFitOptions {
  double marker_sigma_m = 0.5e-3;  // a marker's position uncertainty
  double huber_m = 2e-3;           // residuals beyond this are down-weighted (robust loss)
  // The priors' standard deviations: the joint angles' jerk (third derivative) and the hip's
  // acceleration. A dove's swing reaches ~1e5 rad/s³ and a few m/s², so both priors are weak
  // where markers are seen and only shape the path inside gaps.
  double angle_jerk_sigma_rad_s3 = 2e5;
  double hip_accel_sigma_m_s2 = 30;
  double segment_angle_sigma_rad = 0.02;
  bool fit_link_lengths = true;
  // Per-frame joint-angle uncertainty from ceres::Covariance on every frame's angle block
  // (a sparse QR of the whole trial's Jacobian; ~linear in the number of frames).
  bool compute_angle_sd = true;
  // Drop markers whose residual after a first solve exceeds kGrossErrorSigmas times the
  // residuals' robust spread (and kGrossErrorHubers Huber scales), then solve again.
  bool reject_gross_errors = true;
  // Doubtful points (issue 12: no fit built on a doubtful point). A marker reported with a
  // confidence below `doubtful_confidence` may be a wrong blob (stress_09: a far hip placed on
  // the floor, confidence 0); with a free hip and a missing knee the fit can bend the leg to
  // reach it, so its own residual stays small and the gross-error screen does not see it. It is
  // admitted only when a fit on the other points, without any doubtful one, puts the marker
  // within `doubtful_admit_m` of it. 20 mm: a genuine point where the confident ones leave the
  // pose open (a swinging foot with its knee hidden) lies up to 8-20 mm from that fit's guess
  // (dove_moderate: refusing those at 8 mm moved its kinetic energy by 2.5 %), while the wrong
  // blobs seen lay 41-245 mm off (stress_00: 72 mm, stress_09: 60 mm and more).
  bool check_doubtful_points = true;
  double doubtful_confidence = 0.5;
  double doubtful_admit_m = 20e-3;
  int max_iterations = 200;
  void Check() const;
};

// A frame's marker residual "stands out" above this many times the median frame residual
// (and above the marker sigma, so exact data does not flag its rounding).
inline constexpr double kHighResidualFactor = 3.0;
// Gross-error cutoff: a Gaussian 2-D residual passes 6 σ once in 6·10⁷ (exp(−18)); the Huber
// floor keeps exact data (σ ≈ 0) from rejecting rounding.
inline constexpr double kGrossErrorSigmas = 6.0;
inline constexpr double kGrossErrorHubers = 2.0;
// Before the fit, a point is judged against a cubic in time through its marker's neighbours;
// a fast swing foot misses that by several mm (a genuine point 4 Huber scales off was
// measured in a fast small-dove swing), hence the higher floor.
inline constexpr double kTimeScreenHubers = 6.0;

struct LegFitResult {
  std::string leg;
  Eigen::Vector3d link_lengths_m = Eigen::Vector3d::Zero();  // femur, tibiotarsus, tarsus
  // From ceres::Covariance, scaled by the residuals' spread; NaN for a length held fixed.
  Eigen::Vector3d link_lengths_sd_m = Eigen::Vector3d::Zero();
  // A length that no marker depends on (no marker on or beyond that segment's distal joint,
  // e.g. the robot's tarsometatarsus: its tag sits mid-segment and there is no foot marker)
  // cannot be seen; it stays at the chain's value and `length_notes` says why in words.
  std::array<bool, 3> length_fitted = {true, true, true};
  std::array<std::string, 3> length_notes;
  std::vector<Eigen::Vector3d> q;       // θ2, θ3, θ4 per frame
  std::vector<Eigen::Vector3d> q_sd;    // their standard deviations (rad); NaN when unavailable
  std::vector<Eigen::Vector2d> hip_m;   // sagittal, per frame
  std::vector<Eigen::Vector2d> foot_m;  // end of the chain, per frame
  std::vector<double> residual_m;       // RMS marker residual per frame (NaN: no marker)
  // Per frame, θ2, θ3, θ4 not determined by the frame's own observations (kept markers and
  // tags, fit/pose_determination.h): the smoothness prior set that angle.
  std::vector<std::array<bool, 3>> angle_bridged;
  // Per frame, the pose not determined by the frame's observations: an angle or the hip
  // bridged, so the foot's position is the prior's too (not merely "a marker was missing").
  std::vector<bool> bridged;
  // Per frame, the hip's position not determined by the frame's observations (its own hip
  // marker, the other leg's, or a trunk marker): the prior carried it (gait velocity uses only
  // the others).
  std::vector<bool> hip_bridged;
  double rms_m = 0;                     // over all marker residuals
  int num_markers = 0;                  // marker residuals in rms_m (the kept ones)
  std::vector<int> rejected_markers;    // indices into the observations' markers: gross errors
  // ... of which doubtful points (low confidence) that the fit on the others contradicted.
  std::vector<int> refused_doubtful_markers;
  double residual_median_m = 0;         // median of the per-frame residuals
  // Frames with a rejected marker, or a residual > kHighResidualFactor × median.
  std::vector<int> high_residual_frames;
  std::string covariance_note;  // empty when the covariance was computed
  int iterations = 0;
  bool converged = false;
  std::string solver_summary;
};

// A point the tracker doubts: confidence below options.doubtful_confidence (NaN: the source
// gave none, trusted). Whether it is then vetted is options.check_doubtful_points.
bool Doubtful(const MarkerObservation& m, const LegFitOptions& options);

// Throws Error when the leg has no markers, too few frames, or a marker on a frame the chain
// does not have (naming the frame and the chain's frame count).
LegFitResult FitLeg(const DhChain& chain, const LegObservations& observations,
                    const LegFitOptions& options);

}  // namespace gaitkit
