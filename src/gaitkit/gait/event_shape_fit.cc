#include "gaitkit/gait/event_shape_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <optional>

#include "gaitkit/util/stats.h"

namespace gaitkit {

namespace {

// One event's frames: times, heights above its stance level, and the range its time may take.
// τ = sign·(t − t_event): +1 for a lift-off (the swing follows), −1 for a touchdown.
struct Window {
  int foot = 0, change = 0;
  double sign = 1;
  std::vector<double> t, h;
  double lo_s = 0, hi_s = 0;
  double event_s = 0;
  double stance_sd_m = 0;  // the stance heights' robust SD: the measurement noise
  double cap_m = 0;        // the window's top: a share of the swing's clearance
};

struct Shape {
  double p = 2, a = 0, c = 0;
  double Height(double u) const { return u <= 0 ? 0.0 : std::pow(u, p) * (a + u * c); }
};

// Sum of squared residuals of one window for an event at `event_s`; `scale_s` makes τ O(1).
double WindowSse(const Window& w, const Shape& s, double event_s, double scale_s) {
  double sse = 0;
  for (std::size_t i = 0; i < w.t.size(); ++i) {
    const double r = w.h[i] - s.Height(w.sign * (w.t[i] - event_s) / scale_s);
    sse += r * r;
  }
  return sse;
}

// One window's share of the normal equations of (A, C) for an event at `event_s`.
struct AmplitudeNormal {
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  int n = 0;  // frames in the air
  AmplitudeNormal Plus(const AmplitudeNormal& o) const { return {m + o.m, r + o.r, n + o.n}; }
  AmplitudeNormal Minus(const AmplitudeNormal& o) const { return {m - o.m, r - o.r, n - o.n}; }
};

AmplitudeNormal WindowNormal(const Window& w, double p, double event_s, double scale_s) {
  AmplitudeNormal out;
  for (std::size_t i = 0; i < w.t.size(); ++i) {
    const double u = w.sign * (w.t[i] - event_s) / scale_s;
    if (u <= 0) continue;
    const double f = std::pow(u, p);
    const Eigen::Vector2d g(f, f * u);
    out.m += g * g.transpose(), out.r += w.h[i] * g;
    ++out.n;
  }
  return out;
}

AmplitudeNormal Sum(const std::vector<AmplitudeNormal>& parts) {
  AmplitudeNormal total;
  for (const AmplitudeNormal& p : parts) total = total.Plus(p);
  return total;
}

// (A, C) by least squares from the pooled normal equations: none with fewer than 4 frames in
// the air, or where A is not positive. Two terms: a third, u^(p+2), fitted a noise-free sin²
// bend better (events within 0.6 ms instead of 2.6 ms at 60-240 fps) but followed the noise of
// a real path (events up to 15 ms off at 0.3 mm of noise), so it is not used.
std::optional<Eigen::Vector2d> SolveAmplitudes(const AmplitudeNormal& total) {
  if (total.n < 4) return std::nullopt;
  const Eigen::Vector2d x = total.m.ldlt().solve(total.r);
  if (!x.allFinite() || !(x(0) > 0)) return std::nullopt;
  return x;
}

// (A, C) pooled over every window given p and the event times.
bool FitSharedAmplitudes(const std::vector<Window>& ws, const std::vector<double>& event_s,
                         double scale_s, Shape* s) {
  AmplitudeNormal total;
  for (std::size_t k = 0; k < ws.size(); ++k)
    total = total.Plus(WindowNormal(ws[k], s->p, event_s[k], scale_s));
  const std::optional<Eigen::Vector2d> x = SolveAmplitudes(total);
  if (!x) return false;
  s->a = (*x)(0), s->c = (*x)(1);
  return true;
}

// The residual of those amplitudes given the pooled normal equations, `hh` the sum of every
// window frame's squared height (Σh² − rᵀx at the least-squares x).
double ProjectedSse(const AmplitudeNormal& total, double hh) {
  const std::optional<Eigen::Vector2d> x = SolveAmplitudes(total);
  return x ? hh - total.r.dot(*x) : std::numeric_limits<double>::infinity();
}

// Golden-section refinement of a 1-D function around `x` within ±`half` (and [lo, hi]).
template <typename F>
double Refine(F f, double x, double half, double lo, double hi, double* fx) {
  double a = std::max(lo, x - half), b = std::min(hi, x + half);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 25; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
    }
  }
  const double m = 0.5 * (a + b), fm = f(m);
  if (fm < *fx) {
    *fx = fm;
    return m;
  }
  return x;
}

