#include "gaitkit/gait/stride_plausibility.h"

#include "gaitkit/gait/stride_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

std::string Describe(const std::vector<std::string>& legs, const Stride& s) {
  char b[200];
  std::snprintf(b, sizeof b, "stride %d of leg '%s' (touchdown %.3f s, %.1f mm, %.3f s)", s.index,
                legs[s.leg].c_str(), s.touchdown_s, s.length_m * kMToMm, s.duration_s);
  return b;
}

// Times listed for a message, the unit once: "0.410 and 0.816 s".
std::string Seconds(const std::vector<double>& times_s) {
  std::string out;
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", times_s[i]);
    out += (i == 0 ? "" : i + 1 == times_s.size() ? " and " : ", ") + std::string(b);
  }
  return out + " s";
}

std::string Percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100 * fraction);
  return b;
}

}  // namespace

void PlausibilityOptions::Check() const {
  gaitkit::Check(outlier_mad > 0 && min_outlier_fraction >= 0 && flag_fraction > 0,
                 "stride plausibility: expected outlier_mad > 0, fractions >= 0");
  gaitkit::Check(hidden_stance_fraction > 0,
                 "stride plausibility: expected hidden_stance_fraction > 0");
}

void CheckStridesAgainstBody(const std::vector<std::string>& legs,
                             const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector2d>& hip_m,
                             const std::vector<bool>& hip_observed, double forward,
                             const PlausibilityOptions& options, std::vector<Stride>* strides,
                             std::vector<Stride>* kept_out, std::vector<std::string>* warnings) {
  options.Check();
  const int n = static_cast<int>(std::min(time_s.size(), hip_m.size()));
  if (strides->empty() || n < 3) return;
  // The hip's own pace over the clip, to tell overground (it keeps pace with the strides)
  // from a belt (it stands still while the strides are the belt's).
  const double hip_velocity = forward * PlacedHipPace(time_s, hip_m, hip_observed);
  if (std::isnan(hip_velocity)) return;  // no hip placed twice: nothing to judge the body by
  auto seen = [&](int k) { return hip_observed.empty() || hip_observed[k]; };
  std::vector<double> heights, velocities;
  for (int k = 0; k < n; ++k) {
    if (seen(k)) heights.push_back(hip_m[k].y());
  }
  for (const Stride& s : *strides) {
    if (!std::isnan(s.velocity_m_s)) velocities.push_back(s.velocity_m_s);
  }
  const double median_height = Median(heights);
  const double median_velocity = velocities.empty() ? kNaN : Median(velocities);
  const bool overground = median_velocity > 0 && hip_velocity > 0.5 * median_velocity;
  std::vector<Stride> kept;
  for (Stride& s : *strides) {
    int first = 0, last = n - 1;
    while (first < n - 1 && time_s[first] < s.touchdown_s) ++first;
    while (last > first && time_s[last] > s.next_touchdown_s) --last;
    std::string why;
    double lowest = 1e300;
    for (int k = first; k <= last; ++k) {
      if (seen(k)) lowest = std::min(lowest, hip_m[k].y());
    }
    if (median_height > 0 && lowest < options.fall_height_fraction * median_height) {
      char b[160];
      std::snprintf(b, sizeof b, "across a fall: the hip dropped to %.0f mm, %s of its median %.0f mm",
                    lowest * kMToMm, Percent(lowest / median_height).c_str(),
                    median_height * kMToMm);
      why = b;
    } else if (overground && last > first) {
      // The slowest forward pace over any quarter of the stride (at least 2 frames).
      const double window_s = std::max(0.25 * s.duration_s, 2 * (time_s[1] - time_s[0]));
      double slowest = 1e300;
      for (int a = first, b = first; a <= last; ++a) {
        while (b < last && time_s[b] - time_s[a] < window_s) ++b;
        if (time_s[b] - time_s[a] < 0.5 * window_s) break;
        if (!seen(a) || !seen(b)) continue;
        slowest = std::min(slowest, forward * (hip_m[b].x() - hip_m[a].x()) / (time_s[b] - time_s[a]));
      }
      if (slowest < options.stop_speed_fraction * median_velocity) {
        char b[200];
        std::snprintf(b, sizeof b,
                      "across a stop: the hip moved forward at %.0f mm/s over a quarter of it, "
                      "%s of the walk's %.0f mm/s",
                      slowest * kMToMm, Percent(slowest / median_velocity).c_str(),
                      median_velocity * kMToMm);
        why = b;
      }
    }
    if (why.empty()) {
      kept.push_back(s);
      continue;
    }
    s.status = "refused: " + why;
    warnings->push_back(Describe(legs, s) + " kept out of the means: " + why);
    kept_out->push_back(s);
  }
  *strides = std::move(kept);
}

