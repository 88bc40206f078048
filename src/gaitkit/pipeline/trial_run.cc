#include "gaitkit/pipeline/trial_run.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gaitkit/camera/scale_plane.h"
#include "gaitkit/gait/cycle_normalization.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/marker_source.h"
#include "gaitkit/pipeline/overlay_video.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/config/trial_config.h"
#include "gaitkit/pipeline/track_run.h"
#include "gaitkit/pipeline/treadmill_summary.h"
#include "gaitkit/pipeline/trial_energy.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

// Quality thresholds for summary.json's warnings (stated there too).
// Markers hidden by the body or the other leg count as not tracked: the bundled samples show
// 72-88 % of marker-frames, so only under 60 % says the tracking itself is failing.
constexpr double kLowTrackedFraction = 0.6;
constexpr double kHighFitRmsFactor = 3.0;  // fit RMS over 3 × the markers' sigma

}  // namespace

void RunOptions::Check() const {
  gaitkit::Check(video.empty() != markers.empty(),
                 "run: give either --video (track it) or --markers (existing points), not both");
  if (!video.empty()) {
    gaitkit::Check(!camera.empty() && !plane.empty(),
                   "run: --video needs --camera camera.yaml and --plane plane.yaml");
  }
  gaitkit::Check(camera.empty() == plane.empty(),
                 "run: --camera and --plane go together (the plane is calibrated with the camera)");
  gaitkit::Check(!out_dir.empty(), "run: -o DIR is required");
}

