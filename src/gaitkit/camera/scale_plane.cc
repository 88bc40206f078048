#include "gaitkit/camera/scale_plane.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <sstream>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

constexpr double kOrthographicDepthM = 1000;  // the assumed camera's plane distance

std::vector<double> Numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    Check(used > 0 && used == item.size() && std::isfinite(v),
          what + ": '" + item + "' in '" + text + "' is not a number");
    out.push_back(v);
  }
  return out;
}

}  // namespace

ScaleBar ParseScaleBar(const std::string& text) {
  const std::string what = "--scale (expected U1,V1,U2,V2:DIST_MM, pixels and mm)";
  const std::size_t colon = text.find(':');
  Check(colon != std::string::npos, what + ": no ':DIST_MM' in '" + text + "'");
  const std::vector<double> p = Numbers(text.substr(0, colon), what);
  Check(p.size() == 4, what + ": expected 4 pixel coordinates before ':', got " +
                           std::to_string(p.size()) + " in '" + text + "'");
  const std::vector<double> d = Numbers(text.substr(colon + 1), what);
  Check(d.size() == 1 && d[0] > 0, what + ": the distance after ':' must be one number > 0 (mm)");
  ScaleBar bar{{p[0], p[1]}, {p[2], p[3]}, d[0] * 1e-3};
  Check((bar.first_px - bar.second_px).norm() >= 1,
        what + ": the two points are less than 1 px apart");
  return bar;
}

Eigen::Vector2d ParsePixel(const std::string& text, const std::string& what) {
  const std::vector<double> p = Numbers(text, what + " (expected U,V in pixels)");
  Check(p.size() == 2, what + ": expected U,V in pixels, got '" + text + "'");
  return {p[0], p[1]};
}

CameraModel ScaleOnlyCamera(int width_px, int height_px, const ScaleBar& bar) {
  Check(width_px > 0 && height_px > 0, "scale-only camera: the image size must be > 0");
  CameraModel c;
  c.width_px = width_px, c.height_px = height_px;
  const double px_per_m = (bar.first_px - bar.second_px).norm() / bar.distance_m;
  c.fx = c.fy = px_per_m * kOrthographicDepthM;
  c.cx = 0.5 * width_px, c.cy = 0.5 * height_px;
  return c;
}

WalkingPlane ScaleOnlyPlane(const CameraModel& camera, bool camera_calibrated,
                            const ScaleBar& bar, const std::optional<Eigen::Vector2d>& origin_px) {
  camera.Check("scale-only plane");
  const Eigen::Vector2d n1 = camera.Undistort(bar.first_px), n2 = camera.Undistort(bar.second_px);
  Check((n1 - n2).norm() > 0, "--scale: the two points coincide after undistortion");
  const double depth = bar.distance_m / (n1 - n2).norm();
  const Eigen::Vector2d n0 = camera.Undistort(origin_px.value_or(bar.first_px));
  WalkingPlane plane;
  plane.camera = camera;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1, 0, 0);   // plane X: the image's right
  r.col(1) = Eigen::Vector3d(0, -1, 0);  // plane Y: up the image
  r.col(2) = Eigen::Vector3d(0, 0, -1);  // plane Z: toward the camera
  plane.camera_from_plane.linear() = r;
  plane.camera_from_plane.translation() = Eigen::Vector3d(n0.x() * depth, n0.y() * depth, depth);
  plane.camera_from_board = plane.camera_from_plane;
  char spec[200];
  std::snprintf(spec, sizeof spec, "%s %.2f,%.2f,%.2f,%.2f:%.3f (camera %s)", kScaleOnlyPrefix,
                bar.first_px.x(), bar.first_px.y(), bar.second_px.x(), bar.second_px.y(),
                bar.distance_m * 1e3, camera_calibrated ? "calibrated" : "assumed");
  plane.board_spec = spec;
  plane.corners = 2;
  return plane;
}

bool IsScaleOnly(const WalkingPlane& plane) {
  return plane.board_spec.rfind(kScaleOnlyPrefix, 0) == 0;
}

std::string ScaleOnlyLimitations(const WalkingPlane& plane) {
  const bool calibrated = plane.board_spec.find("(camera calibrated)") != std::string::npos;
  return calibrated
             ? "scale-only calibration from a scale bar with a calibrated camera: lens distortion "
               "and the legs' lateral depth are corrected; perspective is not (the plane is "
               "taken as facing the camera squarely, X along the image rows)"
             : "scale-only calibration from a scale bar: lens distortion, perspective (the plane "
               "is taken as facing the camera squarely, X along the image rows) and the legs' "
               "lateral depth are all uncorrected";
}

std::string ScaleOnlyCameraFileText(const CameraModel& c) {
  cv::FileStorage fs("camera.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                        cv::FileStorage::FORMAT_YAML);
  fs.writeComment(
      "scale-only camera (gaitkit calibrate plane --scale): undistorted, the image's "
      "resolution, a focal length that puts the walking plane 1 km away (a pure scale); not a "
      "calibration: lens distortion, perspective and the legs' depth are not corrected");
  fs << "calibration" << "scale_only";
  fs << "image_width" << c.width_px;
  fs << "image_height" << c.height_px;
  cv::Mat k = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  fs << "camera_matrix" << k;
  fs << "distortion_coefficients" << cv::Mat::zeros(5, 1, CV_64F);
  fs << "avg_reprojection_error" << 0.0;
  return fs.releaseAndGetString();
}

}  // namespace gaitkit
