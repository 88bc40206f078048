// The treadmill step (gait/treadmill.h) on hand-built walks carried by a belt: the walk's
// truth is the belt-relative gait (walk_builder.h), the lab paths are the walk moved back by
// the belt's displacement, with 0.1 mm of independent noise per frame (the fitted paths the
// gait stage sees are smoother than the markers; with 0.3 mm the contact detector's duty
// factor falls 0.02 low overground too, the same as here). Tolerances are the issue's: stride
// length, frequency and velocity within 1 %, duty factor within 0.02, belt speed within 0.5 %.

#include "gaitkit/gait/treadmill.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gait/walk_builder.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using test::BuildWalk;
using test::WalkSpec;
using ::testing::HasSubstr;

struct Belt {
  double speed_m_s = 0;
  double change_s = -1, speed_after_m_s = 0;
  double Displacement(double t) const {
    if (change_s < 0 || t <= change_s) return speed_m_s * t;
    return speed_m_s * change_s + speed_after_m_s * (t - change_s);
  }
};

// The walk on the belt, seen in the lab, with noise (seeded: the test is deterministic).
GaitInput OnBelt(const WalkSpec& w, const Belt& belt, double noise_m, unsigned seed) {
  GaitInput in = BuildWalk(w);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, noise_m);
  for (LegTrack& leg : in.legs) {
    for (std::size_t k = 0; k < in.time_s.size(); ++k) {
      const Eigen::Vector2d back(belt.Displacement(in.time_s[k]), 0);
      const Eigen::Vector2d along = test::Turn(w.tilt_rad, back);
      leg.foot_m[k] += -along + Eigen::Vector2d(noise(rng), noise(rng));
      leg.hip_m[k] += -along + Eigen::Vector2d(noise(rng), noise(rng));
    }
  }
  return in;
}

void ExpectGaitMatches(const WalkSpec& w, const GaitAnalysis& a, const std::string& what) {
  ASSERT_GE(a.summary.strides, 10) << what;
  const double velocity = w.stride_m / w.period_s;
  EXPECT_NEAR(a.summary.stride_length_m.mean, w.stride_m, 0.01 * w.stride_m) << what;
  EXPECT_NEAR(a.summary.stride_frequency_hz.mean, 1 / w.period_s, 0.01 / w.period_s) << what;
  EXPECT_NEAR(a.summary.velocity_m_s.mean, velocity, 0.01 * velocity) << what;
  EXPECT_NEAR(a.summary.duty_factor.mean, w.duty, 0.02) << what;
}

WalkSpec LongWalk() {
  WalkSpec w;  // the dove's slow walk: 182 mm at 2.27 Hz, 414 mm/s, duty 0.65
  w.duration_s = 6;
  return w;
}

TEST(TreadmillTest, TwoBeltSpeedsGiveTheBeltRelativeGait) {
  // The belt at the walking speed (the bird stays in place) and faster (it drifts back at
  // 66 mm/s, still in view over the clip).
  for (double speed : {0.4136, 0.48}) {
    const WalkSpec w = LongWalk();
    const GaitInput lab = OnBelt(w, {speed}, 0.1e-3, 7);
    // Overground analysis of the lab paths finds no stance at all (the symptom).
    const GaitAnalysis naive = AnalyseGait(lab, GaitOptions{});
    EXPECT_EQ(naive.summary.strides, 0);

    const TreadmillEstimate e = EstimateTreadmill(lab, TreadmillOptions{});
    ASSERT_TRUE(e.treadmill) << e.decision;
    EXPECT_THAT(e.decision, HasSubstr("treadmill detected"));
    EXPECT_NEAR(e.belt_speed_m_s, speed, 0.005 * speed);
    EXPECT_NEAR(e.direction.x(), -1, 1e-3);
    EXPECT_LT(e.variation, 0.03);
    EXPECT_TRUE(e.warnings.empty()) << e.warnings[0];
    const GaitAnalysis a = AnalyseGait(ToBeltFrame(lab, e), GaitOptions{});
    ExpectGaitMatches(w, a, "belt " + std::to_string(speed));
    std::printf("belt %.1f mm/s: estimated %.2f ± %.2f mm/s; stride %.2f mm (truth %.1f), "
                "%.4f Hz (%.4f), velocity %.1f mm/s (%.1f), duty %.4f (%.2f)\n",
                speed * 1e3, e.belt_speed_m_s * 1e3, e.measured_speed_sd_m_s * 1e3,
                a.summary.stride_length_m.mean * 1e3, w.stride_m * 1e3,
                a.summary.stride_frequency_hz.mean, 1 / w.period_s,
                a.summary.velocity_m_s.mean * 1e3, w.stride_m / w.period_s * 1e3,
                a.summary.duty_factor.mean, w.duty);
  }
}