RunResult RunTrial(const RunOptions& options) {
  options.Check();
  const bool from_video = !options.video.empty();
  std::vector<fs::path> outputs;
  for (const char* name : {"markers.csv", "joints.csv", "fit.json", "strides.csv", "cycles.csv",
                           "energy.csv", "summary.json"}) {
    outputs.push_back(options.out_dir / name);
  }
  if (from_video) outputs.push_back(options.out_dir / "track.json");
  // The overlay draws the fit on the video's own frames: not with a frame range (yet).
  const bool overlay = from_video && options.overlay && !options.first_frame;
  if (overlay) outputs.push_back(options.out_dir / "overlay.mp4");
  // Reading markers.csv from the output folder itself rewrites nothing there.
  std::error_code same_ec;
  const bool markers_in_place =
      !from_video && fs::equivalent(options.markers, options.out_dir / "markers.csv", same_ec);
  if (!options.force) {
    for (const fs::path& p : outputs) {
      if (markers_in_place && p.filename() == "markers.csv") continue;
      gaitkit::Check(!fs::exists(p), p.string() + ": already exists; pass --force to overwrite it");
    }
  }

  const Subject subject = LoadSubject(options.subject);
  std::optional<WalkingPlane> plane;
  if (!options.camera.empty()) plane = ReadCameraAndPlane(options.camera, options.plane);

  RunResult result;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    result.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - clock).count());
    clock = now;
  };

  // Track (or import), fit, gait, energy: all in memory first.
  std::vector<MarkerRow> rows;
  std::vector<std::string> warnings;
  TrackReport track;
  double tracked_fraction = 0;
  if (from_video) {
    rows = TrackVideo(subject, *plane, options.video, &track);
    tracked_fraction = track.tracked_fraction;
    warnings.insert(warnings.end(), track.warnings.begin(), track.warnings.end());
  } else {
    MarkerSourceOptions source;
    source.file = options.markers;
    source.mapping_file = options.mapping;
    source.plane = plane;
    source.fps = options.fps;
    MarkerSourceReport report;
    rows = LoadMarkerSource(subject, source, &report);
    tracked_fraction = report.visible_fraction;
    warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
  }
  if (options.first_frame) {
    // The frame range: frames renumbered from 0, times kept.
    std::vector<MarkerRow> kept;
    int frames_in = 0;
    for (MarkerRow r : rows) {
      frames_in = std::max(frames_in, r.frame + 1);
      if (r.frame < *options.first_frame || r.frame > *options.last_frame) continue;
      r.frame -= *options.first_frame;
      kept.push_back(std::move(r));
    }
    gaitkit::Check(!kept.empty(), "frames: the range [" + std::to_string(*options.first_frame) +
                                      ", " + std::to_string(*options.last_frame) +
                                      "] holds no frame of the trial (it has " +
                                      std::to_string(frames_in) + ")");
    rows = std::move(kept);
  }
  lap(from_video ? "track" : "import");
  TrialFit fit = FitTrial(subject, rows, subject.fit);
  lap("fit");
  warnings.insert(warnings.end(), fit.warnings.begin(), fit.warnings.end());

  GaitInput gait_input;
  TreadmillEstimate belt;
  const GaitAnalysis gait =
      AnalyseTrialGait(subject, rows, &fit, &gait_input, options.treadmill, &belt);
  warnings.insert(warnings.end(), gait.warnings.begin(), gait.warnings.end());
  // A stated incline: the levelled frame is the ramp's; the energy model takes true vertical.
  std::vector<Eigen::Vector2d> energy_hip_m = gait.hip_m;
  if (options.incline_deg) {
    const double incline = *options.incline_deg * kDegToRad;
    const double tilt = gait.floor.TiltRad();
    if (!gait.floor.determined || std::abs(tilt - incline) > 1.0 * kDegToRad) {
      char w[240];
      std::snprintf(w, sizeof w,
                    "incline: the floor line's fitted tilt is %.2f deg%s, the trial file states "
                    "%.2f deg (more than 1 deg apart: a wrong incline or plane calibration?)",
                    tilt * kRadToDeg, gait.floor.determined ? "" : " (undetermined)",
                    *options.incline_deg);
      warnings.push_back(w);
    }
    const Eigen::Rotation2Dd to_vertical(incline);
    for (Eigen::Vector2d& p : energy_hip_m) p = to_vertical * p;
  }

  lap("gait");
  std::vector<StrideWindow> windows;
  for (const Stride& s : gait.strides) windows.push_back({s.touchdown_s, s.next_touchdown_s});
  const double contact_time =
      std::isfinite(gait.summary.stance_s.mean) ? gait.summary.stance_s.mean : 0.0;
  const TrialEnergy energy = ComputeTrialEnergy(subject, fit, energy_hip_m, windows, contact_time);
  warnings.insert(warnings.end(), energy.warnings.begin(), energy.warnings.end());

  lap("energy");
  const nlohmann::json fit_json = TrialFitJson(subject, fit);
  const double fit_rms_mm = fit_json.value("fit_rms_mm", 0.0);
  if (tracked_fraction < kLowTrackedFraction) {
    char w[160];
    std::snprintf(w, sizeof w, "low tracked fraction: %.1f %% of marker-frames were seen",
                  100 * tracked_fraction);
    warnings.push_back(w);
  }
  if (fit_rms_mm > kHighFitRmsFactor * subject.fit.marker_sigma_m * kMToMm) {
    char w[200];
    std::snprintf(w, sizeof w,
                  "high fit residual: %.2f mm RMS, over %.0f × the markers' %.2f mm sigma "
                  "(wrong subject file, lateral offsets or calibration?)",
                  fit_rms_mm, kHighFitRmsFactor, subject.fit.marker_sigma_m * kMToMm);
    warnings.push_back(w);
  }

  // summary.json (DESIGN.md §4).
  nlohmann::json s;
  s["gaitkit_version"] = GAITKIT_VERSION;
  s["subject"] = options.subject.string();
  s["video"] = from_video ? options.video.string() : "";
  s["markers"] = from_video ? (options.out_dir / "markers.csv").string() : options.markers.string();
  const double fps = fit.time_s.size() > 1
                         ? (fit.time_s.size() - 1) / (fit.time_s.back() - fit.time_s.front())
                         : 0.0;
  s["fps"] = from_video ? track.fps : fps;
  s["frames"] = fit.time_s.size();
  s["direction"] = fit.right_to_left ? "left" : "right";
  for (const auto& [leg, lengths] : fit_json["legs"].items()) {
    s["link_lengths_mm"][leg] = lengths["link_lengths_mm"];
    s["link_lengths_sd_mm"][leg] = lengths["link_lengths_sd_mm"];
  }
  const nlohmann::json gait_json =
      GaitSummaryJson(gait, MakeTable1Row(gait.summary, subject.mass_kg));
  s["gait"] = gait_json["gait"];
  s["treadmill"] = TreadmillJson(belt);
  if (belt.treadmill) {
    s["gait"]["definitions"] =
        s["gait"]["definitions"].get<std::string>() + kTreadmillGaitDefinitions;
  }
  if (options.incline_deg) {
    s["incline"] = {
        {"stated_deg", *options.incline_deg},
        {"fitted_tilt_deg", gait.floor.TiltRad() * kRadToDeg},
        {"definitions",
         "strides and lengths are along the levelled floor (the ramp); the energy model's hip "
         "path is the levelled one turned back by the stated incline, so gravity is true "
         "vertical; a warning when the fitted tilt is more than 1 deg from the stated one"}};
  }
  if (!options.trial.is_null()) s["trial"] = options.trial;
  if (plane) {
    s["calibration"] = {{"method", IsScaleOnly(*plane) ? "scale_only" : "board"},
                        {"plane", plane->board_spec}};
    if (IsScaleOnly(*plane)) {
      s["calibration"]["uncorrected"] = ScaleOnlyLimitations(*plane);
      warnings.push_back(ScaleOnlyLimitations(*plane));
      s["quality"]["warnings"] = warnings;
    }
  }
  for (std::size_t l = 0; l < fit.legs.size(); ++l) {
    double kmin = 1e9, kmax = -1e9, amin = 1e9, amax = -1e9;
    for (const Eigen::Vector3d& q : fit.legs[l].q) {
      kmin = std::min(kmin, q[1] * kRadToDeg), kmax = std::max(kmax, q[1] * kRadToDeg);
      amin = std::min(amin, q[2] * kRadToDeg), amax = std::max(amax, q[2] * kRadToDeg);
    }
    s["angles_deg"][fit.legs[l].leg] = {{"knee", {{"min", kmin}, {"max", kmax}}},
                                        {"ankle", {{"min", amin}, {"max", amax}}}};
  }
  s["energy"] = EnergyJson(energy);
  if (belt.treadmill) {
    s["energy"]["definitions"] =
        s["energy"]["definitions"].get<std::string>() + kTreadmillEnergyDefinitions;
  }
  s["table1"] = gait_json["table1"];
  s["quality"] = {
      {"tracked_fraction", tracked_fraction},
      {"fit_rms_mm", NumberOrNull(fit_rms_mm)},
      {"strides_used", gait.strides.size()},
      {"strides_dropped", gait.dropped_strides},
      {"warnings", warnings},
      {"thresholds",
       "warnings for fewer than 2 whole strides, under 60 % of marker-frames "
       "tracked (hidden markers count as untracked), and a fit RMS over 3 × the markers' sigma"}};

  result.summary = s;
  result.warnings = warnings;
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  gaitkit::Check(!ec,
                 options.out_dir.string() + ": cannot create the output folder: " + ec.message());
  auto write = [&](const char* name, const std::string& content) {
    WriteFileAtomically(options.out_dir / name, content,
                        options.force || (markers_in_place && std::string(name) == "markers.csv"));
    result.files.push_back((options.out_dir / name).string());
  };
  if (!markers_in_place) write("markers.csv", MarkersCsv(rows));
  if (from_video) {
    nlohmann::json t = {{"video", options.video.string()},
                        {"frames_read", track.frames_read},
                        {"frames_expected", track.frames_expected},
                        {"fps", track.fps},
                        {"tracked_fraction", track.tracked_fraction},
                        {"warnings", track.warnings}};
    write("track.json", t.dump(2) + "\n");
  }
  write("joints.csv", JointsCsv(TrialJointRows(fit)));
  write("fit.json", fit_json.dump(2) + "\n");
  write("strides.csv", StridesCsv(gait));
  write("cycles.csv", CyclesCsv(NormaliseCycles(gait_input, gait)));
  write("energy.csv", EnergyCsv(subject, fit, energy));
  write("summary.json", s.dump(2) + "\n");
  lap("write");
  if (overlay) {
    WriteOverlayVideo(subject, *plane, fit, rows, options.video, options.out_dir / "overlay.mp4",
                      options.force, &belt);
    result.files.push_back((options.out_dir / "overlay.mp4").string());
    lap("overlay");
  }
  return result;
}

