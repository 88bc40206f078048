// Issue 12's gait defects, each on a hand-built input with a known answer.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gaitkit/gait/event_table.h"
#include "gaitkit/gait/floor_line.h"
#include "gaitkit/gait/phase_merge.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/gait/stride_plausibility.h"
#include "gait/walk_builder.h"

namespace gaitkit {
namespace {

using ::testing::HasSubstr;
using ::testing::Contains;

int ShortestInteriorRun(const std::vector<bool>& s) {
  int shortest = 1 << 30;
  std::vector<int> lengths;
  for (std::size_t k = 0; k < s.size();) {
    std::size_t end = k;
    while (end < s.size() && s[end] == s[k]) ++end;
    lengths.push_back(static_cast<int>(end - k));
    k = end;
  }
  for (std::size_t i = 1; i + 1 < lengths.size(); ++i) shortest = std::min(shortest, lengths[i]);
  return shortest;
}

// Chattering input (runs of 1-3 frames between long phases, seeded): after the merge no
// interior run is shorter than the minimum. The old single pass left some.
TEST(PhaseMergeTest, NoShortPhaseSurvivesChatter) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> chatter(1, 3), phase(6, 20), kind(0, 2);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<bool> s;
    bool v = false;
    while (s.size() < 300) {
      const int len = kind(rng) == 0 ? phase(rng) : chatter(rng);
      s.insert(s.end(), len, v);
      v = !v;
    }
    MergeShortRuns(&s, 5);
    EXPECT_GE(ShortestInteriorRun(s), 5) << "trial " << trial;
  }
}

// The ostrich walk's glitch: a 2-frame false stance inside a swing (and a 1-frame swing inside
// a stance) are absorbed; the long phases keep their exact boundaries.
TEST(PhaseMergeTest, GlitchesAreAbsorbed) {
  std::vector<bool> s(60, false);
  for (int k = 0; k < 20; ++k) s[k] = true;        // stance 0-19
  s[30] = s[31] = true;                            // 2-frame false stance
  for (int k = 40; k < 60; ++k) s[k] = true;       // stance 40-59
  s[50] = false;                                   // 1-frame false swing
  EXPECT_EQ(MergeShortRuns(&s, 3), 2);
  for (int k = 0; k < 60; ++k) EXPECT_EQ(s[k], k < 20 || k >= 40) << k;
}

// Defect 1: a stance split in two by a 65 ms "swing" in the same footprint (the far leg on the
// other renderer's scene: a stride of 0.26 mm in 0.216 s, 10 % off the trial's stride length,
// no warning). The foot rises 12 mm (above the 8 mm lift-off height) for 4 frames at 60 fps
// without moving forward: the two stances are merged, every stride keeps the hand-built
// length (0.182 m, to 1 mm: the footprints are exact, the hip path is exact) and the duty
// factor its 0.65 (to 0.02: the events are refined to within a few ms of the truth).
TEST(RobustGaitTest, StanceSplitInTheSameFootprintIsMerged) {
  test::WalkSpec w;
  w.duration_s = 2.0;
  GaitInput in = test::BuildWalk(w);
  // Leg 1's second stance: touchdown at t0 + period/2 + period, stance 0.286 s.
  const double td = w.first_touchdown_s + 0.5 * w.period_s + w.period_s;
  for (std::size_t k = 0; k < in.time_s.size(); ++k) {
    const double t = in.time_s[k] - (td + 0.11);
    if (t >= 0 && t < 0.065) in.legs[1].foot_m[k].y() += 0.012;
  }
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  ASSERT_GE(a.strides.size(), 4u);
  for (const Stride& s : a.strides) {
    EXPECT_NEAR(s.length_m, 0.182, 1e-3) << "leg " << s.leg << " stride " << s.index;
    EXPECT_NEAR(s.duty_factor, 0.65, 0.02);
  }
  EXPECT_GE(a.legs[1].contacts.merged_same_footprint, 1);
  EXPECT_NEAR(a.summary.stride_length_m.mean, 0.182, 1e-3);
}

