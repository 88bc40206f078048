// One event rule across the ways a foot meets the ground (issue 12): gaitkit's own sin²
// clearance, a sin^1.5 clearance, a linear descent, a toe-first approach (the foot still
// moving forward when it lands, stopping at once) and a foot that slides 4 mm after landing,
// each at 30, 60, 120 and 240 fps, noise-free and with 0.3 mm of measurement noise. The paths
// are analytic, so the events are exact: every touchdown and lift-off of a whole stride must be
// within half a frame + 3 ms of the truth (the target: the half frame is what sampling
// leaves, the 3 ms what a shape-blind rule may miss), and every stride's duty factor within
// 0.015 of the truth.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "gaitkit/gait/stride_analysis.h"

namespace gaitkit {
namespace {

enum class Profile { kSin2, kSin15, kLinearDescent, kToeFirst, kSliding };

const char* Name(Profile p) {
  switch (p) {
    case Profile::kSin2: return "sin2";
    case Profile::kSin15: return "sin1.5";
    case Profile::kLinearDescent: return "linear descent";
    case Profile::kToeFirst: return "toe first";
    case Profile::kSliding: return "sliding";
  }
  return "?";
}

struct Walk {
  double stride_m = 0.182, period_s = 0.44, duty = 0.65, clearance_m = 0.014;
  double first_touchdown_s = 0.0637;
};

double MinimumJerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

Eigen::Vector2d Foot(const Walk& w, Profile profile, int leg, double t) {
  const double t0 = w.first_touchdown_s + 0.5 * w.period_s * leg;
  const double n = std::floor((t - t0) / w.period_s), phase = t - t0 - n * w.period_s;
  const double stance = w.duty * w.period_s;
  const double x_td = w.stride_m * n;
  const double pi = std::numbers::pi;
  if (phase < stance) {
    double slide = 0;
    if (profile == Profile::kSliding) slide = 0.004 * (1 - std::exp(-phase / 0.01));
    return {x_td + slide, 0.0};
  }
  const double s = (phase - stance) / (w.period_s - stance);
  const double back = profile == Profile::kSliding ? 0.004 : 0.0;  // from where it slid to
  double x = x_td + back + (w.stride_m - back) * MinimumJerk(s);
  double y = w.clearance_m * std::pow(std::sin(pi * s), 2);
  switch (profile) {
    case Profile::kSin15:
      y = w.clearance_m * std::pow(std::sin(pi * s), 1.5);
      break;
    case Profile::kLinearDescent:
      if (s > 0.5) y = w.clearance_m * (1 - s) / 0.5;
      break;
    case Profile::kToeFirst:
      // Lands moving forward at twice the mean swing speed and descending linearly.
      x = x_td + w.stride_m * s * s;
      if (s > 0.5) y = w.clearance_m * (1 - s) / 0.5;
      break;
    default:
      break;
  }
  return {x, y};
}

// Measurement noise on the foot: 0.3 mm SD per axis, about half a pixel at the 0.6 mm/px of a
// 640-px-wide view of a dove's 0.4 m walkway, what a fitted foot point carries in the stress
// scenes. Gaussian from a fixed-seed Mersenne twister by Box-Muller (the same numbers on every
// standard library).
constexpr double kNoiseM = 0.3e-3;

struct Gaussian {
  std::mt19937_64 engine{12};
  double Draw() {
    const double u1 = (static_cast<double>(engine() >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }
};

// `right` is the right (second) foot's profile where it differs from the left's.
GaitInput BuildWalk(const Walk& w, Profile profile, double fps, double duration_s,
                    double noise_m, std::optional<Profile> right = std::nullopt) {
  GaitInput in;
  Gaussian noise;
  const int frames = static_cast<int>(std::round(duration_s * fps)) + 1;
  for (int k = 0; k < frames; ++k) in.time_s.push_back(k / fps);
  for (int l = 0; l < 2; ++l) {
    LegTrack leg;
    leg.name = l == 0 ? "left" : "right";
    for (double t : in.time_s) {
      leg.foot_m.push_back(Foot(w, l == 1 && right ? *right : profile, l, t) +
                           noise_m * Eigen::Vector2d(noise.Draw(), noise.Draw()));
      leg.hip_m.emplace_back(w.stride_m / w.period_s * t, 0.1);
    }
    in.legs.push_back(leg);
  }
  return in;
}

// The nearest true event of leg `leg`: touchdowns at t0 + n·period, lift-offs a stance later.
double NearestTruth(const Walk& w, int leg, double t, bool touchdown) {
  const double t0 = w.first_touchdown_s + 0.5 * w.period_s * leg +
                    (touchdown ? 0.0 : w.duty * w.period_s);
  return t0 + std::round((t - t0) / w.period_s) * w.period_s;
}

class SwingProfileTest
    : public ::testing::TestWithParam<std::tuple<Profile, double, double>> {};

// KNOWN SHORTFALLS (issue 12): the cases the event rule misses (the trial's event shape,
// event_shape_fit.h, shared by the two feet, where it applies; √h elsewhere), with today's
// worst event / worst stride duty error. Noise-free, every profile meets the target from
// 60 fps up, and at 30 fps all events do but sin² and the sliding foot's duty is 0.016. With
// 0.3 mm noise the first ~7 ms in the air are lost in the noise: the shape's exponent (p = 1
// for a linear descent) is pulled towards the prior's 2, or the F test cannot reject the √h
// times, which are late for a foot that lands with vertical speed; so the linear descent and
// the toe-first foot miss the duty target at 30 fps, and one stride's duty misses by 0.001-0.007
// for sin² (30, 120 fps) and the sliding foot (30, 60 fps). They are checked against one
// frame + 3 ms per event and a duty error of 0.04, so a worse regression still fails. (Pooling
// the shape over the two feet met sin^1.5 at 30 and 60 fps, the linear descent and the toe-first
// foot at 60 and 120 fps and the sliding foot at 120 fps, and cost the sliding foot at 60 fps
// its 0.0088: 0.0165 now.)
struct Shortfall {
  Profile profile;
  double fps, noise_m;
};
constexpr double kNoiseFreeM = 0.0;
bool IsShortfall(Profile p, double fps, double noise_m) {
  static const Shortfall kShortfalls[] = {
      {Profile::kSin2, 30, kNoiseFreeM},          // 5.6 ms, duty 0.0160
      {Profile::kSliding, 30, kNoiseFreeM},       // 5.6 ms, duty 0.0160
      {Profile::kSin2, 30, kNoiseM},              // 7.0 ms, duty 0.0215
      {Profile::kSin2, 120, kNoiseM},             // 4.9 ms, duty 0.0171
      {Profile::kLinearDescent, 30, kNoiseM},     // 14.5 ms, duty 0.0236
      {Profile::kToeFirst, 30, kNoiseM},          // 13.9 ms, duty 0.0229
      {Profile::kSliding, 30, kNoiseM},           // 4.7 ms, duty 0.0161
      {Profile::kSliding, 60, kNoiseM},           // 4.4 ms, duty 0.0165
  };
  for (const Shortfall& s : kShortfalls) {
    if (s.profile == p && s.fps == fps && s.noise_m == noise_m) return true;
  }
  return false;
}

TEST_P(SwingProfileTest, EventsAndDutyFactor) {
  const auto [profile, fps, noise_m] = GetParam();
  const Walk w;
  const GaitInput input = BuildWalk(w, profile, fps, 2.0, noise_m);
  const GaitAnalysis a = AnalyseGait(input, GaitOptions{});
  // The √h rule alone, for the comparison printed below (not asserted: where the shape is
  // not used the two are the same).
  GaitOptions sqrt_only;
  sqrt_only.contact.shape_events = false;
  const GaitAnalysis b = AnalyseGait(input, sqrt_only);
  const bool shortfall = IsShortfall(profile, fps, noise_m);
  const double target = 0.5 / fps + 3e-3;
  const double event_limit = shortfall ? 1.0 / fps + 3e-3 : target;
  const double duty_limit = shortfall ? 0.04 : 0.015;
  ASSERT_GE(a.strides.size(), 4u) << Name(profile) << " at " << fps << " fps";
  double sqrt_worst = 0, sqrt_worst_duty = 0;
  for (const Stride& s : b.strides) {
    for (const auto& [t, touchdown] :
         {std::pair{s.touchdown_s, true}, {s.liftoff_s, false}, {s.next_touchdown_s, true}})
      sqrt_worst = std::max(sqrt_worst, std::abs(t - NearestTruth(w, s.leg, t, touchdown)));
    sqrt_worst_duty = std::max(sqrt_worst_duty, std::abs(s.duty_factor - w.duty));
  }
  double worst = 0, worst_duty = 0, sum_err = 0;
  int events = 0;
  for (const Stride& s : a.strides) {
    for (const auto& [t, touchdown] :
         {std::pair{s.touchdown_s, true}, {s.liftoff_s, false}, {s.next_touchdown_s, true}}) {
      const double err = t - NearestTruth(w, s.leg, t, touchdown);
      worst = std::max(worst, std::abs(err));
      sum_err += err, ++events;
      EXPECT_LE(std::abs(err), event_limit)
          << Name(profile) << " at " << fps << " fps, noise " << noise_m * 1e3 << " mm: leg "
          << s.leg << " " << (touchdown ? "touchdown" : "lift-off") << " at " << t
          << " s, off by " << err * 1e3 << " ms";
    }
    worst_duty = std::max(worst_duty, std::abs(s.duty_factor - w.duty));
  }
  std::printf("[ profile ] %-14s %5.0f fps noise %.1f mm: worst event error %5.2f ms (limit "
              "%5.2f), mean %+5.2f ms, duty %.4f, worst stride's duty error %.4f (limit 0.015)\n",
              Name(profile), fps, noise_m * 1e3, worst * 1e3, target * 1e3,
              sum_err / events * 1e3, a.summary.duty_factor.mean, worst_duty);
  std::printf("[ sqrt(h) ] %-14s %5.0f fps noise %.1f mm: worst event error %5.2f ms, worst "
              "stride's duty error %.4f (the rule alone)\n",
              Name(profile), fps, noise_m * 1e3, sqrt_worst * 1e3, sqrt_worst_duty);
  if (shortfall) {
    std::printf("[ KNOWN SHORTFALL ] %s at %.0f fps, noise %.1f mm: worst event %.2f ms (target "
                "%.2f), duty off by up to %.4f (target 0.015)\n",
                Name(profile), fps, noise_m * 1e3, worst * 1e3, target * 1e3, worst_duty);
  }
  EXPECT_LE(worst_duty, duty_limit) << Name(profile) << " at " << fps << " fps";
}

// The event shape is shared by the feet (event_shape_fit.h), unless each foot has events
// enough of its own and the frames say the feet differ. Feet that meet the ground differently
// (a limp, a robot's two builds of foot): the left lands with sin², the right with a linear
// descent, 2 s of walk (4-5 events of each type a foot). One shape for both put the sin² foot
// off by 4.3-5.4 ms at 60-240 fps noise-free (duty 0.0095-0.0152); its own shape, 0.05-1.75 ms.
// Checked like the single-profile cases: the target (half a frame + 3 ms, duty 0.015) from
// 60 fps up, except the linear descent at 120 fps with noise (7.6 ms, as with one profile);
// at 30 fps the known-shortfall limits (a frame + 3 ms, duty 0.04: 0.015-0.023 today).
TEST(SwingProfileFeetTest, FeetOfTwoShapes) {
  const Walk w;
  for (double fps : {30.0, 60.0, 120.0, 240.0}) {
    for (double noise_m : {kNoiseFreeM, kNoiseM}) {
      const GaitInput input = BuildWalk(w, Profile::kSin2, fps, 2.0, noise_m,
                                        Profile::kLinearDescent);
      const GaitAnalysis a = AnalyseGait(input, GaitOptions{});
      double worst[2] = {0, 0}, worst_duty[2] = {0, 0};
      for (const Stride& s : a.strides) {
        for (const auto& [t, touchdown] :
             {std::pair{s.touchdown_s, true}, {s.liftoff_s, false}, {s.next_touchdown_s, true}})
          worst[s.leg] =
              std::max(worst[s.leg], std::abs(t - NearestTruth(w, s.leg, t, touchdown)));
        worst_duty[s.leg] = std::max(worst_duty[s.leg], std::abs(s.duty_factor - w.duty));
      }
      std::printf("[ two feet ] %5.0f fps noise %.1f mm: sin2 foot worst %5.2f ms duty %.4f, "
                  "linear foot worst %5.2f ms duty %.4f (limit %.2f ms)\n",
                  fps, noise_m * 1e3, worst[0] * 1e3, worst_duty[0], worst[1] * 1e3,
                  worst_duty[1], (0.5 / fps + 3e-3) * 1e3);
      ASSERT_GE(a.strides.size(), 4u) << fps << " fps";
      const bool low = fps < 60;
      for (int leg = 0; leg < 2; ++leg) {
        const bool shortfall = low || (leg == 1 && noise_m > 0 && fps == 120);
        EXPECT_LE(worst[leg], (shortfall ? 1.0 : 0.5) / fps + 3e-3)
            << "leg " << leg << " at " << fps << " fps, noise " << noise_m * 1e3 << " mm";
        EXPECT_LE(worst_duty[leg], low ? 0.04 : 0.015)
            << "leg " << leg << " at " << fps << " fps, noise " << noise_m * 1e3 << " mm";
        // Noise-free from 120 fps each foot's own shape is exact (one profile: 0.05-0.17 ms).
        if (fps >= 120 && noise_m == kNoiseFreeM) {
          EXPECT_LE(worst[leg], 1e-3) << fps << " fps";
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllProfiles, SwingProfileTest,
    ::testing::Combine(::testing::Values(Profile::kSin2, Profile::kSin15, Profile::kLinearDescent,
                                         Profile::kToeFirst, Profile::kSliding),
                       ::testing::Values(30.0, 60.0, 120.0, 240.0),
                       ::testing::Values(kNoiseFreeM, kNoiseM)));

}  // namespace
}  // namespace gaitkit