RunOptions WithTrialFile(const fs::path& trial_yaml, const RunOptions& cli,
                         bool cli_treadmill) {
  const TrialConfig trial = LoadTrialConfig(trial_yaml);
  RunOptions o = cli;
  auto pick = [](const fs::path& from_cli, const fs::path& from_trial) {
    return from_cli.empty() ? from_trial : from_cli;
  };
  o.subject = pick(cli.subject, trial.subject);
  o.camera = pick(cli.camera, trial.camera);
  o.plane = pick(cli.plane, trial.plane);
  // One source of points: a video or markers on the command line replaces the trial's.
  if (cli.video.empty() && cli.markers.empty()) o.video = trial.video, o.markers = trial.markers;
  o.mapping = pick(cli.mapping, trial.mapping);
  if (!cli.fps) o.fps = trial.fps;
  if (!cli_treadmill) o.treadmill = trial.treadmill;
  if (!cli.incline_deg) o.incline_deg = trial.incline_deg;
  if (!cli.first_frame) o.first_frame = trial.first_frame, o.last_frame = trial.last_frame;
  gaitkit::Check(!o.subject.empty(), trial_yaml.string() +
                                         ": subject: missing (give it in the trial file or "
                                         "with --subject)");
  o.trial = {{"file", trial_yaml.string()},
             {"contents", trial.text},
             {"notes", trial.notes},
             {"resolved",
              {{"subject", o.subject.string()},
               {"camera", o.camera.string()},
               {"plane", o.plane.string()},
               {"video", o.video.string()},
               {"markers", o.markers.string()},
               {"fps", o.fps ? nlohmann::json(*o.fps) : nlohmann::json()},
               {"treadmill", o.treadmill.mode == TreadmillMode::kAuto   ? nlohmann::json("auto")
                             : o.treadmill.mode == TreadmillMode::kNone ? nlohmann::json("none")
                                                                        : nlohmann::json(
                                                                              {{"belt_speed_mm_s",
                                                                                o.treadmill.given_belt_speed_m_s *
                                                                                    kMToMm}})},
               {"incline_deg", o.incline_deg ? nlohmann::json(*o.incline_deg) : nlohmann::json()},
               {"frames", o.first_frame ? nlohmann::json({*o.first_frame, *o.last_frame})
                                        : nlohmann::json()}}},
             {"definitions",
              "the trial file as read; command-line options override it; resolved: what was "
              "used"}};
  return o;
}

