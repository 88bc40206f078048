#pragma once

// The fit stage's outputs: joints.csv's rows and fit.json (DESIGN.md §4), in file units.

#include <nlohmann/json.hpp>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// joints.csv's rows; `contacts` (one per leg, the gait stage's) give the `contact` column.
std::vector<JointRow> TrialJointRows(const TrialFit& fit,
                                     const std::vector<ContactEvents>& contacts);
nlohmann::json TrialFitJson(const Subject& subject, const TrialFit& fit);
// {"link_lengths_mm": {segment: mm}, "link_lengths_sd_mm": {segment: mm or null}} of one leg.
nlohmann::json LinkLengthsJson(const Subject& subject, const LegFitResult& leg);

}  // namespace gaitkit
