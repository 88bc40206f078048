#pragma once

// Energy bookkeeping of a whole trial (DESIGN.md §5), from sampled kinematics: the hip's
// motion and each leg's joint angles, rates and accelerations per frame. Per frame it gives
// each segment's kinetic and potential energy, the joint torques of the swing-leg Newton-Euler
// model (no ground reaction force: it is not measured) and the joint powers. Over the trial it
// gives the mean kinetic energy and the positive mechanical work, taken as the sum of the
// positive increments of the whole body's mechanical energy (KE + PE of trunk and legs)
// between frames; that counts the work the ground does through the stance leg, which the
// swing-leg torques cannot.

#include <Eigen/Core>
#include <vector>

#include "gaitkit/dynamics/energy.h"
#include "gaitkit/dynamics/leg_model.h"
#include "gaitkit/dynamics/power.h"

namespace gaitkit {

struct TrialMotion {
  std::vector<double> time_s;
  std::vector<BaseMotion> base;  // per frame
  // legs[leg][frame]
  std::vector<std::vector<Eigen::VectorXd>> q, qd, qdd;
};

struct FrameEnergetics {
  BodyEnergy trunk;
  std::vector<std::vector<BodyEnergy>> legs;  // legs[leg][frame index of the chain]
  std::vector<Eigen::VectorXd> tau_n_m;       // per leg
  std::vector<Eigen::VectorXd> power_w;       // per leg, τ·θ̇
  double total_kinetic_j = 0, total_potential_j = 0;
};

struct TrialEnergetics {
  std::vector<FrameEnergetics> frames;
  double mean_kinetic_j = 0;
  double positive_work_j = 0;  // Σ max(ΔE, 0) over the trial
  double duration_s = 0;
  // Positive work per unit time over the trial, W.
  double MechanicalPowerW() const {
    return duration_s > 0 ? gaitkit::MechanicalPowerW(positive_work_j, duration_s) : 0;
  }
};

// Throws Error when the motion's arrays disagree in size or hold NaNs.
TrialEnergetics ComputeTrialEnergetics(const LegModel& model, const TrialMotion& motion);
// One model per leg (each with its own fitted link lengths); the trunk is models[0]'s base
// body and is counted once.
TrialEnergetics ComputeTrialEnergetics(const std::vector<LegModel>& models,
                                       const TrialMotion& motion);

// Σ max(ΔE, 0) of the whole body's mechanical energy over the frame steps inside
// [t_begin_s, t_end_s] (a stride), J.
double PositiveWorkJ(const TrialEnergetics& energetics, const std::vector<double>& time_s,
                     double t_begin_s, double t_end_s);

}  // namespace gaitkit