double PlacedHipPace(const std::vector<double>& time_s, const std::vector<Eigen::Vector2d>& hip_m,
                     const std::vector<bool>& hip_observed) {
  const int n = static_cast<int>(std::min(time_s.size(), hip_m.size()));
  auto seen = [&](int k) { return hip_observed.empty() || hip_observed[k]; };
  int a = 0, b = n - 1;
  while (a < n && !seen(a)) ++a;
  while (b > a && !seen(b)) --b;
  if (b <= a) return kNaN;
  return (hip_m[b].x() - hip_m[a].x()) / (time_s[b] - time_s[a]);
}

void VelocityNotMeasuredWarnings(const std::vector<std::string>& legs,
                                 const std::vector<Stride>& strides,
                                 std::vector<std::string>* warnings) {
  std::string named;
  int measured = 0;
  for (const Stride& s : strides) {
    if (!std::isnan(s.velocity_m_s)) {
      ++measured;
      continue;
    }
    named += (named.empty() ? "" : ", ") + Describe(legs, s);
  }
  if (named.empty()) return;
  warnings->push_back(
      "velocity not measured for " + named +
      ": the hip was not placed by markers at its touchdown or next touchdown (the fit bridged "
      "it, e.g. before the bird came into view), and a bridged hip can be tens of mm off; the "
      "mean velocity is over the other " + std::to_string(measured) + " stride(s)" +
      (measured == 0 ? " (none: the clip's hip displacement between its first and last placed "
                       "frames stands in)"
                     : ""));
}

