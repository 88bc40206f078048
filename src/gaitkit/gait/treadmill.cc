#include "gaitkit/gait/treadmill.h"

#include <map>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/gait/stride_plausibility.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace {

std::string Mm(double v_m_s) { return FormatFixed(v_m_s * 1000, 1); }

// Central-difference velocity per frame; NaN where a neighbour was not seen (or at the ends).
std::vector<Eigen::Vector2d> FrameVelocities(const std::vector<double>& time_s,
                                             const std::vector<Eigen::Vector2d>& p,
                                             const std::vector<bool>& observed) {
  const int n = static_cast<int>(p.size());
  const Eigen::Vector2d nan(kNaN, kNaN);
  std::vector<Eigen::Vector2d> v(n, nan);
  auto seen = [&](int k) { return observed.empty() || observed[k]; };
  for (int k = 1; k + 1 < n; ++k) {
    if (seen(k - 1) && seen(k) && seen(k + 1))
      v[k] = (p[k + 1] - p[k - 1]) / (time_s[k + 1] - time_s[k - 1]);
  }
  return v;
}

}  // namespace

void TreadmillOptions::Check() const {
  if (mode == TreadmillMode::kGiven) {
    gaitkit::Check(std::isfinite(given_belt_speed_m_s) && given_belt_speed_m_s > 0,
                   "treadmill: a given belt speed must be a number > 0");
  }
  gaitkit::Check(match_speed_m_s > 0 && min_belt_speed_m_s >= 0 &&
                     max_search_speed_m_s > min_belt_speed_m_s && min_stance_s >= 0 &&
                     window_s > 0 && variation_window_s > 0 && max_variation > 0,
                 "treadmill: options out of range");
}

CommonVelocity FindCommonVelocity(const std::vector<double>& time_s,
                                  const std::vector<std::vector<double>>& x_m,
                                  double match_speed_m_s, double max_speed_m_s) {
  std::vector<double> v;
  for (const std::vector<double>& x : x_m) {
    for (std::size_t k = 1; k + 1 < x.size() && k + 1 < time_s.size(); ++k) {
      const double d = (x[k + 1] - x[k - 1]) / (time_s[k + 1] - time_s[k - 1]);
      if (std::isfinite(d)) v.push_back(d);
    }
  }
  CommonVelocity out;
  out.samples = static_cast<int>(v.size());
  if (v.empty()) return out;
  std::sort(v.begin(), v.end());
  auto votes = [&](double u) {
    return static_cast<int>(std::upper_bound(v.begin(), v.end(), u + match_speed_m_s) -
                            std::lower_bound(v.begin(), v.end(), u - match_speed_m_s));
  };
  // Candidates a quarter of the match width apart: the winner is within an eighth of it.
  const double step = match_speed_m_s / 4;
  double best_u = 0;
  int best = -1;
  for (double u = -max_speed_m_s; u <= max_speed_m_s + 1e-12; u += step) {
    const int c = votes(u);
    // Ties go to the slower candidate: overground, rest wins over a coincidence.
    if (c > best || (c == best && std::abs(u) < std::abs(best_u))) best = c, best_u = u;
  }
  // The winner: the median velocity of the samples that voted for it.
  const auto lo = std::lower_bound(v.begin(), v.end(), best_u - match_speed_m_s);
  const auto hi = std::upper_bound(v.begin(), v.end(), best_u + match_speed_m_s);
  out.velocity_m_s = Median(std::vector<double>(lo, hi));
  out.votes = best;
  out.votes_at_rest = votes(0.0);
  return out;
}

