#include "gaitkit/gait/stride_analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gaitkit/gait/frame_interpolation.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// A run of frames in one contact state, bounded by events (sub-frame times) or by the clip.
struct Phase {
  bool stance = false;
  int k_begin = 0, k_end = 0;  // frames [k_begin, k_end)
  double t_begin = 0, t_end = 0;
  bool begins_with_event = false, ends_with_event = false;
  // How the event that ends the phase was timed.
  EventTiming end_timing = EventTiming::kHeightRefined;
  bool footprint_valid = false;
  Eigen::Vector2d footprint_m = Eigen::Vector2d::Zero();
};

class Clip {
 public:
  explicit Clip(const std::vector<double>& time_s)
      : time_s_(time_s),
        n_(static_cast<int>(time_s.size())),
        dt_((time_s.back() - time_s.front()) / (n_ - 1)) {}
  int n() const { return n_; }
  double dt() const { return dt_; }
  // Frames within `margin` of time t were all observed.
  bool Observed(const std::vector<bool>& observed, double t, int margin) const {
    if (observed.empty()) return true;
    // Clamped before the int casts: a time far outside the clip (markers at 1e300) would
    // overflow them and index outside `observed`.
    const double u = std::clamp((t - time_s_.front()) / dt_, -1.0 - margin, n_ + 1.0 + margin);
    if (!std::isfinite(u)) return false;
    const int a = std::max(0, static_cast<int>(std::floor(u)) - margin + 1);
    const int b = std::min(n_ - 1, static_cast<int>(std::ceil(u)) + margin - 1);
    for (int k = std::min(a, b); k <= b; ++k) {
      if (!observed[k]) return false;
    }
    return true;
  }
  // The frames a speed-threshold event at t may be off by: one, plus the unseen frames that
  // adjoin the four its speeds rest on (each speed a central difference of its neighbours),
  // where the fit's prior drew the foot. A foot that reappears already planted after a gap (a
  // robot's tags blurred through the swing at 30 fps: stress robot_03) gets its touchdown at
  // its first seen frames, 3.2 frames after the real one there, inside its 8-frame gap. A lone
  // unseen frame adds none: the fit spans one frame between seen ones closely (seed-7 scene
  // 8: a touchdown 6 ms from the truth at 49 fps across one).
  int ThresholdEventFrames(const std::vector<bool>& observed, double t) const {
    if (observed.empty()) return 1;
    const double u = std::clamp((t - time_s_.front()) / dt_, 0.0, n_ - 1.0);
    int before = 0, after = 0;
    for (int k = static_cast<int>(std::floor(u)) - 1; k >= 0 && !observed[k]; --k) ++before;
    for (int k = static_cast<int>(std::ceil(u)) + 1; k < n_ && !observed[k]; ++k) ++after;
    return 1 + (before > 1 ? before : 0) + (after > 1 ? after : 0);
  }

