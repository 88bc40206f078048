#pragma once

// events.csv and steps.csv (issue 12): the gait stage's events and steps as file text, for
// the run's output list. Values in file units (s, mm).
//
// events.csv lists every touchdown and lift-off of every measured foot, partial strides
// included, in time order per leg: its sub-frame time and nearest frame (0-based, as in
// joints.csv), how it was timed ("shape_fitted": from
// the trial's own touchdown or lift-off shape, event_shape_fit.h; "height_refined": where
// √height leaves or rejoins the stance level, contact_detection.h; "height_bracket": the
// midpoint of the last frame on the stance level and the first clear of it, where nothing
// else timed it, within half a frame; "speed_threshold": where the speed crosses its
// threshold), and the whole stride it opens or closes inside
// (`stride`, the leg's stride index; empty for an event of a partial stride), with that
// stride's status ("ok" or why it is kept out). Events where the foot was not seen (a gap the
// fit bridged) are not listed: a guessed foot makes no events.
//
// steps.csv lists the steps: a touchdown of one foot to the next touchdown of another.

#include <string>
#include <vector>

#include "gaitkit/gait/stride_analysis.h"

namespace gaitkit {

inline constexpr const char* kEventsCsvHeader =
    "leg,event,time_s,frame,method,stride,stride_status";
inline constexpr const char* kStepsCsvHeader =
    "from_leg,to_leg,from_touchdown_s,touchdown_s,step_length_mm,step_duration_s";

// `time_s`: the frames' times (evenly spaced), for each event's nearest frame.
std::string EventsCsv(const GaitAnalysis& analysis, const std::vector<double>& time_s);
std::string StepsCsv(const GaitAnalysis& analysis);

}  // namespace gaitkit
