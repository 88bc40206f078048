#pragma once

// summary.json's "treadmill" object (issue 13): whether the trial was taken as a treadmill
// trial and why, the belt speed used and the one measured from the stance feet with its
// spread, its variation over the trial, and what the belt frame means for the other numbers.

#include <nlohmann/json.hpp>
#include <string>

#include "gaitkit/gait/treadmill.h"

namespace gaitkit {

// What the gait and energy numbers mean on a treadmill (appended to their definitions).
extern const char* const kTreadmillGaitDefinitions;
extern const char* const kTreadmillEnergyDefinitions;

nlohmann::json TreadmillJson(const TreadmillEstimate& estimate);

}  // namespace gaitkit
