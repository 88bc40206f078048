#include "gaitkit/gait/contact_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// A foot point that never reaches the floor (an ostrich's mtp rides ~0.2 m up in stance):
// planted for 60 % of a 1 s stride, then swinging on a sin² arc. The floor line is learned
// from the stance minima.
std::pair<std::vector<double>, std::vector<Eigen::Vector2d>> ElevatedFootPath() {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> foot;
  const double period = 1.0, stance = 0.6;
  for (int k = 0; k < 600; ++k) {
    const double time = k / 200.0, phase = std::fmod(time, period);
    const int n = static_cast<int>(time / period);
    double x = n * 1.5, y = 0.2;
    if (phase >= stance) {
      const double s = (phase - stance) / (period - stance);
      x += 1.5 * s * s * s * (10 - 15 * s + 6 * s * s);
      y += 0.12 * std::pow(std::sin(std::numbers::pi * s), 2);
    }
    t.push_back(time);
    foot.emplace_back(x, y);
  }
  return {t, foot};
}

// With the refinement, √height extrapolated to zero from the first two frames clear of the
// stance level: on the sin² arc at 200 Hz its bias is hand-worked at 0.04 ms (√h = √c·sin(πs)
// is slightly concave); 0.5 ms allows for it.
// The fixed thresholds alone (no scaling to the trial: with it, the last frame's slow
// approach at the clip's end also counts as down; swing_profile_test.cc covers the scaling).
ContactOptions FixedThresholds() {
  ContactOptions options;
  options.speed_fraction_of_walk = options.height_fraction_of_excursion = 0;
  return options;
}

TEST(ContactDetectionTest, LearnsAnElevatedFloorLine) {
  const auto [t, foot] = ElevatedFootPath();
  const ContactEvents events = DetectContacts(t, foot, FixedThresholds());
  EXPECT_NEAR(events.floor_y_m, 0.2, 1e-9);
  ASSERT_EQ(events.liftoff_s.size(), 3u);
  ASSERT_EQ(events.touchdown_s.size(), 2u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(events.liftoff_s[i], i + 0.6, 0.5e-3);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(events.touchdown_s[i], i + 1.0, 0.5e-3);
  EXPECT_TRUE(events.contact[10]);
  EXPECT_FALSE(events.contact[150]);  // 0.75 s: mid-swing
}

// Without it, lift-offs lag by the time the foot takes to reach the 0.1 m/s speed threshold
// on its slow start (hand-worked: the sin² arc's vertical speed 2π²·0.12 m·s/0.4 s reaches
// 0.1 m/s at s = 0.017, 7 ms, of which the interpolation between frames recovers part), so
// they are checked to 2-8 ms late; touchdowns within a frame (5 ms).
TEST(ContactDetectionTest, SpeedThresholdAloneLagsAtLiftOff) {
  const auto [t, foot] = ElevatedFootPath();
  ContactOptions options = FixedThresholds();
  options.refine_events = false;
  const ContactEvents events = DetectContacts(t, foot, options);
  ASSERT_EQ(events.liftoff_s.size(), 3u);
  ASSERT_EQ(events.touchdown_s.size(), 2u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(events.liftoff_s[i], i + 0.6 + 0.005, 0.003);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(events.touchdown_s[i], i + 1.0, 0.005);
}

// Events are timed from observed frames only (issue 12): the foot unseen for the first 30 ms
// after the first lift-off, its path there drawn by a straight bridge (as a fit's prior might),
// must not refine that lift-off. It keeps the speed threshold's time (and says so), within a
// frame (5 ms) of the truth; the other events keep their 0.5 ms.
TEST(ContactDetectionTest, BridgedFramesDoNotTimeAnEvent) {
  auto [t, foot] = ElevatedFootPath();
  std::vector<bool> observed(t.size(), true);
  const int first = 121, last = 126;  // 0.605-0.630 s, just after the 0.6 s lift-off
  for (int k = first; k <= last; ++k) {
    observed[k] = false;
    const double w = double(k - first + 1) / (last - first + 2);
    foot[k] = (1 - w) * foot[first - 1] + w * foot[last + 1];
  }
  const ContactEvents events = DetectContacts(t, foot, FixedThresholds(), observed);
  ASSERT_EQ(events.liftoff_s.size(), 3u);
  ASSERT_EQ(events.touchdown_s.size(), 2u);
  EXPECT_FALSE(events.liftoff_refined[0]);
  EXPECT_NEAR(events.liftoff_s[0], 0.6, 0.005);
  for (int i = 1; i < 3; ++i) {
    EXPECT_TRUE(events.liftoff_refined[i]);
    EXPECT_NEAR(events.liftoff_s[i], i + 0.6, 0.5e-3);
  }
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(events.touchdown_s[i], i + 1.0, 0.5e-3);
  // The same path with every frame counted as seen: the bridge is taken at its word and the
  // refinement puts that lift-off elsewhere (the check above is not vacuous).
  const ContactEvents trusting = DetectContacts(t, foot, FixedThresholds());
  ASSERT_EQ(trusting.liftoff_s.size(), 3u);
  EXPECT_GT(std::abs(trusting.liftoff_s[0] - events.liftoff_s[0]), 1e-4);
  EXPECT_THROW(DetectContacts(t, foot, FixedThresholds(), std::vector<bool>(7, true)), Error);
}

TEST(ContactDetectionTest, RefusesTooLittleData) {
  EXPECT_THROW(DetectContacts({0, 0.1}, {{0, 0}, {0, 0}}, ContactOptions{}), Error);
  std::vector<double> t = {0, 0.1, 0.2, 0.3, 0.4};
  std::vector<Eigen::Vector2d> f(5, Eigen::Vector2d(0, 0));
  f[2].y() = std::nan("");
  EXPECT_THROW(DetectContacts(t, f, ContactOptions{}), Error);
}

}  // namespace
}  // namespace gaitkit
