#include "gaitkit/camera/walking_plane.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/plane_scale_uncertainty.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

cv::Mat CameraMatrixCv(const CameraModel& camera) {
  cv::Mat k;
  cv::eigen2cv(camera.CameraMatrix(), k);
  return k;
}

cv::Mat DistortionCv(const CameraModel& camera) {
  cv::Mat d(5, 1, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[i];
  return d;
}

cv::Mat VectorCv(const Eigen::Vector3d& v) {
  cv::Mat m(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) m.at<double>(i) = v[i];
  return m;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

Eigen::Isometry3d PoseFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(r, rotation);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return pose;
}

}  // namespace

Eigen::Vector2d WalkingPlane::PixelToPlane(const Eigen::Vector2d& pixel,
                                           double lateral_offset_m) const {
  const Eigen::Vector2d n = camera.Undistort(pixel);
  const Eigen::Vector3d ray(n.x(), n.y(), 1.0);
  const Eigen::Matrix3d r = camera_from_plane.linear();
  const Eigen::Vector3d t = camera_from_plane.translation();
  const Eigen::Vector3d normal = r.col(2);
  // Points p of the offset plane satisfy normal · (p - t) = offset; p = s · ray.
  const double denominator = normal.dot(ray);
  const double s = (normal.dot(t) + lateral_offset_m) / denominator;
  if (!(std::abs(denominator) > 1e-12) || !(s > 0)) {
    throw Error("pixel (" + std::to_string(pixel.x()) + ", " + std::to_string(pixel.y()) +
                ") does not see the walking plane in front of the camera");
  }
  const Eigen::Vector3d in_plane = r.transpose() * (s * ray - t);
  return in_plane.head<2>();
}

Eigen::Vector2d WalkingPlane::PlaneToPixel(const Eigen::Vector2d& point_in_plane_m,
                                           double lateral_offset_m) const {
  const Eigen::Vector3d point_in_camera =
      camera_from_plane *
      Eigen::Vector3d(point_in_plane_m.x(), point_in_plane_m.y(), lateral_offset_m);
  return camera.Project(point_in_camera);
}

Eigen::Isometry3d PlaneFrameFromBoardPose(const Eigen::Isometry3d& camera_from_board,
                                          const Board& board) {
  const Eigen::Matrix3d rb = camera_from_board.linear();
  const Eigen::Vector3d origin = camera_from_board * board.CornerInPage(0);
  // Z: the board normal on the camera's side (the camera centre is the camera frame origin).
  Eigen::Vector3d z = rb.col(2);
  if (z.dot(-origin) < 0) z = -z;
  // X: the board's own row or column direction nearest the image's right. A board standing
  // on the floor has level rows, so X is horizontal whatever the camera's roll (which the
  // image alone cannot tell from a tilted floor); a board used in portrait still gives the
  // rows-or-columns axis that points right. The levelling step corrects a board that was
  // not level.
  const Eigen::Vector3d camera_right = z.cross(Eigen::Vector3d::UnitY());
  Check(camera_right.norm() > 1e-6,
        "the board's plane contains the camera's vertical axis; the walking plane must face "
        "the camera (is the board lying flat on the floor?)");
  Eigen::Vector3d x = rb.col(0);
  const Eigen::Vector3d bx = rb.col(0), by = rb.col(1);
  for (const Eigen::Vector3d& axis : {bx, Eigen::Vector3d(-bx), by, Eigen::Vector3d(-by)}) {
    if (axis.dot(camera_right) > x.dot(camera_right)) x = axis;
  }
  // Re-orthogonalise against z, which may have been flipped.
  x = (x - x.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);  // up in the image, as X × Y = Z
  Eigen::Isometry3d camera_from_plane = Eigen::Isometry3d::Identity();
  camera_from_plane.linear().col(0) = x;
  camera_from_plane.linear().col(1) = y;
  camera_from_plane.linear().col(2) = z;
  camera_from_plane.translation() = origin;
  return camera_from_plane;
}

