#include "gaitkit/gait/stride_analysis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "gait/walk_builder.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using test::BuildWalk;
using test::WalkSpec;

// The dove's slow walk by hand at 60 fps, touchdowns off the frame grid: left lands at
// 0.0637 + 0.44 n, right at 0.2837 + 0.44 n, each lifts off 0.286 s later, every footfall
// 0.182 m on from the last of the same foot.
TEST(StrideAnalysisTest, HandBuiltWalk) {
  const WalkSpec w;
  const GaitAnalysis a = AnalyseGait(BuildWalk(w), GaitOptions{});
  // Whole strides in 1.5 s: left 0.0637 → 0.5037 → 0.9437 → 1.3837 (3), right 0.2837 →
  // 0.7237 → 1.1637 (2); the right's stance from 1.1637 is cut by the clip's end (dropped),
  // and so is the right's stance the clip starts in.
  ASSERT_EQ(a.strides.size(), 5u);
  EXPECT_EQ(a.dropped_strides, 3);  // left: the last stance; right: the first and the last
  EXPECT_EQ(a.legs[0].summary.strides, 3);
  EXPECT_EQ(a.legs[1].summary.strides, 2);
  EXPECT_TRUE(a.warnings.empty()) << a.warnings[0];
  EXPECT_TRUE(a.floor.determined);
  EXPECT_NEAR(a.floor.TiltRad(), 0, 1e-9);  // footprints exactly on y = 0
  for (const Stride& s : a.strides) {
    // Footprints are the exact planted positions.
    EXPECT_NEAR(s.length_m, w.stride_m, 1e-9);
    // Each event lands within 3.5 ms of the truth at 60 fps (the √height extrapolation's
    // bias on the sin² arc when the nearest frame clear of the floor is almost a frame
    // away, contact_detection.cc), so a duration is within 2 × 3.5 ms.
    EXPECT_NEAR(s.duration_s, w.period_s, 0.007);
    const double td = w.first_touchdown_s + 0.5 * w.period_s * s.leg;
    EXPECT_NEAR(std::remainder(s.touchdown_s - td, w.period_s), 0, 0.0035);
    EXPECT_NEAR(std::remainder(s.liftoff_s - td - w.duty * w.period_s, w.period_s), 0, 0.0035);
    // Duty within the contract's 0.02 (9 ms of the stride).
    EXPECT_NEAR(s.duty_factor, w.duty, 0.02);
    // The hip surge cancels over a whole stride: velocity = stride / period, to the
    // duration's 7 ms in 440 (1.6 %).
    EXPECT_NEAR(s.velocity_m_s, w.stride_m / w.period_s, 0.016 * w.stride_m / w.period_s);
    // Both feet down for 2 × (duty − ½) of the stride; its two intervals are bounded by four
    // events of both legs, 3.5 ms each: 14 ms of 440, 0.032.
    EXPECT_NEAR(s.double_support_fraction, 2 * w.duty - 1, 0.032);
  }
  // Steps: half a stride apart in space and time.
  ASSERT_GE(a.steps.size(), 5u);
  for (const Step& s : a.steps) {
    EXPECT_NE(s.from_leg, s.to_leg);
    EXPECT_NEAR(s.length_m, 0.5 * w.stride_m, 1e-9);
    EXPECT_NEAR(s.duration_s, 0.5 * w.period_s, 0.007);
  }
  EXPECT_EQ(a.summary.strides, 5);
  EXPECT_NEAR(a.summary.stride_length_m.mean, w.stride_m, 1e-9);
  // The mean over five strides: the contract's 1 %.
  EXPECT_NEAR(a.summary.stride_frequency_hz.mean, 1 / w.period_s, 0.01 / w.period_s);
  EXPECT_NEAR(a.summary.duty_factor.mean, w.duty, 0.01);
  EXPECT_NEAR(a.summary.step_length_m.mean, 0.5 * w.stride_m, 1e-9);
  EXPECT_EQ(a.summary.direction, "right");
  EXPECT_LT(a.summary.stride_length_m.sd, 1e-9);
}

