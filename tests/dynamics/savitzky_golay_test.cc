#include "gaitkit/dynamics/savitzky_golay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// A cubic is inside the filter's polynomial space, so value, rate and acceleration come out
// exactly (to rounding, ~1e-9 relative at these magnitudes), at the ends too where the window
// slides inward.
TEST(SavitzkyGolayTest, ReproducesPolynomialsUpToItsOrderExactly) {
  const double fps = 60;
  const SavitzkyGolay filter({6, 3, fps});
  std::vector<double> x;
  auto p = [](double t) { return 0.3 - 1.2 * t + 4.0 * t * t - 2.5 * t * t * t; };
  for (int i = 0; i < 40; ++i) x.push_back(p(i / fps));
  const SmoothedSignal s = filter.Apply(x);
  for (int i = 0; i < 40; ++i) {
    const double t = i / fps;
    EXPECT_NEAR(s.value[i], p(t), 1e-10) << i;
    EXPECT_NEAR(s.rate[i], -1.2 + 8.0 * t - 7.5 * t * t, 1e-8) << i;
    EXPECT_NEAR(s.acceleration[i], 8.0 - 15.0 * t, 1e-6) << i;
  }
}

// The classic tabulated Savitzky-Golay weights (Savitzky & Golay 1964; any table of them),
// read off as the centred response to a unit impulse at each window position (sample rate
// 1/s, so rate and acceleration are per sample and per sample²): the 5-point quadratic smooth
// (-3, 12, 17, 12, -3)/35, its second derivative (2, -1, -2, -1, 2)/7, the 7-point quadratic
// first derivative (-3, -2, -1, 0, 1, 2, 3)/28 and the 7-point cubic smooth
// (-2, 3, 6, 7, 6, 3, -2)/21. Exact rationals, so 1e-12 is rounding only.
TEST(SavitzkyGolayTest, CentredWeightsAreTheTabulatedCoefficients) {
  auto centred = [](int half_width, int order, int which) {
    const SavitzkyGolay filter({half_width, order, 1.0});
    const int len = filter.WindowLength();
    std::vector<double> weights;
    for (int k = 0; k < len; ++k) {
      std::vector<double> impulse(len, 0.0);
      impulse[k] = 1.0;
      const SmoothedSignal s = filter.Apply(impulse);
      const std::vector<double>& out = which == 0 ? s.value : which == 1 ? s.rate : s.acceleration;
      weights.push_back(out[half_width]);
    }
    return weights;
  };
  auto expect = [](const std::vector<double>& got, std::vector<double> numerators, double den) {
    ASSERT_EQ(got.size(), numerators.size());
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], numerators[k] / den, 1e-12) << k;
  };
  expect(centred(2, 2, 0), {-3, 12, 17, 12, -3}, 35);
  expect(centred(2, 2, 2), {2, -1, -2, -1, 2}, 7);
  expect(centred(3, 2, 1), {-3, -2, -1, 0, 1, 2, 3}, 28);
  expect(centred(3, 3, 0), {-2, 3, 6, 7, 6, 3, -2}, 21);
}

// A 2 Hz swing (a stride frequency) sampled at 60 fps with the dove's 12 Hz cutoff keeps its
// rate within 1 %; the acceleration, which a cubic window fits only to second order, is
// attenuated by 3.5 % there (hence 5 %): the smoother's price, stated in the energy output.
TEST(SavitzkyGolayTest, KeepsStrideFrequencyMotion) {
  const double fps = 60, f = 2.0, w = 2 * std::numbers::pi * f;
  const int m = SavitzkyGolay::HalfWidthForCutoff(12, 3, fps, 20);
  const SavitzkyGolay filter({m, 3, fps});
  std::vector<double> x;
  for (int i = 0; i < 120; ++i) x.push_back(std::sin(w * i / fps));
  const SmoothedSignal s = filter.Apply(x);
  for (int i = m; i < 120 - m; ++i) {
    const double t = i / fps;
    EXPECT_NEAR(s.rate[i], w * std::cos(w * t), 0.01 * w) << i;
    EXPECT_NEAR(s.acceleration[i], -w * w * std::sin(w * t), 0.05 * w * w) << i;
  }
}

// The chosen window meets the cutoff: the response is -3 dB at or below it, and one sample
// narrower would not be. Filtering a sinusoid at the reported cutoff really halves its power
// (amplitude 1/√2 within 0.2 %, the residue of the sliding ends being excluded).
TEST(SavitzkyGolayTest, WindowFollowsTheCutoff) {
  const double fps = 200;
  for (double cutoff : {5.0, 10.0, 20.0}) {
    const int m = SavitzkyGolay::HalfWidthForCutoff(cutoff, 3, fps, 200);
    const SavitzkyGolay chosen({m, 3, fps}), narrower({m - 1, 3, fps});
    EXPECT_LE(chosen.CutoffHz(), cutoff) << cutoff;
    EXPECT_GT(narrower.CutoffHz(), cutoff) << cutoff;
    EXPECT_NEAR(chosen.Response(chosen.CutoffHz()), std::sqrt(0.5), 1e-9);
    const double w = 2 * std::numbers::pi * chosen.CutoffHz();
    std::vector<double> x;
    for (int i = 0; i < 4 * m + 400; ++i) x.push_back(std::cos(w * i / fps));
    const SmoothedSignal s = chosen.Apply(x);
    double peak = 0;
    for (int i = m; i < static_cast<int>(x.size()) - m; ++i)
      peak = std::max(peak, std::abs(s.value[i]));
    EXPECT_NEAR(peak, std::sqrt(0.5), 0.002) << cutoff;
  }
}

TEST(SavitzkyGolayTest, RejectsShortOrBadSignals) {
  const SavitzkyGolay filter({5, 3, 60});
  EXPECT_THROW(filter.Apply(std::vector<double>(10, 0.0)), Error);
  std::vector<double> x(20, 0.0);
  x[7] = std::nan("");
  try {
    filter.Apply(x);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sample 7"), std::string::npos);
  }
  EXPECT_THROW(SavitzkyGolay({1, 3, 60}), Error);  // 3 samples cannot hold a cubic
}

}  // namespace
}  // namespace gaitkit
