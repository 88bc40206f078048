// The quality figures of the report: each marker's found share and the confidence histogram
// (markers.csv), and the fit residual over time with the bridged frames shaded (joints.csv).

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gaitkit/report/leg_series.h"
#include "gaitkit/report/report_figure.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using Rows = std::vector<std::vector<double>>;
constexpr const char* kSection = "quality";
constexpr int kConfidenceBins = 20;  // 0.05 wide: fine enough to see the 0.5 partly-hidden cut

GnuplotFigure MarkerFigure(const TrialFolder& t) {
  Check(t.markers.has_value(), t.Reason("markers.csv"));
  const CsvTable& m = *t.markers;
  Check(m.Rows() > 0, "markers.csv has no rows");
  std::vector<std::string> names;
  std::vector<double> seen, total;
  std::vector<double> bins(kConfidenceBins, 0);
  for (std::size_t r = 0; r < m.Rows(); ++r) {
    const std::string& name = m.Text(r, "marker");
    auto it = std::find(names.begin(), names.end(), name);
    std::size_t i = it - names.begin();
    if (it == names.end()) names.push_back(name), seen.push_back(0), total.push_back(0);
    total[i] += 1;
    if (m.Number(r, "visible") == 1) {
      seen[i] += 1;
      const double c = m.Number(r, "confidence");
      if (std::isfinite(c)) {
        bins[std::clamp(static_cast<int>(c * kConfidenceBins), 0, kConfidenceBins - 1)] += 1;
      }
    }
  }
  GnuplotFigure f;
  f.height_mm = 65;
  Rows share, hist;
  std::ostringstream tics;
  for (std::size_t i = 0; i < names.size(); ++i) {
    share.push_back({double(i), 100 * seen[i] / total[i]});
    tics << (i ? ", " : "") << GnuplotQuote(names[i]) << " " << i;
  }
  for (int b = 0; b < kConfidenceBins; ++b) hist.push_back({(b + 0.5) / kConfidenceBins, bins[b]});
  f.data.emplace_back("share", share);
  f.data.emplace_back("hist", hist);
  std::ostringstream s;
  s << "set multiplot layout 1,2\nset style fill solid 0.85 noborder\nset key off\n"
       "set grid ytics lc rgb '#dddddd'\n"
       "set title 'frames in which each marker was found'\nset ylabel 'found (%)'\n"
       "set yrange [0:105]\nset xrange [-0.6:"
    << names.size() - 0.4 << "]\nset xtics (" << tics.str()
    << ") rotate by -45 font ',7' noenhanced\nset boxwidth 0.7\nplot $share using 1:2 with boxes lc rgb "
       "'#1f77b4'\n"
       "set title 'confidence of the found markers'\nset ylabel 'marker-frames'\n"
       "set xlabel 'confidence'\nset xtics auto norotate font ',9'\nset xrange [0:1]\n"
       "set yrange [0:*]\nset boxwidth "
    << 0.9 / kConfidenceBins << "\nplot $hist using 1:2 with boxes lc rgb '#555555'\n"
    << "unset multiplot\n";
  f.script = s.str();
  return f;
}

GnuplotFigure ResidualFigure(const TrialFolder& t) {
  Check(t.joints.has_value(), t.Reason("joints.csv"));
  const std::vector<LegSeries> legs = ReadLegSeries(*t.joints);
  Check(!legs.empty(), "joints.csv has no rows");
  GnuplotFigure f;
  f.height_mm = 30 + 30 * legs.size();
  std::ostringstream s;
  s << "set multiplot layout " << legs.size() << ",1\nset grid lc rgb '#dddddd'\n"
       "set key top right\nset yrange [0:*]\n";
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const LegSeries& leg = legs[l];
    Rows rows;
    for (std::size_t i = 0; i < leg.time_s.size(); ++i) rows.push_back({leg.time_s[i], leg.residual_mm[i]});
    f.data.emplace_back("r" + std::to_string(l), rows);
    const double half_frame =
        leg.time_s.size() > 1
            ? 0.5 * (leg.time_s.back() - leg.time_s.front()) / (leg.time_s.size() - 1)
            : 0.0;
    s << "unset object\n";
    int shaded = 0;
    for (const auto& [a, b] : Runs(leg.bridged)) {
      s << "set object rect from " << leg.time_s[a] - half_frame << ", graph 0 to "
        << leg.time_s[b] + half_frame << ", graph 1 behind fc rgb '#e4e4e4' fs solid noborder\n";
      ++shaded;
    }
    s << "set title " << GnuplotQuote("leg " + leg.leg + ": fit residual per frame (grey: " +
                                      std::to_string(shaded) +
                                      " bridged gaps, a marker missing)")
      << "\nset ylabel 'residual (mm)'\n"
      << (l + 1 == legs.size() ? "set xlabel 'time (s)'\n" : "unset xlabel\n") << "plot $r" << l
      << " using 1:2 with lines lw 1.2 lc rgb '" << LegColour(l) << "' title 'fit residual'\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

}  // namespace

std::vector<ReportFigure> QualityFigures(const TrialFolder& t) {
  std::vector<ReportFigure> out;
  out.push_back(PlanFigure("marker_quality", kSection, "Markers found and their confidence",
                           "Per marker, the share of frames it was found in (hidden markers "
                           "count as not found); and the histogram of the found markers' "
                           "confidence (below 0.5: partly hidden). From markers.csv.",
                           [&] { return MarkerFigure(t); }));
  out.push_back(PlanFigure("fit_residuals", kSection, "Fit residuals over time",
                           "Each leg's per-frame fit residual (joints.csv), with the frames where "
                           "a marker was missing and the smoothness prior carried the angles "
                           "shaded.",
                           [&] { return ResidualFigure(t); }));
  return out;
}

}  // namespace gaitkit