// The scene turned by 2.5°: the floor line is recovered from the footprints, and heights and
// lengths are measured along it, so the strides come out as on a level floor.
TEST(StrideAnalysisTest, TiltedFloorIsLevelled) {
  WalkSpec w;
  w.tilt_rad = 2.5 * std::numbers::pi / 180;
  const GaitAnalysis a = AnalyseGait(BuildWalk(w), GaitOptions{});
  ASSERT_TRUE(a.floor.determined);
  // Footprints exact: the tilt to rounding.
  EXPECT_NEAR(a.floor.TiltRad(), w.tilt_rad, 1e-9);
  EXPECT_LT(a.floor.rms_m, 1e-9);
  ASSERT_EQ(a.strides.size(), 5u);
  for (const Stride& s : a.strides) {
    EXPECT_NEAR(s.length_m, w.stride_m, 1e-9);
    EXPECT_NEAR(s.duty_factor, w.duty, 0.02);
  }
  // Without levelling the same walk's feet rise 8 mm per stride: the later footfalls lie above
  // the height threshold learned from the lowest ones and are missed.
  GaitOptions flat;
  flat.level_floor = false;
  const GaitAnalysis b = AnalyseGait(BuildWalk(w), flat);
  EXPECT_LT(b.strides.size(), 5u);
}

// 0.6 s: one whole stride of the left foot (0.0637 → 0.5037) and none of the right (it lands
// at 0.2837 and not again). A partial summary with a warning, not a crash.
TEST(StrideAnalysisTest, FewerThanTwoStridesWarns) {
  WalkSpec w;
  w.duration_s = 0.6;
  GaitAnalysis a = AnalyseGait(BuildWalk(w), GaitOptions{});
  ASSERT_EQ(a.strides.size(), 1u);
  EXPECT_NEAR(a.summary.stride_length_m.mean, w.stride_m, 1e-9);
  EXPECT_TRUE(std::isnan(a.summary.stride_length_m.sd));
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_THAT(a.warnings.back(), ::testing::HasSubstr("only 1 whole stride"));
  // 0.45 s: no whole stride at all; the step from the left's touchdown at 0.0637 to the
  // right's at 0.2837 is still measured.
  w.duration_s = 0.45;
  a = AnalyseGait(BuildWalk(w), GaitOptions{});
  EXPECT_TRUE(a.strides.empty());
  ASSERT_EQ(a.steps.size(), 1u);
  EXPECT_NEAR(a.summary.step_length_m.mean, 0.5 * w.stride_m, 1e-9);
  EXPECT_TRUE(std::isnan(a.summary.stride_length_m.mean));
  EXPECT_FALSE(a.summary.velocity_over_whole_strides);
  // The hip's mean over the clip: the surge adds up to 2 × 2 mm / 0.45 s.
  EXPECT_NEAR(a.summary.velocity_m_s.mean, w.stride_m / w.period_s, 0.009);
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_THAT(a.warnings.back(), ::testing::HasSubstr("no whole stride"));
}

