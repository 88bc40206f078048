#include "gaitkit/dynamics/metabolic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// Eq. 9 with the paper's inputs: c = 0.225 J/N, W_b = 0.310 kg × 9.81 m/s² = 3.0411 N,
// t_c = 0.287 s (slow) and 0.231 s (moderate). Hand-worked: 0.684248 J / 0.287 s = 2.384138 W
// and 0.684248 J / 0.231 s = 2.962110 W. The paper prints 2.34 W and 2.92 W.
TEST(MetabolicTest, EquationNineWithThePapersInputs) {
  const double weight = 0.310 * 9.81;
  EXPECT_NEAR(MetabolicPowerW(kQuailCostCoefficientJPerN, weight, 0.287), 2.384138, 1e-6);
  EXPECT_NEAR(MetabolicPowerW(kQuailCostCoefficientJPerN, weight, 0.231), 2.962110, 1e-6);
  // The paper's efficiency from its own powers: 232 mW ÷ 2.34 W = 9.915 %.
  EXPECT_NEAR(Efficiency(0.232, 2.34), 0.0991453, 1e-7);
}

TEST(MetabolicTest, RejectsImpossibleInputs) {
  EXPECT_THROW(MetabolicPowerW(0.225, 3.0, 0.0), Error);
  EXPECT_THROW(MetabolicPowerW(0.225, -1.0, 0.3), Error);
  EXPECT_THROW(MetabolicPowerW(0.0, 3.0, 0.3), Error);
  EXPECT_THROW(Efficiency(0.2, 0.0), Error);
}

// Issue 12's case: a 13 ms false stance made eq. 9 read 12.9 kW for a 78.6 kg ostrich
// (164 W/kg); the paper's dove (2.34 W, 0.31 kg: 7.5 W/kg) and a real ostrich walk (c W_b/t_c
// with 0.225 J/N, 771 N and 0.9 s: 193 W, 2.5 W/kg) are plausible.
TEST(MetabolicTest, ImplausiblePowersAreFlagged) {
  EXPECT_FALSE(ImplausibleMetabolicPower(2.34, 0.31).has_value());
  EXPECT_FALSE(ImplausibleMetabolicPower(0.225 * 771.4 / 0.9, 78.6373).has_value());
  const auto high = ImplausibleMetabolicPower(12.9e3, 78.6373);
  ASSERT_TRUE(high.has_value());
  EXPECT_NE(high->find("164 W/kg"), std::string::npos) << *high;
  EXPECT_NE(high->find("far above"), std::string::npos) << *high;
  const auto low = ImplausibleMetabolicPower(0.02, 0.31);  // 0.065 W/kg
  ASSERT_TRUE(low.has_value());
  EXPECT_NE(low->find("far below"), std::string::npos) << *low;
  // Just inside the bounds, and not measured at all.
  EXPECT_FALSE(ImplausibleMetabolicPower(99.9 * 0.31, 0.31).has_value());
  EXPECT_FALSE(ImplausibleMetabolicPower(0.101 * 0.31, 0.31).has_value());
  EXPECT_FALSE(ImplausibleMetabolicPower(std::nan(""), 0.31).has_value());
}

}  // namespace
}  // namespace gaitkit
