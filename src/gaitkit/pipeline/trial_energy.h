#pragma once

// Energy on the measured motion (DESIGN.md §5, the gait issue): the fitted trial's hip path
// and joint angles go through the subject's Savitzky-Golay smoother, the leg models take the
// fitted link lengths (the density model rescales the segments' mass properties with them),
// and the Newton-Euler model gives each frame's segment energies, joint torques and powers.
// Per stride: the positive work is the sum of the positive increments of the whole body's
// mechanical energy (KE + PE of trunk and legs) between frames, from touchdown to the next
// touchdown of the same foot; mechanical power = that work ÷ the stride's duration (= work ×
// stride frequency), averaged over strides. Metabolic power is eq. 9 with the measured
// contact time; efficiency = mechanical ÷ metabolic.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/dynamics/trial_energetics.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_fit.h"

namespace gaitkit {

struct StrideWindow {
  double begin_s = 0, end_s = 0;  // touchdown to the next touchdown of the same foot
};

struct TrialEnergy {
  TrialEnergetics energetics;
  std::vector<std::string> segment_names;             // the leg segments, proximal to distal
  std::vector<double> stride_work_j, stride_power_w;  // per stride window
  double mean_kinetic_j = 0;
  double mechanical_power_w = 0, mechanical_power_sd_w = 0;  // over strides (NaN: none)
  double contact_time_s = 0;                                 // as given (measured)
  double metabolic_power_w = 0, efficiency_percent = 0;
  double smoother_cutoff_hz = 0;  // the smoother's actual -3 dB point
  int smoother_window = 0;        // samples
  std::vector<std::string> warnings;
};

// `hip_m` is the pelvis path per frame with y up from the floor (the gait stage's levelled
// mean hip, GaitAnalysis::hip_m); `contact_time_s` the measured mean stance time (≤ 0:
// unknown; then no metabolic power). Throws Error when the fit has too few frames for the
// smoother or the hip path another length.
TrialEnergy ComputeTrialEnergy(const Subject& subject, const TrialFit& fit,
                               const std::vector<Eigen::Vector2d>& hip_m,
                               const std::vector<StrideWindow>& strides, double contact_time_s);

// energy.csv: one row per frame and body (the trunk, then each leg's segments): kinetic
// (translational, rotational), potential energy in mJ, and for leg segments the torque at the
// segment's proximal joint (N·mm) and that joint's power (mW).
std::string EnergyCsv(const Subject& subject, const TrialFit& fit, const TrialEnergy& energy);

// The summary.json "energy" object.
nlohmann::json EnergyJson(const TrialEnergy& energy);

}  // namespace gaitkit
