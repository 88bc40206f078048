// The stress suite's summary (issue 12): after every scene has run (ctest fixture), the
// per-scene table and the confidence calibration over all scenes: for each confidence decile,
// the share of reported points within 2 px of the truth. Asserts that every scene left its
// result, and the calibration targets over the suite: >= 99 % of points with
// confidence >= 0.5 within 2 px, and >= 95 % of wholly visible markers given >= 0.5 (known
// shortfalls are printed and a looser stated bound guarded, as in the scene test).
// Run as `stress_summary_test --results DIR SCENE...`.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "stress/stress_metrics.h"

namespace gaitkit {
namespace {

std::string g_results;
std::vector<std::string> g_scenes;

TEST(StressSummary, TableAndConfidenceCalibration) {
  ASSERT_FALSE(g_scenes.empty()) << "pass --results DIR SCENE...";
  std::printf(
      "| scene | conf>=0.5 wrong/all | max err px | near found | stride | frequency | velocity "
      "| duty | strides | knee+ankle RMS deg | bridged (visible) | silent bad strides | "
      "warnings |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::array<int, 10> count{}, within{};
  int confident = 0, confident_within = 0, wholly = 0;
  double wholly_confident = 0;
  for (const std::string& scene : g_scenes) {
    const std::filesystem::path file = std::filesystem::path(g_results) / (scene + ".json");
    if (!std::filesystem::exists(file)) {
      ADD_FAILURE() << scene << ": no result (its scene test did not finish)";
      continue;
    }
    const testing::StressMetrics m = testing::ReadStressResult(file);
    testing::PrintStressRow(scene, m);
    for (const auto& [c, e] : m.points) {
      const int decile = std::min(9, static_cast<int>(c * 10));
      ++count[decile], within[decile] += e <= 2.0;
      if (c >= 0.5) ++confident, confident_within += e <= 2.0;
    }
    wholly += m.wholly_visible;
    wholly_confident += m.wholly_confident_share * m.wholly_visible;
  }
  std::printf("\nCONFIDENCE CALIBRATION (all scenes; share of reported points within 2 px)\n");
  std::printf("| confidence | points | within 2 px |\n|---|---|---|\n");
  for (int d = 0; d < 10; ++d) {
    std::printf("| %.1f-%.1f | %d | %s |\n", d / 10.0, (d + 1) / 10.0, count[d],
                count[d] ? (std::to_string(100.0 * within[d] / count[d]).substr(0, 5) + " %").c_str()
                         : "-");
  }
  const double confident_share = confident ? double(confident_within) / confident : 1.0;
  const double given_share = wholly ? wholly_confident / wholly : 1.0;
  std::printf("confidence >= 0.5: %d points, %.2f %% within 2 px (target >= 99 %%)\n", confident,
              100 * confident_share);
  std::printf("wholly visible markers with confidence >= 0.5: %.2f %% of %d (target >= 95 %%)\n",
              100 * given_share, wholly);
  // Known shortfalls of the calibration (issue 12, part 2 only partly done): the bounds guarded.
  constexpr double kConfidentWithinTarget = 0.99, kConfidentWithinGuard = 0.99;
  // 95.03 % of the wholly visible markers get >= 0.5 on the suite since each marker's expected
  // size is learned from its own clean blobs (94.26 % before: the far leg's smaller dots were
  // taken for cut ones; 83 % before h26's size-scaled completeness): the 95 % is met
  // and asserted (the plain and the sanitized build of a fresh clone both give 95.03 %).
  constexpr double kGivenTarget = 0.95, kGivenGuard = kGivenTarget;
  if (confident_share < kConfidentWithinTarget)
    std::printf("KNOWN SHORTFALL (issue 12): all confident_within_2px = %.4f (target 0.99)\n",
                confident_share);
  if (given_share < kGivenTarget)
    std::printf("KNOWN SHORTFALL (issue 12): all wholly_visible_confident = %.4f (target 0.95)\n",
                given_share);
  EXPECT_GE(confident_share, kConfidentWithinGuard);
  EXPECT_GE(given_share, kGivenGuard);
}

}  // namespace
}  // namespace gaitkit

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--results" && i + 1 < argc) {
      gaitkit::g_results = argv[++i];
    } else {
      gaitkit::g_scenes.push_back(a);
    }
  }
  return RUN_ALL_TESTS();
}
