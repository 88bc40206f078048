// The kinematics figures of the report: joint angles over the gait cycle, the footfall
// diagram, the stick-figure strip, the foot's workspace relative to the hip, and the hip's
// height and forward speed over time.

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gaitkit/config/subject.h"
#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/report/leg_series.h"
#include "gaitkit/report/report_figure.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

using Rows = std::vector<std::vector<double>>;
constexpr const char* kSection = "kinematics";

std::string Colour(const char* c) { return std::string("lc rgb '") + c + "'"; }
// What is measured but kept out of the means.
constexpr const char* kRefusedColour = "#999999";

const std::vector<LegSeries>& NeedJoints(const TrialFolder& t, std::vector<LegSeries>* cache) {
  Check(t.joints.has_value(), t.Reason("joints.csv"));
  if (cache->empty()) *cache = ReadLegSeries(*t.joints);
  Check(!cache->empty(), "joints.csv has no rows");
  return *cache;
}

// The mean toe-off of a leg, % of the stride: its mean duty factor from summary.json.
std::optional<double> ToeOffPercent(const TrialFolder& t, const std::string& leg) {
  const std::optional<double> duty = JsonNumberAt(t.summary, "gait.legs." + leg + ".duty_factor");
  if (!duty) return std::nullopt;
  return 100 * *duty;
}