// At 30 fps, a touchdown whose approach was not seen is timed by the speed threshold alone,
// which can be a frame (33 ms) off, and one only bracketed by two frames half a frame: the
// stride they could move by over 5 % is named in a warning. With every frame seen, none is. 0.9 s:
// two touchdowns per foot, timed by the event shape the two feet share (event_shape_fit.h) where
// their frames were seen.
TEST(StrideAnalysisTest, ThresholdTimedTouchdownAtLowFrameRateIsNamed) {
  WalkSpec w;
  w.fps = 30;
  w.duration_s = 0.9;
  GaitInput input = BuildWalk(w);
  const auto timing = [](const GaitAnalysis& a) {
    std::vector<std::string> out;
    for (const std::string& s : a.warnings)
      if (s.find("timed without the foot's height") != std::string::npos) out.push_back(s);
    return out;
  };
  const GaitAnalysis seen = AnalyseGait(input, GaitOptions{});
  ASSERT_EQ(seen.strides.size(), 2u);
  EXPECT_TRUE(timing(seen).empty()) << timing(seen)[0];
  // Leg 0 lands at 0.5037 s (frame 15.1): frames 15 (0.08 mm up) and 14 are the √h rule's;
  // frame 14 (0.467 s) unseen. Frames 15 and 16 around the event stay seen: the stride is
  // kept; the speed threshold's frame is 7 % of its measured 0.469 s.
  input.legs[0].observed.assign(input.time_s.size(), true);
  input.legs[0].observed[14] = false;
  const GaitAnalysis a = AnalyseGait(input, GaitOptions{});
  ASSERT_EQ(a.strides.size(), 2u);
  const std::vector<std::string> named = timing(a);
  ASSERT_EQ(named.size(), 1u) << ::testing::PrintToString(a.warnings);
  EXPECT_THAT(named[0], ::testing::HasSubstr("stride 0 of leg '" + a.legs[0].name +
                                             "': the next touchdown (by the speed alone) was "
                                             "timed"));
  EXPECT_THAT(named[0], ::testing::HasSubstr("33.3 ms"));
  EXPECT_THAT(named[0], ::testing::HasSubstr("up to 7 %"));
  // Unseen for 3 frames before it (12-14), the foot may have landed anywhere in them (a
  // robot's blurred tags at 30 fps, stress robot_03: 3.2 frames late): the warning counts
  // them, 1 + 3 frames, and the first touchdown's half frame (with fewer windows left, the
  // touchdowns' shape is no longer tested, and that touchdown at 0.0637 s is bracketed by
  // frames 1 and 2): 4.5 × 33.3 ms of the stride's measured 0.477 s. The lift-off at 0.35 s
  // (frame 10.5) lies between seen frames 10 (on the level) and 11 (in the air; 12, beyond it,
  // unseen): their midpoint, half a frame.
  // The other foot's stride, its touchdowns now timed by √h through two frames each (the
  // shape shared by fewer windows is not tested), is named too: half a frame each, 2 × 16.7
  // ms of its 0.445 s.
  for (int k = 12; k <= 14; ++k) input.legs[0].observed[k] = false;
  const GaitAnalysis gap = AnalyseGait(input, GaitOptions{});
  ASSERT_EQ(gap.strides.size(), 2u);
  const std::vector<std::string> counted = timing(gap);
  ASSERT_EQ(counted.size(), 2u) << ::testing::PrintToString(gap.warnings);
  EXPECT_THAT(counted[1], ::testing::HasSubstr("stride 0 of leg '" + gap.legs[1].name +
                                               "': its touchdown (by √height through two frames)"));
  EXPECT_THAT(counted[1], ::testing::HasSubstr("by √height through two, an event can be half a "
                                               "frame, 16.7 ms, off"));
  EXPECT_THAT(counted[1], ::testing::HasSubstr("up to 7 %"));
  EXPECT_THAT(counted[0], ::testing::HasSubstr("its touchdown (between two frames), its lift-off "
                                               "(between two frames) and the next touchdown (by "
                                               "the speed alone, 4 frames) were"));
  EXPECT_NEAR(gap.strides[0].liftoff_s, 0.35, 1e-9);
  EXPECT_THAT(counted[0], ::testing::HasSubstr("where the foot was not seen"));
  EXPECT_THAT(counted[0], ::testing::HasSubstr("up to 31 %, its duty factor by up to 0.0698"));
}

