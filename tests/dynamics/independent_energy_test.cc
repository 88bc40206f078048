// The energy of the synthetic truth by a route that shares nothing with the one under test.
// truth.json's energy (and so every energy test that compares with it) comes from
// BuildLegModel + ComputeTrialEnergetics on SampleSyntheticMotion. Here the same gait
// (SyntheticGait: the hip path and joint angles as functions of time) is turned into energy
// directly: each segment's centre of mass is placed with the chain's forward kinematics (itself
// checked against hand-worked poses in dh_chain_test), its velocity and angular velocity come
// from central differences of those paths at h = 10 µs, and its energy is the closed form
// ½ m v² + ½ ωᵀ R I Rᵀ ω + m g y with the subject file's masses, centres and inertia diagonals.
// From that: the mean kinetic energy, the mechanical power (positive increments of KE + PE
// between frames over the clip), and the efficiency with the truth's metabolic power.
//
// Tolerance 1e-4 relative: both routes sample the same exact functions of time and differ
// only by their central differences' truncation error, (2πf·h)²/6 for motion at f Hz. The
// truth's own step is 0.1 ms (SampleSyntheticMotion), which for content up to 23 Hz (ten
// harmonics of the 2.3 Hz stride) is 3.5e-5; ours at 10 µs is 100x smaller. A wrong mass,
// centre, inertia axis or a missing segment moves the results by far more than 0.01 %.
// Only the dove samples: their segments come from the table model (measured masses and
// inertias); the robot's come from the density model, whose frustum integrals are not closed
// form in the subject file.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gaitkit/config/scene_config.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

struct BodyState {
  Eigen::Vector3d com_m;
  Eigen::Matrix3d world_from_segment;
};

// Every segment's centre of mass and orientation at time t: the trunk on the hip (no pitch
// in the synthetic gait), each leg segment on the frame of its proximal joint with its centre
// `com_m` along that frame's x axis (the modified-DH link to the next joint).
std::vector<BodyState> Bodies(const Subject& subject, const DhChain& chain,
                              const SyntheticGait& gait, double t) {
  std::vector<BodyState> out;
  const Eigen::Vector2d hip = gait.HipAt(t);
  const Eigen::Vector3d hip3(hip.x(), hip.y(), 0);
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0) out.push_back({hip3 + Eigen::Vector3d(s.com_m, 0, 0), Eigen::Matrix3d::Identity()});
  }
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
    const Eigen::Vector3d q = gait.JointAnglesAt(leg, t);
    const std::vector<Eigen::Isometry3d> frames = ForwardKinematics(chain, Eigen::VectorXd(q));
    for (const SegmentSpec& s : subject.segments) {
      if (s.frame == 0) continue;
      const Eigen::Isometry3d& f = frames[s.frame];
      out.push_back({hip3 + f * Eigen::Vector3d(s.com_m, 0, 0), f.linear()});
    }
  }
  return out;
}

struct Energy {
  double kinetic_j = 0, potential_j = 0;
};

Energy EnergyAt(const Subject& subject, const DhChain& chain, const SyntheticGait& gait,
                double t) {
  constexpr double h = 1e-5;
  const std::vector<BodyState> now = Bodies(subject, chain, gait, t),
                               plus = Bodies(subject, chain, gait, t + h),
                               minus = Bodies(subject, chain, gait, t - h);
  // The segments in Bodies' order: trunk(s), then each leg's segments.
  std::vector<const SegmentSpec*> order;
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0) order.push_back(&s);
  }
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
    for (const SegmentSpec& s : subject.segments) {
      if (s.frame != 0) order.push_back(&s);
    }
  }
  Energy e;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const SegmentSpec& s = *order[i];
    const Eigen::Vector3d v = (plus[i].com_m - minus[i].com_m) / (2 * h);
    // ω from the rotation between t - h and t + h, in the world frame.
    const Eigen::AngleAxisd turn(plus[i].world_from_segment * minus[i].world_from_segment.transpose());
    const Eigen::Vector3d omega = turn.axis() * turn.angle() / (2 * h);
    const Eigen::Matrix3d& r = now[i].world_from_segment;
    const Eigen::Matrix3d inertia_world = r * s.inertia_kg_m2.asDiagonal() * r.transpose();
    e.kinetic_j += 0.5 * s.mass_kg * v.squaredNorm() + 0.5 * omega.dot(inertia_world * omega);
    e.potential_j += s.mass_kg * subject.gravity_m_s2 * now[i].com_m.y();
  }
  return e;
}

class IndependentEnergyTest : public ::testing::TestWithParam<const char*> {};

TEST_P(IndependentEnergyTest, TruthEnergyMatchesClosedFormSegments) {
  const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / GetParam();
  const LoadedScene loaded = LoadScene(dir / "scene.yaml");
  const SynthScene& scene = loaded.scene;
  ASSERT_EQ(loaded.subject.inertia_model, InertiaModel::kTable);
  const SyntheticGait gait(scene.subject.chain, scene.motion.gait, scene.motion.posture);
  std::ifstream in(dir / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(in)["summary"]["energy"];

  const int frames = scene.NumFrames();
  ASSERT_GT(frames, 10);
  double kinetic_sum = 0, positive_work = 0, previous_total = 0;
  for (int f = 0; f < frames; ++f) {
    const Energy e = EnergyAt(loaded.subject, scene.subject.chain, gait, scene.FrameTime(f));
    kinetic_sum += e.kinetic_j;
    const double total = e.kinetic_j + e.potential_j;
    if (f > 0) positive_work += std::max(0.0, total - previous_total);
    previous_total = total;
  }
  const double duration_s = scene.FrameTime(frames - 1) - scene.FrameTime(0);
  const double mean_kinetic_mj = kinetic_sum / frames * 1e3;
  const double mechanical_mw = positive_work / duration_s * 1e3;
  const double metabolic_w = truth["metabolic_power_w"].get<double>();
  // Eq. 9 by hand: c·W_b / t_c with the subject's coefficient, mass and gravity.
  EXPECT_NEAR(metabolic_w,
              loaded.subject.cost_coefficient_j_per_n * loaded.subject.WeightN() /
                  truth["contact_time_s"].get<double>(),
              1e-9 * metabolic_w);
  const double efficiency = mechanical_mw * 1e-3 / metabolic_w;
  std::printf("%s: mean KE %.6f mJ (truth.json %.6f), mechanical %.6f mW (%.6f), "
              "positive work %.6f mJ over %.4f s, efficiency %.6f (%.6f)\n",
              GetParam(), mean_kinetic_mj, truth["mean_kinetic_energy_mj"].get<double>(),
              mechanical_mw, truth["mechanical_power_mw"].get<double>(), positive_work * 1e3,
              duration_s, efficiency, truth["efficiency"].get<double>());
  EXPECT_NEAR(truth["mean_kinetic_energy_mj"].get<double>(), mean_kinetic_mj,
              1e-4 * mean_kinetic_mj);
  EXPECT_NEAR(truth["mechanical_power_mw"].get<double>(), mechanical_mw, 1e-4 * mechanical_mw);
  EXPECT_NEAR(truth["efficiency"].get<double>(), efficiency, 1e-4 * efficiency);
}

INSTANTIATE_TEST_SUITE_P(DoveSamples, IndependentEnergyTest,
                         ::testing::Values("dove_slow", "dove_moderate"));

}  // namespace
}  // namespace gaitkit
