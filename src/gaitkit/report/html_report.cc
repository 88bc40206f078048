#include "gaitkit/report/html_report.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <opencv2/core/persistence.hpp>
#include <sstream>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/report/overlay_stills.h"
#include "gaitkit/report/source_paper.h"
#include "gaitkit/report/trial_folder.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

// Every figure the report can draw, in page order (the figure builders' ids).
const std::vector<std::string> kFigureIds = {
    "joint_angles",     "footfall",         "stick_figures",   "workspace",
    "hip_height_speed", "energy_over_time", "work_per_stride", "power_vs_paper",
    "marker_quality",   "fit_residuals"};

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "—";  // not measured (an empty cell)
  return FormatFixed(v, decimals);
}

// A number from summary.json, tagged with its key and the decimals shown, or an em dash
// (tagged too) when the value is null or absent.
class SummaryNumbers {
 public:
  explicit SummaryNumbers(const nlohmann::json& summary) : summary_(summary) {}
  std::string operator()(const std::string& key, int decimals, double scale = 1) const {
    const std::optional<double> v = JsonNumberAt(summary_, key);
    std::string attrs = " class=\"num\" data-key=\"" + key + "\" data-decimals=\"" +
                        std::to_string(decimals) + "\"";
    if (scale != 1) attrs += " data-scale=\"" + Fixed(scale, 0) + "\"";
    if (!v) return "<span" + attrs + " data-null=\"1\">—</span>";
    return "<span" + attrs + ">" + Fixed(*v * scale, decimals) + "</span>";
  }
  // "mean ± sd" for a key and its _sd sibling (the _sd goes before the unit suffix).
  std::string MeanSd(const std::string& key, const std::string& sd_key, int decimals) const {
    const std::string sd = (*this)(sd_key, decimals);
    return (*this)(key, decimals) + (JsonNumberAt(summary_, sd_key) ? " ± " + sd : "");
  }

 private:
  const nlohmann::json& summary_;
};

// What each of the pipeline's warnings means for the numbers.
std::string WarningMeaning(const std::string& w) {
  auto has = [&](const char* s) { return w.find(s) != std::string::npos; };
  if (has("never touched down"))
    return "That foot has no stance: its strides, duty factor and the trial's double support are "
           "not measured, and the footfall diagram shows an empty row for it.";
  if (has("matched nothing"))
    return "That marker gives no position in any frame: where it is its leg's hip, the other "
           "leg's hip marker stands in for it (fit.json says so); if it should be visible, check "
           "its colour rule in the subject file.";
  if (has("never lifted off"))
    return "That foot stood the whole clip: it gives no stride, and the trial's means rest on "
           "the other legs.";
  if (has("no measured contact time"))
    return "Eq. 9 needs the contact time: the metabolic power and the efficiency are not given.";
  if (has("mechanical power"))
    return "The mechanical power is not a per-stride mean: compare it with the paper's values "
           "with care.";
  if (has("whole stride") || has("fewer than 2"))
    return "The means rest on fewer than two strides: no SD or interval, and the Table 1 row "
           "is not a trial average.";
  if (has("tracked fraction") || has("tracked"))
    return "Many marker-frames were missing: the angles there come from the fit's smoothness "
           "prior (shaded in the residual figure), and strides whose events fall in a gap are "
           "dropped.";
  if (has("fit residual"))
    return "The leg model does not fit the markers well: link lengths, angles and everything "
           "computed from them (energy, power) may be wrong. Check the subject file, the "
           "markers' lateral offsets and the calibration.";
  if (has("dropped"))
    return "Some strides were cut by the clip's ends or hidden: they are not in the means.";
  if (has("smoother") || has("energy"))
    return "The energy values may be off: see the energy section.";
  return "Check the figures this concerns before using the numbers.";
}

std::string SummaryDate(const fs::path& summary) {
  struct stat info {};
  if (stat(summary.c_str(), &info) != 0) return "unknown";
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&info.st_mtime));
  return b;
}

