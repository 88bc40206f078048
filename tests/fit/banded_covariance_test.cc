// The band form of the covariance against ceres::Covariance (a sparse QR, computed another
// way) on a problem shaped like the leg fit: per-frame angle (3) and hip (2) blocks, a
// two-segment planar chain's markers under a Huber loss with a gap of unseen frames, jerk
// and acceleration priors coupling neighbouring frames, and shared lengths (one held by a
// subset manifold). Hip, knee and foot markers: six measurements for a frame's five unknowns.

#include "gaitkit/fit/banded_covariance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

struct MarkerResidual {
  double u, v;
  template <typename T>
  bool operator()(const T* q, const T* hip, const T* lengths, T* r) const {
    const T a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
    const T x = hip[0] + lengths[0] * cos(a1) + lengths[1] * cos(a2) + lengths[2] * cos(a3);
    const T y = hip[1] + lengths[0] * sin(a1) + lengths[1] * sin(a2) + lengths[2] * sin(a3);
    r[0] = (x - u) / 5e-4, r[1] = (y - v) / 5e-4;
    return true;
  }
};
struct KneeResidual {  // a second marker at the end of the first segment
  double u, v;
  template <typename T>
  bool operator()(const T* q, const T* hip, const T* lengths, T* r) const {
    r[0] = (hip[0] + lengths[0] * cos(q[0]) - u) / 5e-4;
    r[1] = (hip[1] + lengths[0] * sin(q[0]) - v) / 5e-4;
    return true;
  }
};
struct HipResidual {  // a marker on the hip itself
  double u, v;
  template <typename T>
  bool operator()(const T* hip, T* r) const {
    r[0] = (hip[0] - u) / 5e-4, r[1] = (hip[1] - v) / 5e-4;
    return true;
  }
};
struct Jerk {  // third difference of the angles, sigma in rad per frame³
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, const T* d, T* r) const {
    for (int j = 0; j < 3; ++j) r[j] = (d[j] - 3.0 * c[j] + 3.0 * b[j] - a[j]) / 0.01;
    return true;
  }
};
struct Accel {  // second difference of the hip, sigma in m per frame²
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int j = 0; j < 2; ++j) r[j] = (c[j] - 2.0 * b[j] + a[j]) / 1e-3;
    return true;
  }
};