// Stride velocity comes only from hips the markers placed at both touchdowns (stress seed 7
// scene 2: a hip bridged 30 mm behind the truth as the bird came into view made one stride
// 8.7 % slow, silently). Here both hips stand still 30 mm behind over the first 21 frames
// (0-0.333 s), as a fit's prior does there: the two strides that touch down in that stretch
// get no velocity (and are not refused as a stop), a warning names them, and the mean over the
// other strides is the walk's (0.414 m/s; 0.5 mm/s allows for the linear interpolation of the
// hip's 2 mm sway between frames).
TEST(StrideAnalysisTest, VelocityOnlyFromPlacedHips) {
  const WalkSpec w;
  const double v = w.stride_m / w.period_s;
  GaitInput in = BuildWalk(w);
  const int n = static_cast<int>(in.time_s.size()), hidden = 21;
  for (LegTrack& leg : in.legs) {
    const Eigen::Vector2d still = leg.hip_m[hidden] - Eigen::Vector2d(0.03, 0);
    for (int k = 0; k < hidden; ++k) leg.hip_m[k] = still;
  }
  // Unmarked, the still hips refuse the left's first stride as "across a stop" and make the
  // right's first 2.7 % fast.
  const GaitAnalysis unmarked = AnalyseGait(in, GaitOptions{});
  ASSERT_EQ(unmarked.kept_out.size(), 1u);
  EXPECT_THAT(unmarked.kept_out[0].status, ::testing::HasSubstr("across a stop"));
  for (const Stride& s : unmarked.strides) {
    if (s.leg == 1 && s.touchdown_s < hidden / w.fps) {
      EXPECT_GT(s.velocity_m_s / v - 1, 0.02);
    }
  }
  for (LegTrack& leg : in.legs) {
    leg.hip_observed.assign(n, true);
    for (int k = 0; k < hidden; ++k) leg.hip_observed[k] = false;
  }
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  int unmeasured = 0;
  for (const Stride& s : a.strides) {
    const bool early = s.touchdown_s < hidden / w.fps;
    EXPECT_EQ(std::isnan(s.velocity_m_s), early) << "stride at " << s.touchdown_s << " s";
    unmeasured += early;
  }
  EXPECT_EQ(unmeasured, 2);
  EXPECT_EQ(a.summary.velocity_m_s.n, static_cast<int>(a.strides.size()) - 2);
  EXPECT_NEAR(a.summary.velocity_m_s.mean, v, 0.0005);
  EXPECT_TRUE(a.summary.velocity_over_whole_strides);
  EXPECT_TRUE(a.kept_out.empty());  // the still stretch is no stop: it was not seen
  bool named = false;
  for (const std::string& s : a.warnings) {
    if (s.find("velocity not measured for stride 0 of leg '" + a.legs[0].name) != std::string::npos)
      named = s.find("stride 0 of leg '" + a.legs[1].name + "'") != std::string::npos;
  }
  EXPECT_TRUE(named) << ::testing::PrintToString(a.warnings);
  // Hips placed only over frames 21-47 (0.35-0.78 s, about one stride: the sway nearly
  // cancels): no stride has both touchdowns there, so the placed stretch's pace stands in
  // (0.5 % for the sway between its ends, 0.4 mm).
  for (LegTrack& leg : in.legs) {
    for (int k = 0; k < n; ++k) leg.hip_observed[k] = k >= 21 && k <= 47;
  }
  const GaitAnalysis none = AnalyseGait(in, GaitOptions{});
  EXPECT_EQ(none.summary.velocity_m_s.n, 0);
  EXPECT_FALSE(none.summary.velocity_over_whole_strides);
  EXPECT_NEAR(none.summary.velocity_m_s.mean, v, 0.005 * v);
}

// Leg 1 hovers 30 mm up the whole clip: the left's strides are measured, the right is named
// with what was and was not measured, and double support (which needs the other foot) too.
TEST(StrideAnalysisTest, FootThatNeverLands) {
  WalkSpec w;
  w.lift_leg1 = true;
  const GaitAnalysis a = AnalyseGait(BuildWalk(w), GaitOptions{});
  EXPECT_EQ(a.legs[1].summary.strides, 0);
  EXPECT_EQ(a.legs[0].summary.strides, 3);
  EXPECT_THAT(a.legs[1].status, ::testing::HasSubstr("never touched down"));
  EXPECT_THAT(a.legs[1].status, ::testing::HasSubstr("Not measured: its strides"));
  bool warned = false;
  for (const std::string& s : a.warnings) warned |= s.find("'right'") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_NEAR(a.summary.stride_length_m.mean, w.stride_m, 1e-9);
  EXPECT_NEAR(a.summary.double_support_fraction.mean, 0, 1e-12);  // the right is never down
  EXPECT_TRUE(a.steps.empty());
}