std::string FigureHtml(const ReportFigure& f) {
  std::ostringstream h;
  h << "<figure class=\"plot\" id=\"fig-" << f.id << "\" data-figure=\"" << f.id << "\">\n"
    << "<figcaption><b>" << Escape(f.title) << ".</b> " << Escape(f.caption);
  if (f.Drawn()) h << " <a href=\"figures/" << f.id << ".svg\">figures/" << f.id << ".svg</a>";
  h << "</figcaption>\n";
  if (f.Drawn()) {
    h << InlineSvg(f.svg, f.id + "_") << "\n";
  } else {
    h << "<p class=\"left-out\">Left out: " << Escape(f.left_out) << "</p>\n";
  }
  h << "</figure>\n";
  return h.str();
}

void Table1Section(const TrialFolder& t, const SummaryNumbers& num, std::ostringstream& h) {
  h << "<section id=\"table1\"><h2>Table 1: the trial beside the source paper</h2>\n"
    << "<table class=\"data\"><tr><th></th><th>step length (mm)</th><th>step frequency (Hz)</th>"
       "<th>step velocity (mm/s)</th><th>mass (g)</th><th>strides</th></tr>\n"
    << "<tr class=\"ours\"><td>this trial</td><td>"
    << num.MeanSd("table1.step_length_mm", "table1.step_length_sd_mm", 1) << "</td><td>"
    << num.MeanSd("table1.step_frequency_hz", "table1.step_frequency_sd_hz", 3) << "</td><td>"
    << num.MeanSd("table1.step_velocity_mm_s", "table1.step_velocity_sd_mm_s", 1) << "</td><td>"
    << num("table1.mass_g", 0) << "</td><td>" << num("table1.strides", 0) << "</td></tr>\n";
  for (const PaperGaitRow& r : PaperGaitRows()) {
    h << "<tr class=\"paper\"><td>paper: " << Escape(r.name) << "</td><td>"
      << Fixed(r.step_length_mm, 1) << "</td><td>" << Fixed(r.step_frequency_hz, 3) << "</td><td>"
      << Fixed(r.step_velocity_mm_s, 1) << "</td><td>" << Fixed(r.mass_g, 1)
      << "</td><td></td></tr>\n";
  }
  h << "</table>\n<p class=\"note\">" << Escape(t.summary["table1"].value("definitions", ""))
    << ". Paper rows as printed (Table 1 tests; Fujita's 40 doves, Table 5, mass Table 6).</p>\n";

  // The strides table: each whole stride, then the trial's mean, SD and 95 % interval.
  h << "<h3>Strides</h3>\n";
  if (!t.strides) {
    h << "<p class=\"left-out\">Left out: " << Escape(t.Reason("strides.csv")) << "</p>\n";
  } else {
    struct Column {
      const char* csv;
      const char* head;
      int decimals;
      const char* key;  // summary.json "gait" key of its mean (its SD: key + "_sd")
      const char* unit_suffix;
    };
    const Column columns[] = {
        {"stride_length_mm", "length (mm)", 1, "stride_length", "_mm"},
        {"stride_duration_s", "duration (s)", 3, "stride_duration", "_s"},
        {"stride_frequency_hz", "frequency (Hz)", 3, "stride_frequency", "_hz"},
        {"stance_s", "stance (s)", 3, "stance", "_s"},
        {"swing_s", "swing (s)", 3, "swing", "_s"},
        {"duty_factor", "duty factor", 3, "duty_factor", ""},
        {"double_support_fraction", "double support", 3, "double_support_fraction", ""},
        {"velocity_mm_s", "velocity (mm/s)", 1, "velocity", "_mm_s"}};
    const bool has_status = t.strides->Has("status");
    h << "<table class=\"data\" id=\"strides\"><tr><th>leg</th><th>stride</th><th>touchdown (s)"
         "</th><th>lift-off (s)</th>";
    for (const Column& c : columns) h << "<th>" << c.head << "</th>";
    if (has_status) h << "<th>status</th>";
    h << "</tr>\n";
    for (std::size_t r = 0; r < t.strides->Rows(); ++r) {
      h << "<tr><td>" << Escape(t.strides->Text(r, "leg")) << "</td><td>"
        << Escape(t.strides->Text(r, "stride")) << "</td><td>"
        << Fixed(t.strides->Number(r, "touchdown_s"), 3) << "</td><td>"
        << Fixed(t.strides->Number(r, "liftoff_s"), 3) << "</td>";
      for (const Column& c : columns) h << "<td>" << Fixed(t.strides->Number(r, c.csv), c.decimals) << "</td>";
      if (has_status) h << "<td>" << Escape(t.strides->Text(r, "status")) << "</td>";
      h << "</tr>\n";
    }
    const std::optional<double> n = JsonNumberAt(t.summary, "gait.strides");
    for (const char* stat : {"mean", "SD", "95 % CI ±"}) {
      h << "<tr class=\"stat\"><td colspan=\"4\">" << stat << "</td>";
      for (const Column& c : columns) {
        const std::string mean_key = std::string("gait.") + c.key + c.unit_suffix;
        const std::string sd_key = std::string("gait.") + c.key + "_sd" + c.unit_suffix;
        h << "<td>";
        if (std::string(stat) == "mean") {
          h << num(mean_key, c.decimals);
        } else if (std::string(stat) == "SD") {
          h << num(sd_key, c.decimals);
        } else {
          // Student's t interval of the mean: t(0.975, n − 1) × SD ÷ √n.
          const std::optional<double> sd = JsonNumberAt(t.summary, sd_key);
          if (sd && n && *n >= 2) {
            h << Fixed(StudentT975(static_cast<int>(*n) - 1) * *sd / std::sqrt(*n), c.decimals);
          } else {
            h << "—";
          }
        }
        h << "</td>";
      }
      if (has_status) h << "<td></td>";
      h << "</tr>\n";
    }
    h << "</table>\n<p class=\"note\">Means and SD from summary.json over "
      << num("gait.strides", 0) << " whole strides of all legs ("
      << num("gait.dropped_strides", 0)
      << " partial or unobserved dropped); the interval is Student's t over those strides.</p>\n";
  }
  h << "</section>\n";
}

