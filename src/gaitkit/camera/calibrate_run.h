#pragma once

// `gaitkit calibrate`'s three jobs as library calls, so the CLI only parses options (issue
// 11, thin CLI): intrinsics from board views → camera.yaml, the walking plane from one board
// image (or a ruler) → plane.yaml, and a printable board. Each checks that its outputs are
// free before any work (a long calibration is not thrown away), writes them atomically, and
// returns what the command prints.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/camera/intrinsic_calibration.h"
#include "gaitkit/camera/scale_plane.h"

namespace gaitkit {

struct IntrinsicsRunOptions {
  std::string board;  // a board file or an inline spec
  std::vector<std::string> images;
  std::string video;  // instead of images: every `step`-th frame, at most `max_views` kept
  int step = 10, max_views = 30;
  IntrinsicOptions options;  // min_views included
  std::string out;           // camera.yaml
  bool force = false;
};
// The calibration summary and "wrote OUT".
std::string RunIntrinsicsCalibration(const IntrinsicsRunOptions& run);

struct PlaneRunOptions {
  std::string camera, board, image;  // camera.yaml, the board, its image in the walking plane
  std::string floor_points;          // optional CSV of floor pixels for levelling
  double floor_offset_m = 0;         // their lateral offset, + toward the camera
  std::string out;                   // plane.yaml
  bool force = false;
};
// The plane summary, the levelling line when levelled, and "wrote OUT".
std::string RunPlaneCalibration(const PlaneRunOptions& run);

// Ruler-only (camera/scale_plane.h): with no camera.yaml an undistorted one is written beside
// plane.yaml, at the resolution of `image` (any frame) or else `width_px` × `height_px`.
struct ScalePlaneRunOptions {
  ScaleBar bar;
  std::optional<Eigen::Vector2d> origin_px;
  std::string camera;               // camera.yaml, or empty
  std::string image;                // without a camera: a frame, for its resolution
  int width_px = 0, height_px = 0;  // without a camera or an image
  std::string out;                  // plane.yaml
  bool force = false;
};
// "wrote camera.yaml" when one was made, the scale line and "wrote OUT".
std::string RunScalePlaneCalibration(const ScalePlaneRunOptions& run);

// A printable board target (PNG at `dpi`, or PDF); returns the "wrote ..." line.
std::string RunBoardPrint(const std::string& board, const std::string& print, double dpi,
                          bool force);

}  // namespace gaitkit