GnuplotFigure AnglesFigure(const TrialFolder& t) {
  Check(t.cycles.has_value(), t.Reason("cycles.csv"));
  Check(t.cycles->Rows() > 0,
        "cycles.csv has no rows: no whole stride was found, so no cycle can be averaged");
  GnuplotFigure f;
  f.height_mm = 70;
  std::vector<std::string> legs;
  for (std::size_t r = 0; r < t.cycles->Rows(); ++r) {
    const std::string& leg = t.cycles->Text(r, "leg");
    if (std::find(legs.begin(), legs.end(), leg) == legs.end()) legs.push_back(leg);
  }
  for (std::size_t l = 0; l < legs.size(); ++l) {
    Rows rows;
    for (std::size_t r = 0; r < t.cycles->Rows(); ++r) {
      if (t.cycles->Text(r, "leg") != legs[l]) continue;
      std::vector<double> row = {t.cycles->Number(r, "cycle_percent")};
      bool unobserved = false;  // a sample left out of the cycle (its frame was bridged)
      for (const char* j : {"hip", "knee", "ankle"}) {
        row.push_back(t.cycles->Number(r, std::string(j) + "_deg_mean"));
        row.push_back(t.cycles->Number(r, std::string(j) + "_deg_sd"));
        unobserved = unobserved || !std::isfinite(row[row.size() - 2]);
      }
      // A blank row, not a row of NaNs: gnuplot breaks a line at either, but draws a
      // filled SD band straight across NaNs, as if the gap had been observed.
      if (unobserved) {
        if (!rows.empty() && !rows.back().empty()) rows.emplace_back();
        continue;
      }
      rows.push_back(row);
    }
    f.data.emplace_back("c" + std::to_string(l), rows);
  }
  std::ostringstream s;
  s << "set multiplot layout 1,3\nset xrange [0:100]\nset xtics 25\nset grid lc rgb '#dddddd'\n"
       "set style fill transparent solid 0.22 noborder\nset xlabel 'stride (%)'\n"
       "set key top center samplen 1.5\n";
  const char* titles[] = {"hip (θ_2)", "knee (θ_3)", "ankle (θ_4)"};
  for (int j = 0; j < 3; ++j) {
    s << "set title " << GnuplotQuote(titles[j]) << "\nset ylabel "
      << GnuplotQuote(j == 0 ? "joint angle (deg)" : "") << "\nunset arrow\n";
    for (std::size_t l = 0; l < legs.size(); ++l) {
      if (const auto toe_off = ToeOffPercent(t, legs[l])) {
        s << "set arrow from " << *toe_off << ", graph 0 to " << *toe_off
          << ", graph 1 nohead dt 2 lw 1.2 " << Colour(LegColour(l)) << "\n";
      }
    }
    s << "plot ";
    const int mean_col = 2 + 2 * j, sd_col = 3 + 2 * j;
    for (std::size_t l = 0; l < legs.size(); ++l) {
      const std::string c = Colour(LegColour(l)), d = "$c" + std::to_string(l);
      s << (l ? ", " : "") << d << " using 1:($" << mean_col << "-$" << sd_col << "):($"
        << mean_col << "+$" << sd_col << ") with filledcurves " << c << " notitle, " << d
        << " using 1:" << mean_col << " with lines lw 1.8 " << c
        << (j == 0 ? " title " + GnuplotQuote(legs[l] + " mean ± SD") : std::string(" notitle"));
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

GnuplotFigure FootfallFigure(const TrialFolder& t, std::vector<LegSeries>* cache) {
  const std::vector<LegSeries>& legs = NeedJoints(t, cache);
  GnuplotFigure f;
  f.height_mm = 18 + 12 * legs.size();
  double t0 = 1e300, t1 = -1e300;
  std::ostringstream s, tics;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const LegSeries& leg = legs[l];
    t0 = std::min(t0, leg.time_s.front()), t1 = std::max(t1, leg.time_s.back());
    const double half_frame =
        leg.time_s.size() > 1 ? 0.5 * (leg.time_s.back() - leg.time_s.front()) /
                                    (leg.time_s.size() - 1)
                              : 0.0;
    Rows bars;
    for (const auto& [a, b] : Runs(leg.contact)) {
      const double lo = leg.time_s[a] - half_frame, hi = leg.time_s[b] + half_frame;
      bars.push_back({0.5 * (lo + hi), double(l), lo, hi, l - 0.32, l + 0.32});
    }
    // A foot that never lands has no bar; the label says so rather than leaving a blank row.
    if (bars.empty()) {
      s << "set label " << GnuplotQuote("no stance found") << " at graph 0.5, first " << l
        << " center tc rgb '#b00000'\n";
      bars.push_back({NAN, double(l), NAN, NAN, NAN, NAN});
    }
    f.data.emplace_back("s" + std::to_string(l), bars);
    tics << (l ? ", " : "") << GnuplotQuote(leg.leg) << " " << l;
  }
  std::string title;
  const auto duty = JsonNumberAt(t.summary, "gait.duty_factor");
  const auto duty_sd = JsonNumberAt(t.summary, "gait.duty_factor_sd");
  const auto ds = JsonNumberAt(t.summary, "gait.double_support_fraction");
  title = "stance (bars) per foot; duty factor " +
          (duty ? FormatFixed(*duty, 3) + (duty_sd ? " ± " + FormatFixed(*duty_sd, 3) : "") : "not measured") +
          ", double support " + (ds ? FormatFixed(100 * *ds, 1) + " % of the stride" : "not measured");
  s << "set title " << GnuplotQuote(title) << "\nset ytics (" << tics.str()
    << ")\nset yrange [-0.6:" << legs.size() - 0.4 << "]\nset xrange [" << t0 << ":" << t1
    << "]\nset xlabel 'time (s)'\nset grid xtics lc rgb '#dddddd'\n"
       "set style fill solid 0.85 noborder\nset key off\nplot ";
  for (std::size_t l = 0; l < legs.size(); ++l) {
    s << (l ? ", " : "") << "$s" << l << " using 1:2:3:4:5:6 with boxxyerror fc rgb '"
      << LegColour(l) << "'";
  }
  f.script = s.str() + "\n";
  return f;
}

struct LegGeometry {
  PlanarLeg leg;
  PlanarLegFrames frames;
  std::vector<std::string> segments;  // proximal to distal
};

LegGeometry SubjectGeometry(const TrialFolder& t) {
  const std::string subject_file = t.summary.value("subject", "");
  Check(!subject_file.empty(), "summary.json names no subject file");
  Subject subject;
  try {
    subject = LoadSubject(subject_file);
  } catch (const Error& e) {
    throw Error("the subject file named in summary.json could not be read (the stick figures "
                "need its joint offsets): " +
                std::string(e.what()));
  }
  LegGeometry g{PlanarLeg::FromChain(subject.chain), PlanarLegFrames::FromChain(subject.chain), {}};
  for (const SegmentSpec* s : LegSegments(subject)) g.segments.push_back(s->name);
  Check(g.segments.size() == 3, "the subject's leg has " + std::to_string(g.segments.size()) +
                                    " segments; the stick figure draws three");
  return g;
}

// Hip, knee, ankle and foot relative to the hip (mm) for one frame's angles.
std::array<Eigen::Vector2d, 4> Stick(const LegGeometry& g, const double lengths_mm[3],
                                     const double q_deg[3]) {
  const double q[3] = {q_deg[0] * kDegToRad, q_deg[1] * kDegToRad, q_deg[2] * kDegToRad};
  std::array<Eigen::Vector2d, 4> p;
  const int frames[4] = {g.frames.hip, g.frames.knee, g.frames.ankle, g.frames.foot};
  for (int i = 0; i < 4; ++i) {
    double x, y, angle;
    PlanarFrame(g.leg, g.frames, frames[i], lengths_mm, q, &x, &y, &angle);
    p[i] = {x, y};
  }
  return p;
}

// Linear interpolation of a series at time `t`.
double At(const std::vector<double>& time_s, const std::vector<double>& v, double t) {
  const auto it = std::lower_bound(time_s.begin(), time_s.end(), t);
  if (it == time_s.begin()) return v.front();
  if (it == time_s.end()) return v.back();
  const std::size_t i = it - time_s.begin();
  const double w = (t - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

GnuplotFigure SticksFigure(const TrialFolder& t, std::vector<LegSeries>* cache) {
  const std::vector<LegSeries>& legs = NeedJoints(t, cache);
  Check(t.strides.has_value(), t.Reason("strides.csv"));
  const std::vector<StrideRow> strides = KeptStrideRows(*t.strides);
  Check(!strides.empty(), "strides.csv has no whole stride kept in the means to draw");
  const LegGeometry g = SubjectGeometry(t);
  GnuplotFigure f;
  std::ostringstream s;
  int drawn = 0;
  double spacing = 0;
  std::string without_stride;  // legs not drawn: said in the title
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const LegSeries& leg = legs[l];
    const auto stride = std::find_if(strides.begin(), strides.end(),
                                     [&](const StrideRow& r) { return r.leg == leg.leg; });
    if (stride == strides.end()) {
      without_stride += (without_stride.empty() ? "" : ", ") + leg.leg;
      continue;
    }
    double lengths[3];
    for (int i = 0; i < 3; ++i) {
      const auto mm = JsonNumberAt(t.summary, "link_lengths_mm." + leg.leg + "." + g.segments[i]);
      Check(mm.has_value(), "summary.json has no link_lengths_mm." + leg.leg + "." + g.segments[i]);
      lengths[i] = *mm;
    }
    // The chain must reproduce joints.csv's own foot, or this is not the trial's subject.
    std::vector<double> misfit;
    for (std::size_t i = 0; i < leg.time_s.size(); ++i) {
      const double q[3] = {leg.hip_deg[i], leg.knee_deg[i], leg.ankle_deg[i]};
      const Eigen::Vector2d foot = Stick(g, lengths, q)[3];
      const Eigen::Vector2d seen(leg.foot_x_mm[i] - leg.hip_x_mm[i],
                                 leg.foot_y_mm[i] - leg.hip_y_mm[i]);
      if (foot.allFinite() && seen.allFinite()) misfit.push_back((foot - seen).norm());
    }
    Check(!misfit.empty() && Median(misfit) < 1.0,
          "the subject file's chain with the fitted lengths does not reproduce joints.csv's "
          "foot (median " + (misfit.empty() ? std::string("n/a") : FormatFixed(Median(misfit), 1)) +
              " mm apart): is summary.json's subject the trial's?");
    spacing = 0.9 * (lengths[0] + lengths[1] + lengths[2]);
    Rows stance, swing;
    for (int k = 0; k <= 10; ++k) {
      const double p = 0.1 * k;
      const double time = stride->touchdown_s + p * (stride->next_touchdown_s - stride->touchdown_s);
      const double q[3] = {At(leg.time_s, leg.hip_deg, time), At(leg.time_s, leg.knee_deg, time),
                           At(leg.time_s, leg.ankle_deg, time)};
      const auto stick = Stick(g, lengths, q);
      Rows& out = time < stride->liftoff_s ? stance : swing;
      for (const Eigen::Vector2d& pt : stick) out.push_back({k * spacing + pt.x(), pt.y() - l * 1.5 * spacing});
      out.push_back({});  // a blank line ends the stick
    }
    f.data.emplace_back("st" + std::to_string(l), stance.empty() ? Rows{{NAN, NAN}} : stance);
    f.data.emplace_back("sw" + std::to_string(l), swing.empty() ? Rows{{NAN, NAN}} : swing);
    s << "set label " << GnuplotQuote(leg.leg + ", stride " + std::to_string(stride->stride))
      << " at " << -0.6 * spacing << "," << -(l * 1.5 * spacing) << " right\n";
    ++drawn;
  }
  Check(drawn > 0, "no leg has a whole stride to draw");
  // Equal axes: 12.2 spacings wide, 1.5 spacings per leg tall, plus the title and tics.
  f.height_mm = 20 + kDoubleColumnMm * 1.5 * drawn / 12.2;
  // Kept short: gnuplot does not wrap a title, and one wider than the strip is cut off.
  s << "set title 'each leg over its first stride kept in the means (stance green, swing "
       "orange; walking to the right)"
    << (without_stride.empty() ? "" : "; none kept: " + without_stride) << "'\n"
       "set size ratio -1\nunset ytics\nset xtics (";
  for (int k = 0; k <= 10; ++k) s << (k ? ", " : "") << "'" << 10 * k << " %%' " << k * spacing;  // tic labels are formats
  s << ")\nset key off\nset border 0\nset xrange [" << -1.6 * spacing << ":" << 10.6 * spacing
    << "]\nplot ";
  for (std::size_t l = 0, first = 1; l < legs.size(); ++l) {
    for (const char* kind : {"st", "sw"}) {
      const bool exists = std::any_of(f.data.begin(), f.data.end(), [&](const auto& d) {
        return d.first == kind + std::to_string(l);
      });
      if (!exists) continue;
      s << (first ? "" : ", ") << "$" << kind << l << " using 1:2 with linespoints lw 1.6 pt 7 "
        << "ps 0.35 " << Colour(kind[1] == 't' ? kStanceColour : kSwingColour);
      first = 0;
    }
  }
  f.script = s.str() + "\n";
  return f;
}

GnuplotFigure WorkspaceFigure(const TrialFolder& t, std::vector<LegSeries>* cache) {
  const std::vector<LegSeries>& legs = NeedJoints(t, cache);
  GnuplotFigure f;
  f.width_mm = kDoubleColumnMm;
  f.height_mm = 75;
  std::ostringstream s;
  s << "set multiplot layout 1," << legs.size() << "\nset size ratio -1\nset grid lc rgb "
       "'#dddddd'\nset xlabel 'foot - hip, forward (mm)'\nset key top left\n"
       "set offsets 0, 0, 25, 0\n";  // room above the hip for the key
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const LegSeries& leg = legs[l];
    Rows stance, swing;
    for (std::size_t i = 0; i < leg.time_s.size(); ++i) {
      (leg.contact[i] ? stance : swing)
          .push_back({leg.foot_x_mm[i] - leg.hip_x_mm[i], leg.foot_y_mm[i] - leg.hip_y_mm[i]});
    }
    if (stance.empty()) stance.push_back({NAN, NAN});
    if (swing.empty()) swing.push_back({NAN, NAN});
    f.data.emplace_back("ws" + std::to_string(l), stance);
    f.data.emplace_back("wf" + std::to_string(l), swing);
    s << "set title " << GnuplotQuote("leg " + leg.leg + ": foot path relative to the hip")
      << "\nset ylabel " << GnuplotQuote(l == 0 ? "foot - hip, up (mm)" : "") << "\nplot $ws" << l
      << " using 1:2 with points pt 7 ps 0.3 " << Colour(kStanceColour) << " title 'stance', $wf"
      << l << " using 1:2 with points pt 7 ps 0.3 " << Colour(kSwingColour) << " title 'swing', '+' using (0):(0) with points pt 2 ps 1.2 lc rgb 'black' title 'hip'\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

GnuplotFigure HipFigure(const TrialFolder& t, std::vector<LegSeries>* cache) {
  const std::vector<LegSeries>& legs = NeedJoints(t, cache);
  GnuplotFigure f;
  f.height_mm = 100;
  // A stride kept out of the means (strides.csv's status) is bounded in grey, drawn first, so
  // that a touchdown it shares with a kept stride shows in the leg's colour: a refused "stride"
  // may be two read as one, and marked like the others it reads as a measured one.
  std::ostringstream kept_arrows, refused_arrows;
  if (t.strides) {
    for (const StrideRow& r : ReadStrideRows(*t.strides)) {
      std::size_t l = 0;
      while (l < legs.size() && legs[l].leg != r.leg) ++l;
      for (double x : {r.touchdown_s, r.next_touchdown_s}) {
        (r.Kept() ? kept_arrows : refused_arrows)
            << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead dt 3 "
            << Colour(r.Kept() ? LegColour(l) : kRefusedColour) << "\n";
      }
    }
  }
  // Forward speed: the hip's displacement over ±2 frames (a 5-frame central difference keeps
  // the pixel noise of one frame from dominating at 60 fps).
  constexpr std::size_t kHalfSpan = 2;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const LegSeries& leg = legs[l];
    Rows rows;
    for (std::size_t i = 0; i < leg.time_s.size(); ++i) {
      double speed = NAN;
      if (i >= kHalfSpan && i + kHalfSpan < leg.time_s.size()) {
        speed = (leg.hip_x_mm[i + kHalfSpan] - leg.hip_x_mm[i - kHalfSpan]) /
                (leg.time_s[i + kHalfSpan] - leg.time_s[i - kHalfSpan]);
      }
      rows.push_back({leg.time_s[i], leg.hip_y_mm[i], speed});
    }
    f.data.emplace_back("h" + std::to_string(l), rows);
  }
  std::ostringstream s;
  s << "set multiplot layout 2,1\nset grid lc rgb '#dddddd'\nset key top right horizontal\n"
    << refused_arrows.str() << kept_arrows.str()
    << (refused_arrows.str().empty()
            ? "set title 'hip height (dotted lines: touchdowns bounding whole strides)'\n"
            : "set title 'hip height (dotted: touchdowns bounding whole strides; grey: strides "
              "kept out of the means)'\n")
    << "set ylabel 'hip y (mm)'\nunset xlabel\nplot ";
  for (std::size_t l = 0; l < legs.size(); ++l) {
    s << (l ? ", " : "") << "$h" << l << " using 1:2 with lines lw 1.5 "
      << Colour(LegColour(l)) << " title " << GnuplotQuote(legs[l].leg + " hip");
  }
  s << "\nset title 'forward speed of the hip'\nset ylabel 'speed (mm/s)'\n"
       "set xlabel 'time (s)'\n";
  const auto v = JsonNumberAt(t.summary, "gait.velocity_mm_s");
  s << "plot ";
  for (std::size_t l = 0; l < legs.size(); ++l) {
    s << (l ? ", " : "") << "$h" << l << " using 1:3 with lines lw 1.2 "
      << Colour(LegColour(l)) << " title " << GnuplotQuote(legs[l].leg + " hip");
  }
  if (v) s << ", " << *v << " with lines dt 2 lw 1.5 lc rgb 'black' title 'mean velocity'";
  s << "\nunset multiplot\n";
  f.script = s.str();
  return f;
}

}  // namespace

std::vector<ReportFigure> KinematicsFigures(const TrialFolder& t) {
  std::vector<LegSeries> cache;
  std::vector<ReportFigure> out;
  out.push_back(PlanFigure("joint_angles", kSection, "Joint angles over the gait cycle",
                           "Hip, knee and ankle (the DH joint variables θ2-θ4) at 0-100 % of the "
                           "stride (touchdown to touchdown of the same foot): mean and ± 1 SD "
                           "band over the whole strides of each leg; dashed: the leg's mean "
                           "toe-off (its mean duty factor). From cycles.csv.",
                           [&] { return AnglesFigure(t); }));
  out.push_back(PlanFigure("footfall", kSection, "Footfall diagram",
                           "Stance of each foot over time (Hildebrand style), from joints.csv's "
                           "contact; duty factor and double support from summary.json.",
                           [&] { return FootfallFigure(t, &cache); }));
  out.push_back(PlanFigure("stick_figures", kSection, "Stick figures over one stride",
                           "Each leg's fitted chain (hip, knee, ankle, foot) at 10 % steps of "
                           "its first stride kept in the means, hip fixed, drawn side by side.",
                           [&] { return SticksFigure(t, &cache); }));
  out.push_back(PlanFigure("workspace", kSection, "Workspace: the foot relative to the hip",
                           "Every frame's foot position relative to the hip in the sagittal "
                           "frame (forward, up), stance and swing apart: the leg's workspace as "
                           "the source paper draws it (§4.1).",
                           [&] { return WorkspaceFigure(t, &cache); }));
  out.push_back(PlanFigure("hip_height_speed", kSection, "Hip height and forward speed",
                           "The fitted hip's height (y of joints.csv's sagittal frame) and its forward "
                           "speed (5-frame central difference) over time; dotted: the "
                           "touchdowns that bound each whole stride (grey: a stride kept out of "
                           "the means, strides.csv's status); dashed: the mean velocity.",
                           [&] { return HipFigure(t, &cache); }));
  return out;
}

}  // namespace gaitkit
