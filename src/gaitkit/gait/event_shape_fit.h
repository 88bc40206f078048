#pragma once

// Sub-frame touchdown and lift-off times from the shape of the foot's height near the ground,
// learned from the trial itself (issue 12: one rule, not one swing profile).
//
// A foot that stands on a flat footprint has a constant height; in the air just after a
// lift-off (or just before a touchdown) its height above that level grows as
//     h(τ) = A·τ^p + C·τ^(p+1),   τ = time since lift-off (or until touchdown),
// where p says how the foot meets the ground: 2 for a foot whose vertical speed is continuous
// (gaitkit's sin² swing), 1.5 for a sin^1.5 clearance, 1 for a linear descent or a toe that
// lands still moving down, and the C term carries the bend of the curve further up. A foot's
// swings repeat through a trial, and the feet of one animal walking one gait swing alike, so
// the shape (p, A, C) is shared by all lift-offs of the trial's feet and, separately, by all
// their touchdowns, and only each event's time τ = 0 is its own. With
// the shape pooled over the trial's strides, which the frames sample at different sub-frame
// phases, a 30 fps clip with one or two frames between the floor and half the clearance still
// pins every event; at 240 fps each event has many frames of its own.
//
// Fitted by least squares: p on a grid, (A, C) linear given the event times, each event time
// by a fine search given the shape, alternated to convergence. The window of each event
// holds its frames on the ground side (the stance that the height classification called
// stance, which may include the first low frames of the swing) and its swing frames up to
// half the foot's clearance.
//
// Only a planted foot is refined: a stance whose height spread (robust SD) exceeds
// `max_stance_sd_fraction` of the clearance is not standing still on a footprint (an
// ostrich's mtp joint rolls up over its toes through stance), and its events keep the
// fallback time (contact_detection.cc: √h, or the threshold crossing's).
//
// The shape is used only where it applies (otherwise every event of the type keeps its
// fallback): at least `min_events` events of the type (two touchdowns of two frames each do
// not identify it: the bundled dove_slow's left foot), and an F test at 1 % must reject the
// fallback times held under the same shape family, with the noise from the free fit's own
// residuals (a fitted foot's stance is stiller than its swing).

#include <vector>

namespace gaitkit {

struct EventShapeOptions {
  double window_fraction_of_clearance = 0.5;  // swing frames up to this share of the clearance
  double max_stance_sd_fraction = 0.05;       // a planted stance's height SD / clearance
  double min_exponent = 0.8, max_exponent = 3.0;
  // The exponent's prior (event_shape_fit.cc): centre and SD.
  double prior_exponent = 2.0, prior_exponent_sd = 0.3;
  // Fewest events of one type (over the feet) to pool a shape over (event_shape_fit.cc).
  int min_events = 3;
  // A window frame is clear of the stance level above max(4 × the stance's noise, this): the
  // √h rule's gate (ContactOptions::refine_min_height_m, which DetectContactsOfFeet passes).
  double min_clear_height_m = 0.2e-3;
};

// One change of the contact state: the first frame of the new state, whether it is a
// touchdown, and the fallback time (contact_detection.cc: the √h rule's, or the threshold
// crossing's).
struct ContactChange {
  int frame = 0;
  bool touchdown = false;
  double fallback_s = 0;
};

struct EventShapeResult {
  std::vector<double> time_s;  // per change
  std::vector<bool> refined;   // false where the fallback stands
  // The fitted exponent p of the shape that timed this foot's lift-offs and of its touchdowns
  // (shared or its own; 0 where none was fitted).
  double liftoff_exponent = 0, touchdown_exponent = 0;
  // The F statistic of the free times against the fallback times held, over its 1 % critical
  // value (0 where not fitted): the shape's times are used above 1.
  double liftoff_f_ratio = 0, touchdown_f_ratio = 0;
};

// One foot's series: `height_m` its height per frame (any datum), `contact` the cleaned-up
// per-frame state, `observed` whether the foot was seen in each frame (empty: everywhere; an
// event whose window holds a frame not seen keeps its fallback), `changes` its contact
// changes, `clearance_m` the foot's height excursion above its stance level.
struct FootEventSeries {
  std::vector<double> height_m;
  std::vector<bool> contact, observed;
  std::vector<ContactChange> changes;
  double clearance_m = 0;
};

// Every foot of the trial at once: one shape per event type, shared by the lift-offs (and,
// separately, the touchdowns) of all the feet. The feet of one animal walking one gait swing
// alike, and a short clip has too few events per foot to pin a shape at a low frame rate (two
// strides at 30 fps: two touchdowns a foot, under `min_events`) where the pooled events are
// enough. Where every foot has `min_events` of its own and an F test (1 %) rejects the shared
// shape against one per foot, each foot gets its own (a limp; a robot's two builds of foot:
// one shape for a sin² and a linearly landing foot put the sin² foot's events 4-5 ms off at
// 60-240 fps). Returns one result per foot, in order; `time_s` evenly spaced.
std::vector<EventShapeResult> FitEventShapes(const std::vector<double>& time_s,
                                             const std::vector<FootEventSeries>& feet,
                                             const EventShapeOptions& options);

}  // namespace gaitkit
