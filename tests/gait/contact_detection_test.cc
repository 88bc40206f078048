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

// Events are timed from observed frames only (issue 12): with the foot unseen from 5 ms before
// the first lift-off to 30 ms after it, what the path holds there (a fit's straight bridge, or a
// wild guess 30 mm above it) must not move any other event, as it would through the shared
// event shape. That lift-off keeps the speed threshold's time on the bridged path and is not
// called refined (the gait stage drops it: the frames around it were not seen); the others
// keep their 0.5 ms.
TEST(ContactDetectionTest, BridgedFramesDoNotTimeAnEvent) {
  const auto [t, truth] = ElevatedFootPath();
  std::vector<bool> observed(t.size(), true);
  const int first = 119, last = 126;  // 0.595-0.630 s, across the 0.6 s lift-off
  std::vector<Eigen::Vector2d> bridged = truth, wild = truth;
  for (int k = first; k <= last; ++k) {
    observed[k] = false;
    const double w = double(k - first + 1) / (last - first + 2);
    bridged[k] = (1 - w) * truth[first - 1] + w * truth[last + 1];
    // The wild guess keeps the bridge's first frame, so that both paths give the same
    // frame-by-frame contact states; what may differ is only how the events are timed.
    wild[k] = bridged[k] + Eigen::Vector2d(0, k > first ? 0.03 : 0.0);
  }
  const ContactEvents a = DetectContacts(t, bridged, FixedThresholds(), observed);
  const ContactEvents b = DetectContacts(t, wild, FixedThresholds(), observed);
  ASSERT_EQ(a.liftoff_s.size(), 3u);
  ASSERT_EQ(a.touchdown_s.size(), 2u);
  ASSERT_EQ(a.contact, b.contact);
  EXPECT_EQ(a.liftoff_s, b.liftoff_s);
  EXPECT_EQ(a.touchdown_s, b.touchdown_s);
  EXPECT_EQ(a.liftoff_timing[0], EventTiming::kSpeedThreshold);
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(a.liftoff_s[i], i + 0.6, 0.5e-3);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(a.touchdown_s[i], i + 1.0, 0.5e-3);
  // The same two paths with every frame counted as seen: the bridged frames then do move the
  // events (the check above is not vacuous).
  const ContactEvents trusting_a = DetectContacts(t, bridged, FixedThresholds());
  const ContactEvents trusting_b = DetectContacts(t, wild, FixedThresholds());
  ASSERT_EQ(trusting_a.liftoff_s.size(), 3u);
  ASSERT_EQ(trusting_b.liftoff_s.size(), 3u);
  double moved_s = 0;
  for (int i = 0; i < 3; ++i)
    moved_s = std::max(moved_s, std::abs(trusting_a.liftoff_s[i] - trusting_b.liftoff_s[i]));
  EXPECT_GT(moved_s, 1e-4);
  EXPECT_THROW(DetectContacts(t, bridged, FixedThresholds(), std::vector<bool>(7, true)), Error);
}

// A 30 fps clip where the swing is seen only in the frame next to each stance (a smeared swing
// whose marker is lost in between, seed-12 stress_02): the √h line needs a second frame in the
// air, so each event is only bracketed by the last frame on the stance level and the first
// clear of it, and is timed at their midpoint: within half a frame (16.7 ms) of the truth by
// construction, where the speed threshold's crossing, whose central difference reaches into
// the swing frame, put lift-offs 17-27 ms early and touchdowns as late. A dove-like walk:
// 0.45 s strides, duty 0.65, 12 mm clearance on a sin² arc; events at uneven sub-frame phases.
TEST(ContactDetectionTest, EventBetweenTwoSeenFramesIsTheirMidpoint) {
  const double fps = 30, period = 0.45, stance = 0.65 * period, start = 0.113;
  std::vector<double> t;
  std::vector<Eigen::Vector2d> foot;
  std::vector<bool> in_swing;
  for (int k = 0; k < 62; ++k) {  // 2.07 s: the last stance 4 frames long
    const double time = k / fps, u = time - start;
    const double phase = u - period * std::floor(u / period);
    const int n = static_cast<int>(std::floor(u / period));
    double x = 0.15 * n, y = 0;
    const bool swing = phase >= stance;
    if (swing) {
      const double s = (phase - stance) / (period - stance);
      x += 0.15 * s * s * s * (10 - 15 * s + 6 * s * s);
      y = 0.012 * std::pow(std::sin(std::numbers::pi * s), 2);
    }
    t.push_back(time);
    foot.emplace_back(x, y);
    in_swing.push_back(swing);
  }
  std::vector<bool> observed(t.size(), true);
  for (std::size_t k = 1; k + 1 < t.size(); ++k)
    observed[k] = !in_swing[k] || !in_swing[k - 1] || !in_swing[k + 1];
  const ContactEvents e = DetectContacts(t, foot, ContactOptions{}, observed);
  // The clip opens in a swing: touchdowns at 0.113 s + i × 0.45 s (5), lift-offs 0.2925 s
  // after each of the first four.
  ASSERT_EQ(e.touchdown_s.size(), 5u);
  ASSERT_EQ(e.liftoff_s.size(), 4u);
  const double half_frame = 0.5 / fps;
  for (std::size_t i = 0; i < 5; ++i) {
    SCOPED_TRACE("event " + std::to_string(i));
    EXPECT_EQ(e.touchdown_timing[i], EventTiming::kHeightBracket);
    EXPECT_LE(std::abs(e.touchdown_s[i] - (start + i * period)), half_frame);
    if (i == 4) break;
    EXPECT_EQ(e.liftoff_timing[i], EventTiming::kHeightBracket);
    EXPECT_LE(std::abs(e.liftoff_s[i] - (start + i * period + stance)), half_frame);
  }
}

// The floor level and the thresholds' scales come from seen frames (stress_09: a fit bridging
// a foot out of view drew it 57 mm under the floor, the floor percentile followed it and no
// stance was found). Here one swing of the three (frames 320-399, 13 % of the clip) is unseen
// and drawn 60 mm below the floor: the floor line stays at the stances' 0.2 m and the events
// clear of that swing keep their 0.5 ms.
TEST(ContactDetectionTest, FloorLevelIgnoresUnseenFrames) {
  auto [t, foot] = ElevatedFootPath();
  std::vector<bool> observed(t.size(), true);
  for (int k = 320; k < 400; ++k) observed[k] = false, foot[k].y() = 0.2 - 0.06;
  const ContactEvents trusting = DetectContacts(t, foot, FixedThresholds());
  EXPECT_LT(trusting.floor_y_m, 0.19);  // the failure this guards against
  const ContactEvents events = DetectContacts(t, foot, FixedThresholds(), observed);
  EXPECT_NEAR(events.floor_y_m, 0.2, 1e-9);
  ASSERT_EQ(events.liftoff_s.size(), 3u);
  ASSERT_EQ(events.touchdown_s.size(), 2u);
  EXPECT_NEAR(events.liftoff_s[0], 0.6, 0.5e-3);
  EXPECT_NEAR(events.touchdown_s[0], 1.0, 0.5e-3);
  EXPECT_NEAR(events.liftoff_s[2], 2.6, 0.5e-3);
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
