#include "gaitkit/fit/leg_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gaitkit/synth/synthetic_gait.h"
#include "gaitkit/util/error.h"
#include "test_chains.h"

namespace gaitkit {
namespace {

struct Trial {
  LegObservations obs;
  std::vector<Eigen::Vector3d> q_true;
  std::vector<bool> in_gap;
};

// One leg of the dove's slow walk at 60 fps, markers on the four joint centres with Gaussian
// noise, optionally with a gap where the knee and ankle markers vanish, and outliers.
Trial MakeTrial(const DhChain& chain, double noise_m, double gap_start_s, double gap_s,
                double outlier_share, unsigned seed, std::vector<int> hidden = {3, 4}) {
  PostureSpec posture;
  posture.hip_height_m = 0.72 * (chain.LinkLength(2) + chain.LinkLength(3) + chain.LinkLength(4));
  const SyntheticGait gait(chain, GaitParameters{0.182, 2.27, 0.65}, posture);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::uniform_real_distribution<double> u(0, 1), gross(-0.02, 0.02);
  Trial t;
  t.obs.leg = "left";
  const int frames = 120;
  for (int k = 0; k < frames; ++k) {
    const double time = k / 60.0;
    t.obs.time_s.push_back(time);
    const Eigen::Vector3d q = gait.JointAnglesAt(0, time);
    t.q_true.push_back(q);
    const auto poses = ForwardKinematics(chain, q);
    const bool gap = time >= gap_start_s && time < gap_start_s + gap_s;
    t.in_gap.push_back(gap);
    for (int f : {2, 3, 4, 5}) {
      if (gap && std::count(hidden.begin(), hidden.end(), f)) continue;
      MarkerObservation m;
      m.frame = k;
      m.chain_frame = f;
      m.position_m = gait.HipAt(time) + poses[f].translation().head<2>() +
                     Eigen::Vector2d(noise(rng), noise(rng));
      if (u(rng) < outlier_share) m.position_m += Eigen::Vector2d(gross(rng), gross(rng));
      t.obs.markers.push_back(m);
    }
  }
  return t;
}

double AngleRmsDeg(const LegFitResult& r, const Trial& t, int joint, bool gaps) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.q_true.size(); ++k) {
    if (t.in_gap[k] != gaps) continue;
    sum += std::pow(r.q[k][joint] - t.q_true[k][joint], 2);
    ++n;
  }
  return n ? std::sqrt(sum / n) * 180 / 3.14159265358979 : 0.0;
}

DhChain ChainWithLengths(double femur, double tibia, double tarsus) {
  std::vector<DhRow> rows = testing::DoveChain().Rows();
  rows[2].a_prev_m = femur;
  rows[3].a_prev_m = tibia;
  rows[4].a_prev_m = tarsus;
  rows[1].min_rad = -2.8, rows[1].max_rad = -0.26;
  rows[2].min_rad = -2.8, rows[2].max_rad = -0.17;
  rows[3].min_rad = -0.5, rows[3].max_rad = 2.9;
  return DhChain(rows);
}

// The fit starts from the dove's Table 8 lengths and must find the scene's own ones (a leg
// 8 % longer in the femur, 5 % shorter in the tibiotarsus) to 1 %, with knee and ankle angles
// within 1° RMS on seen frames and 3° RMS inside a 0.1 s gap, from 0.3 mm marker noise. The
// gaps: the knee and ankle markers lost together for 0.1 s in stance (t = 0.5 s, 14-37 % of
// the cycle), and the knee alone for 0.1 s in swing (the far leg's usual occlusion).
TEST(LegFitTest, RecoversLengthsAndAnglesAcrossAGap) {
  const DhChain truth = ChainWithLengths(0.0473, 0.0586, 0.0335);
  const DhChain start = ChainWithLengths(0.0438, 0.0617, 0.0329);
  const Trial t = MakeTrial(truth, 0.3e-3, 0.5, 0.1, 0.0, 1);
  const LegFitResult r = FitLeg(start, t.obs, LegFitOptions{});
  EXPECT_TRUE(r.converged) << r.solver_summary;
  EXPECT_NEAR(r.link_lengths_m[0], 0.0473, 0.01 * 0.0473);
  EXPECT_NEAR(r.link_lengths_m[1], 0.0586, 0.01 * 0.0586);
  EXPECT_NEAR(r.link_lengths_m[2], 0.0335, 0.01 * 0.0335);
  EXPECT_LT(AngleRmsDeg(r, t, 1, false), 1.0);
  EXPECT_LT(AngleRmsDeg(r, t, 2, false), 1.0);
  EXPECT_LT(AngleRmsDeg(r, t, 1, true), 3.0);
  EXPECT_LT(AngleRmsDeg(r, t, 2, true), 3.0);
  // The reported uncertainty is of the size of the real error, not zero and not wild.
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(r.link_lengths_sd_m[j], 1e-6);
    EXPECT_LT(r.link_lengths_sd_m[j], 1e-3);
  }
  // Marker residuals are at the noise level: 0.3 mm per axis is 0.42 mm in 2D.
  EXPECT_LT(r.rms_m, 0.6e-3);
  int bridged = 0;
  for (bool b : r.bridged) bridged += b;
  EXPECT_EQ(bridged, 6);  // 0.1 s at 60 fps

  const Trial swing = MakeTrial(truth, 0.3e-3, 0.8, 0.1, 0.0, 4, {3});
  const LegFitResult rs = FitLeg(start, swing.obs, LegFitOptions{});
  EXPECT_LT(AngleRmsDeg(rs, swing, 1, true), 3.0);
  EXPECT_LT(AngleRmsDeg(rs, swing, 2, true), 3.0);
}