std::string SummaryText(const nlohmann::json& s) {
  auto num = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
  };
  std::ostringstream out;
  char line[320];
  std::snprintf(
      line, sizeof line, "%s: %d frames at %.1f fps, walking %s, %d whole strides\n",
      s.value("video", "").empty() ? s.value("markers", "").c_str() : s.value("video", "").c_str(),
      s.value("frames", 0), num(s, "fps"), s.value("direction", "?").c_str(),
      s["gait"].value("strides", 0));
  out << line;
  const nlohmann::json& t = s["table1"];
  const nlohmann::json& g = s["gait"];
  out << "Table 1 row   step length   step frequency   step velocity   mass\n";
  std::snprintf(line, sizeof line,
                "              %7.1f mm    %6.3f Hz        %7.1f mm/s    %.0f g\n",
                num(t, "step_length_mm"), num(t, "step_frequency_hz"), num(t, "step_velocity_mm_s"),
                num(t, "mass_g"));
  out << line;
  std::snprintf(line, sizeof line,
                "stride %.1f ± %.1f mm, %.3f ± %.3f Hz, duty factor %.3f ± %.3f, double support "
                "%.3f, step length %.1f mm\n",
                num(g, "stride_length_mm"), num(g, "stride_length_sd_mm"),
                num(g, "stride_frequency_hz"), num(g, "stride_frequency_sd_hz"),
                num(g, "duty_factor"), num(g, "duty_factor_sd"), num(g, "double_support_fraction"),
                num(g, "step_length_mm"));
  out << line;
  for (const auto& [leg, lengths] : s["link_lengths_mm"].items()) {
    out << "  " << leg << " lengths:";
    for (const auto& [segment, mm] : lengths.items()) {
      const nlohmann::json sd = s["link_lengths_sd_mm"][leg][segment];
      if (sd.is_number()) {
        std::snprintf(line, sizeof line, " %s %.2f ± %.2f mm", segment.c_str(), mm.get<double>(),
                      sd.get<double>());
      } else {  // not fitted: no marker sees it (fit.json says why)
        std::snprintf(line, sizeof line, " %s %.2f mm (held)", segment.c_str(), mm.get<double>());
      }
      out << line;
    }
    out << "\n";
  }
  const nlohmann::json& e = s["energy"];
  std::snprintf(line, sizeof line,
                "energy: mean KE %.1f mJ, mechanical power %.0f mW, contact %.3f s, metabolic "
                "%.2f W, efficiency %.1f %%\n",
                num(e, "mean_kinetic_energy_mj"), num(e, "mechanical_power_mw"),
                num(e, "contact_time_s"), num(e, "metabolic_power_w"), num(e, "efficiency"));
  out << line;
  if (s.contains("treadmill") && s["treadmill"].value("treadmill", false)) {
    const nlohmann::json& b = s["treadmill"];
    std::snprintf(line, sizeof line,
                  "treadmill (%s): belt %.1f mm/s (measured %.1f ± %.1f mm/s), velocity relative "
                  "to the belt\n",
                  b.value("mode", "?").c_str(), num(b, "belt_speed_mm_s"),
                  num(b, "measured_belt_speed_mm_s"), num(b, "measured_belt_speed_sd_mm_s"));
    out << line;
  }
  for (const auto& w : s["quality"]["warnings"]) out << "warning: " << w.get<std::string>() << "\n";
  return out.str();
}

}  // namespace gaitkit