// A stride far from the trial's centre is kept out of the means, listed with its reason, and
// warned about; a stance shorter than the minimum phase is refused; a negative step is refused.
TEST(RobustGaitTest, ImplausibleStridesAreKeptOut) {
  std::vector<Stride> strides, kept_out;
  for (int i = 0; i < 6; ++i) {
    Stride s;
    s.leg = i % 2, s.index = i / 2;
    s.length_m = 0.182 + 0.001 * (i % 3 - 1);
    s.duration_s = 0.44 + 0.002 * (i % 2);
    s.stance_s = 0.28, s.swing_s = s.duration_s - s.stance_s;
    strides.push_back(s);
  }
  Stride odd = strides[0];
  odd.index = 3, odd.length_m = 0.150;  // 17.6 % short
  strides.push_back(odd);
  Stride glitch = strides[1];
  glitch.index = 3, glitch.stance_s = 0.013, glitch.swing_s = 0.427;
  strides.push_back(glitch);
  std::vector<std::string> warnings;
  CheckStrides({"left", "right"}, 0.04, 0.005, PlausibilityOptions{}, &strides, &kept_out, &warnings);
  EXPECT_EQ(strides.size(), 6u);
  ASSERT_EQ(kept_out.size(), 2u);
  EXPECT_THAT(kept_out[0].status, HasSubstr("stance 0.013 s shorter than the minimum"));
  EXPECT_THAT(kept_out[1].status, HasSubstr("outlier: length 17"));
  ASSERT_GE(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("leg 'right'"));
  EXPECT_THAT(warnings[1], HasSubstr("kept out of the means"));

  std::vector<Step> steps = {{0, 1, 0.0, 0.2, 0.09, 0.2}, {1, 0, 0.2, 0.4, -0.514, 0.2}};
  warnings.clear();
  CheckSteps({"left", "right"}, &steps, &warnings);
  EXPECT_EQ(steps.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("-514.0 mm is not positive"));
}

// Issue 12: a stride across a fall or across the end of walking is not a stride of the walk.
// The hand-built 2.6 s walk (period 0.44 s, 182 mm strides at 414 mm/s, hip 100 mm up) gets
// a fall (the hip at 30 mm for 0.1 s around t = 1.3 s) or a stop (the hip still from 1.2 to
// 1.5 s); exactly the strides whose touchdown-to-touchdown spans the event are kept out, with
// the reason, and the others stay. With the hip still throughout (a belt), nothing is.
TEST(RobustGaitTest, StridesAcrossAFallOrAStopAreKeptOut) {
  test::WalkSpec w;
  w.duration_s = 2.6;
  auto spans = [](const Stride& s, double t0, double t1) {
    return s.touchdown_s < t1 && s.next_touchdown_s > t0;
  };
  const GaitAnalysis steady = AnalyseGait(test::BuildWalk(w), GaitOptions{});
  ASSERT_GE(steady.strides.size(), 6u);
  ASSERT_TRUE(steady.kept_out.empty());

  GaitInput fall = test::BuildWalk(w);
  for (LegTrack& leg : fall.legs) {
    for (std::size_t k = 0; k < fall.time_s.size(); ++k)
      if (std::abs(fall.time_s[k] - 1.3) <= 0.05) leg.hip_m[k].y() = 0.03;
  }
  const GaitAnalysis a = AnalyseGait(fall, GaitOptions{});
  ASSERT_FALSE(a.kept_out.empty());
  for (const Stride& s : a.kept_out) {
    EXPECT_TRUE(spans(s, 1.25, 1.35)) << s.touchdown_s;
    EXPECT_THAT(s.status, HasSubstr("across a fall: the hip dropped to 30 mm"));
  }
  for (const Stride& s : a.strides) EXPECT_FALSE(spans(s, 1.25, 1.35)) << s.touchdown_s;
  EXPECT_EQ(a.strides.size() + a.kept_out.size(), steady.strides.size());
  EXPECT_THAT(a.warnings, Contains(HasSubstr("across a fall")));

  GaitInput stop = test::BuildWalk(w);
  const double v = w.stride_m / w.period_s;
  for (LegTrack& leg : stop.legs) {
    for (std::size_t k = 0; k < stop.time_s.size(); ++k) {
      const double t = stop.time_s[k];
      leg.hip_m[k].x() -= v * std::clamp(t - 1.2, 0.0, 0.3);  // still from 1.2 to 1.5 s
    }
  }
  const GaitAnalysis b = AnalyseGait(stop, GaitOptions{});
  ASSERT_FALSE(b.kept_out.empty());
  for (const Stride& s : b.kept_out) {
    EXPECT_TRUE(spans(s, 1.2, 1.5)) << s.touchdown_s;
    EXPECT_THAT(s.status, HasSubstr("across a stop"));
  }
  EXPECT_THAT(b.warnings, Contains(HasSubstr("across a stop")));

  GaitInput belt = test::BuildWalk(w);
  for (LegTrack& leg : belt.legs) {
    for (Eigen::Vector2d& hip : leg.hip_m) hip.x() = 0.0;
  }
  const GaitAnalysis c = AnalyseGait(belt, GaitOptions{});
  EXPECT_TRUE(c.kept_out.empty());
  EXPECT_EQ(c.strides.size(), steady.strides.size());
}

