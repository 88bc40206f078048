#pragma once

// What the stages of one trial returned, side by side: the input of the output registry's
// writers (pipeline/output_registry.h). Each stage fills its own member once; nothing later
// changes it (DESIGN.md §1, one-way stages).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/pipeline/trial_energy.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/report/overlay_video.h"
#include "gaitkit/track/track_video.h"

namespace gaitkit {

struct TrialResults {
  const Subject* subject = nullptr;
  std::optional<WalkingPlane> plane;
  std::filesystem::path video;  // the tracked video; empty when the points came from a file
  // The markers the fit used; written as markers.csv only when this run made them (tracked,
  // or imported from pixels), never when they were read from a markers.csv.
  std::vector<MarkerRow> markers;
  bool write_markers = false;
  std::optional<TrackReport> track;  // track stage (video)
  std::optional<TrialFit> fit;       // fit stage
  bool joints_with_sd = false;       // `gaitkit fit` writes joints.csv's *_sd_deg columns
  std::optional<GaitAnalysis> gait;  // gait stage: events, strides, the levelled hip
  std::optional<GaitInput> gait_input;
  std::optional<TreadmillEstimate> treadmill;  // gait stage: the belt (or "no treadmill")
  std::optional<double> incline_deg;           // stated by the trial file or --incline-deg
  nlohmann::json trial;                        // the trial file's contents (null without one)
  std::optional<TrialEnergy> energy;     // energy stage
  std::optional<nlohmann::json> summary;  // summary.json, built from the structs above
  bool overlay = false;                   // overlay.mp4 wanted (needs the video and the fit)
  OverlayOptions overlay_options;         // its scale, and the frames kept from tracking
  bool report = false;                    // report.html and figures/ wanted (last: read the rest)
};

}  // namespace gaitkit