void EnergyTable(const SummaryNumbers& num, std::ostringstream& h) {
  const std::vector<PaperEnergyRow> paper = PaperEnergyRows();
  h << "<table class=\"data\" id=\"energy-table\"><tr><th></th><th>mean KE (mJ)</th>"
       "<th>mechanical power (mW)</th><th>contact time (s)</th><th>metabolic power (W)</th>"
       "<th>efficiency (%)</th></tr>\n<tr class=\"ours\"><td>this trial</td><td>"
    << num("energy.mean_kinetic_energy_mj", 1) << "</td><td>"
    << num.MeanSd("energy.mechanical_power_mw", "energy.mechanical_power_sd_mw", 0) << "</td><td>"
    << num("energy.contact_time_s", 3) << "</td><td>" << num("energy.metabolic_power_w", 2)
    << "</td><td>" << num("energy.efficiency", 1) << "</td></tr>\n";
  for (const PaperEnergyRow& r : paper) {
    h << "<tr class=\"paper\"><td>paper: " << r.gait << " walk</td><td>"
      << Fixed(r.kinetic_energy_mj, 1) << "</td><td>" << Fixed(r.mechanical_power_mw, 0)
      << "</td><td>" << Fixed(r.contact_time_s, 3) << "</td><td>" << Fixed(r.metabolic_power_w, 2)
      << "</td><td>" << Fixed(r.efficiency_percent, 1) << "</td></tr>\n";
  }
  h << "</table>\n";
}

