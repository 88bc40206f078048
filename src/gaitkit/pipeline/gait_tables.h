#pragma once

// The gait stage's outputs (DESIGN.md §4): strides.csv (one row per whole stride and leg),
// cycles.csv (joint angles at 0-100 % of the stride, mean and SD per leg) and the summary.json
// "gait" and "table1" objects. Values in file units (mm, s, Hz, deg); every column and key
// names its unit.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/gait/cycle_normalization.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/gait/table1_row.h"
#include "gaitkit/gait/treadmill.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

inline constexpr const char* kStridesCsvHeader =
    "leg,stride,touchdown_s,liftoff_s,next_touchdown_s,stride_length_mm,stride_duration_s,"
    "stride_frequency_hz,stance_s,swing_s,duty_factor,double_support_fraction,velocity_mm_s,"
    "footprint_x_mm,next_footprint_x_mm";
inline constexpr const char* kCyclesCsvHeader =
    "cycle_percent,leg,hip_deg_mean,hip_deg_sd,knee_deg_mean,knee_deg_sd,ankle_deg_mean,"
    "ankle_deg_sd,strides";

// The definitions every gait output states (DESIGN.md §2).
extern const char* const kGaitDefinitions;

// The gait analysis's input from a trial fit. With `rows` (the markers the fit used), a leg's
// foot counts as observed in a frame where its most distal marker (highest chain frame) was
// visible; without them every frame counts as observed.
GaitInput GaitInputFromFit(const Subject& subject, const TrialFit& fit,
                           const std::vector<MarkerRow>* rows = nullptr);

// The gait stage on a fitted trial with the subject's gait_events options; the fit's contacts
// (joints.csv's `contact`, the overlay's phases) are replaced by the gait stage's, found on the
// levelled foot paths, so every output of a trial shows the same events.
// `input`, when given, receives the gait input built from the fit (for NormaliseCycles).
// On a treadmill (gait/treadmill.h: detected, or stated in `treadmill`) the paths go to the
// belt frame first; `treadmill_out` receives the estimate.
GaitAnalysis AnalyseTrialGait(const Subject& subject, const std::vector<MarkerRow>& rows,
                              TrialFit* fit, GaitInput* input = nullptr,
                              const TreadmillOptions& treadmill = {},
                              TreadmillEstimate* treadmill_out = nullptr);

std::string StridesCsv(const GaitAnalysis& analysis);
std::string CyclesCsv(const std::vector<CycleCurves>& curves);

// {"gait": {...}, "table1": {...}}: the summary.json objects, with _sd keys, stride counts,
// the floor tilt, per-leg values and status, warnings and a "definitions" string. Unmeasured
// values are null.
nlohmann::json GaitSummaryJson(const GaitAnalysis& analysis, const Table1Row& table1);

}  // namespace gaitkit
