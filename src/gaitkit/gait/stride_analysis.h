#pragma once

// Strides, steps and the trial's spatiotemporal parameters (DESIGN.md §2) from the fitted
// foot and hip paths of every leg, in the sagittal frame (X along travel).
//
// The chain: the floor line is levelled from the stance footprints of all feet
// (floor_line.h) and every path is expressed in the levelled frame; touchdowns and lift-offs
// come from DetectContacts on the levelled foot paths; then
//  - footprint: the median foot position over a stance's frames (a planted foot is still, so
//    every stance frame measures the same point; the median ignores the stance's first and
//    last frames, where the foot may still be moving, and is insensitive to when exactly the
//    event falls between frames);
//  - stride: from a touchdown of a foot to its next touchdown. Its length is the forward (X)
//    distance between the footprints of those two stances; its duration the time between the
//    touchdowns; stance time touchdown → lift-off, swing time lift-off → next touchdown; duty
//    factor = stance ÷ stride duration; frequency = 1 ÷ duration;
//  - step: from a touchdown of one foot to the next touchdown of another foot; its length is
//    the forward distance between the two footprints (the paper's "step length" in §2.1, half
//    a stride in a symmetric walk), its duration the time between the touchdowns;
//  - double-support fraction of a stride: the part of the stride during which this foot and at
//    least one other foot are down (both feet, for a biped);
//  - velocity of a stride: the hip's forward displacement between the stride's touchdowns ÷
//    its duration (the hip's oscillations at the step frequency cancel over a whole stride);
//    the hip is the mean of the legs' fitted hips.
// Only whole strides count: one that starts before the clip (no touchdown seen) or has not
// ended by its last frame is dropped, and so is one with an event or footprint where the foot
// was not observed (the fit's prior bridges the gap there, so the path is a guess). Trial
// values are means with the SD over all whole strides of all legs (sample SD, n − 1), the
// standard error and the 95 % interval of the mean; the stride frequency is 1 ÷ the mean
// stride duration, its SD (and SE, interval) from the durations' by the delta method. Whole
// strides that cannot be right, or lie far from the trial's centre, are kept out of the
// means with a reason (stride_plausibility.h); a foot seen in too few frames gets no events.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/gait/floor_line.h"
#include "gaitkit/gait/stride_plausibility.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

struct LegTrack {
  std::string name;
  std::vector<Eigen::Vector2d> foot_m, hip_m;  // sagittal frame, per frame
  std::vector<Eigen::Vector3d> q_rad;          // θ2, θ3, θ4 per frame (may be empty)
  std::vector<bool> observed;                  // the foot seen in this frame; empty: always
  std::vector<bool> hip_observed;              // the hip set by this frame's markers; empty: always
  // Per frame, which of θ2, θ3, θ4 were measured (not bridged by the fit's prior); empty:
  // all, always. Each angle's cycle curve uses its own measured frames only (a hidden foot
  // leaves the knee's curve whole).
  std::vector<std::array<bool, 3>> angles_observed;
};

struct GaitInput {
  std::vector<double> time_s;  // evenly spaced
  std::vector<LegTrack> legs;
  bool right_to_left = false;  // the direction of travel in the plane frame (reported only)
};

struct GaitOptions {
  ContactOptions contact;
  FloorLineOptions floor;
  bool level_floor = true;  // false: take the sagittal frame's X axis as the floor direction
  // An event counts as observed when the foot was seen in the two frames around it and in
  // event_margin_frames − 1 more on either side.
  int event_margin_frames = 1;
  PlausibilityOptions plausibility;
  // A foot observed in fewer frames than this share of the clip is not a measured foot (a
  // leg without a foot marker, a foot extrapolated by the fit): it gets no events at all.
  double min_observed_fraction = 0.2;
  // The floor line is suspect when an observed foot's low point (its 2nd height percentile
  // over observed frames) lies more than this below it: a foot cannot stand under the floor.
  double floor_below_tolerance_m = 0.01;
  void Check() const;
};