  // The longest run of unseen frames strictly between times t0 and t1, in seconds (a run of
  // k frames: k frame intervals, the time the foot may have done anything in).
  double LongestUnseen(const std::vector<bool>& observed, double t0, double t1) const {
    if (observed.empty()) return 0;
    int run = 0, longest = 0;
    for (int k = 0; k < n_; ++k) {
      const bool inside = time_s_[k] > t0 && time_s_[k] < t1;
      run = inside && !observed[k] ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    return longest * dt_;
  }

 private:
  const std::vector<double>& time_s_;
  int n_;
  double dt_;
};

std::vector<Phase> Phases(const std::vector<double>& time_s, const ContactEvents& c,
                          const std::vector<Eigen::Vector2d>& foot_m,
                          const std::vector<bool>& observed) {
  std::vector<Phase> phases;
  const int n = static_cast<int>(time_s.size());
  std::size_t touchdown = 0, liftoff = 0;
  for (int k = 0; k < n;) {
    Phase p;
    p.stance = c.contact[k];
    p.k_begin = k;
    p.t_begin = time_s[k];
    if (k > 0) {
      p.begins_with_event = true;
      p.t_begin = phases.back().t_end;
    }
    int end = k;
    while (end < n && c.contact[end] == p.stance) ++end;
    p.k_end = end;
    p.t_end = time_s[end - 1];
    if (end < n) {
      // The next phase starts with an event: a lift-off after a stance, a touchdown after a
      // swing (DetectContacts lists them in the order the transitions occur).
      const std::vector<double>& events = p.stance ? c.liftoff_s : c.touchdown_s;
      const std::vector<EventTiming>& timing = p.stance ? c.liftoff_timing : c.touchdown_timing;
      std::size_t& i = p.stance ? liftoff : touchdown;
      p.t_end = i < events.size() ? events[i] : 0.5 * (time_s[end - 1] + time_s[end]);
      if (i < timing.size()) p.end_timing = timing[i];
      ++i;
      p.ends_with_event = true;
    }
    if (p.stance) {
      std::vector<double> x, y;
      for (int j = p.k_begin; j < p.k_end; ++j) {
        if (observed.empty() || observed[j]) x.push_back(foot_m[j].x()), y.push_back(foot_m[j].y());
      }
      if (!x.empty()) {
        p.footprint_valid = true;
        p.footprint_m = {Median(x), Median(y)};
      }
    }
    phases.push_back(p);
    k = end;
  }
  return phases;
}

GaitSummary Summarise(const std::vector<Stride>& strides) {
  GaitSummary s;
  s.strides = static_cast<int>(strides.size());
  std::vector<double> length, duration, stance, swing, duty, ds, velocity;
  for (const Stride& r : strides) {
    length.push_back(r.length_m);
    duration.push_back(r.duration_s);
    stance.push_back(r.stance_s);
    swing.push_back(r.swing_s);
    duty.push_back(r.duty_factor);
    if (!std::isnan(r.velocity_m_s)) velocity.push_back(r.velocity_m_s);
    if (!std::isnan(r.double_support_fraction)) ds.push_back(r.double_support_fraction);
  }
  s.stride_length_m = MeanAndSd(length);
  s.stride_duration_s = MeanAndSd(duration);
  s.stance_s = MeanAndSd(stance);
  s.swing_s = MeanAndSd(swing);
  s.duty_factor = MeanAndSd(duty);
  s.double_support_fraction = MeanAndSd(ds);
  s.velocity_m_s = MeanAndSd(velocity);
  s.stride_frequency_hz.n = s.stride_duration_s.n;
  if (s.stride_duration_s.n > 0) {
    const double t = s.stride_duration_s.mean;
    s.stride_frequency_hz.mean = 1 / t;
    s.stride_frequency_hz.sd = s.stride_duration_s.sd / (t * t);  // delta method
    s.stride_frequency_hz.se = s.stride_duration_s.se / (t * t);
    s.stride_frequency_hz.ci95 = s.stride_duration_s.ci95 / (t * t);
  }
  return s;
}

std::string Mm(double m) {
  std::ostringstream o;
  o.precision(3);
  o << m * kMToMm;
  return o.str();
}

// Named steps of AnalyseGait (below), in the order it runs them.

void CheckGaitInput(const GaitInput& input) {
  const int n = static_cast<int>(input.time_s.size());
  Check(n >= 5, "gait: " + std::to_string(n) + " frames; the gait analysis needs at least 5");
  Check(!input.legs.empty(), "gait: no legs");
  for (const LegTrack& leg : input.legs) {
    Check(static_cast<int>(leg.foot_m.size()) == n && static_cast<int>(leg.hip_m.size()) == n &&
              (leg.q_rad.empty() || static_cast<int>(leg.q_rad.size()) == n) &&
              (leg.observed.empty() || static_cast<int>(leg.observed.size()) == n) &&
              (leg.hip_observed.empty() || static_cast<int>(leg.hip_observed.size()) == n),
          "gait: leg '" + leg.name +
              "' needs a foot and hip position (and angles, observed and hip-observed "
              "flags when given) for each of the " +
              std::to_string(n) + " frames");
    for (int k = 0; k < n; ++k) {
      Check(leg.foot_m[k].allFinite() && leg.hip_m[k].allFinite(),
            "gait: leg '" + leg.name + "' has a NaN position at frame " + std::to_string(k));
    }
  }
}

double ObservedFraction(const LegTrack& leg) {
  if (leg.observed.empty()) return 1;
  int seen = 0;
  for (bool b : leg.observed) seen += b;
  return static_cast<double>(seen) / leg.observed.size();
}

// The floor line from every measured foot's still runs; the hip path in the levelled frame.
void LevelFloor(const GaitInput& input, const GaitOptions& options, GaitAnalysis* out) {
  const int n = static_cast<int>(input.time_s.size());
  if (options.level_floor) {
    std::vector<Eigen::Vector2d> footprints;
    for (const LegTrack& leg : input.legs) {
      if (ObservedFraction(leg) < options.min_observed_fraction) continue;
      for (const Eigen::Vector2d& p :
           StillFootprints(input.time_s, leg.foot_m, leg.observed, options.floor))
        footprints.push_back(p);
    }
    out->floor = FitFloorLine(footprints, options.floor);
    if (!out->floor.determined || out->floor.footprints == 2)
      out->warnings.push_back(out->floor.note);
  } else {
    out->floor.note = "floor levelling off: the sagittal X axis is taken as the floor";
  }
  out->hip_m.assign(n, Eigen::Vector2d::Zero());
  out->hip_observed.assign(n, false);
  for (int k = 0; k < n; ++k) {
    Eigen::Vector2d seen_sum = Eigen::Vector2d::Zero(), all_sum = Eigen::Vector2d::Zero();
    int seen = 0;
    for (const LegTrack& leg : input.legs) {
      const Eigen::Vector2d p = out->floor.Level(leg.hip_m[k]);
      all_sum += p;
      if (leg.hip_observed.empty() || leg.hip_observed[k]) seen_sum += p, ++seen;
    }
    out->hip_observed[k] = seen > 0;
    out->hip_m[k] = seen > 0 ? Eigen::Vector2d(seen_sum / seen)
                             : Eigen::Vector2d(all_sum / static_cast<double>(input.legs.size()));
  }
}

// Contacts of each leg on its levelled foot path; a foot seen too rarely gets none.
std::vector<std::vector<Phase>> DetectLegContacts(const GaitInput& input,
                                                  const GaitOptions& options, const Clip& clip,
                                                  GaitAnalysis* out) {
  std::vector<std::vector<Phase>> phases;
  const int margin = options.event_margin_frames;
  // The measured feet's contacts together: their events share one event shape.
  std::vector<LegGait> gaits(input.legs.size());
  std::vector<std::vector<Eigen::Vector2d>> measured_feet;
  std::vector<std::vector<bool>> measured_seen;
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    const LegTrack& leg = input.legs[l];
    LegGait& g = gaits[l];
    g.name = leg.name;
    for (const Eigen::Vector2d& p : leg.foot_m) g.foot_m.push_back(out->floor.Level(p));
    g.foot_measured = ObservedFraction(leg) >= options.min_observed_fraction;
    if (g.foot_measured) measured_feet.push_back(g.foot_m), measured_seen.push_back(leg.observed);
  }
  std::vector<ContactEvents> contacts =
      DetectContactsOfFeet(input.time_s, measured_feet, options.contact, measured_seen);
  std::size_t next_measured = 0;
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    const LegTrack& leg = input.legs[l];
    LegGait& g = gaits[l];
    if (g.foot_measured) {
      g.contacts = std::move(contacts[next_measured++]);
    } else {
      // No events from a guessed foot: the whole clip is one swing-less, stance-less phase.
      g.contacts.contact.assign(input.time_s.size(), false);
    }
    for (double t : g.contacts.touchdown_s)
      g.touchdown_observed.push_back(clip.Observed(leg.observed, t, margin));
    for (double t : g.contacts.liftoff_s)
      g.liftoff_observed.push_back(clip.Observed(leg.observed, t, margin));
    phases.push_back(Phases(input.time_s, g.contacts, g.foot_m, leg.observed));
    out->legs.push_back(std::move(g));
  }
  return phases;
}