void CheckStrides(const std::vector<std::string>& legs, double min_phase_s,
                  double frame_s,
                  const PlausibilityOptions& options, std::vector<Stride>* strides,
                  std::vector<Stride>* kept_out, std::vector<std::string>* warnings) {
  options.Check();
  // Impossible strides first: they must not pull the centre.
  std::vector<Stride> possible;
  for (Stride& s : *strides) {
    std::string why;
    if (s.stance_s < min_phase_s - 1e-9)
      why = "stance " + std::to_string(s.stance_s).substr(0, 5) + " s shorter than the minimum "
            "phase " + std::to_string(min_phase_s).substr(0, 5) + " s";
    else if (s.swing_s < min_phase_s - 1e-9)
      why = "swing " + std::to_string(s.swing_s).substr(0, 5) + " s shorter than the minimum "
            "phase " + std::to_string(min_phase_s).substr(0, 5) + " s";
    else if (!(s.length_m > 0))
      why = "length not positive (the foot did not move forward)";
    else if (s.other_touchdowns_s.size() >= 2)
      why = "the other foot touched down " + std::to_string(s.other_touchdowns_s.size()) +
            " times in it (at " + Seconds(s.other_touchdowns_s) +
            "): the feet alternate, so a touchdown of this foot was missed and the stride is two"
            " or more";
    if (why.empty()) {
      possible.push_back(s);
      continue;
    }
    s.status = "refused: " + why;
    warnings->push_back(Describe(legs, s) + " kept out of the means: " + why);
    kept_out->push_back(s);
  }
  // A footfall that may be hidden: kept (a robot's blurred tags hide every swing), but said.
  for (const Stride& s : possible) {
    if (s.longest_unseen_swing_s >= options.hidden_stance_fraction * s.stance_s - 1e-9)
      warnings->push_back(
          Describe(legs, s) + ": the foot was unseen for " +
          std::to_string(s.longest_unseen_swing_s).substr(0, 5) + " s of its swing, at least " +
          std::to_string(options.hidden_stance_fraction).substr(0, 4) + " x its stance (" +
          std::to_string(s.stance_s).substr(0, 5) +
          " s): a footfall may be hidden there (the stride would be two); kept in the means, a "
          "stride to check");
  }
  std::vector<double> length, duration;
  for (const Stride& s : possible) length.push_back(s.length_m), duration.push_back(s.duration_s);
  std::vector<Stride> kept;
  // Each kept stride more than `flag_fraction` off is named in its own warning, so a reader
  // (and the stress suite's "no stride over 5 % off without a warning") can tell which.
  auto flag = [&](const Stride& s, double off, const char* from) {
    warnings->push_back(Describe(legs, s) + " differs from " + from + " by " + Percent(off) +
                        " in length or duration (over " + Percent(options.flag_fraction) +
                        "): kept in the means; a variable walk, or a stride to check");
  };
  if (possible.size() >= 3) {
    const double l0 = Median(length), d0 = Median(duration);
    const double ls = RobustSigma(length),
                 ds = std::max(RobustSigma(duration), frame_s / std::sqrt(6.0));
    for (Stride& s : possible) {
      const double el = std::abs(s.length_m - l0), ed = std::abs(s.duration_s - d0);
      const bool out_l = el > options.outlier_mad * ls && el > options.min_outlier_fraction * l0;
      const bool out_d = ed > options.outlier_mad * ds && ed > options.min_outlier_fraction * d0;
      if (out_l || out_d) {
        const std::string why =
            std::string(out_l ? "length " + Percent(el / l0) : "") +
            (out_l && out_d ? " and " : "") + (out_d ? "duration " + Percent(ed / d0) : "") +
            " from the trial's median, beyond " + std::to_string(options.outlier_mad).substr(0, 3) +
            " robust SDs";
        s.status = "outlier: " + why;
        warnings->push_back(Describe(legs, s) + " kept out of the means: " + why);
        kept_out->push_back(s);
        continue;
      }
      const double off = std::max(el / l0, ed / d0);
      if (off > options.flag_fraction) flag(s, off, "the trial's median");
      kept.push_back(s);
    }
  } else {
    kept = possible;
    if (possible.size() == 2) {
      const double off = std::max(std::abs(length[0] - length[1]) / (0.5 * (length[0] + length[1])),
                                  std::abs(duration[0] - duration[1]) /
                                      (0.5 * (duration[0] + duration[1])));
      if (off > options.flag_fraction) {
        flag(possible[0], off, "the trial's other stride");
        flag(possible[1], off, "the trial's other stride");
      }
    }
  }
  *strides = std::move(kept);
}

void CheckSteps(const std::vector<std::string>& legs, std::vector<Step>* steps,
                std::vector<std::string>* warnings) {
  std::vector<Step> kept;
  for (const Step& s : *steps) {
    if (s.length_m > 0) {
      kept.push_back(s);
      continue;
    }
    char b[240];
    std::snprintf(b, sizeof b,
                  "step from leg '%s' to leg '%s' at %.3f s refused: its length %.1f mm is not "
                  "positive (the feet did not pass each other)",
                  legs[s.from_leg].c_str(), legs[s.to_leg].c_str(), s.touchdown_s,
                  s.length_m * kMToMm);
    warnings->push_back(b);
  }
  *steps = std::move(kept);
}

}  // namespace gaitkit
