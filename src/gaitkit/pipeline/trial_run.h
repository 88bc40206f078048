#pragma once

// `gaitkit run`: the whole chain on one trial, track → fit → gait → energy (DESIGN.md §1-§5).
// From a video (with camera.yaml and plane.yaml) or from existing points (our markers.csv, or
// DeepLabCut / DLTdv pixels with the calibration). Everything is computed before anything is
// written, so a failing stage leaves no outputs; each file is then written atomically:
// markers.csv, track.json (video), joints.csv, fit.json, strides.csv, cycles.csv, energy.csv,
// summary.json, the exports trial.trc, angles.mot and dlc.csv (io/), and, with a video,
// overlay.mp4; then report.html and figures/*.svg, built from those files.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitkit/gait/treadmill.h"

namespace gaitkit {

struct RunOptions {
  std::filesystem::path subject;
  std::filesystem::path camera, plane;  // camera.yaml and plane.yaml (video and pixel points)
  std::filesystem::path video;          // track this video, or...
  std::filesystem::path markers;        // ...start from these points
  std::filesystem::path mapping;        // DeepLabCut / DLTdv column mapping (optional)
  std::optional<double> fps;            // frame rate of imported points
  std::filesystem::path out_dir;
  bool force = false;
  bool overlay = true;  // write overlay.mp4 when a video is given
  bool report = true;   // write report.html and figures/*.svg (html_report.h)
  // Its size relative to the video, (0, 1], or FrameCache::kAutoScale (AutoOverlayScale).
  double overlay_scale = 0;
  // The frames decoded for tracking are kept for the overlay up to this many bytes (at the
  // overlay's scale: 1.66 GB for 10 s of 720p at 60 fps); a longer video is decoded again.
  std::size_t overlay_cache_bytes = std::size_t{2} << 30;
  TreadmillOptions treadmill;         // auto-detected unless stated (trial file)
  std::optional<double> incline_deg;  // a ramp or tilted belt, rising along travel (trial file)
  nlohmann::json trial;               // the trial file's contents, recorded in summary.json
  std::optional<int> first_frame, last_frame;  // the frame range to use (inclusive)
  void Check() const;   // exactly one of video / markers; a video needs camera and plane
};

struct RunResult {
  nlohmann::json summary;             // as written to summary.json
  std::vector<std::string> files;     // written, in order
  std::vector<std::string> warnings;  // = summary.quality.warnings
  // Wall time of each stage (track or import, fit, gait, energy, write, overlay), s.
  std::vector<std::pair<std::string, double>> stage_seconds;
};

RunResult RunTrial(const RunOptions& options);

// The options of a trial file (config/trial_config.h) with the command line's on top: every
// path, the fps, the treadmill and the incline given on the command line (non-empty in
// `command_line`; `command_line_treadmill` true when it states the treadmill) win. The trial
// file's contents go into `trial` for summary.json.
RunOptions WithTrialFile(const std::filesystem::path& trial_yaml, const RunOptions& command_line,
                         bool command_line_treadmill);

// The short console summary, shaped like the paper's Table 1 plus the lengths and energy.
std::string SummaryText(const nlohmann::json& summary);

}  // namespace gaitkit
