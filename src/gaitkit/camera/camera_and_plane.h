#pragma once

// camera.yaml and plane.yaml read together: the plane was calibrated through one camera, and
// its pixels → millimetres mapping is only right for that camera. Both files store the camera
// (image size, camera matrix, distortion); they must agree.

#include <string>

#include "gaitkit/camera/walking_plane.h"

namespace gaitkit {

// plane.yaml, checked against camera.yaml: the same image size, camera matrix (fx, fy, cx, cy)
// and distortion (k1, k2, p1, p2, k3), each within 1e-6 relative (both files are written with
// full double precision by `gaitkit calibrate`). Throws Error naming both files and every
// value that differs, with both values.
WalkingPlane ReadCameraAndPlane(const std::string& camera_yaml, const std::string& plane_yaml);

}  // namespace gaitkit
