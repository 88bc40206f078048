#include "gaitkit/gait/contact_detection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gaitkit/gait/event_shape_fit.h"
#include "gaitkit/gait/phase_merge.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {

namespace {

// ...then refined where the height leaves (or rejoins) the stance's own level. (The power-law
// and half-sine rule tried for issue 12 moved the real ostrich's events by 90-130 ms against
// its force plates, so this rule stays until one passes both.) A foot whose
// velocity is continuous leaves the floor with h ≈ ½·a·τ², so √h grows linearly with the time
// τ since the event: the line through √h at the two frames nearest the event that stand
// clear of the stance level (below), extended back to zero, gives the event; where it cannot,
// the two frames that bracket the event (below). The stance level is the median height over
// the stance, its noise the MAD; a result outside the frames around the change keeps the
// threshold's time.
struct RefinedEvent {
  double t = 0;
  EventTiming timing = EventTiming::kSpeedThreshold;
};

RefinedEvent RefineEvent(const std::vector<double>& time_s,
                         const std::vector<Eigen::Vector2d>& foot_m,
                         const std::vector<bool>& contact, const std::vector<bool>& observed, int k,
                         const ContactOptions& options, double coarse_t) {
  const RefinedEvent coarse{coarse_t, EventTiming::kSpeedThreshold};
  const int n = static_cast<int>(time_s.size());
  auto seen = [&](int j) { return observed.empty() || observed[j]; };
  const bool touchdown = contact[k];
  // The stance run next to the change, and the direction from it into the swing.
  int a = touchdown ? k : k - 1, b = a;
  while (a > 0 && contact[a - 1]) --a;
  while (b + 1 < n && contact[b + 1]) ++b;
  if (b - a + 1 < 3) return coarse;
  std::vector<double> y;
  for (int j = a; j <= b; ++j)
    if (seen(j)) y.push_back(foot_m[j].y());
  if (y.size() < 3) return coarse;
  const double level = UpperMedian(y);
  for (double& v : y) v = std::abs(v - level);
  const double noise = 1.4826 * UpperMedian(y);
  const double gate = std::max(4 * noise, options.refine_min_height_m);
  const int step = touchdown ? -1 : 1;
  // Walk from mid-stance out to the first frame clear of the level.
  int j1 = (a + b) / 2;
  while (j1 >= 0 && j1 < n && foot_m[j1].y() - level <= gate) j1 += step;
  const int j2 = j1 + step, j0 = j1 - step;
  if (j0 < 0 || j0 >= n || !seen(j0) || j1 < 0 || j1 >= n || !seen(j1)) return coarse;
  // A stance glitch (a lone frame clear of the level: seed-33 stress_01, a doubtful point 0.5
  // mm up in mid-stance) stops the walk far from the change; it says nothing of the event.
  const double frame_s = std::abs(time_s[j1] - time_s[j0]);
  const double change_s = 0.5 * (time_s[k - 1] + time_s[k]);
  if (std::abs(0.5 * (time_s[j0] + time_s[j1]) - change_s) > 2.01 * frame_s) return coarse;
  // The line starts at the frame nearest the event that shows it: j0, the last frame under
  // the gate, when the foot there still stood clearly above the stance level (3 noise SDs),
  // else j1. At 30 fps the frame after j1 lies half a swing out, where √h bends toward the
  // apex, and a line through j1 and j2 put a sin² touchdown 38 ms late (a 14 mm swing: j0
  // 0.08 mm up, j1 6.6 mm, j2 13.7 mm); through j0 and j1, 0.4 ms. Worst event errors of this
  // rule alone (swing_profile_test.cc): sin² at 30 fps 37.9 -> 20.2 ms, at 60 fps 3.5 -> 1.4
  // ms; sin^1.5 at 120 fps 5.2 -> 3.7 ms; linear descent at 60 fps 24.0 -> 20.4 ms.
  const double h0 = foot_m[j0].y() - level;
  if (h0 > 3 * noise && h0 > 0) {
    const double h1 = foot_m[j1].y() - level;
    if (!(h1 > h0)) return coarse;
    const double r0 = std::sqrt(h0), r1 = std::sqrt(h1);
    const double t = time_s[j0] - r0 * (time_s[j1] - time_s[j0]) / (r1 - r0);
    // j0 in the air: the event lies between it and the frame beyond it, give or take the
    // extrapolation's bias on a concave √h (half a frame).
    const int jb = std::clamp(j0 - step, 0, n - 1);
    const double lo = std::min(time_s[jb], time_s[j1]) - (touchdown ? 0 : 0.5 * frame_s);
    const double hi = std::max(time_s[jb], time_s[j1]) + (touchdown ? 0.5 * frame_s : 0);
    return t < lo || t > hi ? coarse : RefinedEvent{t, EventTiming::kHeightRefined};
  }
  // j0 on the level (issue 12, 30 fps): the event lies between j0 and j1, or, where the foot
  // still rose under the gate at j0, just beyond j0. The √h line through j1 and j2 is kept
  // where its zero falls between j0 and j1, or past j0 (before the frame beyond it) where the
  // line itself puts j0 under the gate (a sin² dove rises under the gate for its first 5 ms,
  // a third of a frame at 60 fps: the bundled samples' events). Elsewhere the line is wrong
  // about the shape: a linear descent bends √h the other way, and its line's zero fell 40 ms
  // (1.2 frames) past a j0 on the level, with j0 1.7 mm up by the line (seed-21 stress_03).
  // There, and where no line can be drawn (j2 not seen: a smeared swing at 30 fps; or not
  // above j1, the swing's apex within a frame), the event is the midpoint of j0 and j1,
  // within half a frame of the truth when j0 stood on the floor (kHeightBracket). (Clamping the
  // line's zero to the nearer frame instead put a 30 fps linear-descent touchdown 21 ms off,
  // swing_profile_test.) The speed threshold's time is no better there: its central
  // difference reaches into the swing frame, and at 30 fps it put lift-offs 17-27 ms early
  // and touchdowns as late (seed-12 stress_02). But a j1 under the contact threshold that j2
  // does not rise above is a foot still settling after a touchdown, not in the air (seed-7
  // stress_00: 0.26-0.45 mm for three frames of stance): the threshold's time stands.
  const double t_lo = std::min(time_s[j0], time_s[j1]), t_hi = std::max(time_s[j0], time_s[j1]);
  const double h1 = foot_m[j1].y() - level;
  const RefinedEvent midpoint{0.5 * (t_lo + t_hi), EventTiming::kHeightBracket};
  if (j2 < 0 || j2 >= n || !seen(j2)) return midpoint;
  const double h2 = foot_m[j2].y() - level;
  if (!(h2 > h1)) return h1 >= options.height_on_m ? midpoint : coarse;
  const double r1 = std::sqrt(h1), r2 = std::sqrt(h2);
  const double t = time_s[j1] - r1 * (time_s[j2] - time_s[j1]) / (r2 - r1);
  const RefinedEvent by_line{t, EventTiming::kHeightRefined};
  if (t >= t_lo && t <= t_hi) return by_line;
  const bool past_j0 = touchdown ? t > t_hi : t < t_lo;
  const int jb = std::clamp(j0 - step, 0, n - 1);
  const bool before_jb = touchdown ? t <= time_s[jb] : t >= time_s[jb];
  const double r0 = r1 + (r2 - r1) * (time_s[j0] - time_s[j1]) / (time_s[j2] - time_s[j1]);
  return past_j0 && before_jb && r0 > 0 && r0 * r0 <= gate ? by_line : midpoint;
}

}  // namespace