TreadmillEstimate EstimateTreadmill(const GaitInput& in, const TreadmillOptions& options) {
  options.Check();
  const int n = static_cast<int>(in.time_s.size());
  Check(n >= 5, "treadmill: " + std::to_string(n) + " frames; at least 5 are needed");
  for (const LegTrack& leg : in.legs) {
    Check(static_cast<int>(leg.foot_m.size()) == n && static_cast<int>(leg.hip_m.size()) == n &&
              (leg.observed.empty() || static_cast<int>(leg.observed.size()) == n),
          "treadmill: leg '" + leg.name + "' needs a foot and hip position for each frame");
    Check(leg.hip_observed.empty() || static_cast<int>(leg.hip_observed.size()) == n,
          "treadmill: leg '" + leg.name + "' needs its hip_observed mask for each frame");
  }
  const double dt = (in.time_s.back() - in.time_s.front()) / (n - 1);
  TreadmillEstimate est;
  est.mode = options.mode == TreadmillMode::kAuto   ? "auto"
             : options.mode == TreadmillMode::kNone ? "none"
                                                    : "given";
  est.speed_m_s.assign(n, 0.0);
  est.displacement_m.assign(n, 0.0);
  // The hip's pace from the frames its markers placed: a bridged hip is the fit's prior (an
  // unseen stretch at the clip's start drawn from the first placed pose, stress scene 2 of
  // seed 7), whose drift would read as the body moving, or not.
  double hip_speed = 0;
  int hips = 0;
  for (const LegTrack& leg : in.legs) {
    const double pace = PlacedHipPace(in.time_s, leg.hip_m, leg.hip_observed);
    if (std::isfinite(pace)) hip_speed += pace, ++hips;
  }
  est.hip_speed_m_s = hips == 0 ? kNaN : hip_speed / hips;
  if (options.mode == TreadmillMode::kNone) {
    est.decision = "treadmill: none (stated): the paths are taken as overground";
    return est;
  }

  std::vector<std::vector<double>> x(in.legs.size());
  std::vector<std::vector<Eigen::Vector2d>> vel;
  for (std::size_t l = 0; l < in.legs.size(); ++l) {
    const LegTrack& leg = in.legs[l];
    for (int k = 0; k < n; ++k)
      x[l].push_back(leg.observed.empty() || leg.observed[k] ? leg.foot_m[k].x() : kNaN);
    vel.push_back(FrameVelocities(in.time_s, leg.foot_m, leg.observed));
  }
  const CommonVelocity common =
      FindCommonVelocity(in.time_s, x, options.match_speed_m_s, options.max_search_speed_m_s);
  const bool backward = common.velocity_m_s < -options.min_belt_speed_m_s;
  const bool hip_in_view =
      std::abs(est.hip_speed_m_s) < 0.5 * std::abs(common.velocity_m_s);
  if (options.mode == TreadmillMode::kAuto) {
    char why[400];
    if (!backward || !hip_in_view) {
      std::snprintf(why, sizeof why,
                    "no treadmill: the feet's most common velocity is %s mm/s (%d of %d "
                    "foot-frames within %.0f mm/s of it, %d of them at rest) and %s",
                    Mm(common.velocity_m_s).c_str(), common.votes, common.samples,
                    options.match_speed_m_s * 1000, common.votes_at_rest,
                    std::isnan(est.hip_speed_m_s)
                        ? "no hip was placed by its markers in two frames (its pace, which "
                          "tells a belt from walking, is not measured)"
                        : ("the hip moves at " + Mm(est.hip_speed_m_s) + " mm/s").c_str());
      est.decision = why;
      return est;
    }
    std::snprintf(why, sizeof why,
                  "treadmill detected: %d of %d foot-frames move backward together at %s mm/s "
                  "(%d at rest) while the hip stays in view (%s mm/s)",
                  common.votes, common.samples, Mm(-common.velocity_m_s).c_str(),
                  common.votes_at_rest, Mm(est.hip_speed_m_s).c_str());
    est.decision = why;
  } else {
    est.decision = "treadmill: belt speed stated as " + Mm(options.given_belt_speed_m_s) +
                   " mm/s";
  }
  const double u_x =
      options.mode == TreadmillMode::kGiven ? -options.given_belt_speed_m_s : common.velocity_m_s;

  // The stance velocity vector (it follows an inclined belt), then the stance frames.
  std::vector<Eigen::Vector2d> near;
  for (const auto& v : vel)
    for (const Eigen::Vector2d& s : v)
      if (s.allFinite() && std::abs(s.x() - u_x) < options.match_speed_m_s) near.push_back(s);
  std::vector<double> nx, ny;
  for (const Eigen::Vector2d& s : near) nx.push_back(s.x()), ny.push_back(s.y());
  Eigen::Vector2d u(u_x, 0);
  if (nx.size() >= 3) u = Eigen::Vector2d(Median(nx), Median(ny));
  if (u.norm() > 0) est.direction = u.normalized();

  const int min_run = std::max(3, static_cast<int>(std::ceil(options.min_stance_s / dt)));
  std::vector<std::vector<double>> samples_at(n);
  std::vector<double> all;
  for (const auto& v : vel) {
    int k = 0;
    while (k < n) {
      if (!(v[k].allFinite() && (v[k] - u).norm() < options.match_speed_m_s)) {
        ++k;
        continue;
      }
      int e = k;
      while (e < n && v[e].allFinite() && (v[e] - u).norm() < options.match_speed_m_s) ++e;
      if (e - k >= min_run) {
        // A fifth of the run (at least a frame) trimmed at each end: a foot starting its
        // swing leaves the belt slowly (minimum jerk) and would bias the speed low.
        const int trim = std::max(1, (e - k) / 5);
        for (int j = k + trim; j < e - trim; ++j) {
          const double s = v[j].dot(est.direction);
          samples_at[j].push_back(s);
          all.push_back(s);
        }
      }
      k = e;
    }
  }
  est.stance_samples = static_cast<int>(all.size());
  if (all.size() >= 3) {
    est.measured_speed_m_s = Median(all);
    est.measured_speed_sd_m_s = RobustSigma(all);
    est.measured_speed_se_m_s = 1.2533 * est.measured_speed_sd_m_s / std::sqrt(all.size());
    // The variation over consecutive windows.
    const int w = std::max(1, static_cast<int>(std::lround(options.variation_window_s / dt)));
    for (int k0 = 0; k0 < n; k0 += w) {
      std::vector<double> s;
      for (int k = k0; k < std::min(n, k0 + w); ++k)
        s.insert(s.end(), samples_at[k].begin(), samples_at[k].end());
      if (s.size() < 10) continue;
      const double m = Median(s);
      if (!std::isfinite(est.window_min_m_s) || m < est.window_min_m_s) est.window_min_m_s = m;
      if (!std::isfinite(est.window_max_m_s) || m > est.window_max_m_s) est.window_max_m_s = m;
    }
    if (std::isfinite(est.window_min_m_s))
      est.variation = (est.window_max_m_s - est.window_min_m_s) / est.measured_speed_m_s;
  }

  if (options.mode == TreadmillMode::kGiven) {
    est.belt_speed_m_s = options.given_belt_speed_m_s;
    est.speed_m_s.assign(n, est.belt_speed_m_s);
    if (std::isfinite(est.measured_speed_m_s) &&
        std::abs(est.measured_speed_m_s - est.belt_speed_m_s) >
            options.max_variation * est.belt_speed_m_s) {
      est.warnings.push_back("treadmill: the stance feet move at " +
                             Mm(est.measured_speed_m_s) + " mm/s, not the stated " +
                             Mm(est.belt_speed_m_s) + " mm/s belt speed");
    }
  } else {
    if (all.size() < 3) {  // cannot happen after a detection, which needs votes; kept safe
      est.decision += "; too few stance frames to measure the belt: not transformed";
      return est;
    }
    est.belt_speed_m_s = est.measured_speed_m_s;
    // The running median of the stance samples; frames with none take the nearest value.
    const int half = std::max(1, static_cast<int>(std::lround(options.window_s / dt / 2)));
    std::vector<double> running(n, kNaN);
    for (int k = 0; k < n; ++k) {
      std::vector<double> s;
      for (int j = std::max(0, k - half); j <= std::min(n - 1, k + half); ++j)
        s.insert(s.end(), samples_at[j].begin(), samples_at[j].end());
      if (!s.empty()) running[k] = Median(s);
    }
    double last = kNaN;
    for (int k = 0; k < n; ++k) {
      if (std::isfinite(running[k])) {
        last = running[k];
      } else {
        running[k] = last;
      }
    }
    last = kNaN;
    for (int k = n - 1; k >= 0; --k) {
      if (std::isfinite(running[k])) {
        last = running[k];
      } else {
        running[k] = last;
      }
    }
    est.speed_m_s = running;
  }
  for (int k = 1; k < n; ++k) {
    est.displacement_m[k] = est.displacement_m[k - 1] +
                            0.5 * (est.speed_m_s[k - 1] + est.speed_m_s[k]) *
                                (in.time_s[k] - in.time_s[k - 1]);
  }
  est.treadmill = true;
  if (std::isfinite(est.variation) && est.variation > options.max_variation) {
    char w[300];
    std::snprintf(w, sizeof w,
                  "treadmill: the belt speed varies by %.1f %% over the trial (%s to %s mm/s "
                  "over %.1f s windows): a belt slipping or a changing speed",
                  100 * est.variation, Mm(est.window_min_m_s).c_str(),
                  Mm(est.window_max_m_s).c_str(), options.variation_window_s);
    est.warnings.push_back(w);
  }
  return est;
}

