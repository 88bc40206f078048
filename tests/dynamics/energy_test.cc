#include "gaitkit/dynamics/energy.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "gaitkit/dynamics/newton_euler.h"
#include "test_chains.h"

namespace gaitkit {
namespace {

double TotalEnergy(const LegModel& model, const BaseMotion& base, const LegData& data) {
  double total = 0;
  for (const BodyEnergy& e : LegEnergies(model, base, data)) total += e.Total();
  return total;
}

// Hand-worked: one rod of mass m, centre of mass c along X, turning at rate w about the base
// with the rod pointing up (q = pi/2 from +X): KE = ½ m (c w)² + ½ I_zz w², PE = m g c.
TEST(EnergyTest, SingleRodHandWorked) {
  DhRow joint{"hip", 0, 0, 0, 0, JointType::kRevolute};
  DhRow end{"tip", 0, 0.5, 0, 0, JointType::kFixed};
  LegModel model(DhChain({joint, end}));
  model.gravity_world_m_s2 = {0, -9.81, 0};
  BodyInertia& rod = model.bodies[1];
  rod.mass_kg = 2.0;
  rod.com_in_frame_m = {0.25, 0, 0};
  rod.inertia_com_kg_m2 = Eigen::Vector3d(0.001, 0.04, 0.04).asDiagonal();
  LegData data(model);
  ComputeLegVelocities(model, BaseMotion{}, Eigen::VectorXd::Constant(1, std::numbers::pi / 2),
                       Eigen::VectorXd::Constant(1, 3.0), &data);
  const BodyEnergy e = LegEnergies(model, BaseMotion{}, data)[1];
  EXPECT_NEAR(e.kinetic_translational_j, 0.5 * 2.0 * std::pow(0.25 * 3.0, 2), 1e-12);
  EXPECT_NEAR(e.kinetic_rotational_j, 0.5 * 0.04 * 9.0, 1e-12);
  EXPECT_NEAR(e.potential_j, 2.0 * 9.81 * 0.25, 1e-12);
}

// The trunk rides on the base: translating at v it has ½ m v², raised by h it has m g h.
TEST(EnergyTest, BaseBodyMovesWithTheHip) {
  LegModel model(testing::DoveChain());
  model.gravity_world_m_s2 = {0, -9.81, 0};
  model.bodies[0].mass_kg = 0.2955;
  model.bodies[0].com_in_frame_m = {0.0438, 0, 0};
  const BaseMotion base = BaseMotion::Planar({0, 0.1}, 0, {0.414, 0}, 0, {0, 0}, 0);
  const BodyEnergy e = BaseEnergy(model, base);
  EXPECT_NEAR(e.kinetic_translational_j, 0.5 * 0.2955 * 0.414 * 0.414, 1e-12);
  EXPECT_NEAR(e.kinetic_rotational_j, 0.0, 1e-15);
  EXPECT_NEAR(e.potential_j, 0.2955 * 9.81 * 0.1, 1e-12);
}

// Power balance with a fixed base: the joint power Σ τ·θ̇ equals d(KE + PE)/dt along random
// smooth motions of spatial chains. The derivative is a central difference with h = 1e-5 s
// (truncation ~h² E''' ~ 1e-8 W here), so agreement is checked to 1e-6 W plus 1e-6 relative.
TEST(EnergyTest, JointPowerEqualsRateOfEnergy) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 100; ++trial) {
    const int joints = 2 + trial % 3;
    const DhChain chain =
        trial % 7 == 0 ? testing::DoveChain() : testing::RandomChain(joints, trial % 2 == 0, &rng);
    const LegModel model = testing::RandomModel(chain, false, &rng);
    const int n = chain.NumJoints();
    const Eigen::ArrayXd amp = testing::RandomVector(n, 1.5, &rng).array();
    const Eigen::ArrayXd freq = testing::RandomVector(n, 8.0, &rng).array();
    const Eigen::ArrayXd phase = testing::RandomVector(n, 3.0, &rng).array();
    auto q = [&](double t) { return Eigen::VectorXd(amp * (freq * t + phase).sin()); };
    auto qd = [&](double t) { return Eigen::VectorXd(amp * freq * (freq * t + phase).cos()); };
    auto qdd = [&](double t) {
      return Eigen::VectorXd(-amp * freq * freq * (freq * t + phase).sin());
    };
    const double t = 0.21, h = 1e-5;
    LegData data(model);
    const Eigen::VectorXd tau = InverseDynamics(model, BaseMotion{}, q(t), qd(t), qdd(t), &data);
    const double power = tau.dot(qd(t));
    LegData plus(model), minus(model);
    ComputeLegVelocities(model, BaseMotion{}, q(t + h), qd(t + h), &plus);
    ComputeLegVelocities(model, BaseMotion{}, q(t - h), qd(t - h), &minus);
    const double rate =
        (TotalEnergy(model, BaseMotion{}, plus) - TotalEnergy(model, BaseMotion{}, minus)) /
        (2 * h);
    EXPECT_NEAR(power, rate, 1e-6 + 1e-6 * std::abs(power)) << "trial " << trial;
  }
}

