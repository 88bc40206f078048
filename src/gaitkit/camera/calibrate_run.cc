#include "gaitkit/camera/calibrate_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "gaitkit/camera/board.h"
#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/board_target.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/view_selection.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"

namespace gaitkit {
namespace {

// Fails before any work when the output exists, so a long calibration is not thrown away.
void CheckOutput(const std::string& path, bool force) {
  Check(force || !std::filesystem::exists(path),
        path + ": already exists; pass --force to overwrite it");
}

}  // namespace

std::string RunIntrinsicsCalibration(const IntrinsicsRunOptions& run) {
  CheckOutput(run.out, run.force);
  const Board board = ParseBoard(run.board);
  const BoardDetector detector(board);
  CollectedViews collected;
  std::string source_name;
  if (!run.video.empty()) {
    VideoSamplingOptions sampling;
    sampling.step = run.step;
    sampling.max_views = run.max_views;
    collected = CollectVideoViews(detector, run.video, sampling);
    source_name = run.video;
  } else {
    collected = CollectImageViews(detector, run.images);
    source_name =
        run.images.size() == 1 ? run.images[0] : std::to_string(run.images.size()) + " images";
  }
  const IntrinsicCalibration calibration =
      CalibrateCollectedViews(board, collected, run.options, source_name);
  WriteCameraFile(run.out, calibration, run.force);
  return FormatCalibrationSummary(calibration) + "wrote " + run.out + "\n";
}

std::string RunPlaneCalibration(const PlaneRunOptions& run) {
  CheckOutput(run.out, run.force);
  const CameraModel camera = ReadCameraFile(run.camera);
  const Board board = ParseBoard(run.board);
  WalkingPlane plane = CalibrateWalkingPlane(camera, run.camera, board, run.image);
  std::string levelling;
  if (!run.floor_points.empty()) {
    const LevellingResult result =
        LevelWalkingPlane(&plane, ReadPixelsCsv(run.floor_points), run.floor_offset_m);
    char text[256];
    std::snprintf(text, sizeof(text),
                  "levelling: %d floor points, tilt %.2f deg corrected, floor moved %.1f mm "
                  "to Y = 0, scatter %.2f mm RMS\n",
                  result.points, result.tilt_rad * 180 / M_PI, result.floor_shift_m * 1e3,
                  result.residual_rms_m * 1e3);
    levelling = text;
  }
  WritePlaneFile(run.out, plane, run.force);
  return FormatPlaneSummary(plane) + levelling + "wrote " + run.out + "\n";
}

std::string RunScalePlaneCalibration(const ScalePlaneRunOptions& run) {
  CheckOutput(run.out, run.force);
  CameraModel camera;
  std::string camera_out;
  if (!run.camera.empty()) {
    camera = ReadCameraFile(run.camera);
  } else {
    int w = run.width_px, h = run.height_px;
    if (!run.image.empty()) {
      const cv::Mat image = cv::imread(run.image, cv::IMREAD_GRAYSCALE);
      Check(!image.empty(), run.image + ": cannot read the image (for its resolution)");
      w = image.cols, h = image.rows;
    }
    camera = ScaleOnlyCamera(w, h, run.bar);
    camera_out = (std::filesystem::path(run.out).parent_path() / "camera.yaml").string();
    CheckOutput(camera_out, run.force);
  }
  const WalkingPlane plane = ScaleOnlyPlane(camera, !run.camera.empty(), run.bar, run.origin_px);
  std::string printed;
  if (!camera_out.empty()) {
    WriteFileAtomically(camera_out, ScaleOnlyCameraFileText(camera), run.force);
    printed += "wrote " + camera_out + " (undistorted, " + std::to_string(camera.width_px) + "x" +
               std::to_string(camera.height_px) + " px; no camera.yaml was given)\n";
  }
  WritePlaneFile(run.out, plane, run.force);
  const double span_px = (run.bar.first_px - run.bar.second_px).norm();
  return printed + "scale " + FormatFixed(span_px / (run.bar.distance_m * 1e3), 4) +
         " px/mm from " + FormatFixed(span_px, 1) + " px over " +
         FormatFixed(run.bar.distance_m * 1e3, 2) + " mm; " + ScaleOnlyLimitations(plane) +
         "\nwrote " + run.out + "\n";
}

std::string RunBoardPrint(const std::string& board_spec, const std::string& print, double dpi,
                          bool force) {
  const Board board = ParseBoard(board_spec);
  WriteBoardTarget(board, print, dpi, force);
  const Eigen::Vector2d size = board.PatternSizeMm();
  return "wrote " + print + ": " + board.Spec() + ", pattern " + FormatFixed(size.x(), 1) + " x " +
         FormatFixed(size.y(), 1) + " mm plus " + FormatFixed(board.margin_mm, 1) +
         " mm margins; print at 100 % (no fit-to-page) and measure a square before use\n";
}

}  // namespace gaitkit
