// The measured pipeline's mechanical power, positive work per stride and efficiency against
// an independent truth (issue 17: energy was only printed, never asserted). The pipeline:
// the bundled samples' truth markers (visible ones, 0.15 mm of noise, the tracking target on
// these cameras) -> FitTrial -> AnalyseTrialGait (strides, stance time, levelled hip) ->
// ComputeTrialEnergy (Savitzky-Golay smoother, Newton-Euler energies, positive work).
// The truth: the whole body's energy at every frame from the synthetic gait in closed form
// (tests/support/closed_form_energy.h: FK, central differences, ½mv² + ½ωᵀIω + mgy; it shares
// no code with the energy stage), its positive work over the same stride windows (the
// windows' own error is the gait stage's, held elsewhere), eq. 9 with the truth's contact
// time.
//
// The tolerance is derived, not read off the output. Two things move the measured power:
// 1. The smoother. The positive work counts every rise of the energy between frames, so
//    cutting the energy's harmonics lowers it. Its bias is computed on the truth: the exact
//    kinematics (truth lengths) through ComputeTrialEnergy with the subject's smoother,
//    minus the closed-form value.
// 2. The fit's noise, which adds rises. A Monte-Carlo over the exact kinematics: every
//    observed angle gets Gaussian noise of the fit's own per-frame SD (LegFitResult::q_sd; a
//    bridged angle gets none: the prior's path there is smooth, its error a slow bias the
//    smoothing-bias term does not hold either, so a failure points at it), the hip the fit's
//    residual RMS / √2 per axis (the fit reports no hip SD; the hip marker's own residual is
//    its noise), through the same ComputeTrialEnergy; 40 draws give the noise's mean shift
//    and SD (white noise: the fit's angles are correlated in time by the jerk prior, so this
//    overstates their high-frequency share and the bound is on the generous side).
// Held: |measured - truth| <= |smoothing bias| + |noise shift| + 3 SD, for the power and each
// stride's work, and the stronger |measured - (truth + bias + shift)| <= 3 SD (what is left
// once both known effects are added is noise); the efficiency to that relative bound plus the stance time's, 0.02 of the
// stride (the gait issue's duty-factor target) over the stance. The product target, 3 % (the
// gait issue's for energy), is a KNOWN SHORTFALL where the smoother alone misses it; then the
// run's warnings must say so (no silent error over 5 %).
//
// Why dove_moderate reads 7 % low (153 vs 165 mW): the subject asks for a 12 Hz smoother; at
// 60 fps the cubic Savitzky-Golay windows give 9.6 Hz (7 frames) or 14.3 Hz (5 frames), and
// HalfWidthForCutoff takes the one at or below the request. A 2.59 Hz stride has its energy's
// step harmonics at 5.2, 10.4, 15.5 Hz: the 9.6 Hz window cuts the second, -7.5 % on the
// exact kinematics. The fit and tracking add < 1 % on top. Not a defect of the fit or the
// energy code: a property of the smoother at this frame rate (dove_slow, 2.27 Hz: -2.4 %).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "gaitkit/config/scene_config.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/trial_energy.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/synth/synthetic_gait.h"
#include "gaitkit/util/stats.h"
#include "support/closed_form_energy.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

constexpr double kProductTarget = 0.03;   // the gait issue's energy target
constexpr double kSilentLimit = 0.05;     // no error over 5 % without a warning
constexpr double kDutyTarget = 0.02;      // the gait issue's duty-factor target
constexpr int kDraws = 40;

struct Powers {
  double mean_w = 0;
  std::vector<double> stride_work_j;
};

Powers PowersOf(const TrialEnergy& e) { return {e.mechanical_power_w, e.stride_work_j}; }

class MeasuredEnergyTest : public ::testing::TestWithParam<const char*> {};