// A foot not observed at an event (the fit bridged a gap there) gives no stride.
TEST(StrideAnalysisTest, UnobservedEventsDropStrides) {
  const WalkSpec w;
  GaitInput in = BuildWalk(w);
  in.legs[0].observed.assign(in.time_s.size(), true);
  in.legs[0].observed[30] = false;  // at the left's touchdown at 0.5037 s (frame 30.2)
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  EXPECT_EQ(a.legs[0].summary.strides, 1);  // two of the three left strides touch it
  EXPECT_EQ(a.legs[1].summary.strides, 2);
  for (const Stride& s : a.strides) {
    // The right's double support needs the left seen at its events: the stride over 0.4537
    // is unknown.
    if (s.touchdown_s < 0.5037 && s.next_touchdown_s > 0.5037) {
      EXPECT_TRUE(std::isnan(s.double_support_fraction));
    }
  }
}

// A foot first seen in the frame before its touchdown: a single frame cannot tell a landing
// from the fit's start-up, which draws a foot found already planted as still coming down
// (stress robot_05: 0.57 mm up, a touchdown 299 ms late). That touchdown starts no stride and
// no step; two frames seen before it are a swing seen, and the stride stands.
TEST(StrideAnalysisTest, FootFirstSeenAtItsTouchdownStartsNoStride) {
  const WalkSpec w;  // the left lands first at 0.0637 s (frame 3.8), from a swing at frame 0
  GaitInput in = BuildWalk(w);
  const GaitAnalysis all = AnalyseGait(in, GaitOptions{});
  ASSERT_EQ(all.legs[0].summary.strides, 3);
  const auto steps_from = [](const GaitAnalysis& a, double t) {
    int n = 0;
    for (const Step& s : a.steps)
      n += std::abs(s.from_touchdown_s - t) < 1e-3 || std::abs(s.touchdown_s - t) < 1e-3;
    return n;
  };
  const double first_touchdown = all.strides.front().touchdown_s;
  ASSERT_NEAR(first_touchdown, 0.0637, 2e-3);
  EXPECT_EQ(steps_from(all, first_touchdown), 1);
  in.legs[0].observed.assign(in.time_s.size(), true);
  for (int k = 0; k <= 1; ++k) in.legs[0].observed[k] = false;  // frames 2 and 3 seen
  EXPECT_EQ(AnalyseGait(in, GaitOptions{}).legs[0].summary.strides, 3);
  in.legs[0].observed[2] = false;  // frame 3 alone
  const GaitAnalysis late = AnalyseGait(in, GaitOptions{});
  EXPECT_EQ(late.legs[0].summary.strides, 2);
  EXPECT_EQ(late.legs[1].summary.strides, all.legs[1].summary.strides);
  ASSERT_FALSE(late.legs[0].contacts.touchdown_s.empty());
  EXPECT_EQ(steps_from(late, late.legs[0].contacts.touchdown_s.front()), 0);
}

TEST(StrideAnalysisTest, RefusesBadInput) {
  GaitInput in = BuildWalk(WalkSpec{});
  in.legs[0].foot_m.pop_back();
  EXPECT_THROW(AnalyseGait(in, GaitOptions{}), Error);
  in = BuildWalk(WalkSpec{});
  in.legs[1].hip_m[3].x() = std::nan("");
  EXPECT_THROW(AnalyseGait(in, GaitOptions{}), Error);
}

}  // namespace
}  // namespace gaitkit
