// Energy on measured motion: the bundled samples' truth markers (visible ones, with 0.15 mm of
// noise, the tracking target on these cameras) go through the fit and the Savitzky-Golay
// smoother into the Newton-Euler model, and the mean kinetic energy is compared with the one
// synth computed from the exact kinematics with the same model (truth.json). Target: 3 % (the
// gait issue). The trunk's ½mv² dominates, so this checks the hip path's velocity above all.

#include "gaitkit/pipeline/trial_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

struct SampleEnergy {
  TrialFit fit;
  TrialEnergy energy;
  nlohmann::json truth;
};

SampleEnergy EnergyOfSample(const std::string& sample, const std::string& subject_file) {
  const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / sample;
  const Subject subject = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / subject_file);
  std::vector<MarkerRow> rows = ReadMarkersCsv(dir / "truth_markers.csv");
  std::mt19937 rng(11);
  std::normal_distribution<double> noise_mm(0.0, 0.15);
  for (MarkerRow& r : rows) {
    if (r.visible) r.x_mm += noise_mm(rng), r.y_mm += noise_mm(rng);
  }
  SampleEnergy out;
  out.fit = FitTrial(subject, rows, subject.fit);
  // The gait stage as `gaitkit run` uses it: whole strides, the measured stance time and the
  // levelled hip path.
  const GaitAnalysis gait = AnalyseTrialGait(subject, rows, out.fit);
  std::vector<StrideWindow> strides;
  for (const Stride& st : gait.strides) strides.push_back({st.touchdown_s, st.next_touchdown_s});
  out.energy =
      ComputeTrialEnergy(subject, out.fit, gait.hip_m, strides, gait.summary.stance_s.mean);
  std::ifstream in(dir / "truth.json");
  out.truth = nlohmann::json::parse(in);
  return out;
}

class TrialEnergySampleTest : public ::testing::TestWithParam<std::pair<const char*, const char*>> {
};

TEST_P(TrialEnergySampleTest, MeanKineticEnergyWithinThreePercentOfTruth) {
  const SampleEnergy s = EnergyOfSample(GetParam().first, GetParam().second);
  const double truth_mj = s.truth["summary"]["energy"]["mean_kinetic_energy_mj"];
  const double measured_mj = s.energy.mean_kinetic_j * 1e3;
  std::printf(
      "%s: mean KE %.3f mJ (truth %.3f, %+.2f %%), power %.1f ± %.1f mW over %zu strides, "
      "metabolic %.3f W, efficiency %.2f %%, smoother %d frames, cutoff %.2f Hz\n",
      GetParam().first, measured_mj, truth_mj, 100 * (measured_mj / truth_mj - 1),
      s.energy.mechanical_power_w * 1e3, s.energy.mechanical_power_sd_w * 1e3,
      s.energy.stride_power_w.size(), s.energy.metabolic_power_w, s.energy.efficiency_percent,
      s.energy.smoother_window, s.energy.smoother_cutoff_hz);
  EXPECT_NEAR(measured_mj, truth_mj, 0.03 * truth_mj);
  EXPECT_GT(s.energy.stride_power_w.size(), 0u);
  EXPECT_LE(s.energy.smoother_cutoff_hz, 12.0 + 1e-9);
  // Eq. 9 with the measured contact time (one foot's stance) and the subject's weight.
  EXPECT_NEAR(s.energy.metabolic_power_w, 0.225 * 0.310 * 9.81 / s.energy.contact_time_s, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Samples, TrialEnergySampleTest,
                         ::testing::Values(std::make_pair("dove_slow", "dove.yaml"),
                                           std::make_pair("dove_moderate", "dove.yaml")));

// energy.csv has the trunk and three segments per leg for every frame, and its kinetic
// energies add up to the trial's per-frame total.
TEST(TrialEnergyTest, EnergyCsvAddsUpToTheFrameTotals) {
  const SampleEnergy s = EnergyOfSample("dove_slow", "dove.yaml");
  const Subject subject = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml");
  std::stringstream csv(EnergyCsv(subject, s.fit, s.energy));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "frame,time_s,leg,segment,kinetic_translational_mj,kinetic_rotational_mj,kinetic_mj,"
            "potential_mj,joint,torque_n_mm,power_mw");
  std::vector<double> kinetic(s.fit.time_s.size(), 0.0);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 11u) << line;
    kinetic[std::stoi(c[0])] += std::stod(c[6]);
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(s.fit.time_s.size()) * 7);
  for (std::size_t f = 0; f < kinetic.size(); ++f) {
    // Rows carry 5 decimals of mJ: 7 bodies × 5e-6 mJ of rounding.
    EXPECT_NEAR(kinetic[f], s.energy.energetics.frames[f].total_kinetic_j * 1e3, 4e-5) << f;
  }
}

}  // namespace
}  // namespace gaitkit