// The calibration behind every millimetre: camera.yaml's RMS and coverage, plane.yaml's RMS
// and its scale at the image centre. summary.json names the files (runs from a video or pixel
// points); without them the table says why.
void CalibrationTable(const TrialFolder& t, std::ostringstream& h) {
  const std::string camera = t.summary.value("camera", ""), plane = t.summary.value("plane", "");
  h << "<h3>Calibration</h3>\n";
  if (camera.empty() || plane.empty()) {
    h << "<p class=\"left-out\">Left out: summary.json names no camera.yaml and plane.yaml "
         "(points imported in plane millimetres, or an older gaitkit).</p>\n";
    return;
  }
  h << "<table class=\"data\" id=\"calibration\">";
  try {
    cv::FileStorage fs(camera, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
    Check(fs.isOpened(), camera + ": cannot be read");
    h << "<tr><td>camera.yaml</td><td>" << Escape(camera) << "</td></tr>"
      << "<tr><td>intrinsic RMS reprojection error</td><td>"
      << Fixed(static_cast<double>(fs["avg_reprojection_error"]), 3)
      << " px</td></tr><tr><td>image coverage of the board views</td><td>"
      << Fixed(100 * static_cast<double>(fs["image_coverage"]), 0) << " %</td></tr>";
  } catch (const std::exception& e) {
    h << "<tr><td>camera.yaml</td><td class=\"left-out\">" << Escape(e.what()) << "</td></tr>";
  }
  try {
    const WalkingPlane p = ReadPlaneFile(plane);
    // The plane's scale: the plane distance between two points half a pixel either side of
    // the image centre (as `gaitkit calibrate plane` prints it).
    const Eigen::Vector2d centre(p.camera.width_px / 2.0, p.camera.height_px / 2.0);
    const double mm_per_px = (p.PixelToPlane(centre + Eigen::Vector2d(0.5, 0)) -
                              p.PixelToPlane(centre - Eigen::Vector2d(0.5, 0)))
                                 .norm() * 1e3;
    h << "<tr><td>plane.yaml</td><td>" << Escape(plane) << "</td></tr>"
      << "<tr><td>plane board RMS reprojection error</td><td>" << Fixed(p.reprojection_rms_px, 3)
      << " px (" << p.corners << " corners)</td></tr><tr><td>scale of the walking plane</td><td>"
      << Fixed(mm_per_px, 3) << " mm per px at the image centre</td></tr>";
  } catch (const std::exception& e) {
    h << "<tr><td>plane.yaml</td><td class=\"left-out\">" << Escape(e.what()) << "</td></tr>";
  }
  h << "</table>\n";
}

constexpr const char* kStyle = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:0 auto;max-width:1060px;padding:12px 20px;color:#222;font-size:14px}
h1{font-size:22px;margin:8px 0}h2{font-size:18px;border-bottom:2px solid #1f77b4;padding-bottom:2px;margin-top:28px}h3{font-size:15px}
table.data{border-collapse:collapse;margin:6px 0;font-size:13px}table.data td,table.data th{border:1px solid #ccc;padding:2px 7px;text-align:right}
table.data td:first-child,table.data th:first-child{text-align:left}tr.ours{background:#e8f1fa;font-weight:bold}tr.paper{color:#555}tr.stat{background:#f4f4f4;font-style:italic}
table.meta td{padding:1px 10px 1px 0;vertical-align:top}
.warnings{border:2px solid #c00;background:#fff0f0;padding:8px 14px;margin:10px 0}.warnings h2{border:none;color:#b00;margin:4px 0}
.warnings li{margin:4px 0}.meaning{color:#444}.ok{border:2px solid #2ca02c;background:#f0fff0;padding:6px 14px}
figure.plot{margin:14px 0;page-break-inside:avoid}figure.plot svg{width:100%;height:auto;display:block}
figcaption{font-size:13px;margin-bottom:4px}.left-out{color:#b00;font-style:italic}.note{font-size:12px;color:#555}
.stills{display:flex;gap:8px;flex-wrap:wrap}.stills figure{margin:0;flex:1;min-width:300px}.stills img{width:100%}
)";

}  // namespace

std::vector<std::string> ReportFileNames() {
  std::vector<std::string> names = {"report.html"};
  for (const std::string& id : kFigureIds) names.push_back("figures/" + id + ".svg");
  return names;
}

TrialReport BuildTrialReport(const fs::path& dir, const std::function<void()>& overlay_ready) {
  TrialFolder t = ReadTrialFolder(dir);
  const SummaryNumbers num(t.summary);
  TrialReport report;
  for (auto family : {KinematicsFigures, EnergyFigures, QualityFigures}) {
    for (ReportFigure& f : family(t)) report.figures.push_back(std::move(f));
  }
  DrawFigures(&report.figures);
  for (const ReportFigure& f : report.figures) {
    if (!f.Drawn()) report.notes.push_back("figure '" + f.title + "' left out: " + f.left_out);
  }
  if (overlay_ready) {
    overlay_ready();
    FindOverlay(dir, &t);
  }
  std::vector<OverlayStill> stills;
  std::string stills_reason;
  try {
    stills = OverlayStills(t);
  } catch (const std::exception& e) {
    stills_reason = e.what();
    report.notes.push_back("overlay frames left out: " + stills_reason);
  }
  auto figure = [&](const std::string& id) {
    for (const ReportFigure& f : report.figures) {
      if (f.id == id) return FigureHtml(f);
    }
    return std::string();
  };

  const nlohmann::json& s = t.summary;
  std::ostringstream h;
  const std::string video = s.value("video", "");
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>gaitkit report: "
    << Escape(video.empty() ? s.value("markers", "trial") : video) << "</title>\n<style>" << kStyle
    << "</style></head><body>\n";
  // 1. Header and warnings.
  h << "<header id=\"header\"><h1>gaitkit trial report</h1>\n<table class=\"meta\">"
    << "<tr><td>video</td><td>" << Escape(video.empty() ? "(points imported)" : video)
    << "</td></tr><tr><td>markers</td><td>" << Escape(s.value("markers", "")) << "</td></tr>"
    << "<tr><td>subject</td><td>" << Escape(s.value("subject", "")) << "</td></tr>"
    << "<tr><td>frames</td><td>" << num("frames", 0) << " at " << num("fps", 2)
    << " fps, walking " << Escape(s.value("direction", "?")) << "</td></tr>"
    << "<tr><td>date</td><td>" << SummaryDate(dir / "summary.json")
    << " (summary.json written)</td></tr><tr><td>gaitkit</td><td>"
    << Escape(s.value("gaitkit_version", "?")) << " (trial), " << GAITKIT_VERSION
    << " (this report)</td></tr></table></header>\n";
  std::vector<std::string> warnings;
  if (s.contains("quality") && s["quality"].contains("warnings")) {
    for (const auto& w : s["quality"]["warnings"]) {
      if (w.is_string()) warnings.push_back(w.get<std::string>());
    }
  }
  if (warnings.empty() && report.notes.empty()) {
    h << "<section id=\"warnings\" class=\"ok\" data-warnings=\"0\">No warnings: every stage "
         "ran within its quality thresholds, and every figure is drawn.</section>\n";
  } else {
    h << "<section id=\"warnings\" class=\"warnings\" data-warnings=\"" << warnings.size()
      << "\"><h2>Warnings (" << warnings.size() << ")</h2>\n<ul>\n";
    for (const std::string& w : warnings) {
      h << "<li class=\"warning\"><b>" << Escape(w) << "</b><br><span class=\"meaning\">"
        << Escape(WarningMeaning(w)) << "</span></li>\n";
    }
    for (const std::string& n : report.notes) {
      h << "<li class=\"report-note\">" << Escape(n) << "</li>\n";
    }
    h << "</ul></section>\n";
  }
  // 2. Table 1 and the strides.
  Table1Section(t, num, h);
  // 3-6. Kinematics.
  h << "<section id=\"kinematics\"><h2>Kinematics</h2>\n";
  for (const char* id : {"joint_angles", "footfall", "stick_figures", "workspace",
                         "hip_height_speed"})
    h << figure(id);
  h << "</section>\n";
  // 7. Energy.
  h << "<section id=\"energy\"><h2>Energy</h2>\n";
  EnergyTable(num, h);
  h << "<p class=\"note\">" << Escape(s.contains("energy") ? s["energy"].value("definitions", "") : "")
    << ". Smoother: Savitzky-Golay, " << num("energy.smoother.window_frames", 0) << " frames, -3 dB at "
    << num("energy.smoother.cutoff_hz", 1) << " Hz.</p>\n";
  for (const char* id : {"energy_over_time", "work_per_stride", "power_vs_paper"}) h << figure(id);
  h << "</section>\n";
  // 8. Quality.
  h << "<section id=\"quality\"><h2>Quality</h2>\n<table class=\"data\"><tr><td>marker-frames "
       "tracked</td><td>"
    << num("quality.tracked_fraction", 1, 100) << " %</td></tr><tr><td>fit RMS</td><td>"
    << num("quality.fit_rms_mm", 2) << " mm</td></tr><tr><td>whole strides used / dropped</td><td>"
    << num("quality.strides_used", 0) << " / " << num("quality.strides_dropped", 0)
    << "</td></tr><tr><td>floor tilt</td><td>" << num("gait.floor.tilt_deg", 2) << " ± "
    << num("gait.floor.tilt_sd_deg", 2) << " deg</td></tr></table>\n<p class=\"note\">"
    << Escape(s.contains("quality") ? s["quality"].value("thresholds", "") : "") << "</p>\n";
  for (const char* id : {"marker_quality", "fit_residuals"}) h << figure(id);
  CalibrationTable(t, h);
  h << "</section>\n";
  // 9. Frames.
  h << "<section id=\"frames\"><h2>Frames of overlay.mp4</h2>\n";
  if (stills.empty()) {
    h << "<p class=\"left-out\">Left out: " << Escape(stills_reason) << "</p>\n";
  } else {
    h << "<div class=\"stills\">\n";
    for (const OverlayStill& still : stills) {
      h << "<figure class=\"still\"><img alt=\"" << still.label << "\" src=\"data:image/jpeg;base64,"
        << still.jpeg_base64 << "\"><figcaption>" << still.label << " of leg " << Escape(still.leg)
        << ": frame " << still.frame << ", " << Fixed(still.time_s, 3)
        << " s (stance green, swing orange)</figcaption></figure>\n";
    }
    h << "</div>\n";
  }
  h << "</section>\n<footer class=\"note\"><p>Definitions: "
    << Escape(s.contains("gait") ? s["gait"].value("definitions", "") : "")
    << ".</p><p>Figures drawn by gnuplot; this page needs no network and no script.</p>"
       "</footer>\n</body></html>\n";
  report.html = h.str();
  return report;
}

std::vector<fs::path> WriteReport(const fs::path& trial_dir, const fs::path& out_dir) {
  const TrialReport report = BuildTrialReport(trial_dir);
  std::error_code ec;
  fs::create_directories(out_dir / "figures", ec);
  Check(!ec, (out_dir / "figures").string() + ": cannot create the folder: " + ec.message());
  // The figures first and the page last, so a page never points at figures not yet there.
  std::vector<fs::path> written = {out_dir / "report.html"};
  for (const ReportFigure& f : report.figures) {
    const fs::path p = out_dir / "figures" / (f.id + ".svg");
    if (f.Drawn()) {
      WriteFileAtomically(p, f.svg, true);
      written.push_back(p);
    } else {
      fs::remove(p, ec);  // a figure left out now must not keep an older drawing
    }
  }
  WriteFileAtomically(out_dir / "report.html", report.html, true);
  return written;
}

}  // namespace gaitkit
