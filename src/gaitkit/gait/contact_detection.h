#pragma once

// Touchdown and lift-off of one foot from its fitted trajectory (sagittal frame): the foot is
// down when it is near the floor line and nearly still. The floor line is learned from the
// stance minima (a low percentile of the foot's height), so a foot point that never touches
// the floor itself (an ostrich's mtp joint rides 0.2 m up on long toes) still works. Both
// thresholds have hysteresis, phases shorter than a minimum are dropped, and event times are
// interpolated between frames where the speed crosses its threshold, then refined to where
// the foot's height leaves (or rejoins) its stance level: √height extrapolated to zero from
// the first two frames clear of it (a foot leaves the floor with continuous velocity, so its
// height grows as the square of the time since lift-off). The speed threshold alone is
// crossed late when the foot starts slowly (8 ms at the dove's lift-off at 60 fps). Where
// the trial's own events show another shape (a foot that lands with vertical speed), they are
// timed from that shape instead (event_shape_fit.h; `shape_events`), where it applies; the
// shape is the trial's, shared by its feet (DetectContactsOfFeet).

#include <Eigen/Core>
#include <vector>

namespace gaitkit {

struct ContactOptions {
  double height_on_m = 0.004;   // down when within this of the floor line...
  double height_off_m = 0.008;  // ...and up again above this
  double speed_on_m_s = 0.05;   // and moving slower than this (a planted foot is still)
  double speed_off_m_s = 0.10;
  double min_phase_s = 0.04;  // shorter stance or swing phases are merged away
  // Stances whose footprints lie closer than this are one stance (phase_merge.h).
  double same_footprint_m = 0.005;
  // Thresholds from the trial, not the animal: each threshold above is a floor, raised to a
  // fraction of the trial's own scale. Speeds scale with the foot's mean forward speed over
  // the clip (the walking speed), heights with the foot's height excursion (its 95th height
  // percentile above the floor line). The dove's defaults (0.4 m/s, 14 mm clearance) stay at
  // the fixed values; an ostrich walking at 1.2 m/s with 0.15 m clearance gets 0.12/0.24 m/s
  // and 15/30 mm. 0 turns the scaling off.
  double speed_fraction_of_walk = 0.1;  // speed_on ≥ this × walking speed, speed_off ≥ 2 ×
  double height_fraction_of_excursion = 0.1;  // height_on ≥ this × excursion, off ≥ 2 ×
  double floor_percentile = 0.1;
  // Refine each event to where the height leaves the stance's level (contact_detection.cc),
  // counting a frame as clear of that level above max(4 × its noise, this).
  bool refine_events = true;
  double refine_min_height_m = 0.2e-3;
  // Where the trial's own event shape describes an event's frames, time it from that shape
  // instead (event_shape_fit.h: one rule for every swing profile); √h elsewhere.
  bool shape_events = true;
  void Check() const;
};

// How an event was timed, from what says least of the moment to what says most.
enum class EventTiming {
  // Where the speed crosses its threshold (the height could not refine it: too short a stance,
  // a result outside the frames around the change): about a frame.
  kSpeedThreshold,
  // The midpoint of the last frame on the stance level and the first clear of it, where
  // nothing else timed it: within half a frame.
  kHeightBracket,
  // √height extrapolated to the stance level: exact for a foot whose vertical speed is
  // continuous, up to about half a frame off for another landing (a linear descent).
  kHeightRefined,
  kShapeFitted,    // the trial's own touchdown or lift-off shape (event_shape_fit.h)
};

// events.csv's name for it: "speed_threshold", "height_bracket", "height_refined" or
// "shape_fitted".
const char* EventTimingName(EventTiming timing);

struct ContactEvents {
  double floor_y_m = 0;
  // The thresholds used on this trial (after scaling) and the repairs made.
  double height_on_m = 0, height_off_m = 0, speed_on_m_s = 0, speed_off_m_s = 0;
  int merged_short_phases = 0, merged_same_footprint = 0;
  std::vector<bool> contact;        // per frame
  std::vector<double> touchdown_s;  // sub-frame times
  std::vector<double> liftoff_s;
  // How each event was timed (EventTiming).
  std::vector<EventTiming> touchdown_timing, liftoff_timing;
};

// `time_s` evenly spaced; `foot_m` the foot point per frame; `observed` per frame whether the
// foot was seen there (empty: everywhere). The floor level, the height excursion and the
// walking speed that scale the thresholds come from the seen frames, and an event is timed
// only from seen frames: the √h refinement and the shape fit skip an event whose frames
// include a bridged one (the fit's prior drew the foot there), which keeps the threshold's
// time. Throws Error for fewer than 5 frames, non-finite positions, or a mask of another
// length.
ContactEvents DetectContacts(const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector2d>& foot_m,
                             const ContactOptions& options, const std::vector<bool>& observed = {});

// The same for every foot of a trial at once (`observed`: one mask per foot, or empty): each
// foot's thresholds, floor and √h times are its own, the event shape is shared by the feet
// (event_shape_fit.h). One result per foot, in order.
std::vector<ContactEvents> DetectContactsOfFeet(
    const std::vector<double>& time_s, const std::vector<std::vector<Eigen::Vector2d>>& feet_m,
    const ContactOptions& options, const std::vector<std::vector<bool>>& observed = {});

}  // namespace gaitkit
