#pragma once

// Sanity limits on whole strides and steps (issue 12): a number that cannot be right is kept
// out of the means, listed with its reason, and said in the warnings; a number that may be
// off is kept and flagged.
//
// Strides (all legs pooled, so a trial of a few strides still has a centre):
//  - a stance shorter than the minimum phase, or a stride shorter than two minimum phases,
//    is refused: DetectContacts merges such phases, so one left is a glitch;
//  - a stride of a biped during which the other foot touched down twice (seen) is refused: the
//    feet alternate, so a touchdown of this foot was missed (hidden, or not told from the
//    swing) and the stride is two;
//  - a stride whose foot was unseen through a stretch of its swing at least
//    `hidden_stance_fraction` of its stance is kept but warned about: a footfall may be hidden
//    there (a robot's tags blurred through every swing, seed-12 robot_03, are such strides);
//  - a stride whose length or duration lies more than `outlier_mad` robust SDs
//    (1.4826 × MAD) from the pooled median, and also more than `min_outlier_fraction` of the
//    median away, is kept out ("outlier"). The fraction stops a very regular walk (MAD near
//    zero) from losing strides that differ by 1 %; the durations' robust SD is at least their
//    own sampling error, two events each known to within a frame (frame / √6), so at 30 fps
//    three strides that differ by a third of a frame are not told apart by a MAD of one of
//    them (seed-3 scene 3: durations -2.2, +3.2 and -3.0 % off the truth, a MAD of 2.7 ms,
//    and a stride 5.5 % from the median kept out);
//  - a kept stride more than `flag_fraction` from the median length or duration is kept but
//    warned about, in a warning that names it ("stride 2 of leg 'left'"): no stride can be
//    off by more than 5 % without a warning about that stride.
// With fewer than 3 strides there is no robust centre: two strides that differ by more than
// `flag_fraction` of their mean are each warned about; a lone stride is named in the gait
// stage's "only 1 whole stride" warning (stride_analysis.cc).
// Strides across a fall or a stop of the body are kept out (CheckStridesAgainstBody).
// Steps: a step of zero or negative length (the feet did not pass each other) is refused.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gaitkit {

struct Stride;  // stride_analysis.h, which holds these options in GaitOptions
struct Step;

struct PlausibilityOptions {
  double outlier_mad = 4;
  double min_outlier_fraction = 0.05;
  double flag_fraction = 0.05;
  // A stride across a fall: the hip drops below this share of the trial's median hip height.
  double fall_height_fraction = 0.6;
  // A stride across a stop (the end of walking, a pause): over a quarter of the stride, the
  // hip's forward speed falls below this share of the trial's median stride velocity. Only
  // overground, where the hip keeps pace with the feet (on a belt it stands still).
  double stop_speed_fraction = 0.25;
  // A stride whose swing holds a stretch with the foot unseen at least this share of its own
  // stance may hold a whole footfall there (a far foot behind an occluder through a stance,
  // the prior drawing it in the air: two strides read as one): warned about.
  double hidden_stance_fraction = 0.5;
  void Check() const;
};

// Moves refused strides from `strides` into `kept_out` (each with its `status`; indices stay
// those of the leg's whole strides, so strides.csv lists both) and appends the warnings.
void CheckStrides(const std::vector<std::string>& leg_names, double min_phase_s,
                  double frame_s, const PlausibilityOptions& options, std::vector<Stride>* strides,
                  std::vector<Stride>* kept_out, std::vector<std::string>* warnings);

// The hip's forward pace (X per second, in `hip_m`'s frame) between its first and last frames
// the markers placed (`hip_observed`; empty: every frame); NaN when fewer than two are.
double PlacedHipPace(const std::vector<double>& time_s, const std::vector<Eigen::Vector2d>& hip_m,
                     const std::vector<bool>& hip_observed);

// One warning naming each stride whose velocity is not measured (NaN: the hip was not placed
// by markers at one of its touchdowns), saying over how many strides the mean velocity is.
void VelocityNotMeasuredWarnings(const std::vector<std::string>& leg_names,
                                 const std::vector<Stride>& strides,
                                 std::vector<std::string>* warnings);

// Keeps out the strides during which the body fell or stopped (issue 12: such a stride is not
// a stride of the walk, whatever its length): `hip_m` is the levelled hip path (Y the height
// above the floor) at `time_s`, `forward` +1 or -1 the direction of travel along X, and
// `hip_observed` the frames whose hip the markers placed (empty: all): only those are looked
// at (a bridged hip standing still before the bird came into view is no stop).
void CheckStridesAgainstBody(const std::vector<std::string>& leg_names,
                             const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector2d>& hip_m,
                             const std::vector<bool>& hip_observed, double forward,
                             const PlausibilityOptions& options, std::vector<Stride>* strides,
                             std::vector<Stride>* kept_out, std::vector<std::string>* warnings);

// Removes steps of zero or negative length, with a warning.
void CheckSteps(const std::vector<std::string>& leg_names, std::vector<Step>* steps,
                std::vector<std::string>* warnings);

}  // namespace gaitkit
