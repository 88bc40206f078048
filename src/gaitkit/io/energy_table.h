#pragma once

// The energy stage's tables: energy.csv and the summary.json "energy" object.

#include <nlohmann/json.hpp>
#include <string>

#include "gaitkit/config/subject.h"
#include "gaitkit/dynamics/trial_energy.h"
#include "gaitkit/fit/trial_fit.h"

namespace gaitkit {

// energy.csv: one row per frame and body (the trunk, then each leg's segments): kinetic
// (translational, rotational), potential energy in mJ, and for leg segments the torque at the
// segment's proximal joint (N·mm) and that joint's power (mW).
std::string EnergyCsv(const Subject& subject, const TrialFit& fit, const TrialEnergy& energy);

// The summary.json "energy" object.
nlohmann::json EnergyJson(const TrialEnergy& energy);

}  // namespace gaitkit