// Double support: this foot's stance shared with any other foot's, when every other foot was
// seen at the stride's start and at each of its events inside the stride.
double DoubleSupportFraction(const GaitInput& input, const std::vector<std::vector<Phase>>& phases,
                             const Clip& clip, int margin, const Stride& s) {
  if (input.legs.size() < 2) return kNaN;
  std::vector<std::pair<double, double>> others;
  for (std::size_t m = 0; m < input.legs.size(); ++m) {
    if (static_cast<int>(m) == s.leg) continue;
    const std::vector<bool>& seen_m = input.legs[m].observed;
    if (!clip.Observed(seen_m, s.touchdown_s, margin)) return kNaN;
    for (const Phase& p : phases[m]) {
      if (p.t_end <= s.touchdown_s || p.t_begin >= s.next_touchdown_s) continue;
      if (p.begins_with_event && p.t_begin > s.touchdown_s &&
          !clip.Observed(seen_m, p.t_begin, margin))
        return kNaN;
      if (p.stance) {
        const double lo = std::max(p.t_begin, s.touchdown_s);
        const double hi = std::min(p.t_end, s.liftoff_s);
        if (hi > lo) others.emplace_back(lo, hi);
      }
    }
  }
  std::sort(others.begin(), others.end());
  double both = 0, reach = -1e300;
  for (const auto& [lo, hi] : others) {
    const double from = std::max(lo, reach);
    if (hi > from) both += hi - from;
    reach = std::max(reach, hi);
  }
  return both / s.duration_s;
}

