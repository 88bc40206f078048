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

namespace gaitkit {

inline constexpr const char* kStridesCsvHeader =
    "leg,stride,touchdown_s,liftoff_s,next_touchdown_s,stride_length_mm,stride_duration_s,"
    "stride_frequency_hz,stance_s,swing_s,duty_factor,double_support_fraction,velocity_mm_s,"
    "footprint_x_mm,next_footprint_x_mm,status";
inline constexpr const char* kCyclesCsvHeader =
    "cycle_percent,leg,hip_deg_mean,hip_deg_sd,knee_deg_mean,knee_deg_sd,ankle_deg_mean,"
    "ankle_deg_sd,strides";

// The definitions every gait output states (DESIGN.md §2).
extern const char* const kGaitDefinitions;

std::string StridesCsv(const GaitAnalysis& analysis);
std::string CyclesCsv(const std::vector<CycleCurves>& curves);

// {"gait": {...}, "table1": {...}}: the summary.json objects, with _sd keys, stride counts,
// the floor tilt, per-leg values and status, warnings and a "definitions" string. Unmeasured
// values are null.
nlohmann::json GaitSummaryJson(const GaitAnalysis& analysis, const Table1Row& table1);
// The two objects on their own.
nlohmann::json GaitJson(const GaitAnalysis& analysis);
nlohmann::json Table1Json(const Table1Row& table1);

}  // namespace gaitkit
