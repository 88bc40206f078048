#include "gaitkit/gait/contact_detection.h"

#include <algorithm>
#include <cmath>

#include "gaitkit/gait/phase_merge.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {

namespace {

// The exponent p in [1, 2.5] that makes h^(1/p) collinear over three equally spaced frames
// with rising heights ha < hb < hc: the second difference of h^(1/p) is positive below the
// true p (h^(1/p) convex) and negative above it, so bisection finds it.
double ShapeExponent(double ha, double hb, double hc) {
  auto curvature = [&](double p) {
    return std::pow(ha, 1 / p) - 2 * std::pow(hb, 1 / p) + std::pow(hc, 1 / p);
  };
  double lo = 1, hi = 2.5;
  if (curvature(lo) <= 0) return lo;
  if (curvature(hi) >= 0) return hi;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (curvature(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The time from the event to the nearer of three frames Δ apart (heights h1, h2, h3, the first
// nearest the event) on h = A·sin^p(π·u / T): for a given p, g = h^(1/p) ∝ sin(π·u / T), and
// g2 / g1 = sin(a + d) / sin(a) with a = π·τ / T, d = π·Δ / T gives cot a = (g2/g1 − cos d) /
// sin d. p in [1, 2.5] is the one whose τ also predicts h3 best.
double HalfSineTau(double h1, double h2, double h3, double dt, double swing_s) {
  const double pi = 3.14159265358979323846;
  const double d = pi * dt / swing_s;
  double best_tau = 0, best_err = 1e300;
  for (int i = 0; i <= 150; ++i) {
    const double p = 1 + 0.01 * i;
    const double r2 = std::pow(h2 / h1, 1 / p), r3 = std::pow(h3 / h1, 1 / p);
    const double a = std::atan2(std::sin(d), r2 - std::cos(d));
    if (!(a > 0) || a + 2 * d >= pi) continue;
    const double err = std::abs(std::log(std::sin(a + 2 * d) / std::sin(a)) - std::log(r3));
    if (err < best_err) best_err = err, best_tau = a * swing_s / pi;
  }
  return best_tau;
}

// ...then refined where the height leaves (or rejoins) the stance's own level. The stance
// level is the median height over the stance, its noise the MAD; a frame is clear of the level
// above max(4 × that noise, refine_min_height_m). Near the event the height grows as a power
// of the time τ since it, h = a·τ^p, with p = 2 for a foot that leaves with continuous
// velocity (gaitkit's sin² swing), 1.5 for a sin^1.5 clearance, 1 for a linear descent that
// lands with a vertical speed. So h^(1/p) is linear in time, and with the first two clear
// frames (heights h1 < h2, Δ apart) τ = Δ / ((h2/h1)^(1/p) − 1) before (after) the nearest.
// p is read off the data (the p that makes h^(1/p) collinear over three frames, in [1, 2.5])
// from the three frames nearest the event when the frame on the level is measurably (3 × its
// noise) in the air, else from the first three clear frames when they rise within the lower
// half of the swing; otherwise (a low frame rate, where the third frame is near the apex) the
// event is the middle of the times p = 1 and p = 2 give.
// Either way the frames on the level bound the event: the model may not lift any of them above
// the gate (the first one may still be in the air, below it). One rule for every
// way a foot meets the ground, tested on five profiles at 30-240 fps (swing_profile_test.cc).
double RefineEvent(const std::vector<double>& time_s, const std::vector<Eigen::Vector2d>& foot_m,
                   const std::vector<bool>& contact, int k, const ContactOptions& options,
                   double coarse_t) {
  const int n = static_cast<int>(time_s.size());
  const bool touchdown = contact[k];
  // The stance run next to the change, and the direction from it into the swing.
  int a = touchdown ? k : k - 1, b = a;
  while (a > 0 && contact[a - 1]) --a;
  while (b + 1 < n && contact[b + 1]) ++b;
  if (b - a + 1 < 3) return coarse_t;
  std::vector<double> y;
  for (int j = a; j <= b; ++j) y.push_back(foot_m[j].y());
  const double level = UpperMedian(y);
  for (double& v : y) v = std::abs(v - level);
  const double gate = std::max(4 * 1.4826 * UpperMedian(y), options.refine_min_height_m);
  const int step = touchdown ? -1 : 1;
  // Walk from mid-stance out to the first frame clear of the level.
  int j1 = (a + b) / 2;
  while (j1 >= 0 && j1 < n && foot_m[j1].y() - level <= gate) j1 += step;
  const int j2 = j1 + step, j3 = j2 + step, j0 = j1 - step;
  if (j2 < 0 || j2 >= n || j0 < 0 || j0 >= n) return coarse_t;
  const double h1 = foot_m[j1].y() - level, h2 = foot_m[j2].y() - level;
  if (!(h2 > h1)) return coarse_t;
  const double dt = std::abs(time_s[j2] - time_s[j1]);
  // The swing's duration: its frames off the stance (the run of non-contact frames), ± a frame.
  int swing_frames = 0;
  for (int j = touchdown ? k - 1 : k; j >= 0 && j < n && !contact[j]; j += step) ++swing_frames;
  const double swing_s = (swing_frames + 1) * dt;
  const double noise = 1.4826 * Median(y);
  const double h0 = foot_m[j0].y() - level;
  const double h3 = j3 >= 0 && j3 < n ? foot_m[j3].y() - level : -1;
  // The swing's apex next to the event: walk out while the height rises.
  double apex = h2;
  for (int j = j2 + step; j >= 0 && j < n && foot_m[j].y() - level > apex; j += step)
    apex = foot_m[j].y() - level;
  // τ before the nearer of two frames Δ apart with heights ha < hb, for exponent p.
  auto tau = [&](double ha, double hb, double p) { return dt / (std::pow(hb / ha, 1 / p) - 1); };
  // The frames between the nearest clear one and the event are on the level (at most `gate`
  // above it): the model may not lift the frame one Δ nearer the stance above the gate, which
  // bounds τ by Δ / (1 − (gate/h1)^(1/p)); and never beyond 3 frames.
  auto bounded = [&](double p) {
    const double bound = dt / (1 - std::pow(gate / h1, 1 / p));
    return std::min({tau(h1, h2, p), bound, 3 * dt});
  };
  double t_from_j1 = 0;
  if (h0 > std::max(3 * noise, 1e-5) && h0 < h1) {
    // The frame on the level is measurably in the air: the three frames nearest the event.
    t_from_j1 = dt + std::min(tau(h0, h1, ShapeExponent(h0, h1, h2)), dt);
  } else if (h3 > h2 && h3 <= 0.5 * apex) {
    // Three clear frames in the lower half of the swing, where the power law holds.
    const double p = ShapeExponent(h1, h2, h3);
    t_from_j1 = std::min(tau(h1, h2, p), dt / (1 - std::pow(gate / h1, 1 / p)));
    t_from_j1 = std::min(t_from_j1, 3 * dt);
  } else if (h3 > 0 && swing_frames > 2 && swing_frames <= 6) {
    // A low frame rate (a swing of 6 frames or fewer): the clear frames reach the apex, where
    // no power law holds. The whole swing then: h = A·sin^p(π·u / T) with u the time from the
    // event and T the swing's duration, p read off the three frames. (At higher rates the
    // half-sine's sensitivity to T, known only to a frame, costs more than it gains.)
    t_from_j1 = std::min(HalfSineTau(h1, h2, h3, dt, swing_s), dt / (1 - std::pow(gate / h1, 0.5)));
  } else {
    // A foot that leaves with continuous velocity: h ∝ τ² (√h linear in time).
    t_from_j1 = bounded(2);
  }
  return time_s[j1] - step * t_from_j1;
}

}  // namespace

void ContactOptions::Check() const {
  gaitkit::Check(height_on_m > 0 && height_off_m >= height_on_m && speed_on_m_s > 0 &&
                     speed_off_m_s >= speed_on_m_s && min_phase_s >= 0 && floor_percentile > 0 &&
                     floor_percentile < 0.5 && refine_min_height_m >= 0 &&
                     same_footprint_m >= 0 && speed_fraction_of_walk >= 0 &&
                     height_fraction_of_excursion >= 0,
                 "contact options: expected 0 < on <= off thresholds, a minimum phase >= 0 and a "
                 "floor percentile in (0, 0.5)");
}

ContactEvents DetectContacts(const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector2d>& foot_m,
                             const ContactOptions& options) {
  options.Check();
  const int n = static_cast<int>(time_s.size());
  Check(n >= 5 && static_cast<int>(foot_m.size()) == n,
        "contacts: need at least 5 frames with a foot position each");
  for (const Eigen::Vector2d& p : foot_m) Check(p.allFinite(), "contacts: a foot position is NaN");
  const double dt = (time_s.back() - time_s.front()) / (n - 1);
  ContactEvents out;
  std::vector<double> heights;
  for (const Eigen::Vector2d& p : foot_m) heights.push_back(p.y());
  std::nth_element(heights.begin(),
                   heights.begin() + static_cast<int>(options.floor_percentile * n), heights.end());
  out.floor_y_m = heights[static_cast<int>(options.floor_percentile * n)];

  auto speed = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    return (foot_m[b] - foot_m[a]).norm() / ((b - a) * dt);
  };
  out.contact.assign(n, false);
  // The trial's own scales: its walking speed and the foot's height excursion.
  const double walk_m_s = std::abs(foot_m.back().x() - foot_m.front().x()) /
                          std::max(time_s.back() - time_s.front(), 1e-9);
  std::vector<double> lifted;
  for (const Eigen::Vector2d& p : foot_m) lifted.push_back(p.y() - out.floor_y_m);
  std::nth_element(lifted.begin(), lifted.begin() + static_cast<int>(0.95 * (n - 1)),
                   lifted.end());
  const double excursion_m = std::max(0.0, lifted[static_cast<int>(0.95 * (n - 1))]);
  const double fs = options.speed_fraction_of_walk * walk_m_s;
  const double fh = options.height_fraction_of_excursion * excursion_m;
  out.speed_on_m_s = std::max(options.speed_on_m_s, fs);
  out.speed_off_m_s = std::max(options.speed_off_m_s, 2 * fs);
  out.height_on_m = std::max(options.height_on_m, fh);
  out.height_off_m = std::max(options.height_off_m, 2 * fh);
  ContactOptions used = options;
  used.speed_on_m_s = out.speed_on_m_s, used.speed_off_m_s = out.speed_off_m_s;
  used.height_on_m = out.height_on_m, used.height_off_m = out.height_off_m;

  bool down = foot_m[0].y() - out.floor_y_m < used.height_on_m && speed(0) < used.speed_on_m_s;
  for (int k = 0; k < n; ++k) {
    const double h = foot_m[k].y() - out.floor_y_m, v = speed(k);
    if (down && (h > used.height_off_m || v > used.speed_off_m_s)) down = false;
    if (!down && h < used.height_on_m && v < used.speed_on_m_s) down = true;
    out.contact[k] = down;
  }
  // Merge phases shorter than the minimum until none is left, then stances split by a
  // "swing" that put the foot back in its own footprint (phase_merge.h).
  const int min_frames = static_cast<int>(std::ceil(options.min_phase_s / dt - 1e-9));
  out.merged_short_phases = MergeShortRuns(&out.contact, min_frames);
  out.merged_same_footprint = MergeSameFootprint(&out.contact, foot_m, options.same_footprint_m);
  // Events between frames: where the speed crosses its threshold (on for a touchdown, off for
  // a lift-off), linearly interpolated between the two frames around the change...
  for (int k = 1; k < n; ++k) {
    if (out.contact[k] == out.contact[k - 1]) continue;
    const double threshold = out.contact[k] ? used.speed_on_m_s : used.speed_off_m_s;
    const double v0 = speed(k - 1), v1 = speed(k);
    double w = 0.5;
    if (std::abs(v1 - v0) > 1e-12) w = std::clamp((threshold - v0) / (v1 - v0), 0.0, 1.0);
    double t = time_s[k - 1] + w * (time_s[k] - time_s[k - 1]);
    const double coarse = t;
    if (options.refine_events) t = RefineEvent(time_s, foot_m, out.contact, k, used, t);
    (out.contact[k] ? out.touchdown_s : out.liftoff_s).push_back(t);
    (out.contact[k] ? out.touchdown_refined : out.liftoff_refined).push_back(t != coarse);
  }
  return out;
}

}  // namespace gaitkit