WalkingPlane EstimateWalkingPlane(const CameraModel& camera, const Board& board,
                                  const BoardDetection& detection, const std::string& image) {
  const cv::Mat k = CameraMatrixCv(camera), d = DistortionCv(camera);
  cv::Mat rvec, tvec;
  // IPPE solves the planar case in closed form on the undistorted points; LM then refines
  // on the distorted pixels, which is where the detection noise lives.
  Check(cv::solvePnP(detection.corners_in_page, detection.corners_px, k, d, rvec, tvec, false,
                     cv::SOLVEPNP_IPPE),
        image + ": solvePnP found no pose for the board");
  cv::solvePnPRefineLM(detection.corners_in_page, detection.corners_px, k, d, rvec, tvec);
  std::vector<cv::Point2f> projected;
  cv::projectPoints(detection.corners_in_page, rvec, tvec, k, d, projected);
  WalkingPlane plane;
  double sum = 0, worst = 0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const double e = cv::norm(projected[i] - detection.corners_px[i]);
    sum += e * e;
    worst = std::max(worst, e);
  }
  plane.camera = camera;
  plane.camera_from_board = PoseFromRvecTvec(rvec, tvec);
  plane.camera_from_plane = PlaneFrameFromBoardPose(plane.camera_from_board, board);
  plane.reprojection_rms_px = std::sqrt(sum / static_cast<double>(projected.size()));
  plane.reprojection_max_px = worst;
  plane.corners = static_cast<int>(projected.size());
  plane.scale_relative_sd = PlaneScaleRelativeSd(camera, detection, rvec, tvec);
  plane.board_spec = board.Spec();
  plane.image = image;
  return plane;
}

WalkingPlane CalibrateWalkingPlane(const CameraModel& camera, const std::string& camera_source,
                                   const Board& board, const std::string& image_path,
                                   const BoardDetectorOptions& options) {
  Check(std::filesystem::exists(image_path), image_path + ": file not found");
  cv::Mat image;
  try {
    image = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    image.release();
  }
  Check(!image.empty(),
        image_path + ": cannot read the image (not an image, corrupt or truncated)");
  Check(image.cols == camera.width_px && image.rows == camera.height_px,
        image_path + ": image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
            " px but " + camera_source + " was calibrated at " + std::to_string(camera.width_px) +
            "x" + std::to_string(camera.height_px) +
            " px; use the same camera mode or recalibrate");
  const BoardDetector detector(board, options);
  std::optional<BoardDetection> detection = detector.Detect(image);
  Check(detection.has_value(), image_path + ": the board " + board.Spec() +
                                   " was not found; check the board spec and that the whole "
                                   "board is in view");
  return EstimateWalkingPlane(camera, board, *detection, image_path);
}

LevellingResult LevelWalkingPlane(WalkingPlane* plane,
                                  const std::vector<Eigen::Vector2d>& floor_pixels,
                                  double lateral_offset_m) {
  Check(floor_pixels.size() >= 2,
        "levelling needs at least 2 floor points, got " + std::to_string(floor_pixels.size()));
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& pixel : floor_pixels) {
    points.push_back(plane->PixelToPlane(pixel, lateral_offset_m));
    mean += points.back();
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  Eigen::Vector2d direction = eigen.eigenvectors().col(1);  // largest eigenvalue
  const double span = 2 * std::sqrt(eigen.eigenvalues()(1) / static_cast<double>(points.size()));
  Check(span >= 0.01, "levelling: the floor points span less than 10 mm; pick points far apart");
  if (direction.x() < 0) direction = -direction;
  LevellingResult result;
  result.points = static_cast<int>(points.size());
  result.tilt_rad = std::atan2(direction.y(), direction.x());
  result.residual_rms_m = std::sqrt(eigen.eigenvalues()(0) / static_cast<double>(points.size()));
  const Eigen::Rotation2Dd to_level(-result.tilt_rad);
  const Eigen::Vector2d mean_level = to_level * mean;
  result.floor_shift_m = mean_level.y();
  Eigen::Isometry3d new_from_old_inverse = Eigen::Isometry3d::Identity();
  new_from_old_inverse.linear() =
      Eigen::AngleAxisd(result.tilt_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Eigen::Vector3d(0, mean_level.y(), 0);
  // old_from_new = rotate by tilt, then move the origin to the floor line.
  plane->camera_from_plane = plane->camera_from_plane * new_from_old_inverse * shift;
  plane->levelling_tilt_rad += result.tilt_rad;
  plane->levelling_floor_shift_m += result.floor_shift_m;
  return result;
}

std::vector<Eigen::Vector2d> ReadPixelsCsv(const std::string& path) {
  std::ifstream in(path);
  Check(in.good(), path + ": file not found or unreadable");
  std::vector<Eigen::Vector2d> pixels;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double u = 0, v = 0;
    std::string rest;
    if (!(fields >> u >> v) || (fields >> rest)) {
      // A header names the columns; anything else is an error.
      if (number == 1 && line.find("u_px") != std::string::npos) continue;
      throw Error(path + ":" + std::to_string(number) + ": expected two numbers u_px,v_px, got '" +
                  line + "'");
    }
    Check(std::isfinite(u) && std::isfinite(v),
          path + ":" + std::to_string(number) + ": u_px and v_px must be finite");
    pixels.emplace_back(u, v);
  }
  return pixels;
}