// The swing that ends in a stride's first touchdown was seen: it began with a lift-off in the
// clip, or the foot was observed in at least two of its frames, not only in the one next to
// the touchdown. Before a foot's first sighting the fit's prior extrapolates the leg with
// nothing to span from, and the fitted foot in the first frame seen stays continuous with that
// guess, within the markers' sigma. A foot that comes into view already planted then has a
// "touchdown" where the prior drew it coming down: robot_05's far foot, its tag first decoded
// 18 frames into a stance, was drawn 0.57 mm up and still moving in that frame (a touchdown
// 299 ms late, a stride 42 % short, its frequency +27 %). The price: a foot first seen in the
// air in one frame only loses its first stride (two true ones of 72 stress scenes, both at 30
// fps). Asking for three frames lost three more (30-50 fps) and still kept robot_02's false
// one, whose first two frames were drawn 0.7 and 0.17 mm under the floor and 1.6 and 0.6 mm
// behind the footprint: the outlier test refuses that stride, with a warning.
bool SwingBeforeSeen(const std::vector<bool>& observed, const Phase& swing) {
  if (swing.begins_with_event || observed.empty()) return true;
  int seen = 0;
  for (int k = swing.k_begin; k < swing.k_end; ++k) seen += observed[k];
  return seen >= 2;
}