TEST(TreadmillTest, ABeltThatSpeedsUpByFivePercentIsFollowedAndWarned) {
  const WalkSpec w = LongWalk();
  const Belt belt{0.48, 3.0, 0.504};
  const GaitInput lab = OnBelt(w, belt, 0.1e-3, 8);
  const TreadmillEstimate e = EstimateTreadmill(lab, TreadmillOptions{});
  ASSERT_TRUE(e.treadmill) << e.decision;
  ASSERT_EQ(e.warnings.size(), 1u);
  EXPECT_THAT(e.warnings[0], HasSubstr("varies by"));
  EXPECT_NEAR(e.variation, 0.05, 0.01);  // the step, between windows clear of it
  EXPECT_NEAR(e.window_min_m_s, 0.48, 0.005 * 0.48);
  EXPECT_NEAR(e.window_max_m_s, 0.504, 0.005 * 0.504);
  // The running median follows the step: the speed used, averaged over each side away from
  // the change (the median's noise per frame is ~0.4 %), is right to 0.5 %.
  const int n = static_cast<int>(lab.time_s.size());
  double before = 0, after = 0;
  int nb = 0, na = 0;
  for (int k = 0; k < n; ++k) {
    const double t = lab.time_s[k];
    if (t < 2.5) before += e.speed_m_s[k], ++nb;
    if (t > 3.5) after += e.speed_m_s[k], ++na;
  }
  EXPECT_NEAR(before / nb, 0.48, 0.005 * 0.48);
  EXPECT_NEAR(after / na, 0.504, 0.005 * 0.504);
  ExpectGaitMatches(w, AnalyseGait(ToBeltFrame(lab, e), GaitOptions{}), "belt change");
}

TEST(TreadmillTest, OvergroundIsNotATreadmillAndIsLeftUntouched) {
  const WalkSpec w = LongWalk();
  const GaitInput ground = OnBelt(w, {0.0}, 0.1e-3, 9);
  const TreadmillEstimate e = EstimateTreadmill(ground, TreadmillOptions{});
  EXPECT_FALSE(e.treadmill);
  const GaitAnalysis g = AnalyseGait(ground, GaitOptions{});
  std::printf("overground with the same noise: stride %.2f mm, duty %.4f\n",
              g.summary.stride_length_m.mean * 1e3, g.summary.duty_factor.mean);
  EXPECT_THAT(e.decision, HasSubstr("no treadmill"));
  const GaitInput same = ToBeltFrame(ground, e);
  for (std::size_t l = 0; l < ground.legs.size(); ++l) {
    EXPECT_EQ(same.legs[l].foot_m, ground.legs[l].foot_m);
    EXPECT_EQ(same.legs[l].hip_m, ground.legs[l].hip_m);
  }
  // Mode none leaves a treadmill walk alone too.
  TreadmillOptions none;
  none.mode = TreadmillMode::kNone;
  EXPECT_FALSE(EstimateTreadmill(OnBelt(w, {0.48}, 0.1e-3, 9), none).treadmill);
}

