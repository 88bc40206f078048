#include "gaitkit/gait/contact_detection.h"

#include <algorithm>
#include <cmath>

#include "gaitkit/gait/event_shape_fit.h"
#include "gaitkit/gait/phase_merge.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {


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
  std::vector<ContactChange> changes;
  for (int k = 1; k < n; ++k) {
    if (out.contact[k] == out.contact[k - 1]) continue;
    const double threshold = out.contact[k] ? used.speed_on_m_s : used.speed_off_m_s;
    const double v0 = speed(k - 1), v1 = speed(k);
    double w = 0.5;
    if (std::abs(v1 - v0) > 1e-12) w = std::clamp((threshold - v0) / (v1 - v0), 0.0, 1.0);
    changes.push_back({k, static_cast<bool>(out.contact[k]),
                       time_s[k - 1] + w * (time_s[k] - time_s[k - 1])});
  }
  // ...then timed from the shape of the height near the ground, learned from the trial's own
  // events (event_shape_fit.h), where the foot stands on a flat footprint.
  EventShapeResult shaped;
  if (options.refine_events) {
    std::vector<double> y;
    for (const Eigen::Vector2d& p : foot_m) y.push_back(p.y());
    shaped = FitEventShapes(time_s, y, out.contact, changes, excursion_m, EventShapeOptions{});
  }
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const bool refined = options.refine_events && shaped.refined[i];
    const double t = refined ? shaped.time_s[i] : changes[i].coarse_s;
    (changes[i].touchdown ? out.touchdown_s : out.liftoff_s).push_back(t);
    (changes[i].touchdown ? out.touchdown_refined : out.liftoff_refined).push_back(refined);
  }
  return out;
}

}  // namespace gaitkit