// Whole strides of every leg: touchdown, lift-off and next touchdown all inside the clip and
// seen, both footprints seen, and the swing before the touchdown seen (SwingBeforeSeen).
// Returns the partial or unobserved ones dropped, per leg.
std::vector<int> WholeStrides(const GaitInput& input, const GaitOptions& options,
                              const std::vector<std::vector<Phase>>& phases, const Clip& clip,
                              GaitAnalysis* out) {
  const int margin = options.event_margin_frames;
  std::vector<int> dropped(input.legs.size(), 0);
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    const std::vector<Phase>& ph = phases[l];
    const std::vector<bool>& seen = input.legs[l].observed;
    int index = 0;
    for (std::size_t i = 0; i < ph.size(); ++i) {
      if (!ph[i].stance) continue;
      if (i + 2 >= ph.size() || !ph[i].begins_with_event || !ph[i + 2].begins_with_event) {
        ++dropped[l];  // starts before the clip or does not end inside it
        continue;
      }
      const Phase &before = ph[i - 1], &a = ph[i], &b = ph[i + 2];
      // The swing before the touchdown seen (above). A swing between two stances may show a
      // single frame: the fit spans the frames it missed from both sides (30 fps smears).
      if (!a.footprint_valid || !b.footprint_valid || !clip.Observed(seen, a.t_begin, margin) ||
          !clip.Observed(seen, a.t_end, margin) || !clip.Observed(seen, b.t_begin, margin) ||
          !SwingBeforeSeen(seen, before)) {
        ++dropped[l];
        continue;
      }
      Stride s;
      s.leg = static_cast<int>(l);
      s.index = index++;
      s.touchdown_s = a.t_begin;
      s.liftoff_s = a.t_end;
      s.next_touchdown_s = b.t_begin;
      s.footprint_x_m = a.footprint_m.x();
      s.next_footprint_x_m = b.footprint_m.x();
      s.length_m = s.next_footprint_x_m - s.footprint_x_m;
      s.duration_s = s.next_touchdown_s - s.touchdown_s;
      s.frequency_hz = 1 / s.duration_s;
      s.stance_s = s.liftoff_s - s.touchdown_s;
      s.swing_s = s.next_touchdown_s - s.liftoff_s;
      s.duty_factor = s.stance_s / s.duration_s;
      s.longest_unseen_swing_s = clip.LongestUnseen(seen, s.liftoff_s, s.next_touchdown_s);
      // The other foot's touchdowns seen inside it (a biped's feet alternate: one, or none
      // seen; two mean a touchdown of this foot was missed).
      if (input.legs.size() == 2) {
        const std::size_t m = 1 - l;
        for (const Phase& p : phases[m]) {
          if (p.stance && p.begins_with_event && p.t_begin > s.touchdown_s &&
              p.t_begin < s.next_touchdown_s &&
              clip.Observed(input.legs[m].observed, p.t_begin, margin))
            s.other_touchdowns_s.push_back(p.t_begin);
        }
      }
      // The hip's displacement only from hips the markers placed at both touchdowns (stress
      // seed 7 scene 2: a hip bridged 30 mm behind the truth as the bird came into view made
      // one stride's velocity 8.7 % low, silently); else not measured.
      s.velocity_m_s = clip.Observed(out->hip_observed, s.touchdown_s, margin) &&
                               clip.Observed(out->hip_observed, s.next_touchdown_s, margin)
                           ? (InterpolateFrames(input.time_s, out->hip_m, s.next_touchdown_s).x() -
                              InterpolateFrames(input.time_s, out->hip_m, s.touchdown_s).x()) /
                                 s.duration_s
                           : kNaN;
      s.double_support_fraction = DoubleSupportFraction(input, phases, clip, margin, s);
      s.touchdown_timing = before.end_timing;
      s.liftoff_timing = a.end_timing;
      s.next_touchdown_timing = ph[i + 1].end_timing;
      out->strides.push_back(s);
    }
  }
  return dropped;
}

// Steps: consecutive touchdowns (any leg) of different legs, both seen.
void Steps(const GaitInput& input, const GaitOptions& options,
           const std::vector<std::vector<Phase>>& phases, const Clip& clip, GaitAnalysis* out) {
  struct Touchdown {
    int leg;
    double t;
    bool usable;
    double x;
  };
  std::vector<Touchdown> touchdowns;
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    const std::vector<Phase>& ph = phases[l];
    const std::vector<bool>& seen = input.legs[l].observed;
    for (std::size_t i = 1; i < ph.size(); ++i) {
      const Phase& p = ph[i];
      if (!p.stance || !p.begins_with_event) continue;
      touchdowns.push_back({static_cast<int>(l), p.t_begin,
                            p.footprint_valid &&
                                clip.Observed(seen, p.t_begin, options.event_margin_frames) &&
                                SwingBeforeSeen(seen, ph[i - 1]),
                            p.footprint_m.x()});
    }
  }
  std::sort(touchdowns.begin(), touchdowns.end(),
            [](const Touchdown& a, const Touchdown& b) { return a.t < b.t; });
  for (std::size_t i = 1; i < touchdowns.size(); ++i) {
    const Touchdown &a = touchdowns[i - 1], &b = touchdowns[i];
    if (a.leg == b.leg || !a.usable || !b.usable) continue;
    out->steps.push_back({a.leg, b.leg, a.t, b.t, b.x - a.x, b.t - a.t});
  }
}