// The event time minimising the window's residuals for a given shape: a half-frame grid over
// the window's range, then golden-section search around the best point. A grid, not a descent
// from the threshold's time, so a shape that starts at the wrong frame is not a trap.
double BestEventTime(const Window& w, const Shape& s, double scale_s, double dt, double* sse_out) {
  auto sse = [&](double t) { return WindowSse(w, s, t, scale_s); };
  const double step = dt / 2;
  double best_t = w.lo_s, best = std::numeric_limits<double>::infinity();
  for (double t = w.lo_s; t <= w.hi_s + 1e-12; t += step) {
    const double v = sse(t);
    if (v < best) best = v, best_t = t;
  }
  best_t = Refine(sse, best_t, step, w.lo_s, w.hi_s, &best);
  *sse_out = best;
  return best_t;
}

// The measurement noise: the stance heights' median robust SD (floored, for noise-free paths).
double NoiseVariance(const std::vector<Window>& ws, double cap_m) {
  std::vector<double> sds;
  for (const Window& w : ws) sds.push_back(w.stance_sd_m);
  return std::pow(std::max(Median(sds), 1e-4 * cap_m), 2);
}

// A fit's score: its residuals in units of the noise plus the exponent's prior (below).
double Posterior(double sse, double p, double noise_var, const EventShapeOptions& options) {
  return sse / noise_var + std::pow((p - options.prior_exponent) / options.prior_exponent_sd, 2);
}

double SharedSse(const std::vector<Window>& ws, const Shape& s, const std::vector<double>& times,
                 double scale_s) {
  double sse = 0;
  for (std::size_t k = 0; k < ws.size(); ++k) sse += WindowSse(ws[k], s, times[k], scale_s);
  return sse;
}

// The least residuals of the shape with every event held at its fallback (√h) time: the
// exponent on the same grid, (A, C) by least squares.
double FallbackSse(const std::vector<Window>& ws, const std::vector<double>& times,
                   const EventShapeOptions& options, double scale_s) {
  double best = std::numeric_limits<double>::infinity();
  for (double p = options.min_exponent; p <= options.max_exponent + 1e-9; p += 0.1) {
    Shape s;
    s.p = p;
    if (FitSharedAmplitudes(ws, times, scale_s, &s))
      best = std::min(best, SharedSse(ws, s, times, scale_s));
  }
  return best;
}

// The F distribution's 99th percentile with (k1, k2) degrees of freedom, by Paulson's
// normal approximation of F^(1/3) (within a few % of the tables for k2 >= 3), solved by
// bisection.
double FQuantile99(int k1, int k2) {
  const double a1 = 2.0 / (9.0 * k1), a2 = 2.0 / (9.0 * k2), z = 2.3263;
  auto zscore = [&](double f) {
    const double c = std::cbrt(f);
    return ((1 - a2) * c - (1 - a1)) / std::sqrt(a1 + c * c * a2);
  };
  double lo = 1, hi = 1e4;
  for (int it = 0; it < 100; ++it) {
    const double mid = std::sqrt(lo * hi);
    (zscore(mid) < z ? lo : hi) = mid;
  }
  return hi;
}

struct FitResult {
  Shape shape;
  std::vector<double> event_s;
  double sse = std::numeric_limits<double>::infinity();
};