TEST(BandedCovariance, EqualsCeresSparseQrOnALegShapedProblem) {
  const int n = 120;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 5e-4);
  std::vector<std::array<double, 3>> q(n);
  std::vector<std::array<double, 2>> hip(n);
  std::array<double, 3> lengths = {0.05, 0.06, 0.04};
  ceres::Problem problem;
  for (int k = 0; k < n; ++k) {
    const double t = k / 60.0;
    q[k] = {-1.2 + 0.3 * std::sin(6 * t), 0.8 + 0.4 * std::sin(6 * t + 1), -0.5 + 0.2 * std::cos(6 * t)};
    hip[k] = {0.1 * t, 0.1 + 0.005 * std::sin(12 * t)};
    if (k >= 50 && k < 62) continue;  // a gap: only the priors hold these frames
    const double a1 = q[k][0], a2 = a1 + q[k][1], a3 = a2 + q[k][2];
    const double u = hip[k][0] + 0.05 * std::cos(a1) + 0.06 * std::cos(a2) + 0.04 * std::cos(a3);
    const double v = hip[k][1] + 0.05 * std::sin(a1) + 0.06 * std::sin(a2) + 0.04 * std::sin(a3);
    // Measurements with noise and, every 17th frame, a gross error the Huber loss caps.
    const double gross = k % 17 == 0 ? 4e-3 : 0.0;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<MarkerResidual, 2, 3, 2, 3>(
            new MarkerResidual{u + noise(rng) + gross, v + noise(rng)}),
        new ceres::HuberLoss(4.0), q[k].data(), hip[k].data(), lengths.data());
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<KneeResidual, 2, 3, 2, 3>(new KneeResidual{
            hip[k][0] + 0.05 * std::cos(a1) + noise(rng), hip[k][1] + 0.05 * std::sin(a1) + noise(rng)}),
        new ceres::HuberLoss(4.0), q[k].data(), hip[k].data(), lengths.data());
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HipResidual, 2, 2>(
                                 new HipResidual{hip[k][0] + noise(rng), hip[k][1] + noise(rng)}),
                             new ceres::HuberLoss(4.0), hip[k].data());
  }
  for (int k = 3; k < n; ++k) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Jerk, 3, 3, 3, 3, 3>(new Jerk),
                             nullptr, q[k - 3].data(), q[k - 2].data(), q[k - 1].data(),
                             q[k].data());
  }
  for (int k = 2; k < n; ++k) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Accel, 2, 2, 2, 2>(new Accel),
                             nullptr, hip[k - 2].data(), hip[k - 1].data(), hip[k].data());
  }
  problem.SetManifold(lengths.data(), new ceres::SubsetManifold(3, {2}));  // the third held

  std::vector<double*> band, border = {lengths.data()};
  for (int k = 0; k < n; ++k) band.push_back(q[k].data()), band.push_back(hip[k].data());
  gaitkit::BandedCovariance banded;
  ASSERT_TRUE(gaitkit::ComputeBandedCovariance(&problem, band, border, &banded));
  EXPECT_EQ(banded.bandwidth, 17);  // q[k-3..k] spans 3 frames of 5 coordinates, plus 2
  ASSERT_EQ(banded.band_variance.size(), 5u * n);
  ASSERT_EQ(banded.border_variance.size(), 2u);

  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> blocks = {{lengths.data(), lengths.data()}};
  for (int k = 0; k < n; ++k) {
    blocks.push_back({q[k].data(), q[k].data()});
    blocks.push_back({hip[k].data(), hip[k].data()});
  }
  ASSERT_TRUE(covariance.Compute(blocks, &problem));
  // Both are exact; they differ by rounding. JᵀJ's condition number here is below 1e9 (the
  // gap's angles are held only by the jerk prior), so a relative 1e-6 leaves a wide margin
  // over 1e9 × 2.2e-16 while catching any wrong entry (a missed coupling changes variances
  // by percent).
  auto expect_close = [](double ours, double theirs, const std::string& what) {
    EXPECT_NEAR(ours, theirs, 1e-6 * std::abs(theirs)) << what;
  };
  for (int k = 0; k < n; ++k) {
    double cq[9], ch[4];
    covariance.GetCovarianceBlock(q[k].data(), q[k].data(), cq);
    covariance.GetCovarianceBlock(hip[k].data(), hip[k].data(), ch);
    for (int j = 0; j < 3; ++j)
      expect_close(banded.band_variance[5 * k + j], cq[4 * j], "q frame " + std::to_string(k));
    for (int j = 0; j < 2; ++j)
      expect_close(banded.band_variance[5 * k + 3 + j], ch[3 * j], "hip frame " + std::to_string(k));
  }
  double cl[9];
  covariance.GetCovarianceBlock(lengths.data(), lengths.data(), cl);
  expect_close(banded.border_variance[0], cl[0], "length 0");
  expect_close(banded.border_variance[1], cl[4], "length 1");
  EXPECT_EQ(cl[8], 0.0);  // the held length: nothing in the tangent space
  // The gap shows: its angles are far less certain than those of seen frames.
  // (the first angle, which the knee marker pins directly: ~100 times the variance mid-gap)
  EXPECT_GT(banded.band_variance[5 * 56], 10 * banded.band_variance[5 * 20]);
}

struct Sum {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = a[0] + b[0] - 1.0;
    return true;
  }
};

TEST(BandedCovariance, RefusesADirectionNoResidualDetermines) {
  // Two frames whose residuals see only the sum of their coordinates: JᵀJ is singular.
  double a[1] = {0.3}, b[1] = {0.2};
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Sum, 1, 1, 1>(new Sum), nullptr, a, b);
  gaitkit::BandedCovariance banded;
  EXPECT_FALSE(gaitkit::ComputeBandedCovariance(&problem, {a, b}, {}, &banded));
}

}  // namespace
