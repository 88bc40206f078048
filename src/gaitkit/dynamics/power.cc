#include "gaitkit/dynamics/power.h"

#include "gaitkit/util/error.h"

namespace gaitkit {

Eigen::VectorXd JointPowers(const Eigen::VectorXd& tau_n_m, const Eigen::VectorXd& qd_rad_s) {
  return tau_n_m.cwiseProduct(qd_rad_s);
}

double MechanicalPowerW(double positive_work_j, double duration_s) {
  Check(duration_s > 0, "mechanical power: the stride's duration must be positive");
  return positive_work_j / duration_s;
}

}  // namespace gaitkit