// The hip's pace that tells a belt from walking comes from the frames its markers placed: a
// bridged stretch (the fit's prior, here held 2 m ahead for the clip's first third, as a hip
// bridged from a far-off pose) must not make the hip look as if it walked out of view. With
// every frame counted, that hip reads as moving at 380 mm/s, over half the belt's 480.
TEST(TreadmillTest, TheHipPaceComesFromPlacedHipsOnly) {
  const WalkSpec w = LongWalk();
  GaitInput lab = OnBelt(w, {0.48}, 0.1e-3, 11);
  const std::size_t n = lab.time_s.size(), bridged = n / 3;
  for (LegTrack& leg : lab.legs) {
    leg.hip_observed.assign(n, true);
    const Eigen::Vector2d prior = leg.hip_m[bridged] + Eigen::Vector2d(2.0, 0);
    for (std::size_t k = 0; k < bridged; ++k) leg.hip_m[k] = prior, leg.hip_observed[k] = false;
  }
  const TreadmillEstimate e = EstimateTreadmill(lab, TreadmillOptions{});
  EXPECT_TRUE(e.treadmill) << e.decision;
  // The drift of the placed hips: the walking speed (413.6 mm/s) less the belt's 480, within
  // 1 mm/s (the hip's ± 2 mm surge over the 4 s it was placed; measured 0.24 mm/s off).
  EXPECT_NEAR(e.hip_speed_m_s, 0.4136 - 0.48, 0.001) << e.hip_speed_m_s;
  EXPECT_NEAR(e.belt_speed_m_s, 0.48, 0.005 * 0.48);

  // No hip placed at all: the pace is not measured, and the decision says so instead of
  // printing a number.
  for (LegTrack& leg : lab.legs) leg.hip_observed.assign(n, false);
  const TreadmillEstimate none = EstimateTreadmill(lab, TreadmillOptions{});
  EXPECT_FALSE(none.treadmill);
  EXPECT_TRUE(std::isnan(none.hip_speed_m_s));
  EXPECT_THAT(none.decision, HasSubstr("no hip was placed by its markers"));
  // A mask of the wrong length is refused, naming the leg.
  lab.legs[0].hip_observed.assign(n - 1, true);
  EXPECT_THROW(EstimateTreadmill(lab, TreadmillOptions{}), Error);
}

TEST(TreadmillTest, AStatedBeltSpeedIsUsedAndCheckedAgainstTheFeet) {
  const WalkSpec w = LongWalk();
  const GaitInput lab = OnBelt(w, {0.48}, 0.1e-3, 10);
  TreadmillOptions given;
  given.mode = TreadmillMode::kGiven;
  given.given_belt_speed_m_s = 0.48;
  const TreadmillEstimate e = EstimateTreadmill(lab, given);
  ASSERT_TRUE(e.treadmill);
  EXPECT_EQ(e.belt_speed_m_s, 0.48);
  EXPECT_NEAR(e.measured_speed_m_s, 0.48, 0.005 * 0.48);
  EXPECT_TRUE(e.warnings.empty());
  ExpectGaitMatches(w, AnalyseGait(ToBeltFrame(lab, e), GaitOptions{}), "given");
  // A wrong stated speed (10 % off) is used as told, and the feet contradict it.
  given.given_belt_speed_m_s = 0.53;
  const TreadmillEstimate wrong = EstimateTreadmill(lab, given);
  ASSERT_EQ(wrong.warnings.size(), 1u);
  EXPECT_THAT(wrong.warnings[0], HasSubstr("not the stated 530.0 mm/s"));
  given.given_belt_speed_m_s = -1;
  EXPECT_THROW(EstimateTreadmill(lab, given), Error);
}

TEST(TreadmillTest, AnInclinedBeltIsFollowedAlongItsSlope) {
  WalkSpec w = LongWalk();
  w.tilt_rad = 5 * std::numbers::pi / 180;
  const GaitInput lab = OnBelt(w, {0.45}, 0.1e-3, 11);
  const TreadmillEstimate e = EstimateTreadmill(lab, TreadmillOptions{});
  ASSERT_TRUE(e.treadmill) << e.decision;
  EXPECT_NEAR(e.belt_speed_m_s, 0.45, 0.005 * 0.45);
  // The belt runs down the slope: its direction is 5° below backward.
  EXPECT_NEAR(std::atan2(-e.direction.y(), -e.direction.x()), w.tilt_rad, 0.5 * std::numbers::pi / 180);
  const GaitAnalysis a = AnalyseGait(ToBeltFrame(lab, e), GaitOptions{});
  EXPECT_NEAR(a.floor.TiltRad(), w.tilt_rad, 0.5 * std::numbers::pi / 180);
  ExpectGaitMatches(w, a, "inclined belt");
}

}  // namespace
}  // namespace gaitkit