const char* EventTimingName(EventTiming timing) {
  switch (timing) {
    case EventTiming::kSpeedThreshold:
      return "speed_threshold";
    case EventTiming::kHeightBracket:
      return "height_bracket";
    case EventTiming::kHeightRefined:
      return "height_refined";
    case EventTiming::kShapeFitted:
      break;
  }
  return "shape_fitted";
}

void ContactOptions::Check() const {
  gaitkit::Check(height_on_m > 0 && height_off_m >= height_on_m && speed_on_m_s > 0 &&
                     speed_off_m_s >= speed_on_m_s && min_phase_s >= 0 && floor_percentile > 0 &&
                     floor_percentile < 0.5 && refine_min_height_m >= 0 && same_footprint_m >= 0 &&
                     speed_fraction_of_walk >= 0 && height_fraction_of_excursion >= 0,
                 "contact options: expected 0 < on <= off thresholds, a minimum phase >= 0 and a "
                 "floor percentile in (0, 0.5)");
}

namespace {

// One foot's contacts from the thresholds, its events timed by √h (or the threshold); the
// shared-shape timing (below) comes after, over all the feet.
struct FootContacts {
  ContactEvents events;
  std::vector<ContactChange> changes;
  std::vector<EventTiming> timing;  // per change: how its fallback time was found
  double excursion_m = 0;
};

FootContacts ThresholdContacts(const std::vector<double>& time_s,
                               const std::vector<Eigen::Vector2d>& foot_m,
                               const ContactOptions& options, const std::vector<bool>& observed) {
  const int n = static_cast<int>(time_s.size());
  Check(n >= 5 && static_cast<int>(foot_m.size()) == n,
        "contacts: need at least 5 frames with a foot position each");
  Check(observed.empty() || static_cast<int>(observed.size()) == n,
        "contacts: the observed mask has " + std::to_string(observed.size()) + " frames, not " +
            std::to_string(n));
  for (const Eigen::Vector2d& p : foot_m) Check(p.allFinite(), "contacts: a foot position is NaN");
  const double dt = (time_s.back() - time_s.front()) / (n - 1);
  FootContacts foot;
  ContactEvents& out = foot.events;
  // The trial's scales (floor level, height excursion, walking speed) from the frames where the
  // foot was seen: a fit bridging a foot that left the view can draw it far below the floor
  // (stress_09: 57 mm), which moved the floor percentile under every real stance. With fewer
  // than 5 seen frames, all frames.
  std::vector<int> scale_frames;
  for (int k = 0; k < n; ++k)
    if (observed.empty() || observed[k]) scale_frames.push_back(k);
  if (scale_frames.size() < 5) {
    scale_frames.resize(n);
    std::iota(scale_frames.begin(), scale_frames.end(), 0);
  }
  const int m = static_cast<int>(scale_frames.size());
  std::vector<double> heights;
  for (int k : scale_frames) heights.push_back(foot_m[k].y());
  std::nth_element(heights.begin(),
                   heights.begin() + static_cast<int>(options.floor_percentile * m), heights.end());
  out.floor_y_m = heights[static_cast<int>(options.floor_percentile * m)];

  auto speed = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    return (foot_m[b] - foot_m[a]).norm() / ((b - a) * dt);
  };
  out.contact.assign(n, false);
  // The trial's own scales: its walking speed and the foot's height excursion.
  const int first = scale_frames.front(), last = scale_frames.back();
  const double walk_m_s =
      std::abs(foot_m[last].x() - foot_m[first].x()) / std::max(time_s[last] - time_s[first], 1e-9);
  std::vector<double> lifted;
  for (int k : scale_frames) lifted.push_back(foot_m[k].y() - out.floor_y_m);
  std::nth_element(lifted.begin(), lifted.begin() + static_cast<int>(0.95 * (m - 1)), lifted.end());
  const double excursion_m = std::max(0.0, lifted[static_cast<int>(0.95 * (m - 1))]);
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
  std::vector<ContactChange>& changes = foot.changes;
  for (int k = 1; k < n; ++k) {
    if (out.contact[k] == out.contact[k - 1]) continue;
    const double threshold = out.contact[k] ? used.speed_on_m_s : used.speed_off_m_s;
    const double v0 = speed(k - 1), v1 = speed(k);
    double w = 0.5;
    if (std::abs(v1 - v0) > 1e-12) w = std::clamp((threshold - v0) / (v1 - v0), 0.0, 1.0);
    const double coarse = time_s[k - 1] + w * (time_s[k] - time_s[k - 1]);
    const RefinedEvent refined =
        options.refine_events ? RefineEvent(time_s, foot_m, out.contact, observed, k, used, coarse)
                              : RefinedEvent{coarse, EventTiming::kSpeedThreshold};
    changes.push_back({k, static_cast<bool>(out.contact[k]), refined.t});
    foot.timing.push_back(refined.timing);
  }
  foot.excursion_m = excursion_m;
  return foot;
}

}  // namespace

