#pragma once

// The scene file of `gaitkit synth` (YAML): the subject (a subject file with overrides for the
// link lengths, the mass and the marker set), the gait, the camera and its pose, the imaging
// and the calibration board. Loading is strict, like the subject file's.

#include <filesystem>

#include "gaitkit/config/subject.h"
#include "gaitkit/synth/synth_scene.h"

namespace gaitkit {

struct LoadedScene {
  std::filesystem::path file;
  Subject subject;  // with the scene's overrides applied
  SynthScene scene;
};

LoadedScene LoadScene(const std::filesystem::path& path);

// The camera pose from its centre, the point it looks at (both in the plane frame) and a roll
// about its optical axis; the image's x axis follows the plane's X when roll is 0.
Eigen::Isometry3d CameraFromPlaneLookingAt(const Eigen::Vector3d& centre_in_plane_m,
                                           const Eigen::Vector3d& target_in_plane_m,
                                           double roll_rad);

}  // namespace gaitkit
