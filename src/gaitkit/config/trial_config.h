#pragma once

// trial.yaml (DESIGN.md §4, issue 13): how one trial was recorded, so `gaitkit run --trial
// trial.yaml -o OUT` needs nothing else. Keys (all optional but one source of points):
//   subject: dove.yaml            camera: camera.yaml      plane: plane.yaml
//   video: clip.mp4   or   markers: points.csv   (mapping: for DeepLabCut / DLTdv)
//   fps: 60                        (the frame rate of imported points)
//   treadmill: auto | none | {belt_speed_mm_s: 480}
//   incline_deg: 5                 (a ramp or tilted belt, rising along travel)
//   frames: [first, last]          (the frame range to use, inclusive)
//   notes: "walkway, lighting, ..."
// Paths are relative to the trial file. Reading is strict: an unknown key, a file that does not
// exist, or a value of the wrong kind is an error naming the file, the key and what was
// expected.

#include <filesystem>
#include <optional>
#include <string>

#include "gaitkit/gait/treadmill.h"

namespace gaitkit {

struct TrialConfig {
  std::filesystem::path file;
  std::filesystem::path subject, camera, plane, video, markers, mapping;  // resolved
  std::optional<double> fps;
  TreadmillOptions treadmill;  // mode auto when the key is absent
  std::optional<double> incline_deg;
  std::optional<int> first_frame, last_frame;
  std::string notes;
  std::string text;  // the file's contents, as read
};

// Throws Error naming the file, the key (with its line) and the value expected.
TrialConfig LoadTrialConfig(const std::filesystem::path& path);

}  // namespace gaitkit