void SummariseTrial(const GaitInput& input, GaitAnalysis* out) {
  out->summary = Summarise(out->strides);
  out->summary.direction = input.right_to_left ? "left" : "right";
  std::vector<double> step_length, step_duration;
  for (const Step& s : out->steps)
    step_length.push_back(s.length_m), step_duration.push_back(s.duration_s);
  out->summary.step_length_m = MeanAndSd(step_length);
  out->summary.step_duration_s = MeanAndSd(step_duration);
  if (out->summary.velocity_m_s.n == 0) {
    // No whole stride with its velocity measured: the hip's mean forward velocity between its
    // first and last placed frames stands in (none placed twice: not measured).
    out->summary.velocity_over_whole_strides = false;
    out->summary.velocity_m_s.mean = PlacedHipPace(input.time_s, out->hip_m, out->hip_observed);
    out->summary.velocity_m_s.n = 0;
  }
}

// The foot's low point over observed frames (2nd percentile of the levelled height).
double ObservedLowPoint(const LegTrack& leg, const LegGait& g) {
  std::vector<double> y;
  for (std::size_t k = 0; k < g.foot_m.size(); ++k)
    if (leg.observed.empty() || leg.observed[k]) y.push_back(g.foot_m[k].y());
  if (y.empty()) return kNaN;
  std::sort(y.begin(), y.end());
  return y[static_cast<std::size_t>(0.02 * (y.size() - 1))];
}

// Each leg's summary and a status saying what was measured and what was not.
void SummariseLegs(const GaitInput& input, const GaitOptions& options,
                   const std::vector<int>& dropped, const Clip& clip, GaitAnalysis* out) {
  const int n = clip.n();
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    LegGait& g = out->legs[l];
    std::vector<Stride> own;
    for (const Stride& s : out->strides) {
      if (s.leg == static_cast<int>(l)) own.push_back(s);
    }
    int kept_out = 0;
    for (const Stride& s : out->kept_out) kept_out += s.leg == static_cast<int>(l);
    g.summary = Summarise(own);
    int stance_frames = 0;
    for (bool c : g.contacts.contact) stance_frames += c;
    std::ostringstream status;
    status << "leg '" << g.name << "': ";
    const double low = ObservedLowPoint(input.legs[l], g);
    if (!g.foot_measured) {
      status << "the foot was seen in only " << std::lround(100 * ObservedFraction(input.legs[l]))
             << " % of the frames (under " << std::lround(100 * options.min_observed_fraction)
             << " %; no foot marker, or a foot the fit extrapolated): no events are taken from "
             << "it. Measured: its joint angles where its markers were seen. Not measured: its "
             << "strides, stance, swing, duty factor, the steps onto it and the double support.";
      out->warnings.push_back(status.str());
    } else if (stance_frames == 0) {
      double slowest = 1e300;
      for (int k = 0; k < n; ++k) {
        const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
        slowest = std::min(slowest, (g.foot_m[b] - g.foot_m[a]).norm() / ((b - a) * clip.dt()));
      }
      status << "the foot never touched down in the " << n << " frames (it never stayed below "
             << Mm(g.contacts.height_on_m) << " mm above its floor line while slower than "
             << Mm(g.contacts.speed_on_m_s) << " mm/s; its slowest was " << Mm(slowest) << " mm/s";
      if (out->floor.determined && std::isfinite(low))
        status << ", its observed low point " << Mm(low) << " mm above the floor";
      status << ")";
      if (std::isfinite(low) && low < -options.floor_below_tolerance_m)
        status << ": the floor line is suspect, not the foot (the foot goes below it)";
      status << ". Measured: its joint angles and hip path. Not measured: its strides, "
             << "stance, swing, duty factor, the steps onto it and the double support.";
      out->warnings.push_back(status.str());
    } else if (stance_frames == n) {
      status << "the foot never lifted off in the " << n << " frames (a standing foot). "
             << "Measured: its footprint and joint angles. Not measured: its strides, stance, "
             << "swing and duty factor.";
      out->warnings.push_back(status.str());
    } else {
      status << g.contacts.touchdown_s.size() << " touchdown(s), " << g.contacts.liftoff_s.size()
             << " lift-off(s), " << own.size() << " whole stride(s)";
      if (kept_out) status << "; " << kept_out << " kept out of the means (strides.csv's status)";
      if (dropped[l]) {
        status << "; " << dropped[l] << " partial or unobserved stride(s) dropped (cut by the "
               << "clip's ends, or an event where the foot was not seen)";
      }
    }
    g.status = status.str();
  }
}