std::string PlaneFileText(const WalkingPlane& plane) {
  cv::FileStorage fs("plane.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                       cv::FileStorage::FORMAT_YAML);
  fs.writeComment(
      "walking plane frame: X along the board's rows toward the image's right (levelled onto "
      "the floor line if levelling_tilt_deg is set), Y up, Z toward the camera, origin at "
      "board corner 0; rvec/tvec map plane coordinates (mm) to camera coordinates (mm)");
  fs << "image_width" << plane.camera.width_px;
  fs << "image_height" << plane.camera.height_px;
  fs << "camera_matrix" << CameraMatrixCv(plane.camera);
  fs << "distortion_coefficients" << DistortionCv(plane.camera);
  fs << "rvec" << VectorCv(RotationVector(plane.camera_from_plane.linear()));
  fs << "tvec" << VectorCv(plane.camera_from_plane.translation() * 1e3);
  fs << "origin_in_camera_mm" << VectorCv(plane.camera_from_plane.translation() * 1e3);
  fs << "x_axis_in_camera" << VectorCv(plane.camera_from_plane.linear().col(0));
  fs << "y_axis_in_camera" << VectorCv(plane.camera_from_plane.linear().col(1));
  fs << "z_axis_in_camera" << VectorCv(plane.camera_from_plane.linear().col(2));
  fs << "board_rvec" << VectorCv(RotationVector(plane.camera_from_board.linear()));
  fs << "board_tvec_mm" << VectorCv(plane.camera_from_board.translation() * 1e3);
  fs << "reprojection_error" << plane.reprojection_rms_px;
  fs << "max_reprojection_error" << plane.reprojection_max_px;
  fs << "corners" << plane.corners;
  fs << "board" << plane.board_spec;
  fs << "image" << plane.image;
  fs << "levelling_tilt_deg" << plane.levelling_tilt_rad * 180 / M_PI;
  fs << "levelling_floor_shift_mm" << plane.levelling_floor_shift_m * 1e3;
  // Written only when measured: a length in the plane is uncertain by this fraction from the
  // board pose alone (the calibration's share of a link or stride length's uncertainty).
  if (std::isfinite(plane.scale_relative_sd)) fs << "scale_relative_sd" << plane.scale_relative_sd;
  return fs.releaseAndGetString();
}

void WritePlaneFile(const std::string& path, const WalkingPlane& plane, bool overwrite) {
  WriteFileAtomically(path, PlaneFileText(plane), overwrite);
}

WalkingPlane ReadPlaneFile(const std::string& path) {
  cv::FileStorage fs = OpenFileStorage(path);
  const auto vector3 = [&](const char* key) {
    const cv::Mat m = ReadNumbers(fs, path, key);  // finite, shape checked
    Check(m.total() == 3, path + ": " + key + " must have 3 values");
    return m.reshape(1, 3);
  };
  WalkingPlane plane;
  try {
    plane.camera.width_px = ReadInteger(fs, path, "image_width", 1, 100000);
    plane.camera.height_px = ReadInteger(fs, path, "image_height", 1, 100000);
    const cv::Mat k = ReadNumbers(fs, path, "camera_matrix");
    cv::Mat d = ReadNumbers(fs, path, "distortion_coefficients");
    Check(k.rows == 3 && k.cols == 3, path + ": camera_matrix must be a 3x3 matrix");
    Check(d.total() >= 4, path + ": distortion_coefficients needs 4 or 5 values");
    d = d.reshape(1, static_cast<int>(d.total()));
    plane.camera.fx = k.at<double>(0, 0);
    plane.camera.fy = k.at<double>(1, 1);
    plane.camera.cx = k.at<double>(0, 2);
    plane.camera.cy = k.at<double>(1, 2);
    for (int i = 0; i < std::min<int>(5, static_cast<int>(d.total())); ++i) {
      plane.camera.distortion[i] = d.at<double>(i);
    }
    plane.camera_from_plane = PoseFromRvecTvec(vector3("rvec"), vector3("tvec") * 1e-3);
    if (!fs["board_rvec"].empty()) {
      plane.camera_from_board =
          PoseFromRvecTvec(vector3("board_rvec"), vector3("board_tvec_mm") * 1e-3);
    }
    plane.reprojection_rms_px = static_cast<double>(fs["reprojection_error"]);
    plane.reprojection_max_px = static_cast<double>(fs["max_reprojection_error"]);
    plane.corners = static_cast<int>(fs["corners"]);
    plane.board_spec = static_cast<std::string>(fs["board"]);
    plane.image = static_cast<std::string>(fs["image"]);
    plane.levelling_tilt_rad = static_cast<double>(fs["levelling_tilt_deg"]) * M_PI / 180;
    plane.levelling_floor_shift_m = static_cast<double>(fs["levelling_floor_shift_mm"]) * 1e-3;
    if (!fs["scale_relative_sd"].empty()) {
      const double sd = static_cast<double>(fs["scale_relative_sd"]);
      Check(std::isfinite(sd) && sd >= 0 && sd < 1,
            path + ": scale_relative_sd must be a fraction in [0, 1), got " + std::to_string(sd));
      plane.scale_relative_sd = sd;
    }
  } catch (const cv::Exception& e) {
    throw Error(path + ": malformed plane file (" + e.err + ")");
  }
  plane.camera.Check(path);
  return plane;
}

std::string FormatPlaneSummary(const WalkingPlane& plane) {
  char text[1024];
  const Eigen::Vector3d o = plane.camera_from_plane.translation() * 1e3;
  const Eigen::Vector3d z = plane.camera_from_plane.linear().col(2);
  // The angle between the plane's normal and the optical axis: 0 for a fronto-parallel plane.
  const double obliquity_deg = std::acos(std::min(1.0, std::abs(z.z()))) * 180 / M_PI;
  const Eigen::Vector2d centre(plane.camera.width_px / 2.0, plane.camera.height_px / 2.0);
  const double mm_per_px = (plane.PixelToPlane(centre + Eigen::Vector2d(0.5, 0)) -
                            plane.PixelToPlane(centre - Eigen::Vector2d(0.5, 0)))
                               .norm() *
                           1e3;
  char scale_text[96] = "";
  if (std::isfinite(plane.scale_relative_sd)) {
    std::snprintf(scale_text, sizeof scale_text,
                  " (SD %.3f %%, from the board pose: every length in the plane shares it)",
                  100 * plane.scale_relative_sd);
  }
  const std::string scale_sd = scale_text;
  std::snprintf(text, sizeof(text),
                "board %s in %s: %d corners, reprojection RMS %.3f px (max %.3f px)\n"
                "plane origin (board corner 0) at (%.1f, %.1f, %.1f) mm from the camera, "
                "%.1f mm away\n"
                "plane normal %.1f deg from the optical axis; %.3f mm per px at the image "
                "centre%s\n",
                plane.board_spec.c_str(), plane.image.c_str(), plane.corners,
                plane.reprojection_rms_px, plane.reprojection_max_px, o.x(), o.y(), o.z(), o.norm(),
                obliquity_deg, mm_per_px, scale_sd.c_str());
  return text;
}

}  // namespace gaitkit