// A stride 6 % off in a very regular walk (MAD near zero) is kept out; in a walk that varies
// by up to 4 % around its median nothing is kept out or flagged; a 6 % stride in a walk that
// varies that much (robust SD 4.4 %, so within 4 SDs) is kept, and flagged as over 5 %.
TEST(RobustGaitTest, NoStrideOffByFivePercentWithoutWarning) {
  auto run = [](std::vector<double> lengths) {
    std::vector<Stride> strides, kept_out;
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      Stride s;
      s.index = static_cast<int>(i);
      s.length_m = lengths[i], s.duration_s = 0.44, s.stance_s = 0.28, s.swing_s = 0.16;
      strides.push_back(s);
    }
    std::vector<std::string> warnings;
    CheckStrides({"left"}, 0.04, 0.005, PlausibilityOptions{}, &strides, &kept_out, &warnings);
    return std::make_pair(kept_out.size(), warnings);
  };
  auto [out1, w1] = run({0.182, 0.182, 0.182, 0.182, 0.182 * 1.06});
  EXPECT_EQ(out1, 1u);
  auto [out2, w2] = run({0.182 * 0.96, 0.182 * 1.04, 0.182 * 0.97, 0.182 * 1.03, 0.182 * 1.0});
  EXPECT_EQ(out2, 0u);
  EXPECT_TRUE(w2.empty());
  auto [out3, w3] = run({0.182 * 0.96, 0.182 * 1.04, 0.182 * 0.97, 0.182 * 1.03, 0.182, 0.182,
                         0.182 * 1.06});
  EXPECT_EQ(out3, 0u);
  ASSERT_EQ(w3.size(), 1u);
  // The flagged stride is named (index 6, the 6 % one), with how far off it is.
  EXPECT_THAT(w3[0], HasSubstr("stride 6 of leg 'left'"));
  EXPECT_THAT(w3[0], HasSubstr("differs from the trial's median by 6.0 %"));
}

// Three strides at 30 fps whose durations differ only by their events' frame timing (seed-3
// scene 3: -2.2, +3.2 and -3.0 % off the truth, all 0.357 s): the MAD of three (2.7 ms) put
// the longest 4 SDs out and kept it out of the means. Their durations' own sampling error
// (two events each within a frame: 33 ms / √6 = 13.6 ms) is the least SD they can have: kept,
// and flagged (5.5 % > 5 %). At 200 fps the same spread is a real one and is kept out, as is a
// stride 20 % long at 30 fps.
TEST(RobustGaitTest, StrideDurationsAreNotToldApartFinerThanTheFrames) {
  auto run = [](std::vector<double> durations, double frame_s) {
    std::vector<Stride> strides, kept_out;
    for (std::size_t i = 0; i < durations.size(); ++i) {
      Stride s;
      s.index = static_cast<int>(i);
      s.length_m = 0.1186, s.duration_s = durations[i], s.stance_s = 0.2, s.swing_s = durations[i] - 0.2;
      strides.push_back(s);
    }
    std::vector<std::string> warnings;
    CheckStrides({"left"}, 0.04, frame_s, PlausibilityOptions{}, &strides, &kept_out, &warnings);
    return std::make_pair(kept_out.size(), warnings);
  };
  const std::vector<double> frame_jitter = {0.34877, 0.36799, 0.34603};
  auto [kept_out_30, warnings_30] = run(frame_jitter, 1 / 30.0);
  EXPECT_EQ(kept_out_30, 0u);
  ASSERT_EQ(warnings_30.size(), 1u);
  EXPECT_THAT(warnings_30[0], HasSubstr("stride 1 of leg 'left'"));
  auto [kept_out_200, warnings_200] = run(frame_jitter, 1 / 200.0);
  EXPECT_EQ(kept_out_200, 1u);
  auto [kept_out_long, warnings_long] = run({0.357, 0.357 * 1.2, 0.357}, 1 / 30.0);
  EXPECT_EQ(kept_out_long, 1u);
}