// A foot cannot stand below the floor: an observed foot far under the floor line means the
// line is wrong (mid-air footprints, a bridged path), and every event of that foot with it.
void CheckFloorAgainstFeet(const GaitInput& input, const GaitOptions& options, GaitAnalysis* out) {
  if (!options.level_floor) return;
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    if (!out->legs[l].foot_measured) continue;
    const double low = ObservedLowPoint(input.legs[l], out->legs[l]);
    if (!(low < -options.floor_below_tolerance_m)) continue;
    out->warnings.push_back("floor line suspect: the observed foot of leg '" + input.legs[l].name +
                            "' goes " + Mm(-low) + " mm below it (tolerance " +
                            Mm(options.floor_below_tolerance_m) +
                            " mm); its contacts and strides may be wrong");
  }
}

// A stride whose touchdowns only the speed threshold timed (each can be about a frame off:
// stress_02's came 32 ms late at 30 fps, more next to frames where the foot was not seen), or
// only two frames bracketed or the √height line through two (half a frame either way), is
// named when those frames could move its duration by more than `flag_fraction` (issue 12: no
// stride off by over 5 % without a warning). The √height line is exact only for a foot whose
// vertical speed is continuous; on a robot's linear-descent landing at 30 fps, which the leg
// fit rounds off, it put a touchdown 23 ms late, and with a bracketed one 13 ms early the
// stride was 6.2 % short, unnamed. At 30 fps one threshold touchdown is 9 % of a dove's 0.36 s
// stride, two bracketed ones as much; at 60 fps 4.6 %, not named. Only the trial's shared
// shape (event_shape_fit.h) times an event to within a fraction of a frame. The duty factor's
// share is said in the same warning.
void EventTimingWarnings(const GaitInput& input, const Clip& clip,
                         const PlausibilityOptions& options, GaitAnalysis* out) {
  const double dt = clip.dt();
  for (const Stride& s : out->strides) {
    const std::vector<bool>& seen = input.legs[s.leg].observed;
    // How far, in frames, each event may be off.
    auto frames = [&](EventTiming timing, double t) {
      return timing == EventTiming::kSpeedThreshold ? clip.ThresholdEventFrames(seen, t)
             : timing == EventTiming::kShapeFitted  ? 0.0
                                                    : 0.5;
    };
    const double touchdown = frames(s.touchdown_timing, s.touchdown_s);
    const double liftoff = frames(s.liftoff_timing, s.liftoff_s);
    const double next = frames(s.next_touchdown_timing, s.next_touchdown_s);
    const double duration_share = (touchdown + next) * dt / s.duration_s;
    const double duty_shift = (touchdown + liftoff) * dt / s.duration_s;
    if (!(duration_share > options.flag_fraction)) continue;
    std::ostringstream w;
    w.precision(3);
    w << "stride " << s.index << " of leg '" << out->legs[s.leg].name << "': ";
    std::vector<std::string> which;
    bool by_speed = false, bracketed = false, by_line = false;
    auto name = [&](double n, EventTiming timing, const char* event) {
      if (n == 0) return;
      std::string how;
      if (timing == EventTiming::kHeightBracket) {
        bracketed = true, how = " (between two frames)";
      } else if (timing == EventTiming::kHeightRefined) {
        by_line = true, how = " (by √height through two frames)";
      } else {
        by_speed = true, how = " (by the speed alone";
        how += n == 1 ? ")" : ", " + std::to_string(static_cast<int>(n)) + " frames)";
      }
      which.push_back(event + how);
    };
    name(touchdown, s.touchdown_timing, "its touchdown");
    name(liftoff, s.liftoff_timing, "its lift-off");
    name(next, s.next_touchdown_timing, "the next touchdown");
    for (std::size_t i = 0; i < which.size(); ++i)
      w << (i == 0 ? "" : i + 1 == which.size() ? " and " : ", ") << which[i];
    const bool unseen = std::max({touchdown, liftoff, next}) > 1;
    w << (which.size() == 1 ? " was" : " were")
      << " timed without the foot's height showing the moment (";
    if (bracketed || by_line) {
      w << (bracketed && by_line ? "between two frames, or by √height through two, "
            : bracketed          ? "between two frames "
                                 : "by √height through two frames ")
        << "an event can be half a frame, " << 0.5 * dt * 1e3 << " ms, off"
        << (by_speed ? "; " : "");
    }
    if (by_speed)
      w << "by the speed alone about a frame, " << dt * 1e3 << " ms"
        << (unseen ? ", more by the frames beside it where the foot was not seen, as counted" : "");
    w << "): its duration (" << s.duration_s << " s), frequency and velocity may be off by up to "
      << std::lround(100 * duration_share) << " %";
    if (touchdown + liftoff > 0) w << ", its duty factor by up to " << duty_shift;
    w << " (a higher frame rate, or the foot seen around its events, narrows it)";
    out->warnings.push_back(w.str());
  }
}

