#include "gaitkit/camera/intrinsic_calibration.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace {

}  // namespace

void IntrinsicOptions::Check() const {
  gaitkit::Check(outlier_factor > 1, "calibration: outlier_factor must be > 1");
  gaitkit::Check(outlier_floor_px >= 0, "calibration: outlier_floor_px must be >= 0");
  gaitkit::Check(min_views >= 3, "calibration: min_views must be >= 3");
  gaitkit::Check(min_coverage >= 0 && min_coverage <= 1,
                 "calibration: min_coverage must be in [0, 1]");
}

double ImageCoverage(const std::vector<std::vector<cv::Point2f>>& points, cv::Size image_size,
                     int cells) {
  std::vector<char> hit(static_cast<std::size_t>(cells * cells), 0);
  for (const auto& view : points) {
    for (const cv::Point2f& p : view) {
      const int cx = std::clamp(static_cast<int>(p.x * cells / image_size.width), 0, cells - 1);
      const int cy = std::clamp(static_cast<int>(p.y * cells / image_size.height), 0, cells - 1);
      hit[static_cast<std::size_t>(cy * cells + cx)] = 1;
    }
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), 1)) / (cells * cells);
}

IntrinsicCalibration CalibrateIntrinsics(const Board& board,
                                         const std::vector<CalibrationView>& views,
                                         cv::Size image_size, const IntrinsicOptions& options,
                                         const std::string& source) {
  options.Check();
  IntrinsicCalibration result;
  result.board_spec = board.Spec();
  result.options = options;
  for (const CalibrationView& view : views) {
    ViewReport report;
    report.name = view.name;
    report.corners = static_cast<int>(view.detection.corner_ids.size());
    result.views.push_back(report);
  }
  int flags = 0;
  if (options.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  result.opencv_flags = flags;

  const auto count_used = [&] {
    return static_cast<int>(std::count_if(result.views.begin(), result.views.end(),
                                          [](const ViewReport& v) { return v.used; }));
  };
  cv::Mat camera_matrix, distortion;
  for (int round = 0;; ++round) {
    const int used = count_used();
    if (used < options.min_views) {
      std::string why = source + ": " + std::to_string(used) + " usable view" +
                        (used == 1 ? "" : "s") + " of the board " + board.Spec() + ", at least " +
                        std::to_string(options.min_views) + " are needed";
      const int dropped = static_cast<int>(views.size()) - used;
      if (dropped > 0) {
        why += " (" + std::to_string(dropped) + " dropped as outliers)";
      }
      throw Error(why);
    }
    std::vector<std::vector<cv::Point3f>> object_points;
    std::vector<std::vector<cv::Point2f>> image_points;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (!result.views[i].used) continue;
      object_points.push_back(views[i].detection.corners_in_page);
      image_points.push_back(views[i].detection.corners_px);
      index.push_back(i);
    }
    // FIX_ASPECT_RATIO keeps the fx/fy of the initial matrix: start from square pixels.
    camera_matrix = cv::Mat::eye(3, 3, CV_64F);
    distortion = cv::Mat::zeros(5, 1, CV_64F);
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat std_intrinsics, std_extrinsics, per_view;
    double rms = 0;
    try {
      rms = cv::calibrateCamera(  // the overload Python calls calibrateCameraExtended

          object_points, image_points, image_size, camera_matrix, distortion, rvecs, tvecs,
          std_intrinsics, std_extrinsics, per_view, flags,
          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    } catch (const cv::Exception& e) {
      throw Error(source + ": the calibration solve failed (" + std::string(e.err) +
                  "); the views may all show the board from the same angle");
    }
    std::vector<double> errors;
    for (std::size_t k = 0; k < index.size(); ++k) {
      result.views[index[k]].rms_px = per_view.at<double>(static_cast<int>(k));
      for (int j = 0; j < 3; ++j) {
        result.views[index[k]].rvec_tvec_m[j] = rvecs[k].at<double>(j);
        result.views[index[k]].rvec_tvec_m[3 + j] = tvecs[k].at<double>(j);
      }
      errors.push_back(result.views[index[k]].rms_px);
    }
    const double median = Median(errors);
    const double limit = std::max(options.outlier_factor * median, options.outlier_floor_px);
    bool dropped = false;
    for (std::size_t i : index) {
      if (result.views[i].rms_px > limit) {
        result.views[i].used = false;
        result.views[i].dropped_because = "outlier: RMS " + FormatFixed(result.views[i].rms_px, 3) +
                                          " px > " + FormatFixed(options.outlier_factor, 1) +
                                          " x median " + FormatFixed(median, 3) + " px";
        dropped = true;
      }
    }
    if (dropped) continue;

    result.rms_px = rms;
    result.camera.width_px = image_size.width;
    result.camera.height_px = image_size.height;
    result.camera.fx = camera_matrix.at<double>(0, 0);
    result.camera.fy = camera_matrix.at<double>(1, 1);
    result.camera.cx = camera_matrix.at<double>(0, 2);
    result.camera.cy = camera_matrix.at<double>(1, 2);
    for (int k = 0; k < 5; ++k) result.camera.distortion[k] = distortion.at<double>(k);
    for (int k = 0; k < 9; ++k) result.std_dev[k] = std_intrinsics.at<double>(k);
    // With fx = aspect * fy solved as one unknown OpenCV reports sd(fx) = 0; it is sd(fy)
    // scaled by the same aspect.
    if (options.fix_aspect_ratio)
      result.std_dev[0] = result.std_dev[1] * result.camera.fx / result.camera.fy;
    result.views_used = static_cast<int>(index.size());
    result.coverage = ImageCoverage(image_points, image_size);
    return result;
  }
}

std::string FormatCalibrationSummary(const IntrinsicCalibration& c) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line), "board %s, image %dx%d px, %d of %zu views used\n",
                c.board_spec.c_str(), c.camera.width_px, c.camera.height_px, c.views_used,
                c.views.size());
  out << line;
  std::snprintf(line, sizeof(line), "RMS reprojection error %.3f px\n", c.rms_px);
  out << line;
  const auto& s = c.std_dev;
  std::snprintf(line, sizeof(line),
                "fx %.2f ± %.2f px   fy %.2f ± %.2f px   cx %.2f ± %.2f px   cy %.2f ± %.2f px\n",
                c.camera.fx, s[0], c.camera.fy, s[1], c.camera.cx, s[2], c.camera.cy, s[3]);
  out << line;
  const auto& d = c.camera.distortion;
  std::snprintf(line, sizeof(line),
                "k1 %.4f ± %.4f   k2 %.4f ± %.4f   p1 %.5f ± %.5f   p2 %.5f ± %.5f   "
                "k3 %.4f ± %.4f\n",
                d[0], s[4], d[1], s[5], d[2], s[6], d[3], s[7], d[4], s[8]);
  out << line;
  std::snprintf(line, sizeof(line), "corners cover %.0f %% of the image (10x10 grid)%s\n",
                100 * c.coverage,
                c.coverage < 0.5 ? "; move the board into the corners for a better fit" : "");
  out << line;
  out << "per-view RMS (px):\n";
  for (const ViewReport& v : c.views) {
    std::snprintf(line, sizeof(line), "  %-40s %4d corners  %7.3f  %s\n", v.name.c_str(), v.corners,
                  v.rms_px, v.used ? "used" : ("dropped: " + v.dropped_because).c_str());
    out << line;
  }
  return out.str();
}

}  // namespace gaitkit