// Defect 6: a foot that pauses in mid-air (a robot at the top of its swing, or a bridged path
// held by the prior) makes still footprints 93 mm up. The floor is the lowest well-supported
// line, not a compromise between the two: it stays on the planted footprints (to 1e-9 m:
// they are exact) and the mid-air ones are dropped.
TEST(RobustGaitTest, MidAirFootprintsDoNotLiftTheFloor) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 4; ++i) p.emplace_back(0.18 * i, 0.0);
  for (int i = 0; i < 5; ++i) p.emplace_back(0.05 + 0.15 * i, 0.093);
  const FloorLine line = FitFloorLine(p, FloorLineOptions{});
  ASSERT_TRUE(line.determined);
  EXPECT_NEAR(line.height_at_origin_m, 0.0, 1e-9);
  EXPECT_NEAR(line.slope, 0.0, 1e-9);
  EXPECT_EQ(line.dropped, 5);
}

// The same through the gait stage: leg 0 walks; leg 1 pauses 93 mm up at three places. Leg 0
// keeps its strides (0.182 m to 1 mm) and no warning blames its foot.
TEST(RobustGaitTest, RobotWithAPausingFootStillHasStrides) {
  test::WalkSpec w;
  w.duration_s = 2.0;
  GaitInput in = test::BuildWalk(w);
  for (std::size_t k = 0; k < in.time_s.size(); ++k) {
    const double t = in.time_s[k], u = std::fmod(t, 0.5);
    const double x = 0.3 * std::floor(t / 0.5) + (u < 0.3 ? 0.0 : 0.3 * (u - 0.3) / 0.2);
    in.legs[1].foot_m[k] = {x, 0.093};
  }
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  EXPECT_NEAR(a.floor.height_at_origin_m, 0.0, 1e-6);
  std::vector<Stride> leg0;
  for (const Stride& s : a.strides)
    if (s.leg == 0) leg0.push_back(s);
  ASSERT_GE(leg0.size(), 3u);
  for (const Stride& s : leg0) EXPECT_NEAR(s.length_m, 0.182, 1e-3);
}

// When an observed foot goes far below the floor line (here leg 0 walks on a ledge 30 mm up
// and makes every footprint; leg 1 glides along the ground, never still), the warnings say
// the floor line is suspect, and leg 1's status blames the floor line, not the foot.
TEST(RobustGaitTest, AFloorAboveAFootIsBlamed) {
  test::WalkSpec w;
  GaitInput in = test::BuildWalk(w);
  for (Eigen::Vector2d& p : in.legs[0].foot_m) p.y() += 0.03;
  for (std::size_t k = 0; k < in.time_s.size(); ++k) {
    const double t = in.time_s[k];
    in.legs[1].foot_m[k] = {0.41 * t, 0.007 + 0.007 * std::sin(2 * M_PI * t / 0.44)};
  }
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  EXPECT_NEAR(a.floor.height_at_origin_m, 0.03, 1e-6);
  bool warned = false;
  for (const std::string& s : a.warnings)
    warned = warned || s.find("floor line suspect: the observed foot of leg 'right' goes 30") == 0;
  EXPECT_TRUE(warned);
  EXPECT_THAT(a.legs[1].status, HasSubstr("the floor line is suspect, not the foot"));
}

// DLTdv: a floor line through 2 footprints reported its tilt SD as 0.00°. Now its SD comes
// from a 1 mm footprint scatter: hand-worked √2 · 1 mm / 0.3 m = 4.71e-3 rad.
TEST(RobustGaitTest, TwoFootprintTiltHasAnSd) {
  const FloorLine line = FitFloorLine({{0.0, 0.0}, {0.3, 0.0}}, FloorLineOptions{});
  ASSERT_TRUE(line.determined);
  EXPECT_NEAR(line.tilt_sd_rad, std::sqrt(2.0) * 1e-3 / 0.3, 1e-5);
  EXPECT_THAT(line.note, HasSubstr("2 footprints only"));
}

