// The energy of the synthetic truth by a route that shares nothing with the one under test
// (tests/support/closed_form_energy.h).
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
#include "support/closed_form_energy.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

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
    const testing::ClosedFormEnergy e = testing::ClosedFormEnergyAt(loaded.subject, scene.subject.chain, gait, scene.FrameTime(f));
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