struct Stride {
  int leg = 0;
  int index = 0;  // 0, 1, ... within the leg
  double touchdown_s = 0, liftoff_s = 0, next_touchdown_s = 0;
  double footprint_x_m = 0, next_footprint_x_m = 0;  // levelled frame
  double length_m = 0, duration_s = 0, frequency_hz = 0;
  double stance_s = 0, swing_s = 0, duty_factor = 0;
  double double_support_fraction = kNaN;  // NaN: another leg was not observed throughout
  double velocity_m_s = 0;
  // How its events were timed: one the speed threshold timed can be about a frame off (the
  // speed is a central difference over two frames), one bracketed by two frames or timed by
  // √height through two half a frame, which at a low frame rate is a large share of a stride.
  EventTiming touchdown_timing = EventTiming::kHeightRefined;
  EventTiming liftoff_timing = EventTiming::kHeightRefined;
  EventTiming next_touchdown_timing = EventTiming::kHeightRefined;
  // The longest stretch of its swing in which the foot was not seen (the fit's prior drew it
  // there): a stance hidden in it would make this stride two (CheckStrides).
  double longest_unseen_swing_s = 0;
  // The other foot's touchdowns seen between its touchdown and the next (a biped: one).
  std::vector<double> other_touchdowns_s;
  std::string status = "ok";  // "ok", or why it is kept out of the means (stride_plausibility.h)
};

struct Step {
  int from_leg = 0, to_leg = 0;  // `to_leg` touches down at `touchdown_s`
  double from_touchdown_s = 0, touchdown_s = 0;
  double length_m = 0, duration_s = 0;
};

struct MeanSd {
  double mean = kNaN, sd = kNaN;  // sd NaN for fewer than 2 values
  double se = kNaN, ci95 = kNaN;  // standard error and 95 % interval half-width (Student's t)
  int n = 0;
};
MeanSd MeanAndSd(const std::vector<double>& values);

struct GaitSummary {
  std::string direction;  // "right" or "left" in the plane frame
  int strides = 0;
  MeanSd stride_length_m, stride_duration_s, stride_frequency_hz, stance_s, swing_s, duty_factor,
      double_support_fraction, velocity_m_s, step_length_m, step_duration_s;
  // False when no whole stride exists and the velocity is the hip's mean over the clip.
  bool velocity_over_whole_strides = true;
};

struct LegGait {
  std::string name;
  ContactEvents contacts;               // on the levelled path
  std::vector<Eigen::Vector2d> foot_m;  // levelled frame
  GaitSummary summary;                  // this leg's strides only (direction and steps not filled)
  std::string status;                   // what was measured for this leg and what was not
  bool foot_measured = true;  // false: too few observed frames; no events (contacts cleared)
  // Per event of `contacts`: the foot was seen around it (only these count anywhere).
  std::vector<bool> touchdown_observed, liftoff_observed;
};

struct GaitAnalysis {
  FloorLine floor;
  std::vector<LegGait> legs;
  // Levelled, per frame: the mean of the legs' hips that frame's markers set (all legs' when
  // none did), and whether any did. Bridged hips (the fit's prior across a gap, or before the
  // bird came into view) can be tens of mm off and do not time the body.
  std::vector<Eigen::Vector2d> hip_m;
  std::vector<bool> hip_observed;
  std::vector<Stride> strides;   // whole strides used in the means, by leg then time
  std::vector<Stride> kept_out;  // whole strides refused or outliers, with their status
  std::vector<Step> steps;       // in time order
  GaitSummary summary;
  std::vector<std::string> warnings;  // fewer than 2 strides, a foot that never lands, ...
  int dropped_strides = 0;            // partial or unobserved (kept_out not counted)
};

// Throws Error for a leg without a position per frame or fewer than 5 frames. Never throws
// for a gait it cannot measure: what it could not measure is NaN, with a warning.
GaitAnalysis AnalyseGait(const GaitInput& input, const GaitOptions& options);

}  // namespace gaitkit