TEST_P(MeasuredEnergyTest, PowerWorkAndEfficiencyAgainstClosedFormTruth) {
  const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / GetParam();
  const LoadedScene loaded = LoadScene(dir / "scene.yaml");
  const Subject subject = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml");
  const SyntheticGait gait(loaded.scene.subject.chain, loaded.scene.motion.gait,
                           loaded.scene.motion.posture);

  // The measured pipeline.
  std::vector<MarkerRow> rows = ReadMarkersCsv(dir / "truth_markers.csv");
  std::mt19937 rng(11);
  std::normal_distribution<double> noise_mm(0.0, 0.15);
  for (MarkerRow& r : rows) {
    if (r.visible) r.x_mm += noise_mm(rng), r.y_mm += noise_mm(rng);
  }
  const TrialFit fit = FitTrial(subject, rows, subject.fit);
  const GaitAnalysis g = AnalyseTrialGait(subject, rows, fit);
  std::vector<StrideWindow> strides;
  for (const Stride& st : g.strides) strides.push_back({st.touchdown_s, st.next_touchdown_s});
  ASSERT_GE(strides.size(), 2u);
  const TrialEnergy measured =
      ComputeTrialEnergy(subject, fit, g.hip_m, strides, g.summary.stance_s.mean);
  ASSERT_EQ(measured.stride_work_j.size(), strides.size());

  // The closed-form truth over the same windows.
  const std::vector<double>& t = fit.time_s;
  const int n = static_cast<int>(t.size());
  std::vector<double> total_j(n);
  for (int f = 0; f < n; ++f) {
    total_j[f] = testing::ClosedFormEnergyAt(loaded.subject, loaded.scene.subject.chain, gait, t[f])
                     .Total();
  }
  Powers truth;
  std::vector<double> truth_power;
  for (const StrideWindow& w : strides) {
    truth.stride_work_j.push_back(testing::PositiveWorkBetween(t, total_j, w.begin_s, w.end_s));
    truth_power.push_back(truth.stride_work_j.back() / (w.end_s - w.begin_s));
  }
  truth.mean_w = Mean(truth_power);

  // 1. The smoother's bias: the exact kinematics through the energy stage.
  std::vector<std::vector<Eigen::Vector3d>> q(fit.legs.size(), std::vector<Eigen::Vector3d>(n));
  std::vector<Eigen::Vector2d> hip(n);
  for (int f = 0; f < n; ++f) {
    hip[f] = gait.HipAt(t[f]);
    for (std::size_t leg = 0; leg < fit.legs.size(); ++leg)
      q[leg][f] = gait.JointAnglesAt(static_cast<int>(leg), t[f]);
  }
  TrialEnergyModel exact_model = TrialEnergyModelOf(subject, fit);
  for (LegModel& m : exact_model.legs) m = BuildLegModel(loaded.subject, loaded.subject.chain);
  const double contact_s = g.summary.stance_s.mean;
  const Powers smoothed =
      PowersOf(ComputeTrialEnergy(exact_model, t, q, hip, strides, contact_s));

  // 2. The fit's noise, Monte-Carlo over the exact kinematics.
  std::mt19937 mc_rng(5);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<double> mc_power;
  std::vector<std::vector<double>> mc_work(strides.size());
  const double hip_sd_m = fit.legs[0].rms_m / std::sqrt(2.0);
  for (int draw = 0; draw < kDraws; ++draw) {
    auto qn = q;
    auto hn = hip;
    for (std::size_t leg = 0; leg < fit.legs.size(); ++leg) {
      const LegFitResult& l = fit.legs[leg];
      for (int f = 0; f < n; ++f) {
        for (int j = 0; j < 3; ++j) {
          const double sd = l.q_sd[f][j];
          if (std::isfinite(sd) && !l.angle_bridged[f][j]) qn[leg][f][j] += sd * z(mc_rng);
        }
      }
    }
    for (Eigen::Vector2d& h : hn) h += hip_sd_m * Eigen::Vector2d(z(mc_rng), z(mc_rng));
    const TrialEnergy e = ComputeTrialEnergy(exact_model, t, qn, hn, strides, contact_s);
    mc_power.push_back(e.mechanical_power_w);
    for (std::size_t s = 0; s < strides.size(); ++s) mc_work[s].push_back(e.stride_work_j[s]);
  }

  const double smooth_bias = smoothed.mean_w - truth.mean_w;
  const double noise_shift = Mean(mc_power) - smoothed.mean_w;
  const double noise_sd = SampleSD(mc_power);
  const double tolerance = std::abs(smooth_bias) + std::abs(noise_shift) + 3 * noise_sd;
  const double error = measured.mechanical_power_w / truth.mean_w - 1;
  std::printf(
      "%s: power %.2f mW, truth %.2f mW (%+.2f %%); smoother bias %+.2f mW (%d frames, %.2f "
      "Hz), noise shift %+.2f mW, SD %.2f mW: bound ±%.2f mW; truth + bias + shift %.2f mW\n",
      GetParam(), measured.mechanical_power_w * 1e3, truth.mean_w * 1e3, 100 * error,
      smooth_bias * 1e3, measured.smoother_window, measured.smoother_cutoff_hz,
      noise_shift * 1e3, noise_sd * 1e3, tolerance * 1e3,
      (truth.mean_w + smooth_bias + noise_shift) * 1e3);
  EXPECT_NEAR(measured.mechanical_power_w, truth.mean_w, tolerance);
  // Stronger: once the two known effects are added to the truth, what is left is noise.
  EXPECT_NEAR(measured.mechanical_power_w, truth.mean_w + smooth_bias + noise_shift,
              3 * noise_sd);

  for (std::size_t s = 0; s < strides.size(); ++s) {
    const double bias = smoothed.stride_work_j[s] - truth.stride_work_j[s];
    const double shift = Mean(mc_work[s]) - smoothed.stride_work_j[s];
    const double tol = std::abs(bias) + std::abs(shift) + 3 * SampleSD(mc_work[s]);
    std::printf("  stride %zu (%.3f-%.3f s): work %.3f mJ, truth %.3f mJ, bound ±%.3f mJ\n", s,
                strides[s].begin_s, strides[s].end_s, measured.stride_work_j[s] * 1e3,
                truth.stride_work_j[s] * 1e3, tol * 1e3);
    EXPECT_NEAR(measured.stride_work_j[s], truth.stride_work_j[s], tol) << "stride " << s;
    EXPECT_NEAR(measured.stride_work_j[s], truth.stride_work_j[s] + bias + shift,
                3 * SampleSD(mc_work[s]))
        << "stride " << s << ": beyond the smoother's bias and the noise";
  }

  // Efficiency: the power's relative bound plus the stance time's (t_c = duty x stride, so a
  // duty-factor error of 0.02 is 0.02 x stride / t_c relative).
  const nlohmann::json energy_truth = [&] {
    std::ifstream in(dir / "truth.json");
    return nlohmann::json::parse(in)["summary"]["energy"];
  }();
  const double truth_contact_s = energy_truth["contact_time_s"].get<double>();
  const double truth_metabolic_w =
      subject.cost_coefficient_j_per_n * subject.WeightN() / truth_contact_s;
  const double truth_efficiency = 100 * truth.mean_w / truth_metabolic_w;
  const double stride_s = 1 / loaded.scene.motion.gait.stride_frequency_hz;
  const double efficiency_rel_tol = tolerance / truth.mean_w + kDutyTarget * stride_s / truth_contact_s;
  std::printf("  efficiency %.3f %%, truth %.3f %% (bound ±%.1f %% of it); contact %.4f s, "
              "truth %.4f s\n",
              measured.efficiency_percent, truth_efficiency, 100 * efficiency_rel_tol,
              measured.contact_time_s, truth_contact_s);
  EXPECT_NEAR(measured.efficiency_percent, truth_efficiency, efficiency_rel_tol * truth_efficiency);

  // The product target, and no silent miss.
  bool warned = false;
  for (const std::string& w : measured.warnings) warned |= w.find("depends on the smoother") != std::string::npos;
  if (std::abs(error) > kProductTarget) {
    std::printf("KNOWN SHORTFALL (issue 17): %s mechanical power %+.2f %% from the truth (target "
                "%.0f %%): the smoother's bias alone is %+.2f %%\n",
                GetParam(), 100 * error, 100 * kProductTarget, 100 * smooth_bias / truth.mean_w);
  }
  if (std::abs(error) > kSilentLimit) {
    EXPECT_TRUE(warned) << "a power " << 100 * error << " % off the truth without a warning";
  }
}

INSTANTIATE_TEST_SUITE_P(DoveSamples, MeasuredEnergyTest,
                         ::testing::Values("dove_slow", "dove_moderate"));

}  // namespace
}  // namespace gaitkit
