#include "gaitkit/report/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

std::string Html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char text[40];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

// One trial's mean cycle per leg: [leg] -> {hip, knee, ankle} × 101 samples, deg.
using Curves = std::map<std::string, std::array<std::vector<double>, 3>>;

Curves ReadCycles(const fs::path& file) {
  Curves curves;
  if (!fs::exists(file)) return curves;
  try {
    const std::vector<CsvLine> lines = ReadCsvLines(file);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const auto& c = lines[i].cells;
      if (c.size() < 8) continue;
      for (int j = 0; j < 3; ++j) {
        curves[c[1]][j].push_back(
            CsvNumber(c[2 + 2 * j], file, lines[i].number, 3 + 2 * j, "mean"));
      }
    }
  } catch (const Error&) {
    curves.clear();  // a broken cycles.csv draws no curve; the trial's own report says why
  }
  return curves;
}

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                          "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

// One SVG: angle `joint` (0 hip, 1 knee, 2 ankle) against % of stride for every trial and leg.
std::string CurvesSvg(const std::vector<std::pair<std::string, Curves>>& trials, int joint) {
  const char* names[] = {"hip", "knee", "ankle"};
  double lo = 1e9, hi = -1e9;
  for (const auto& [id, curves] : trials) {
    for (const auto& [leg, c] : curves) {
      for (double v : c[joint]) {
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    }
  }
  if (lo > hi) return "";
  if (hi - lo < 1) lo -= 0.5, hi += 0.5;
  const double w = 360, h = 220, left = 48, right = 8, top = 22, bottom = 32;
  auto x = [&](double pct) { return left + (w - left - right) * pct / 100.0; };
  auto y = [&](double v) { return top + (h - top - bottom) * (hi - v) / (hi - lo); };
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' viewBox='0 0 " << w << " " << h << "' role='img' aria-label='" << names[joint]
      << " angle'>";
  svg << "<text x='" << left << "' y='14' font-size='12'>" << names[joint] << "_deg (θ" << joint + 2
      << ") vs % of stride</text>";
  svg << "<rect x='" << left << "' y='" << top << "' width='" << w - left - right << "' height='"
      << h - top - bottom << "' fill='none' stroke='#999'/>";
  for (int t = 0; t <= 4; ++t) {
    const double v = lo + (hi - lo) * t / 4.0;
    svg << "<text x='" << left - 4 << "' y='" << y(v) + 4 << "' font-size='10' text-anchor='end'>"
        << Fixed(std::round(v) + 0.0, 0) << "</text>";  // + 0.0: "0", never "-0"
    svg << "<text x='" << x(25.0 * t) << "' y='" << h - bottom + 14
        << "' font-size='10' text-anchor='middle'>" << 25 * t << "</text>";
  }
  int k = 0;
  for (const auto& [id, curves] : trials) {
    for (const auto& [leg, c] : curves) {
      const std::vector<double>& v = c[joint];
      svg << "<polyline fill='none' stroke-width='1.5' stroke='" << kPalette[k % 10] << "'"
          << (leg == curves.begin()->first ? "" : " stroke-dasharray='4 3'") << " points='";
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i])) continue;
        svg << Fixed(x(100.0 * i / std::max<std::size_t>(1, v.size() - 1)), 1) << ","
            << Fixed(y(v[i]), 1) << " ";
      }
      svg << "'><title>" << Html(id + " " + leg) << "</title></polyline>";
    }
    ++k;
  }
  svg << "</svg>";
  return svg.str();
}

}  // namespace