// One shape (p, A, C) shared by every event of the type, each event only its own time. For
// each p on a 0.1 grid: A on a log grid with C = 0, each point scored by every event's best
// time, then A refined; from those times, (A, C) by variable projection (below). The exponent
// is chosen with a prior (below).
FitResult FitSharedShape(const std::vector<Window>& ws, const EventShapeOptions& options, double dt,
                         double scale_s, double cap_m) {
  auto score = [&](Shape s, std::vector<double>* times) {
    double total = 0;
    if (times) times->clear();
    for (const Window& w : ws) {
      double sse = 0;
      const double t = BestEventTime(w, s, scale_s, dt, &sse);
      total += sse;
      if (times) times->push_back(t);
    }
    return total;
  };
  FitResult best;
  std::vector<FitResult> by_p;
  for (double p = options.min_exponent; p <= options.max_exponent + 1e-9; p += 0.1) {
    Shape s;
    s.p = p;
    double best_log_a = 0, best_sse = std::numeric_limits<double>::infinity();
    const double lo = std::log(0.1 * cap_m), hi = std::log(30 * cap_m), step = (hi - lo) / 24;
    for (double la = lo; la <= hi + 1e-12; la += step) {
      s.a = std::exp(la);
      const double v = score(s, nullptr);
      if (v < best_sse) best_sse = v, best_log_a = la;
    }
    best_log_a = Refine(
        [&](double la) {
          Shape t = s;
          t.a = std::exp(la);
          return score(t, nullptr);
        },
        best_log_a, step, lo, hi, &best_sse);
    FitResult r;
    r.shape = s, r.shape.a = std::exp(best_log_a), r.sse = best_sse;
    by_p.push_back(r);
  }
  // Then the bend C, for every exponent: (A, C) pooled by least squares given
  // the event times, the times given the shape, alternated.
  // Scored with the exponent's prior: the residuals in units of the measurement noise (the
  // stance heights' scatter) plus ((p - 2) / prior_sd)². Noise-free data pick p by their
  // residuals alone; noisy ones, whose first millimetre in the air is lost in the noise and
  // fits a late, steep start (p near 1) as well as an early, gentle one, lean to p = 2, the
  // exponent of a foot whose vertical velocity is continuous.
  const double noise_var = NoiseVariance(ws, cap_m);
  auto posterior = [&](const FitResult& r) {
    return Posterior(r.sse, r.shape.p, noise_var, options);
  };
  std::sort(by_p.begin(), by_p.end(),
            [&](const FitResult& a, const FitResult& b) { return posterior(a) < posterior(b); });
  // Variable projection: (A, C) solved for any set of event times, so the residual is a
  // function of the times alone; each time in turn is searched on a half-frame grid and
  // refined (coordinate descent), from the one-term fit's times. The residual given the
  // times is Σh² − rᵀM⁻¹r over the normal equations (M, r) of (A, C), and moving one event
  // changes only its own window's share of them: each step costs one window, not the trial
  // (pooled over the feet and a long clip's strides, 40+ windows).
  double hh = 0;
  for (const Window& w : ws)
    for (double h : w.h) hh += h * h;
  for (std::size_t i = 0; i < by_p.size(); ++i) {
    FitResult r = by_p[i];
    r.sse = score(r.shape, &r.event_s);
    std::vector<double> times = r.event_s;
    std::vector<AmplitudeNormal> parts;
    for (std::size_t k = 0; k < ws.size(); ++k)
      parts.push_back(WindowNormal(ws[k], r.shape.p, times[k], scale_s));
    double sse = ProjectedSse(Sum(parts), hh);
    for (int sweep = 0; sweep < 4 && std::isfinite(sse); ++sweep) {
      double moved = 0;
      for (std::size_t k = 0; k < ws.size(); ++k) {
        const AmplitudeNormal others = Sum(parts).Minus(parts[k]);
        auto f = [&](double t) {
          return ProjectedSse(others.Plus(WindowNormal(ws[k], r.shape.p, t, scale_s)), hh);
        };
        double best_t = times[k], best_v = sse;
        for (double t = ws[k].lo_s; t <= ws[k].hi_s + 1e-12; t += dt / 2) {
          const double v = f(t);
          if (v < best_v) best_v = v, best_t = t;
        }
        best_t = Refine(f, best_t, dt / 2, ws[k].lo_s, ws[k].hi_s, &best_v);
        moved = std::max(moved, std::abs(best_t - times[k]));
        times[k] = best_t, sse = best_v;
        parts[k] = WindowNormal(ws[k], r.shape.p, best_t, scale_s);
      }
      if (moved < dt / 100) break;
    }
    // Kept where it beats the one-term fit, compared by the residual itself (not the
    // projection's difference of sums).
    Shape s = r.shape;
    if (std::isfinite(sse) && FitSharedAmplitudes(ws, times, scale_s, &s)) {
      sse = SharedSse(ws, s, times, scale_s);
      if (sse < r.sse) r.shape = s, r.sse = sse, r.event_s = times;
    }
    if (best.event_s.empty() || posterior(r) < posterior(best)) best = r;
  }
  return best;
}

