#include "gaitkit/pipeline/trial_run.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/io/marker_source.h"
#include "gaitkit/pipeline/output_registry.h"
#include "gaitkit/pipeline/trial_summary.h"
#include "gaitkit/camera/scale_plane.h"
#include "gaitkit/config/stage_models.h"
#include "gaitkit/config/trial_config.h"
#include "gaitkit/pipeline/treadmill_summary.h"
#include "gaitkit/util/error.h"
#include "gaitkit/video/frame_cache.h"

namespace gaitkit {
namespace fs = std::filesystem;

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
  gaitkit::Check(overlay_scale == FrameCache::kAutoScale || (overlay_scale > 0 && overlay_scale <= 1),
                 "run: --overlay-scale must be 'auto' or in (0, 1] (0.5: half the width and "
                 "height), got " + nlohmann::json(overlay_scale).dump());
}

RunResult RunTrial(const RunOptions& options) {
  options.Check();
  const bool from_video = !options.video.empty();
  // Reading markers.csv from the output folder itself rewrites nothing there.
  std::error_code same_ec;
  const bool markers_in_place =
      !from_video && fs::equivalent(options.markers, options.out_dir / "markers.csv", same_ec);

  // Which files this run writes, known before any work: refuse early without --force.
  TrialResults results;
  results.video = options.video;
  // The overlay draws the fit on the video's own frames: not with a frame range (yet).
  results.overlay = from_video && options.overlay && !options.first_frame;
  results.report = options.report;
  results.write_markers = !markers_in_place;
  if (from_video) results.track.emplace();  // filled by the track stage below
  const std::vector<const OutputFile*> plan =
      OutputsFor(results, OutputStage::kTrack, OutputStage::kReport);
  CheckOutputsFree(plan, options.out_dir, options.force);

  const Subject subject = LoadSubject(options.subject);
  results.subject = &subject;
  if (!options.camera.empty()) results.plane = ReadCameraAndPlane(options.camera, options.plane);

  RunResult result;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    result.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - clock).count());
    clock = now;
  };

  // Track (or import), fit, gait, energy: all in memory first, each stage once.
  std::vector<std::string> warnings;
  double tracked_fraction = 0;
  // A reduced overlay draws on the frames decoded here, shrunk as they pass, rather than
  // decoding the video twice. A full-size one decodes again: keeping every 2.7 MB frame of a
  // 720p video cost more in page faults than the second decode saves (bench/speed.sh, 10 s at
  // 720p: 13.2-13.7 s decoding again against 14.9-17.5 s keeping the frames; at scale 0.5,
  // 6.6-8.6 s keeping them against 11.8-12.8 s decoding again). The automatic scale is chosen
  // by the cache at the first frame.
  std::optional<FrameCache> frames;
  if (from_video && results.overlay && options.overlay_scale < 1)
    frames.emplace(options.overlay_scale, options.overlay_cache_bytes);
  if (from_video) {
    results.markers =
        TrackVideo(TrackModelOf(subject), *results.plane, options.video, &*results.track,
                   frames ? FrameCallback([&](int f, const cv::Mat& bgr) { frames->Add(f, bgr); })
                          : FrameCallback());
    if (frames) frames->Finish();
    tracked_fraction = results.track->tracked_fraction;
    warnings.insert(warnings.end(), results.track->warnings.begin(),
                    results.track->warnings.end());
  } else {
    MarkerSourceOptions source;
    source.file = options.markers;
    source.mapping_file = options.mapping;
    source.plane = results.plane;
    source.fps = options.fps;
    MarkerSourceReport report;
    results.markers = LoadMarkerSource(subject, source, &report);
    tracked_fraction = report.visible_fraction;
    warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
  }
  if (options.first_frame) {
    // The frame range: frames renumbered from 0, times kept.
    std::vector<MarkerRow> kept;
    int frames_in = 0;
    for (MarkerRow r : results.markers) {
      frames_in = std::max(frames_in, r.frame + 1);
      if (r.frame < *options.first_frame || r.frame > *options.last_frame) continue;
      r.frame -= *options.first_frame;
      kept.push_back(std::move(r));
    }
    gaitkit::Check(!kept.empty(), "frames: the range [" + std::to_string(*options.first_frame) +
                                      ", " + std::to_string(*options.last_frame) +
                                      "] holds no frame of the trial (it has " +
                                      std::to_string(frames_in) + ")");
    results.markers = std::move(kept);
  }
  lap(from_video ? "track" : "import");
  const TrialFit& fit = results.fit.emplace(FitTrial(subject, results.markers, subject.fit));
  lap("fit");
  warnings.insert(warnings.end(), fit.warnings.begin(), fit.warnings.end());

  const GaitAnalysis& gait = results.gait.emplace(
      AnalyseTrialGait(subject, results.markers, fit, &results.gait_input.emplace(),
                       options.treadmill, &results.treadmill.emplace()));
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
  const TrialEnergy& energy = results.energy.emplace(
      ComputeTrialEnergy(subject, fit, energy_hip_m, windows, contact_time));
  warnings.insert(warnings.end(), energy.warnings.begin(), energy.warnings.end());

  lap("energy");
  for (const std::string& w : TrialQualityWarnings(subject, tracked_fraction, fit))
    warnings.push_back(w);

  if (results.plane && IsScaleOnly(*results.plane))
    warnings.push_back(ScaleOnlyLimitations(*results.plane));
  results.incline_deg = options.incline_deg;
  results.trial = options.trial;
  SummarySources sources;
  sources.subject = options.subject;
  sources.video = options.video;
  sources.camera = options.camera;
  sources.plane = options.plane;
  sources.markers = from_video ? options.out_dir / "markers.csv" : options.markers;
  result.summary = results.summary.emplace(
      TrialSummaryJson(results, sources, tracked_fraction, warnings));
  result.warnings = warnings;

  const double overlay_scale =
      frames && frames->scale() != FrameCache::kAutoScale ? frames->scale()
      : options.overlay_scale == FrameCache::kAutoScale   ? 1.0  // no frame was decoded
                                                          : options.overlay_scale;
  results.overlay_options = {overlay_scale, frames ? &*frames : nullptr, &*results.treadmill};
  const WrittenOutputs written = WriteOutputs(results, plan, options.out_dir, options.force);
  result.files = written.files;
  // The overlay is encoded on its own thread while the tables and figures are written: the two
  // times overlap ("write" includes the report's wait for the overlay's stills).
  double write_s = 0, overlay_s = 0;
  for (const auto& [name, seconds] : written.seconds)
    (name == "overlay.mp4" ? overlay_s : write_s) += seconds;
  result.stage_seconds.emplace_back("write", write_s);
  if (results.overlay) result.stage_seconds.emplace_back("overlay", overlay_s);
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
