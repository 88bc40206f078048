#pragma once

// The walking plane (DESIGN.md §2): the pose of the plane the subject walks in, from one
// image of a board standing in that plane, and the mapping between pixels and plane
// coordinates. Plane frame: X along the board's rows (or columns, whichever points nearer
// the image's right: horizontal when the board stands level), Y up, Z toward the camera
// (right-handed); the origin is the board's corner id 0. Levelling from floor points turns
// X onto the floor line. Metres inside the library; plane.yaml stores mm.

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "gaitkit/camera/board.h"
#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/camera_model.h"

namespace gaitkit {

struct WalkingPlane {
  CameraModel camera;
  Eigen::Isometry3d camera_from_plane = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_from_board = Eigen::Isometry3d::Identity();  // the page frame
  double reprojection_rms_px = 0;
  double reprojection_max_px = 0;
  int corners = 0;
  std::string board_spec;
  std::string image;
  double levelling_tilt_rad = 0;       // rotation about Z applied by LevelWalkingPlane
  double levelling_floor_shift_m = 0;  // origin moved up by this to put the floor at Y = 0
  // Relative SD of lengths measured in the plane, from the board pose's uncertainty
  // (plane_scale_uncertainty.h); NaN when not measured (a scale bar, an older plane.yaml).
  double scale_relative_sd = std::numeric_limits<double>::quiet_NaN();

  // The point of the plane parallel to the walking plane at `lateral_offset_m` (positive
  // toward the camera) that the pixel sees, as (X, Y) in the plane frame. Throws Error when
  // the pixel's ray does not meet that plane in front of the camera.
  Eigen::Vector2d PixelToPlane(const Eigen::Vector2d& pixel, double lateral_offset_m = 0) const;
  // The pixel that sees (X, Y, lateral_offset_m) of the plane frame, distortion included.
  Eigen::Vector2d PlaneToPixel(const Eigen::Vector2d& point_in_plane_m,
                               double lateral_offset_m = 0) const;
};

// The plane frame defined by a board pose (camera_from_board, page frame) and the board.
Eigen::Isometry3d PlaneFrameFromBoardPose(const Eigen::Isometry3d& camera_from_board,
                                          const Board& board);

// solvePnP (IPPE, then Levenberg-Marquardt on the distorted pixels) on one detection.
WalkingPlane EstimateWalkingPlane(const CameraModel& camera, const Board& board,
                                  const BoardDetection& detection, const std::string& image);

// Reads the image, checks its resolution against the camera (`camera_source` names the
// camera file in the message), detects the board and estimates the plane.
WalkingPlane CalibrateWalkingPlane(const CameraModel& camera, const std::string& camera_source,
                                   const Board& board, const std::string& image_path,
                                   const BoardDetectorOptions& options = {});

struct LevellingResult {
  double tilt_rad = 0;        // angle of the floor line in the old frame, now corrected
  double floor_shift_m = 0;   // the floor's old Y, now 0
  double residual_rms_m = 0;  // scatter of the points about the fitted floor line
  int points = 0;
};

// Levelling: `floor_pixels` (e.g. stance footprints, at `lateral_offset_m`) lie on the floor.
// Fits the floor line in the plane, turns the frame about Z so the line is horizontal (X
// along the floor) and moves the origin so the floor is Y = 0. Throws Error for fewer than
// 2 points or points spanning less than 10 mm.
LevellingResult LevelWalkingPlane(WalkingPlane* plane,
                                  const std::vector<Eigen::Vector2d>& floor_pixels,
                                  double lateral_offset_m = 0);

// Floor points for levelling from a CSV file: one `u_px,v_px` pair a line, an optional
// header line, `#` comments. Throws Error naming the file and line.
std::vector<Eigen::Vector2d> ReadPixelsCsv(const std::string& path);

std::string PlaneFileText(const WalkingPlane& plane);
void WritePlaneFile(const std::string& path, const WalkingPlane& plane, bool overwrite);
// Throws Error naming the file and the key.
WalkingPlane ReadPlaneFile(const std::string& path);

// The summary printed by `gaitkit calibrate plane`.
std::string FormatPlaneSummary(const WalkingPlane& plane);

}  // namespace gaitkit
