// The energy figures of the report: kinetic and potential energy over time per body and for
// the whole body (energy.csv), positive work per stride, and the trial's mechanical power,
// metabolic power and efficiency beside the source paper's values (summary.json).

#include <cmath>
#include <cstdio>
#include <optional>
#include <map>
#include <sstream>

#include "gaitkit/report/leg_series.h"
#include "gaitkit/report/report_figure.h"
#include "gaitkit/report/source_paper.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using Rows = std::vector<std::vector<double>>;
constexpr const char* kSection = "energy";

GnuplotFigure EnergyOverTime(const TrialFolder& t) {
  Check(t.energy.has_value(), t.Reason("energy.csv"));
  const CsvTable& e = *t.energy;
  Check(e.Rows() > 0, "energy.csv has no rows");
  // Bodies in the file's order: the trunk, then each leg's segments.
  std::vector<std::string> bodies;
  std::map<std::string, std::size_t> body_index;
  std::map<int, std::size_t> frame_index;
  std::vector<double> time_s;
  for (std::size_t r = 0; r < e.Rows(); ++r) {
    const std::string leg = e.Text(r, "leg"), segment = e.Text(r, "segment");
    const std::string name = leg.empty() ? segment : leg + " " + segment;
    if (!body_index.count(name)) body_index[name] = bodies.size(), bodies.push_back(name);
    const int frame = static_cast<int>(e.Number(r, "frame"));
    if (!frame_index.count(frame)) frame_index[frame] = time_s.size(), time_s.push_back(e.Number(r, "time_s"));
  }
  // Columns: time, then (KE, PE) per body, then the whole body's KE and PE.
  Rows rows(time_s.size(), std::vector<double>(1 + 2 * bodies.size() + 2, 0.0));
  for (std::size_t i = 0; i < time_s.size(); ++i) rows[i][0] = time_s[i];
  for (std::size_t r = 0; r < e.Rows(); ++r) {
    const std::string leg = e.Text(r, "leg"), segment = e.Text(r, "segment");
    const std::size_t b = body_index[leg.empty() ? segment : leg + " " + segment];
    std::vector<double>& row = rows[frame_index[static_cast<int>(e.Number(r, "frame"))]];
    const double ke = e.Number(r, "kinetic_mj"), pe = e.Number(r, "potential_mj");
    row[1 + 2 * b] = ke, row[2 + 2 * b] = pe;
    row[1 + 2 * bodies.size()] += ke, row[2 + 2 * bodies.size()] += pe;
  }
  GnuplotFigure f;
  f.height_mm = 110;
  f.data.emplace_back("e", rows);
  std::ostringstream s;
  s << "set multiplot layout 2,1\nset grid lc rgb '#dddddd'\nset key outside right top "
       "samplen 1.5\nset lmargin 9\nset rmargin 30\n";
  const char* palette[] = {"#555555", "#1f77b4", "#6baed6", "#9ecae1", "#d62728", "#fc8d59",
                           "#fdbb84", "#9467bd", "#8c564b"};
  for (int kind = 0; kind < 2; ++kind) {
    s << "set title " << GnuplotQuote(kind == 0 ? "kinetic energy (translational + rotational)"
                                                : "potential energy (above the floor)")
      << "\nset ylabel " << GnuplotQuote(kind == 0 ? "KE (mJ)" : "PE (mJ)") << "\n"
      << (kind == 1 ? "set xlabel 'time (s)'\n" : "unset xlabel\n") << "plot ";
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      s << "$e using 1:" << 2 + 2 * b + kind << " with lines lw 1.1 lc rgb '" << palette[b % 9]
        << "' title " << GnuplotQuote(bodies[b]) << ", ";
    }
    s << "$e using 1:" << 2 + 2 * bodies.size() + kind
      << " with lines lw 2.2 lc rgb 'black' title 'whole body'\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

GnuplotFigure WorkPerStride(const TrialFolder& t) {
  const nlohmann::json* work = nullptr;
  if (t.summary.contains("energy") && t.summary["energy"].contains("positive_work_per_stride_mj"))
    work = &t.summary["energy"]["positive_work_per_stride_mj"];
  Check(work && work->is_array() && !work->empty(),
        "summary.json has no positive work per stride (no whole stride)");
  std::vector<StrideRow> strides;
  if (t.strides) strides = KeptStrideRows(*t.strides);  // the energy's strides (gait.strides)
  GnuplotFigure f;
  f.width_mm = kSingleColumnMm;
  f.height_mm = 65;
  Rows rows;
  std::ostringstream tics;
  for (std::size_t i = 0; i < work->size(); ++i) {
    const double mj = (*work)[i].is_number() ? (*work)[i].get<double>() : NAN;
    rows.push_back({double(i), mj});
    const std::string label = i < strides.size()
                                  ? strides[i].leg + std::to_string(strides[i].stride)
                                  : std::to_string(i + 1);
    tics << (i ? ", " : "") << GnuplotQuote(label) << " " << i;
  }
  f.data.emplace_back("w", rows);
  std::ostringstream s;
  s << "set title 'positive work per stride (whole body KE + PE)'\nset ylabel 'work (mJ)'\n"
       "set xlabel 'stride (leg, index)'\nset xtics (" << tics.str() << ")\nset yrange [0:*]\n"
       "set xrange [-0.6:" << work->size() - 0.4 << "]\nset boxwidth 0.6\nset style fill solid "
       "0.8 noborder\nset grid ytics lc rgb '#dddddd'\nset key off\nplot $w using 1:2 with boxes "
       "lc rgb '#1f77b4'\n";
  f.script = s.str();
  return f;
}

GnuplotFigure PowerBesidePaper(const TrialFolder& t) {
  const auto mech = JsonNumberAt(t.summary, "energy.mechanical_power_mw");
  const auto met = JsonNumberAt(t.summary, "energy.metabolic_power_w");
  const auto eff = JsonNumberAt(t.summary, "energy.efficiency");
  Check(mech || met || eff, "summary.json has no mechanical power, metabolic power or efficiency");
  const std::vector<PaperEnergyRow> paper = PaperEnergyRows();
  GnuplotFigure f;
  f.height_mm = 60;
  // Rows: x, this trial, paper slow, paper moderate.
  auto row = [&](double x, std::optional<double> ours, double slow, double moderate) {
    return std::vector<double>{x, ours.value_or(NAN), slow, moderate};
  };
  f.data.emplace_back("mech", Rows{row(0, mech, paper[0].mechanical_power_mw,
                                       paper[1].mechanical_power_mw)});
  f.data.emplace_back("met", Rows{row(0, met, paper[0].metabolic_power_w,
                                      paper[1].metabolic_power_w)});
  f.data.emplace_back("eff", Rows{row(0, eff, paper[0].efficiency_percent,
                                      paper[1].efficiency_percent)});
  std::ostringstream s;
  s << "set multiplot layout 1,3\nset style fill solid 0.85 noborder\nset boxwidth 0.7\n"
       "set xrange [-0.6:2.6]\nset yrange [0:*]\nset grid ytics lc rgb '#dddddd'\nset key off\n"
       "set xtics ('this trial' 0, 'paper slow' 1, 'paper moderate' 2) rotate by -20\n";
  const char* panels[][3] = {{"mech", "mechanical power", "mW"},
                             {"met", "metabolic power (eq. 9)", "W"},
                             {"eff", "efficiency", "%"}};
  for (const auto& p : panels) {
    s << "set title " << GnuplotQuote(p[1]) << "\nset ylabel " << GnuplotQuote(p[2])
      << "\nplot $" << p[0] << " using (0):2 with boxes lc rgb '#1f77b4', $" << p[0]
      << " using (1):3 with boxes lc rgb '#aaaaaa', $" << p[0]
      << " using (2):4 with boxes lc rgb '#777777'\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

}  // namespace

std::vector<ReportFigure> EnergyFigures(const TrialFolder& t) {
  std::vector<ReportFigure> out;
  out.push_back(PlanFigure("energy_over_time", kSection, "Kinetic and potential energy",
                           "Each body's kinetic and potential energy per frame (energy.csv: the "
                           "trunk and each leg's segments) and their sum, the whole body.",
                           [&] { return EnergyOverTime(t); }));
  out.push_back(PlanFigure("work_per_stride", kSection, "Positive work per stride",
                           "The sum of the positive increments of the whole body's KE + PE from "
                           "a touchdown to the next touchdown of the same foot (summary.json).",
                           [&] { return WorkPerStride(t); }));
  out.push_back(PlanFigure("power_vs_paper", kSection, "Power and efficiency beside the paper",
                           "Mechanical power (positive work ÷ stride time), metabolic power "
                           "(eq. 9 with the measured contact time) and their ratio, beside the "
                           "source paper's slow and moderate walks (§4.3-4.4).",
                           [&] { return PowerBesidePaper(t); }));
  return out;
}

}  // namespace gaitkit
