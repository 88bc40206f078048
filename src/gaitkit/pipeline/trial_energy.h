#pragma once

// The energy stage of a Subject: dynamics/trial_energy.h with the subject's and the fit's
// model (config/stage_models.h), and its tables (io/energy_table.h).

#include <Eigen/Core>
#include <vector>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/dynamics/trial_energy.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/io/energy_table.h"

namespace gaitkit {

inline TrialEnergy ComputeTrialEnergy(const Subject& subject, const TrialFit& fit,
                                      const std::vector<Eigen::Vector2d>& hip_m,
                                      const std::vector<StrideWindow>& strides,
                                      double contact_time_s) {
  std::vector<std::vector<Eigen::Vector3d>> q_rad;
  for (const LegFitResult& leg : fit.legs) q_rad.push_back(leg.q);
  return ComputeTrialEnergy(TrialEnergyModelOf(subject, fit), fit.time_s, q_rad, hip_m, strides,
                            contact_time_s);
}

}  // namespace gaitkit