// The still speed scales with the walk: a foot rolling at 80 mm/s through its stance while
// the animal walks at 1.2 m/s (an ostrich) still makes footprints; with the fixed 50 mm/s
// alone it makes none.
TEST(RobustGaitTest, FastWalkerGetsFootprints) {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> foot;
  for (int k = 0; k < 200; ++k) {
    const double time = k / 100.0, u = std::fmod(time, 0.5);
    const double base = 0.6 * std::floor(time / 0.5);
    t.push_back(time);
    foot.emplace_back(u < 0.3 ? base + 0.08 * u : base + 0.024 + 0.576 * (u - 0.3) / 0.2,
                      u < 0.3 ? 0.0 : 0.05);
  }
  FloorLineOptions options;
  EXPECT_GE(StillFootprints(t, foot, {}, options).size(), 3u);
  options.still_fraction_of_walk = 0;
  EXPECT_EQ(StillFootprints(t, foot, {}, options).size(), 0u);
}

// A leg without a foot marker (observed nowhere) gets no events, no strides and no steps;
// the other leg is measured as before.
TEST(RobustGaitTest, UnobservedFootMakesNoEvents) {
  test::WalkSpec w;
  GaitInput in = test::BuildWalk(w);
  in.legs[1].observed.assign(in.time_s.size(), false);
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  EXPECT_FALSE(a.legs[1].foot_measured);
  EXPECT_TRUE(a.legs[1].contacts.touchdown_s.empty());
  EXPECT_TRUE(a.legs[1].contacts.liftoff_s.empty());
  for (const Stride& s : a.strides) EXPECT_EQ(s.leg, 0);
  EXPECT_TRUE(a.steps.empty());
  EXPECT_THAT(a.legs[1].status, HasSubstr("no events are taken from it"));
  EXPECT_GE(a.strides.size(), 2u);
  EXPECT_EQ(EventsCsv(a, in.time_s).find("right,"), std::string::npos);
}

