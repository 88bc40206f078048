#pragma once

// The energy stage on the measured motion (DESIGN.md §5, the gait issue): the fitted trial's
// hip path and joint angles go through a Savitzky-Golay smoother, each leg's model carries
// its fitted link lengths (config/stage_models.h builds them from the subject), and the
// Newton-Euler model gives each frame's segment energies, joint torques and powers.
// Per stride: the positive work is the sum of the positive increments of the whole body's
// mechanical energy (KE + PE of trunk and legs) between frames, from touchdown to the next
// touchdown of the same foot (dynamics/power.h); mechanical power = that work ÷ the stride's
// duration, averaged over strides. Metabolic power is eq. 9 with the measured contact time;
// efficiency = mechanical ÷ metabolic.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitkit/dynamics/leg_model.h"
#include "gaitkit/dynamics/trial_energetics.h"

namespace gaitkit {

// What the energy stage needs of the subject and the fit's link lengths.
struct TrialEnergyModel {
  std::vector<LegModel> legs;  // one per fitted leg, in the fit's order, with its link lengths
  double cutoff_hz = 12;       // the smoother's wanted -3 dB frequency
  int polynomial_order = 3;
  double cost_coefficient_j_per_n = 0;  // eq. 9
  double weight_n = 0;
  double mass_kg = 0;  // for the plausibility of eq. 9's power (metabolic.h)
  std::vector<std::string> segment_names;  // the leg segments, proximal to distal
};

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
  // The same mechanical power with the next narrower smoothing window (the next wider when
  // the window is already the narrowest; NaN when the clip holds neither): how much the
  // smoother's choice moves it. Over kPowerSmootherSensitivity apart, `warnings` says so.
  double alternative_power_w = 0;
  double alternative_cutoff_hz = 0;
  std::vector<std::string> warnings;
};

// The positive work sums every rise of the body's energy between frames, so it depends on
// the smoother's cutoff: on the dove's moderate walk at 60 fps the 7-frame window (9.6 Hz)
// gives 7.5 % less than the exact kinematics (the energy's second step harmonic, 10.4 Hz, is
// cut) and the 5-frame window (14.3 Hz) 2.7 % less plus noise (tests/pipeline/
// measured_energy_test.cc). Two neighbouring windows more than this far apart say the power is
// uncertain by about as much: a warning (the gait issue's 5 % for a silent error).
inline constexpr double kPowerSmootherSensitivity = 0.05;

// `time_s` and `q_rad[leg][frame]` are the fit's frames and joint angles; `hip_m` is the
// pelvis path per frame with y up from the floor (the gait stage's levelled mean hip,
// GaitAnalysis::hip_m); `contact_time_s` the measured mean stance time (≤ 0: unknown; then no
// metabolic power). Throws Error when there are too few frames for the smoother or the hip
// path another length.
TrialEnergy ComputeTrialEnergy(const TrialEnergyModel& model, const std::vector<double>& time_s,
                               const std::vector<std::vector<Eigen::Vector3d>>& q_rad,
                               const std::vector<Eigen::Vector2d>& hip_m,
                               const std::vector<StrideWindow>& strides, double contact_time_s);

}  // namespace gaitkit
