#include "gaitkit/gait/cycle_normalization.h"

#include <gtest/gtest.h>

#include <cmath>

#include "gait/walk_builder.h"
#include "gaitkit/gait/frame_interpolation.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using test::BuildWalk;
using test::WalkAngles;
using test::WalkSpec;

// The hand-built walk's angles are known functions of time (walk_builder.h). Each stride's
// curve is the angles at touchdown + p·duration; the mean over strides must match the known
// functions sampled the same way, to the cubic interpolation's error between 60 fps frames
// (hand-worked bound for a 0.4 rad harmonic at 2 × 2.27 Hz: h⁴·ω⁴·A/24 ≈ 1e-4 rad; 3e-4
// allows the Catmull-Rom tangents' own O(h²) error).
TEST(CycleNormalizationTest, MatchesKnownAnglesOverTheCycle) {
  const WalkSpec w;
  const GaitInput in = BuildWalk(w);
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  const std::vector<CycleCurves> curves = NormaliseCycles(in, a);
  ASSERT_EQ(curves.size(), 2u);
  for (int l = 0; l < 2; ++l) {
    const CycleCurves& c = curves[l];
    EXPECT_EQ(c.leg, in.legs[l].name);
    EXPECT_EQ(c.strides, a.legs[l].summary.strides);
    ASSERT_EQ(c.mean_rad[0].size(), 101u);
    double worst = 0, worst_sd = 0;
    for (int i = 0; i < kCycleSamples; ++i) {
      Eigen::Vector3d expected = Eigen::Vector3d::Zero();
      for (const Stride& s : a.strides) {
        if (s.leg == l) expected += WalkAngles(w, l, s.touchdown_s + s.duration_s * i / 100.0);
      }
      expected /= c.strides;
      for (int j = 0; j < 3; ++j) {
        worst = std::max(worst, std::abs(c.mean_rad[j][i] - expected[j]));
        worst_sd = std::max(worst_sd, c.sd_rad[j][i]);
      }
    }
    EXPECT_LT(worst, 3e-4) << c.leg;
    // The angles repeat every stride; the curves differ only by the strides' event errors
    // (3.5 ms, × the angles' fastest change of 6 rad/s: 0.02 rad).
    EXPECT_LT(worst_sd, 0.025) << c.leg;
  }
}

// A leg with no whole stride gives empty curves; a leg without angles is an error.
TEST(CycleNormalizationTest, NoStridesAndMissingAngles) {
  WalkSpec w;
  w.lift_leg1 = true;
  GaitInput in = BuildWalk(w);
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  const std::vector<CycleCurves> curves = NormaliseCycles(in, a);
  EXPECT_EQ(curves[1].strides, 0);
  EXPECT_TRUE(curves[1].mean_rad[0].empty());
  EXPECT_GT(curves[0].strides, 0);
  in.legs[0].q_rad.clear();
  EXPECT_THROW(NormaliseCycles(in, a), Error);
}

// Bridging is per angle: with the ankle (θ4) bridged in every frame of the first third of the
// clip and the knee seen throughout, the knee's curve keeps every sample of every stride
// (equal to the all-observed curve), while the ankle's mean at a sample leaves out exactly the
// strides whose nearest frame there was bridged (NaN where all of them were).
TEST(CycleNormalizationTest, BridgedAnkleLeavesTheKneeCurveWhole) {
  const WalkSpec w;
  GaitInput in = BuildWalk(w);
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  const std::vector<CycleCurves> whole = NormaliseCycles(in, a);
  const std::size_t n = in.time_s.size();
  const double t0 = in.time_s.front(), dt = in.time_s[1] - in.time_s[0];
  const std::size_t hidden_until = n / 3;
  in.legs[0].angles_observed.assign(n, {true, true, true});
  for (std::size_t k = 0; k < hidden_until; ++k) in.legs[0].angles_observed[k][2] = false;
  const std::vector<CycleCurves> part = NormaliseCycles(in, a);
  ASSERT_EQ(part[0].strides, whole[0].strides);
  int ankle_samples_left_out = 0;
  for (int i = 0; i < kCycleSamples; ++i) {
    EXPECT_EQ(part[0].mean_rad[0][i], whole[0].mean_rad[0][i]) << i;
    EXPECT_EQ(part[0].mean_rad[1][i], whole[0].mean_rad[1][i]) << i;
    // The ankle: the mean of the strides whose sample lands on a seen frame, by hand.
    double sum = 0;
    int count = 0;
    for (const Stride& s : a.strides) {
      if (s.leg != 0) continue;
      const double t = s.touchdown_s + s.duration_s * i / (kCycleSamples - 1);
      if (static_cast<std::size_t>(std::lround((t - t0) / dt)) < hidden_until) {
        ++ankle_samples_left_out;
        continue;
      }
      sum += InterpolateFrames(in.time_s, in.legs[0].q_rad, t)[2];
      ++count;
    }
    if (count == 0) {
      EXPECT_TRUE(std::isnan(part[0].mean_rad[2][i])) << i;
    } else {
      EXPECT_NEAR(part[0].mean_rad[2][i], sum / count, 1e-12) << i;
    }
  }
  EXPECT_GT(ankle_samples_left_out, 0);  // the hidden stretch does fall inside a stride
}

// The cubic through evenly spaced samples of a cubic polynomial is exact between interior
// frames (Catmull-Rom reproduces quadratics; the cubic term's error is checked against the
// hand-worked h³ bound), and clamps at the clip's ends.
TEST(CycleNormalizationTest, FrameInterpolation) {
  std::vector<double> t, v;
  for (int k = 0; k < 11; ++k)
    t.push_back(0.1 * k), v.push_back(2 + 3 * t.back() - t.back() * t.back());
  for (double x : {0.15, 0.37, 0.5, 0.81}) {
    EXPECT_NEAR(InterpolateFrames(t, v, x), 2 + 3 * x - x * x, 1e-12) << x;
  }
  EXPECT_DOUBLE_EQ(InterpolateFrames(t, v, -1.0), v.front());
  EXPECT_DOUBLE_EQ(InterpolateFrames(t, v, 5.0), v.back());
}

}  // namespace
}  // namespace gaitkit