// Losing the knee and the ankle together in mid-swing leaves the tarsometatarsus angle free
// (hip and foot fix only two of three joints); the jerk prior then bridges with a cubic while
// the true ankle tucks and unfolds. The error stays bounded but is larger: a stated limit.
TEST(LegFitTest, TwoMarkerSwingGapIsBoundedNotExact) {
  const DhChain truth = ChainWithLengths(0.0438, 0.0617, 0.0329);
  const Trial t = MakeTrial(truth, 0.3e-3, 0.8, 0.1, 0.0, 5);
  const LegFitResult r = FitLeg(truth, t.obs, LegFitOptions{});
  EXPECT_LT(AngleRmsDeg(r, t, 2, true), 10.0);
  EXPECT_LT(AngleRmsDeg(r, t, 2, false), 1.0);
}

// Gross errors on 2 % of the points (up to 20 mm) barely move the robust fit.
TEST(LegFitTest, OutliersDegradeGracefully) {
  const DhChain truth = ChainWithLengths(0.0438, 0.0617, 0.0329);
  const Trial t = MakeTrial(truth, 0.3e-3, 10, 0, 0.02, 2);
  const LegFitResult r = FitLeg(truth, t.obs, LegFitOptions{});
  EXPECT_NEAR(r.link_lengths_m[0], 0.0438, 0.015 * 0.0438);
  EXPECT_NEAR(r.link_lengths_m[1], 0.0617, 0.015 * 0.0617);
  EXPECT_LT(AngleRmsDeg(r, t, 1, false), 1.5);
}

// Issue 12 (stress_00, stress_09): a doubtful point (confidence below 0.5) far off, in frames
// where the knee is hidden. The hip is free per frame, so the fit can bend the knee to reach
// it and keep the residual small; vetted against the fit on the confident points it is refused,
// and the knee keeps the gap bound of RecoversLengthsAndAnglesAcrossAGap (3° RMS). Genuine
// doubtful points (the ankle at confidence 0.3 on every 5th frame, within the noise) are kept.
TEST(LegFitTest, DoubtfulPointsDoNotBendTheLeg) {
  const DhChain truth = ChainWithLengths(0.0438, 0.0617, 0.0329);
  Trial t = MakeTrial(truth, 0.3e-3, 0.5, 0.1, 0.0, 6, {3});
  int wrong = 0;
  std::vector<int> genuine;
  for (std::size_t i = 0; i < t.obs.markers.size(); ++i) {
    MarkerObservation& m = t.obs.markers[i];
    if (m.chain_frame == 2 && t.in_gap[m.frame]) {
      m.position_m += Eigen::Vector2d(0.01, -0.04);  // a blob on the floor, 41 mm off
      m.confidence = 0;
      ++wrong;
    } else if (m.chain_frame == 4 && m.frame % 5 == 0 && !t.in_gap[m.frame]) {
      m.confidence = 0.3;
      genuine.push_back(static_cast<int>(i));
    }
  }
  ASSERT_EQ(wrong, 6);
  const LegFitResult r = FitLeg(truth, t.obs, LegFitOptions{});
  EXPECT_EQ(r.refused_doubtful_markers.size(), 6u);
  for (int i : genuine) {
    EXPECT_FALSE(std::count(r.refused_doubtful_markers.begin(), r.refused_doubtful_markers.end(), i))
        << "genuine doubtful point " << i << " refused";
  }
  EXPECT_LT(AngleRmsDeg(r, t, 1, true), 3.0);
  EXPECT_LT(AngleRmsDeg(r, t, 2, true), 3.0);
  // Without the check the same points bend the leg well past that bound.
  LegFitOptions unchecked;
  unchecked.check_doubtful_points = false;
  const LegFitResult u = FitLeg(truth, t.obs, unchecked);
  EXPECT_GT(std::max(AngleRmsDeg(u, t, 1, true), AngleRmsDeg(u, t, 2, true)), 3.0);
}

TEST(LegFitTest, RefusesWhatItCannotFit) {
  const DhChain chain = ChainWithLengths(0.0438, 0.0617, 0.0329);
  LegObservations empty;
  empty.leg = "right";
  empty.time_s = {0, 1.0 / 60, 2.0 / 60, 3.0 / 60};
  try {
    FitLeg(chain, empty, LegFitOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no visible marker in the whole trial"));
  }
  LegObservations bad = MakeTrial(chain, 0, 10, 0, 0, 3).obs;
  bad.markers[0].chain_frame = 9;
  EXPECT_THROW(FitLeg(chain, bad, LegFitOptions{}), Error);
  LegObservations short_trial = bad;
  short_trial.time_s.resize(2);
  EXPECT_THROW(FitLeg(chain, short_trial, LegFitOptions{}), Error);
}

}  // namespace
}  // namespace gaitkit