// Each timeable event's window of one foot, appended to `by_type` ([0] lift-offs, [1]
// touchdowns).
void AddWindows(const std::vector<double>& time_s, const FootEventSeries& foot, int foot_index,
                const EventShapeOptions& options, std::vector<Window> by_type[2]) {
  const int n = static_cast<int>(time_s.size());
  const std::vector<double>& height_m = foot.height_m;
  const std::vector<bool>& contact = foot.contact;
  const std::vector<bool>& observed = foot.observed;
  const double clearance_m = foot.clearance_m;
  if (!(clearance_m > 0) || static_cast<int>(height_m.size()) != n ||
      static_cast<int>(contact.size()) != n)
    return;
  for (std::size_t ci = 0; ci < foot.changes.size(); ++ci) {
    const ContactChange& c = foot.changes[ci];
    const int k = c.frame;
    if (k < 1 || k >= n) continue;
    // The stance next to the change, and the step from it into the swing.
    int a = c.touchdown ? k : k - 1, b = a;
    while (a > 0 && contact[a - 1]) --a;
    while (b + 1 < n && contact[b + 1]) ++b;
    if (b - a + 1 < 3) continue;
    // Only events whose frames were all seen: a bridged frame's height is the fit's prior,
    // not the foot's. (Keeping a window's seen frames around a gap was tried: on a test path
    // the gapped window's time traded off against the shared shape and moved all three
    // lift-offs by 6.7 ms, contact_detection_test's BridgedFramesDoNotTimeAnEvent.)
    auto seen = [&](int j) { return observed.empty() || observed[j]; };
    std::vector<double> stance;
    for (int j = a; j <= b; ++j)
      if (seen(j)) stance.push_back(height_m[j]);
    if (stance.size() < 3) continue;
    const double level = Median(stance);
    const double stance_sd = RobustSigma(stance);
    const int step = c.touchdown ? -1 : 1;
    const int edge = c.touchdown ? a : b;  // the stance frame next to the swing
    // This swing's own clearance (its peak above the level), if lower than the foot's: a
    // foot path that leaves the view or flies off where it was bridged must not stretch the
    // window over the whole swing, where no power law holds.
    double peak = 0;
    for (int j = edge + step; j >= 0 && j < n && !contact[j]; j += step)
      if (seen(j)) peak = std::max(peak, height_m[j] - level);
    const double swing_clearance = std::min(peak, clearance_m);
    if (!(swing_clearance > 0)) continue;
    if (stance_sd > options.max_stance_sd_fraction * clearance_m) continue;
    Window w;
    w.foot = foot_index, w.change = static_cast<int>(ci);
    w.sign = step;
    // Half the foot's clearance, but never past 80 % of this swing's own peak (so the window
    // stops before the apex even where the clearance overstates this swing).
    const double cap = std::min(options.window_fraction_of_clearance * clearance_m, 0.8 * peak);
    w.cap_m = cap;
    int swing = 0;
    bool all_seen = true;
    for (int j = edge + step; j >= 0 && j < n && !contact[j]; j += step) {
      if (seen(j) && height_m[j] - level >= cap) break;
      all_seen = all_seen && seen(j);
      w.t.push_back(time_s[j]), w.h.push_back(height_m[j] - level);
      ++swing;
    }
    if (swing == 0) continue;
    w.stance_sd_m = stance_sd;
    const int ground = std::min(std::max(3, swing + 1), (b - a + 2) / 2);
    int innermost = edge;
    for (int i = 0; i < ground; ++i) {
      const int j = edge - step * i;
      all_seen = all_seen && seen(j);
      w.t.push_back(time_s[j]), w.h.push_back(height_m[j] - level);
      innermost = j;
    }
    if (!all_seen) continue;
    const double t_in = time_s[innermost];
    const double t_out = time_s[std::clamp(edge + step * swing, 0, n - 1)];
    w.lo_s = std::min(t_in, t_out), w.hi_s = std::max(t_in, t_out);
    w.event_s = std::clamp(c.fallback_s, w.lo_s, w.hi_s);
    by_type[c.touchdown ? 1 : 0].push_back(w);
  }
}

