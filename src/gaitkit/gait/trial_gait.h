#pragma once

// The gait stage on a fitted trial (fit/trial_fit.h): the legs' fitted foot and hip paths and
// angles into AnalyseGait (gait/stride_analysis.h), with a foot observed where its most distal
// marker was seen.

#include <vector>

#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/gait/treadmill.h"
#include "gaitkit/geometry/marker_set.h"
#include "gaitkit/track/marker_row.h"

namespace gaitkit {

// The gait analysis's input from a trial fit. With `rows` (the markers the fit used), a leg's
// foot counts as observed in a frame where its most distal marker (highest chain frame) was
// visible; without them every frame counts as observed. `markers`: the subject's marker set.
GaitInput GaitInputFromFit(const std::vector<MarkerSpec>& markers, const TrialFit& fit,
                           const std::vector<MarkerRow>* rows = nullptr);

// The gait stage on a fitted trial with the subject's markers and gait_events options. Its contacts, found
// once on the levelled foot paths (GaitAnalysis::legs[l].contacts), are the ones every output
// shows: joints.csv's `contact`, the overlay's phases, the strides. The fit is not changed.
// `input`, when given, receives the gait input built from the fit (for NormaliseCycles).
// On a treadmill (gait/treadmill.h: detected, or stated in `treadmill`) the paths go to the
// belt frame first, so stance is the foot moving with the belt; `treadmill_out` receives the
// estimate.
GaitAnalysis AnalyseTrialGait(const std::vector<MarkerSpec>& markers,
                              const ContactOptions& contact, const FloorLineOptions& floor,
                              const PlausibilityOptions& plausibility,
                              const std::vector<MarkerRow>& rows, const TrialFit& fit,
                              GaitInput* input = nullptr, const TreadmillOptions& treadmill = {},
                              TreadmillEstimate* treadmill_out = nullptr);
// Each leg's contacts of a gait analysis, in the fit's leg order (for TrialJointRows).
std::vector<ContactEvents> GaitContacts(const GaitAnalysis& analysis);

}  // namespace gaitkit