std::string StudyReportHtml(const StudyManifest& manifest,
                            const std::vector<StudyTrialResult>& results) {
  std::vector<const StudyTrialResult*> order;
  for (const StudyTrialResult& r : results) order.push_back(&r);
  // Failed first, then flagged, then the rest; manifest order within each.
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    auto rank = [](const StudyTrialResult* r) {
      return r->status != "ok" ? 0 : r->Flagged() ? 1 : 2;
    };
    return rank(a) < rank(b);
  });
  int ok = 0, flagged = 0;
  for (const StudyTrialResult& r : results) ok += r.status == "ok", flagged += r.Flagged();

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>gaitkit study: "
      << Html(manifest.file.filename().string()) << "</title><style>"
      << "body{font-family:sans-serif;margin:1.5em;color:#222}"
      << "table{border-collapse:collapse;font-size:13px}"
      << "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}"
      << "th{background:#f3f3f3}td.l,th.l{text-align:left}"
      << "tr.failed td{background:#fdd}tr.flagged td{background:#fff3cd}"
      << ".err{color:#a00}.curves{display:flex;flex-wrap:wrap;gap:12px}"
      << ".wide{overflow-x:auto}td.flags{min-width:30em;text-align:left;font-size:12px}"
      << "</style></head><body>\n";
  out << "<h1>Study " << Html(manifest.file.filename().string()) << "</h1>\n";
  out << "<p>" << results.size() + manifest.errors.size() << " rows: " << results.size()
      << " trials run, " << ok << " finished, " << flagged << " flagged; " << manifest.errors.size()
      << (manifest.errors.size() == 1 ? " manifest error" : " manifest errors")
      << ". Source: " << Html(manifest.file.string())
      << ". Tables: <a href='trials.csv'>trials.csv</a>, <a href='summary.csv'>summary.csv</a>, "
      << "<a href='errors.csv'>errors.csv</a>.</p>\n";

  if (!manifest.errors.empty()) {
    out << "<h2 id='manifest-errors'>Rows that could not run</h2><ul class='err'>\n";
    for (const StudyRowError& e : manifest.errors) out << "<li>" << Html(e.message) << "</li>\n";
    out << "</ul>\n";
  }

  // The failed trials' errors, where they are read first (the table's last column is often
  // off screen): a failed run, or a failed calibration of its board views.
  if (ok < static_cast<int>(results.size())) {
    out << "<h2 id='failed-trials'>Trials that failed</h2><ul class='err'>\n";
    for (const StudyTrialResult* r : order) {
      if (r->status == "ok") continue;
      out << "<li><b>" << Html(r->trial.id) << "</b> (line " << r->trial.line
          << "): " << Html(r->error) << "</li>\n";
    }
    out << "</ul>\n";
  }

  const std::vector<StudyColumn> columns = StudyNumericColumns(results);
  const std::vector<std::pair<std::string, int>> shown = {
      {"table1_step_length_mm", 1},     {"table1_step_frequency_hz", 3},
      {"table1_step_velocity_mm_s", 1}, {"duty_factor", 3},
      {"double_support_fraction", 3},   {"strides", 0},
      {"mean_kinetic_energy_mj", 1},    {"mechanical_power_mw", 0},
      {"metabolic_power_w", 2},         {"efficiency_percent", 1},
      {"tracked_fraction", 2},          {"fit_rms_mm", 2}};
  std::vector<std::pair<const StudyColumn*, int>> table_columns;
  for (const auto& [name, digits] : shown) {
    for (const StudyColumn& c : columns) {
      if (c.name == name) table_columns.push_back({&c, digits});
    }
  }
  for (const StudyColumn& c : columns) {  // the link lengths
    if (c.name.size() > 3 && c.name.ends_with("_mm") &&
        c.pointer.to_string().starts_with("/link")) {
      table_columns.push_back({&c, 1});
    }
  }
  out << "<h2 id='trials'>Trials (failed and flagged first)</h2>\n<div class='wide'><table "
         "id='trials-table'><tr>"
      << "<th class='l'>trial</th><th class='l'>status</th>";
  for (const std::string& f : manifest.free_columns) out << "<th class='l'>" << Html(f) << "</th>";
  out << "<th class='l'>subject</th>";
  for (const auto& [c, digits] : table_columns) out << "<th>" << Html(c->name) << "</th>";
  out << "<th class='l'>flags</th></tr>\n";
  for (const StudyTrialResult* r : order) {
    const char* cls = r->status != "ok" ? "failed" : r->Flagged() ? "flagged" : "";
    out << "<tr class='" << cls << "' data-trial='" << Html(r->trial.id) << "'><td class='l'>";
    if (fs::exists(r->dir / "report.html")) {
      out << "<a href='../trials/" << Html(r->trial.id) << "/report.html'>" << Html(r->trial.id)
          << "</a>";
    } else {
      out << Html(r->trial.id);
    }
    out << "</td><td class='l'>" << Html(r->status) << "</td>";
    for (const auto& [name, value] : r->trial.free)
      out << "<td class='l'>" << Html(value) << "</td>";
    out << "<td class='l'>" << Html(StudySubjectName(r->trial)) << "</td>";
    for (const auto& [c, digits] : table_columns) {
      out << "<td>" << Fixed(StudyValue(r->summary, *c), digits) << "</td>";
    }
    std::string flags;
    if (!r->error.empty()) flags = r->error;
    for (const std::string& f : r->flags) flags += (flags.empty() ? "" : "; ") + f;
    out << "<td class='flags'>" << Html(flags) << "</td></tr>\n";
  }
  out << "</table></div>\n";

  // Angle cycles overlaid per condition.
  std::string group_column = "subject";
  for (const std::string& f : manifest.free_columns) {
    if (f == "condition") group_column = f;
  }
  std::map<std::string, std::vector<std::pair<std::string, Curves>>> groups;
  for (const StudyTrialResult& r : results) {
    if (r.status != "ok") continue;
    std::string group = StudySubjectName(r.trial);
    for (const auto& [name, value] : r.trial.free) {
      if (name == group_column) group = value;
    }
    Curves c = ReadCycles(r.dir / "cycles.csv");
    if (!c.empty()) groups[group].push_back({r.trial.id, c});
  }
  out << "<h2 id='curves'>Angle cycles per " << Html(group_column) << "</h2>\n"
      << "<p>Mean over each trial's whole strides; one colour per trial, solid the first leg, "
         "dashed the other (hover a line for its trial and leg).</p>\n";
  for (const auto& [group, trials] : groups) {
    out << "<h3>" << Html(group_column) << " = " << Html(group) << " (" << trials.size()
        << " trials)</h3><p>";
    for (std::size_t k = 0; k < trials.size(); ++k) {
      out << "<span style='color:" << kPalette[k % 10] << "'>■ " << Html(trials[k].first)
          << "</span> ";
    }
    out << "</p><div class='curves'>";
    for (int j = 0; j < 3; ++j) out << CurvesSvg(trials, j);
    out << "</div>\n";
  }
  out << "</body></html>\n";
  return out.str();
}

}  // namespace gaitkit