std::vector<ContactEvents> DetectContactsOfFeet(
    const std::vector<double>& time_s, const std::vector<std::vector<Eigen::Vector2d>>& feet_m,
    const ContactOptions& options, const std::vector<std::vector<bool>>& observed) {
  options.Check();
  Check(observed.empty() || observed.size() == feet_m.size(),
        "contacts: " + std::to_string(observed.size()) + " observed masks for " +
            std::to_string(feet_m.size()) + " feet");
  auto seen_mask = [&](std::size_t f) -> const std::vector<bool>& {
    static const std::vector<bool> kEverywhere;
    return observed.empty() ? kEverywhere : observed[f];
  };
  std::vector<FootContacts> feet;
  for (std::size_t f = 0; f < feet_m.size(); ++f)
    feet.push_back(ThresholdContacts(time_s, feet_m[f], options, seen_mask(f)));
  // ...then timed from the trial's own shape of the height near the ground (event_shape_fit.h),
  // shared by the feet, where that shape describes the event's frames; elsewhere the √h time
  // stands.
  std::vector<EventShapeResult> shaped(feet.size());
  if (options.refine_events && options.shape_events) {
    std::vector<FootEventSeries> series(feet.size());
    for (std::size_t f = 0; f < feet.size(); ++f) {
      for (const Eigen::Vector2d& p : feet_m[f]) series[f].height_m.push_back(p.y());
      series[f].contact = feet[f].events.contact;
      series[f].observed = seen_mask(f);
      series[f].changes = feet[f].changes;
      series[f].clearance_m = feet[f].excursion_m;
    }
    EventShapeOptions shape_options;
    shape_options.min_clear_height_m = options.refine_min_height_m;
    shaped = FitEventShapes(time_s, series, shape_options);
  }
  std::vector<ContactEvents> out;
  for (std::size_t f = 0; f < feet.size(); ++f) {
    ContactEvents& ev = feet[f].events;
    const std::vector<ContactChange>& changes = feet[f].changes;
    for (std::size_t i = 0; i < changes.size(); ++i) {
      const bool by_shape = !shaped[f].refined.empty() && shaped[f].refined[i];
      const double t = by_shape ? shaped[f].time_s[i] : changes[i].fallback_s;
      (changes[i].touchdown ? ev.touchdown_s : ev.liftoff_s).push_back(t);
      (changes[i].touchdown ? ev.touchdown_timing : ev.liftoff_timing)
          .push_back(by_shape ? EventTiming::kShapeFitted : feet[f].timing[i]);
    }
    out.push_back(std::move(ev));
  }
  return out;
}

ContactEvents DetectContacts(const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector2d>& foot_m,
                             const ContactOptions& options, const std::vector<bool>& observed) {
  return DetectContactsOfFeet(time_s, {foot_m}, options, {observed})[0];
}

}  // namespace gaitkit