void StrideCountWarnings(GaitAnalysis* out) {
  if (out->strides.empty()) {
    out->warnings.push_back(
        "no whole stride in the clip (a stride needs a touchdown, a lift-off and the next "
        "touchdown of the same foot, all seen): stride length, frequency, stance, swing, duty "
        "factor and double support were not measured; the velocity is the hip's mean over the "
        "clip" +
        std::string(out->steps.empty() ? ""
                                       : "; step lengths come from " +
                                             std::to_string(out->steps.size()) + " step(s)"));
  } else if (out->strides.size() < 2) {
    // Named: with no other stride to compare it with, nothing checks it.
    const Stride& s = out->strides.front();
    out->warnings.push_back("only 1 whole stride in the clip (stride " + std::to_string(s.index) +
                            " of leg '" + out->legs[s.leg].name +
                            "'): the gait values come from that stride alone, have no SD, and "
                            "no other stride checks it");
  }
}

}  // namespace

void GaitOptions::Check() const {
  contact.Check();
  floor.Check();
  plausibility.Check();
  gaitkit::Check(event_margin_frames >= 1, "gait options: event_margin_frames must be >= 1");
  gaitkit::Check(
      min_observed_fraction >= 0 && min_observed_fraction <= 1 && floor_below_tolerance_m > 0,
      "gait options: expected min_observed_fraction in [0, 1] and a floor tolerance > 0");
}

MeanSd MeanAndSd(const std::vector<double>& values) {
  MeanSd m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) return m;
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  if (m.n < 2) return m;
  double sq = 0;
  for (double v : values) sq += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(sq / (m.n - 1));
  m.se = StandardError(values);
  m.ci95 = Ci95HalfWidth(values);
  return m;
}

GaitAnalysis AnalyseGait(const GaitInput& input, const GaitOptions& options) {
  options.Check();
  CheckGaitInput(input);
  const Clip clip(input.time_s);
  GaitAnalysis out;
  out.summary.direction = input.right_to_left ? "left" : "right";
  LevelFloor(input, options, &out);
  const std::vector<std::vector<Phase>> phases = DetectLegContacts(input, options, clip, &out);
  const std::vector<int> dropped = WholeStrides(input, options, phases, clip, &out);
  for (int d : dropped) out.dropped_strides += d;
  std::vector<std::string> names;
  for (const LegTrack& leg : input.legs) names.push_back(leg.name);
  CheckStridesAgainstBody(names, input.time_s, out.hip_m, out.hip_observed,
                          input.right_to_left ? -1.0 : 1.0, options.plausibility, &out.strides,
                          &out.kept_out, &out.warnings);
  CheckStrides(names, options.contact.min_phase_s, clip.dt(), options.plausibility, &out.strides,
               &out.kept_out, &out.warnings);
  VelocityNotMeasuredWarnings(names, out.strides, &out.warnings);
  Steps(input, options, phases, clip, &out);
  CheckSteps(names, &out.steps, &out.warnings);
  SummariseTrial(input, &out);
  SummariseLegs(input, options, dropped, clip, &out);
  CheckFloorAgainstFeet(input, options, &out);
  EventTimingWarnings(input, clip, options.plausibility, &out);
  StrideCountWarnings(&out);
  return out;
}

}  // namespace gaitkit