// One type's shared fit: the events' times where the shape applies (`used`).
struct TypeFit {
  bool fitted = false;  // a shape was fitted (enough events and frames)
  bool used = false;    // and its times replace the fallback's
  std::vector<double> event_s;
  double exponent = 0, f_ratio = 0;
  double sse = 0;  // the fitted shape's residuals, over `points` window frames
  int points = 0;
};

TypeFit FitType(const std::vector<Window>& ws, const std::vector<FootEventSeries>& feet,
                const EventShapeOptions& options, double dt) {
  TypeFit out;
  if (ws.empty()) return out;
  double scale_s = dt;
  std::vector<double> caps;
  for (const Window& w : ws) {
    scale_s = std::max(scale_s, w.hi_s - w.lo_s);
    caps.push_back(w.cap_m);
  }
  const double cap_m = Median(caps);
  // A shape shared by two events is not identified at a low frame rate: with two frames
  // each below the window's top, a wrong time and a bent shape fit them as well as the
  // truth (dove_slow's fitted left foot at 60 fps: both touchdowns timed 45-52 ms into the
  // stance by the free fit). At least `min_events` events pool the shape.
  const int events = static_cast<int>(ws.size());
  if (events < options.min_events) return out;
  const FitResult fit = FitSharedShape(ws, options, dt, scale_s, cap_m);
  if (fit.event_s.size() != ws.size()) return out;
  // The shape's times replace the fallback ones only where the frames reject the fallback:
  // an F test of the free fit against the shape refitted with every event held at its √h
  // time (one degree of freedom per event), at the 1 % level, the noise taken from the free
  // fit's own residuals. Not from the stance: a fitted foot is held still in stance by the
  // leg model, and its stance heights scatter by a third of its swing's (0.05 against
  // 0.1-0.3 mm on dove_slow), so a stance-scaled test calls any misfit significant.
  // Otherwise the √h rule, exact for a foot whose vertical velocity is continuous, stands.
  std::vector<double> fallback;
  for (const Window& w : ws) fallback.push_back(feet[w.foot].changes[w.change].fallback_s);
  int points = 0;
  for (const Window& w : ws) points += static_cast<int>(w.t.size());
  const int dof = points - 3 - events;
  if (dof < 1) return out;
  const double held_sse = FallbackSse(ws, fallback, options, scale_s);
  // Fallback times that leave fewer than 4 frames in the air (no shape fits them) reject
  // themselves, which is a test only where the windows show the shape: at least `min_events`
  // of them hold a frame clear of the level (as the √h rule's gate counts it). Where they do
  // not, the free fit found its times only by lifting stance frames into the air by a noise's
  // worth (seed-12 stress_02 at 30 fps: three touchdowns, airborne frames 0.06-0.42 mm under a
  // 3.2 mm top, timed 30-48 ms late, where √h or the frames' bracket put them 7-11 ms off),
  // and the fallback stands. (At 30 fps each window may hold one frame in the air: three
  // such windows clear of the level pin a noise-free sin² walk's touchdowns to 2-6 ms.)
  int showing = 0;
  for (const Window& w : ws) {
    const double clear = std::max(4 * w.stance_sd_m, options.min_clear_height_m);
    showing += std::any_of(w.h.begin(), w.h.end(), [&](double h) { return h > clear; });
  }
  if (!std::isfinite(held_sse) && showing < options.min_events) return out;
  const double free_sse = SharedSse(ws, fit.shape, fit.event_s, scale_s);
  out.fitted = true, out.sse = free_sse, out.points = points;
  const double f = (held_sse - free_sse) / events / std::max(free_sse / dof, 1e-300);
  const double f_critical = FQuantile99(events, dof);
  out.f_ratio = f / f_critical;
  if (!(f > f_critical)) return out;
  out.used = true, out.event_s = fit.event_s, out.exponent = fit.shape.p;
  return out;
}

// Windows of one type timed by one shape: their indices and the fit.
struct ShapeGroup {
  std::vector<int> windows;
  TypeFit fit;
};

