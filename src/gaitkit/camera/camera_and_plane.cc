#include "gaitkit/camera/camera_and_plane.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaitkit/camera/camera_file.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

WalkingPlane ReadCameraAndPlane(const std::string& camera_yaml, const std::string& plane_yaml) {
  const CameraModel camera = ReadCameraFile(camera_yaml);
  WalkingPlane plane = ReadPlaneFile(plane_yaml);
  const CameraModel& p = plane.camera;
  Check(camera.width_px == p.width_px && camera.height_px == p.height_px,
        plane_yaml + ": made for " + std::to_string(p.width_px) + "x" +
            std::to_string(p.height_px) + " px images, but " + camera_yaml + " is " +
            std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px) + " px");
  std::string differences;
  auto compare = [&](const char* name, double in_camera, double in_plane) {
    if (std::abs(in_camera - in_plane) <= 1e-6 * std::max(1.0, std::abs(in_camera))) return;
    char text[160];
    std::snprintf(text, sizeof text, "%s%s %.10g in %s, %.10g in %s",
                  differences.empty() ? "" : "; ", name, in_camera, camera_yaml.c_str(),
                  in_plane, plane_yaml.c_str());
    differences += text;
  };
  compare("camera_matrix fx", camera.fx, p.fx);
  compare("camera_matrix fy", camera.fy, p.fy);
  compare("camera_matrix cx", camera.cx, p.cx);
  compare("camera_matrix cy", camera.cy, p.cy);
  const char* kDistortion[5] = {"k1", "k2", "p1", "p2", "k3"};
  for (int i = 0; i < 5; ++i) {
    const std::string name = std::string("distortion_coefficients ") + kDistortion[i];
    compare(name.c_str(), camera.distortion[i], p.distortion[i]);
  }
  Check(differences.empty(), plane_yaml + ": made with a different camera than " + camera_yaml +
                                 " (" + differences +
                                 "); calibrate the plane with this camera.yaml");
  return plane;
}

}  // namespace gaitkit