// Issue 12 (unseen seed-21 stress_01): a far foot hidden behind an occluder through a whole
// stance, drawn in the air by the fit's prior, read as one stride of twice the length (267 mm
// in 0.81 s against the other leg's 134 mm in 0.41 s), and the trial's stride length came out
// 50 % long (warned only as two strides that differ). In the hand-built walk (stance 0.286 s)
// leg 1's foot is unseen from 1.13 to 1.48 s, its stance there drawn 20 mm up: the stride
// across it (0.88 s), during which leg 0 touched down twice, is kept out with its reason, and
// the means are those of the walk. With leg 0's touchdowns unseen too (no evidence of the
// missed footfall) the stride is kept, and warned about as one that may hide a footfall.
TEST(RobustGaitTest, StrideAcrossAHiddenStanceIsKeptOut) {
  test::WalkSpec w;
  w.duration_s = 2.6;
  GaitInput in = test::BuildWalk(w);
  LegTrack& far = in.legs[1];
  far.observed.assign(in.time_s.size(), true);
  std::size_t first = 0, last = 0;
  for (std::size_t k = 0; k < in.time_s.size(); ++k) {
    if (in.time_s[k] < 1.13 || in.time_s[k] > 1.48) continue;
    if (first == 0) first = k;
    last = k;
  }
  const Eigen::Vector2d from = far.foot_m[first - 1], to = far.foot_m[last + 1];
  for (std::size_t k = first; k <= last; ++k) {
    const double s = static_cast<double>(k - first + 1) / static_cast<double>(last - first + 2);
    far.foot_m[k] = {from.x() + s * (to.x() - from.x()), 0.02};
    far.observed[k] = false;
  }
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  for (const Stride& s : a.strides) EXPECT_LT(s.duration_s, 0.5) << s.touchdown_s;
  int hidden = 0;
  for (const Stride& s : a.kept_out) {
    if (s.status.find("touched down 2 times") == std::string::npos) continue;
    ++hidden;
    EXPECT_EQ(s.leg, 1);
    EXPECT_NEAR(s.duration_s, 2 * w.period_s, 0.02);
    EXPECT_NEAR(s.length_m, 2 * w.stride_m, 0.005);
  }
  EXPECT_EQ(hidden, 1);
  EXPECT_THAT(a.warnings, Contains(HasSubstr("the feet alternate, so a touchdown of this foot "
                                              "was missed")));
  EXPECT_NEAR(a.summary.stride_length_m.mean, w.stride_m, 0.002);
  EXPECT_NEAR(a.summary.stride_duration_s.mean, w.period_s, 0.005);
  // The reason holds commas: events.csv quotes it (strides.csv is written the same way).
  EXPECT_THAT(EventsCsv(a, in.time_s), HasSubstr(",\"refused: the other foot touched down 2 times"));

  // With two strides in the trial (as in that scene) there is no robust centre to make the
  // double one an outlier: only the alternation refuses it.
  std::vector<Stride> two(2), kept_out;
  two[0].leg = 0, two[0].length_m = 0.134, two[0].duration_s = 0.405, two[0].stance_s = 0.262;
  two[0].swing_s = 0.143;
  two[1].leg = 1, two[1].length_m = 0.267, two[1].duration_s = 0.812, two[1].stance_s = 0.263;
  two[1].swing_s = 0.549, two[1].other_touchdowns_s = {0.410, 0.816};
  std::vector<std::string> warnings;
  CheckStrides({"left", "right"}, 0.04, 1.0 / 60, PlausibilityOptions{}, &two, &kept_out,
               &warnings);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(two[0].leg, 0);
  ASSERT_EQ(kept_out.size(), 1u);
  EXPECT_THAT(kept_out[0].status, HasSubstr("touched down 2 times in it (at 0.410 and 0.816 s)"));

  // Leg 0 unseen at its touchdowns inside that stride: nothing says a footfall was missed.
  GaitInput blind = in;
  blind.legs[0].observed.assign(in.time_s.size(), true);
  for (std::size_t k = 0; k < in.time_s.size(); ++k) {
    for (double td : {0.0637 + 2 * w.period_s, 0.0637 + 3 * w.period_s})
      if (std::abs(in.time_s[k] - td) < 0.05) blind.legs[0].observed[k] = false;
  }
  const GaitAnalysis b = AnalyseGait(blind, GaitOptions{});
  const Stride* doubled = nullptr;
  for (const std::vector<Stride>* list : {&b.strides, &b.kept_out}) {
    for (const Stride& s : *list)
      if (s.leg == 1 && s.duration_s > 0.8) doubled = &s;
  }
  ASSERT_NE(doubled, nullptr);
  // Not refused by the alternation rule (no seen touchdown of leg 0 inside it); with 3 or
  // more strides its length still makes it an outlier.
  EXPECT_THAT(doubled->status, ::testing::Not(HasSubstr("touched down")));
  EXPECT_THAT(b.warnings, Contains(HasSubstr("a footfall may be hidden there")));
}

// events.csv lists every event of every foot, partial strides included, in time order per
// leg, with its nearest frame; steps.csv every step. The hand-built walk at 60 fps over 1.5 s: leg 0 touches down at
// 0.0637 + 0.44 n and lifts off 0.286 s later; each row's time within 3 ms of that.
TEST(RobustGaitTest, EventsAndStepsTables) {
  test::WalkSpec w;
  const GaitInput in = test::BuildWalk(w);
  const GaitAnalysis a = AnalyseGait(in, GaitOptions{});
  const std::string events = EventsCsv(a, in.time_s);
  EXPECT_EQ(events.rfind(kEventsCsvHeader, 0), 0u);
  std::size_t rows = 0;
  for (const LegGait& g : a.legs) rows += g.contacts.touchdown_s.size() + g.contacts.liftoff_s.size();
  EXPECT_EQ(static_cast<std::size_t>(std::count(events.begin(), events.end(), '\n')), rows + 1);
  // 0.0637 + 0.44 = 0.5037 s, frame 30.2: its nearest frame 30.
  EXPECT_THAT(events, ::testing::ContainsRegex("left,touchdown,0\\.50[0-9]+,30,"));
  // Refined events: by √h or by the trial's shape (which one depends on the F test).
  EXPECT_THAT(events, ::testing::AnyOf(HasSubstr(",height_refined,"), HasSubstr(",shape_fitted,")));
  EXPECT_THAT(events, HasSubstr(",partial"));
  const std::string steps = StepsCsv(a);
  EXPECT_EQ(static_cast<std::size_t>(std::count(steps.begin(), steps.end(), '\n')),
            a.steps.size() + 1);
}

}  // namespace
}  // namespace gaitkit
