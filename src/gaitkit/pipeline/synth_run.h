#pragma once

// `gaitkit synth`: renders a scene and writes what DESIGN.md and the synthetic-scenes issue
// promise: video.mp4 (H.264), calibration/view_NN.jpg, plane_board.jpg, truth.json,
// truth_markers.csv and truth_joints.csv (the columns of markers.csv and joints.csv).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/synth/scene_renderer.h"

namespace gaitkit {

struct SynthOptions {
  std::filesystem::path out_dir;
  bool force = false;  // overwrite existing outputs
};

struct SynthReport {
  int frames = 0;
  double render_seconds = 0;
  std::vector<std::filesystem::path> files;
};

// Throws Error (naming the value) for an impossible scene before anything is written, and for
// an existing output without `force`.
SynthReport RunSynth(const LoadedScene& scene, const SynthOptions& options);

// The true camera and walking plane a truth.json records: plane millimetres computed with it
// compare directly with truth_markers.csv (the truth's plane frame, not the board's corner 0).
CameraModel TruthCamera(const nlohmann::json& truth);
WalkingPlane TruthWalkingPlane(const nlohmann::json& truth);
// Reads `truth_json` (a file written by RunSynth). Throws Error when it cannot be read.
WalkingPlane ReadTruthWalkingPlane(const std::filesystem::path& truth_json);

// The truth's summary block, shaped like summary.json (DESIGN.md §4), computed from the exact
// gait: footfalls, spatiotemporal parameters, angle ranges and the energy model.
nlohmann::json TruthSummary(const LoadedScene& scene, const SceneRenderer& renderer,
                            double tracked_fraction);

}  // namespace gaitkit
