#include "gaitkit/dynamics/power.h"

#include <gtest/gtest.h>

#include "gaitkit/dynamics/trial_energetics.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// Whole-body energies (KE + PE) by hand, at 10 fps: 1.0, 3.0, 2.0, 5.0, 4.5 J. The positive
// increments are +2 (0 → 0.1 s) and +3 (0.2 → 0.3 s); the drops (−1, −0.5) are absorbed and
// add nothing. So a "stride" from 0 to 0.4 s did 5 J of positive work, 12.5 W over 0.4 s;
// one from 0.1 to 0.2 s holds only the drop, 0 J. Sums of a few exact binary values: the
// results are exact up to rounding of the energies' decimal inputs (1e-12).
TEST(PowerTest, PositiveWorkAndMechanicalPowerByHand) {
  const std::vector<double> time_s = {0.0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<double> total_j = {1.0, 3.0, 2.0, 5.0, 4.5};
  TrialEnergetics e;
  for (std::size_t k = 0; k < time_s.size(); ++k) {
    FrameEnergetics f;
    // Split unevenly between kinetic and potential: only their sum counts.
    f.total_kinetic_j = 0.25 * total_j[k];
    f.total_potential_j = 0.75 * total_j[k];
    e.frames.push_back(f);
  }
  EXPECT_NEAR(PositiveWorkJ(e, time_s, 0.0, 0.4), 5.0, 1e-12);
  EXPECT_NEAR(PositiveWorkJ(e, time_s, 0.1, 0.2), 0.0, 1e-12);
  EXPECT_NEAR(PositiveWorkJ(e, time_s, 0.2, 0.4), 3.0, 1e-12);
  EXPECT_NEAR(MechanicalPowerW(5.0, 0.4), 12.5, 1e-12);
  // The trial-level power is the same definition over the whole clip.
  e.positive_work_j = 5.0, e.duration_s = 0.4;
  EXPECT_NEAR(e.MechanicalPowerW(), 12.5, 1e-12);
  EXPECT_THROW(MechanicalPowerW(0.089, 0.0), Error);
}

TEST(PowerTest, JointPowerIsTorqueTimesRate) {
  const Eigen::VectorXd p = JointPowers(Eigen::Vector3d(1, -2, 3), Eigen::Vector3d(4, 5, -6));
  EXPECT_EQ(p, Eigen::Vector3d(4, -10, -18));
}

}  // namespace
}  // namespace gaitkit