GaitInput ToBeltFrame(const GaitInput& input, const TreadmillEstimate& est) {
  if (!est.treadmill) return input;
  GaitInput out = input;
  for (LegTrack& leg : out.legs) {
    for (std::size_t k = 0; k < leg.foot_m.size(); ++k) {
      // The belt moves along `direction`: the belt frame is carried with it.
      leg.foot_m[k] -= est.displacement_m[k] * est.direction;
      leg.hip_m[k] -= est.displacement_m[k] * est.direction;
    }
  }
  return out;
}

// The distal markers' common velocity along plane X (m/s) when it says treadmill: a backward
// (here: either sign) common velocity of the feet faster than 50 mm/s that beats rest, with
// the markers' net motion smaller than it. 0 otherwise.
double MarkerBeltVelocity(const DhChain& chain, const std::vector<MarkerSpec>& markers,
                          const std::vector<MarkerRow>& rows) {
  const TreadmillOptions defaults;
  int n = 0;
  for (const MarkerRow& r : rows) n = std::max(n, r.frame + 1);
  std::vector<double> time_s(n, std::nan(""));
  for (const MarkerRow& r : rows) {
    if (r.frame >= 0) time_s[r.frame] = r.time_s;
  }
  std::map<std::string, int> distal_frame;
  std::map<std::string, std::string> distal;
  for (const MarkerSpec& m : markers) {
    if (m.frame > 0 && (!distal_frame.count(m.leg) || m.frame > distal_frame[m.leg]))
      distal_frame[m.leg] = m.frame, distal[m.leg] = m.name;
  }
  std::map<std::string, std::vector<double>> x;
  double hip_first = 0, hip_last = 0;
  int hip_first_frame = n, hip_last_frame = -1;
  const int hip_frame = PlanarLegFrames::FromChain(chain).hip;
  std::map<std::string, int> frame_of;
  for (const MarkerSpec& m : markers) frame_of[m.name] = m.frame;
  for (const auto& [leg, name] : distal) x[name].assign(n, std::nan(""));
  for (const MarkerRow& r : rows) {
    if (!r.visible || r.frame < 0 || r.frame >= n) continue;
    if (x.count(r.marker)) x[r.marker][r.frame] = r.x_mm * kMmToM;
    const auto f = frame_of.find(r.marker);
    if (f != frame_of.end() && f->second <= hip_frame) {
      if (r.frame < hip_first_frame) hip_first_frame = r.frame, hip_first = r.x_mm * kMmToM;
      if (r.frame > hip_last_frame) hip_last_frame = r.frame, hip_last = r.x_mm * kMmToM;
    }
  }
  std::vector<std::vector<double>> paths;
  for (auto& [name, p] : x) paths.push_back(std::move(p));
  const CommonVelocity c = FindCommonVelocity(time_s, paths, defaults.match_speed_m_s,
                                              defaults.max_search_speed_m_s);
  if (std::abs(c.velocity_m_s) < defaults.min_belt_speed_m_s) return 0;
  if (hip_last_frame > hip_first_frame) {
    const double hip_speed =
        (hip_last - hip_first) / (time_s[hip_last_frame] - time_s[hip_first_frame]);
    if (std::abs(hip_speed) >= 0.5 * std::abs(c.velocity_m_s)) return 0;
  }
  return c.velocity_m_s;
}

}  // namespace gaitkit