// An unforced leg swinging under gravity keeps its energy. Forward dynamics comes from the
// Newton-Euler recursion itself (M's columns from unit accelerations), integrated with RK4 at
// 0.1 ms for 1 s; RK4's error at this step is ~1e-12 of the energy, so a drift above 1e-8
// relative would mean the dynamics are not conservative.
TEST(EnergyTest, UnforcedSwingConservesEnergy) {
  std::mt19937 rng(29);
  const LegModel model = testing::RandomModel(testing::DoveChain(), false, &rng);
  const int n = model.chain.NumJoints();
  LegData data(model);
  auto accel = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd bias = InverseDynamics(model, BaseMotion{}, q, qd, zero, &data);
    const Eigen::VectorXd gravity = InverseDynamics(model, BaseMotion{}, q, zero, zero, &data);
    Eigen::MatrixXd mass(n, n);
    for (int j = 0; j < n; ++j) {
      mass.col(j) =
          InverseDynamics(model, BaseMotion{}, q, zero, Eigen::VectorXd::Unit(n, j), &data) -
          gravity;
    }
    return Eigen::VectorXd(mass.ldlt().solve(-bias));
  };
  auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    ComputeLegVelocities(model, BaseMotion{}, q, qd, &data);
    return TotalEnergy(model, BaseMotion{}, data);
  };
  Eigen::VectorXd q(3), qd(3);
  q << -2.0, -1.0, 1.2;
  qd << 1.0, -2.0, 3.0;
  const double e0 = energy(q, qd);
  const double dt = 1e-4;
  // How far gravity changed the joint rates from their start: an unforced leg whose
  // accelerations came out zero would keep qd and "conserve" energy trivially.
  const Eigen::VectorXd qd0 = qd;
  double rate_change = 0;
  for (int step = 0; step < 10000; ++step) {
    const Eigen::VectorXd k1q = qd, k1v = accel(q, qd);
    const Eigen::VectorXd k2q = qd + 0.5 * dt * k1v, k2v = accel(q + 0.5 * dt * k1q, k2q);
    const Eigen::VectorXd k3q = qd + 0.5 * dt * k2v, k3v = accel(q + 0.5 * dt * k2q, k3q);
    const Eigen::VectorXd k4q = qd + dt * k3v, k4v = accel(q + dt * k3q, k4q);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    rate_change = std::max(rate_change, (qd - qd0).norm());
  }
  // The rates start at |qd| = 3.7 rad/s; gravity on the swinging leg must move them by more
  // than 1 rad/s within the second (a leg that really swings reverses its rates).
  EXPECT_GT(rate_change, 1.0);
  EXPECT_NEAR(energy(q, qd), e0, 1e-8 * std::abs(e0) + 1e-12);
}

}  // namespace
}  // namespace gaitkit
