#include "gaitkit/camera/plane_scale_uncertainty.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

namespace gaitkit {
namespace {

using Pose = Eigen::Matrix<double, 6, 1>;  // rvec, tvec

// The length, in the board's plane at `pose`, of the segment the pixels `a` and `b` see.
double LengthInPlane(const CameraModel& camera, const Pose& pose, const Eigen::Vector2d& a,
                     const Eigen::Vector2d& b) {
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << pose[0], pose[1], pose[2]), r;
  cv::Rodrigues(rvec, r);
  const Eigen::Vector3d normal(r.at<double>(0, 2), r.at<double>(1, 2), r.at<double>(2, 2));
  const Eigen::Vector3d t = pose.tail<3>();
  std::array<Eigen::Vector3d, 2> points;
  const std::array<Eigen::Vector2d, 2> pixels = {a, b};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d n = camera.Undistort(pixels[i]);
    const Eigen::Vector3d ray(n.x(), n.y(), 1.0);
    points[i] = normal.dot(t) / normal.dot(ray) * ray;
  }
  return (points[0] - points[1]).norm();
}

}  // namespace

double PlaneScaleRelativeSd(const CameraModel& camera, const BoardDetection& detection,
                            const cv::Mat& rvec, const cv::Mat& tvec) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const int n = static_cast<int>(detection.corners_px.size());
  if (n < 4 || static_cast<int>(detection.corners_in_page.size()) != n) return kNaN;
  cv::Mat k = (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat d(5, 1, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[i];
  std::vector<cv::Point2d> projected;
  cv::Mat jacobian;  // 2N x (3 rvec, 3 tvec, 2 f, 2 c, distortion)
  std::vector<cv::Point3d> object(detection.corners_in_page.begin(), detection.corners_in_page.end());
  cv::projectPoints(object, rvec, tvec, k, d, projected, jacobian);
  Eigen::MatrixXd j(2 * n, 6);
  double sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double ex = projected[i].x - detection.corners_px[i].x;
    const double ey = projected[i].y - detection.corners_px[i].y;
    sum_sq += ex * ex + ey * ey;
    for (int c = 0; c < 6; ++c) {
      j(2 * i, c) = jacobian.at<double>(2 * i, c);
      j(2 * i + 1, c) = jacobian.at<double>(2 * i + 1, c);
    }
  }
  const int dof = 2 * n - 6;
  if (dof <= 0) return kNaN;
  const Eigen::Matrix<double, 6, 6> normal = j.transpose() * j;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(normal);
  if (!lu.isInvertible()) return kNaN;
  const Eigen::Matrix<double, 6, 6> covariance = sum_sq / dof * lu.inverse();

  Pose pose;
  for (int i = 0; i < 3; ++i) pose[i] = rvec.at<double>(i), pose[3 + i] = tvec.at<double>(i);
  const Eigen::Vector2d centre(camera.width_px / 2.0, camera.height_px / 2.0);
  const Eigen::Vector2d a = centre - Eigen::Vector2d(50, 0), b = centre + Eigen::Vector2d(50, 0);
  const double length = LengthInPlane(camera, pose, a, b);
  if (!(length > 0) || !std::isfinite(length)) return kNaN;
  // Central differences: the length is smooth in the pose, and steps of 1e-6 (rad, or of the
  // distance) sit well above rounding and well below the pose's own uncertainty.
  Pose gradient;
  for (int i = 0; i < 6; ++i) {
    const double h = i < 3 ? 1e-6 : 1e-6 * pose.tail<3>().norm();
    Pose up = pose, down = pose;
    up[i] += h, down[i] -= h;
    gradient[i] = (LengthInPlane(camera, up, a, b) - LengthInPlane(camera, down, a, b)) / (2 * h);
  }
  return std::sqrt(gradient.dot(covariance * gradient)) / length;
}

}  // namespace gaitkit
