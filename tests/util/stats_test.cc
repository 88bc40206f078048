// util/stats against hand-worked values.
#include "gaitkit/util/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitkit {
namespace {

TEST(Stats, MedianOddAndEven) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);  // mean of the two middle values
  EXPECT_TRUE(std::isnan(Median({})));
}

TEST(Stats, SpreadByHand) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};  // mean 5, sum of squares 32
  EXPECT_DOUBLE_EQ(Mean(v), 5);
  EXPECT_NEAR(SampleSD(v), std::sqrt(32.0 / 7), 1e-12);
  EXPECT_NEAR(StandardError(v), std::sqrt(32.0 / 7) / std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(Ci95HalfWidth(v), 2.3646 * std::sqrt(32.0 / 7) / std::sqrt(8.0), 1e-12);
  // |v − 4.5| = 2.5 .5 .5 .5 .5 .5 2.5 4.5 → median 0.5
  EXPECT_DOUBLE_EQ(MedianAbsoluteDeviation(v), 0.5);
  EXPECT_DOUBLE_EQ(RobustSigma(v), 1.4826 * 0.5);
  EXPECT_TRUE(std::isnan(SampleSD({1})));
}

TEST(Stats, StudentTBeyondTheTable) {
  EXPECT_NEAR(StudentT975(40), 2.0211, 2e-4);
  EXPECT_NEAR(StudentT975(120), 1.9799, 2e-4);
}

}  // namespace
}  // namespace gaitkit