// One type's windows over all the feet: one shape shared by the feet, or one per foot where
// every foot has `min_events` events of its own and the frames reject the shared shape (an F
// test at 1 %, 3 parameters per extra shape: a limp, a robot's two builds of foot). A foot
// short of events borrows the others' shape; feet that swing alike keep the one shape.
std::vector<ShapeGroup> FitTypeOverFeet(const std::vector<Window>& ws,
                                        const std::vector<FootEventSeries>& feet,
                                        const EventShapeOptions& options, double dt) {
  ShapeGroup pooled;
  for (std::size_t k = 0; k < ws.size(); ++k) pooled.windows.push_back(static_cast<int>(k));
  pooled.fit = FitType(ws, feet, options, dt);
  std::vector<ShapeGroup> separate;
  for (std::size_t k = 0; k < ws.size(); ++k) {
    auto g = std::find_if(separate.begin(), separate.end(), [&](const ShapeGroup& x) {
      return ws[x.windows.front()].foot == ws[k].foot;
    });
    if (g == separate.end()) g = separate.insert(separate.end(), ShapeGroup{});
    g->windows.push_back(static_cast<int>(k));
  }
  if (!pooled.fit.fitted || separate.size() < 2) return {pooled};
  double sse = 0;
  int points = 0;
  for (ShapeGroup& g : separate) {
    if (static_cast<int>(g.windows.size()) < options.min_events) return {pooled};
    std::vector<Window> own;
    for (int k : g.windows) own.push_back(ws[k]);
    g.fit = FitType(own, feet, options, dt);
    if (!g.fit.fitted) return {pooled};
    sse += g.fit.sse, points += g.fit.points;
  }
  const int groups = static_cast<int>(separate.size()), events = static_cast<int>(ws.size());
  const int extra = 3 * (groups - 1), dof = points - 3 * groups - events;
  if (dof < 1) return {pooled};
  const double f = (pooled.fit.sse - sse) / extra / std::max(sse / dof, 1e-300);
  return f > FQuantile99(extra, dof) ? separate : std::vector<ShapeGroup>{pooled};
}

}  // namespace

std::vector<EventShapeResult> FitEventShapes(const std::vector<double>& time_s,
                                             const std::vector<FootEventSeries>& feet,
                                             const EventShapeOptions& options) {
  std::vector<EventShapeResult> out(feet.size());
  for (std::size_t f = 0; f < feet.size(); ++f) {
    for (const ContactChange& c : feet[f].changes) out[f].time_s.push_back(c.fallback_s);
    out[f].refined.assign(feet[f].changes.size(), false);
  }
  const int n = static_cast<int>(time_s.size());
  if (n < 5) return out;
  const double dt = (time_s.back() - time_s.front()) / (n - 1);
  std::vector<Window> by_type[2];  // [0] lift-offs, [1] touchdowns
  for (std::size_t f = 0; f < feet.size(); ++f)
    AddWindows(time_s, feet[f], static_cast<int>(f), options, by_type);
  // The two types on their own threads (the fit is most of the gait stage, and they share
  // nothing), merged in order.
  auto lift_offs = std::async(std::launch::async,
                              [&] { return FitTypeOverFeet(by_type[0], feet, options, dt); });
  const std::vector<ShapeGroup> touchdowns = FitTypeOverFeet(by_type[1], feet, options, dt);
  const std::vector<ShapeGroup> fits[2] = {lift_offs.get(), touchdowns};
  for (int type = 0; type < 2; ++type) {
    for (const ShapeGroup& g : fits[type]) {
      const TypeFit& fit = g.fit;
      for (int k : g.windows) {
        const Window& w = by_type[type][k];
        EventShapeResult& r = out[w.foot];
        (type == 0 ? r.liftoff_f_ratio : r.touchdown_f_ratio) = fit.f_ratio;
        if (!fit.used) continue;
        (type == 0 ? r.liftoff_exponent : r.touchdown_exponent) = fit.exponent;
      }
      if (!fit.used) continue;
      for (std::size_t i = 0; i < g.windows.size(); ++i) {
        const Window& w = by_type[type][g.windows[i]];
        out[w.foot].time_s[w.change] = fit.event_s[i];
        out[w.foot].refined[w.change] = true;
      }
    }
  }
  return out;
}

}  // namespace gaitkit
