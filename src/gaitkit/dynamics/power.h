#pragma once

// Joint power and mechanical power: the one definition the energy stage uses
// (dynamics/trial_energy.h). Joint power is τ_j·θ̇_j (energy.csv's power_mw). The positive
// mechanical work of a stride is the sum of the positive increments of the whole body's
// mechanical energy between frames (PositiveWorkJ, dynamics/trial_energetics.h: it counts the
// work the ground does through the stance leg, which the swing-leg joint torques cannot), and
// the mechanical power is that work over the stride's duration (DESIGN.md §5).

#include <Eigen/Core>

namespace gaitkit {

// τ_j θ̇_j for each joint, W.
Eigen::VectorXd JointPowers(const Eigen::VectorXd& tau_n_m, const Eigen::VectorXd& qd_rad_s);

// Mean power over a stride from the positive work done in it: work ÷ duration (= work ×
// stride frequency), W. Throws Error for a duration that is not positive.
double MechanicalPowerW(double positive_work_j, double duration_s);

}  // namespace gaitkit
