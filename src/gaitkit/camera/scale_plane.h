#pragma once

// Ruler-only calibration (issue 13): many labs that digitise by hand have nothing but a scale
// bar in the walking plane. Two image points and their distance give the plane's scale, and
// nothing else: the plane is taken as facing the camera squarely (fronto-parallel), X along
// the image's rows to the right, Y up the image, the origin at a chosen pixel.
//  - With a calibrated camera (camera.yaml), the pixels are undistorted and the plane's depth
//    follows from the focal length (Z = distance / |n1 − n2| in normalised coordinates), so
//    lens distortion and the legs' lateral offsets are corrected; perspective from a plane
//    that does not face the camera squarely is not.
//  - Without one, the camera is undistorted with the image's resolution and a focal length
//    that puts the plane 1 km away: a pure scale (orthographic). Lens distortion, perspective
//    and the legs' depth are then all left uncorrected, and the files say so.
// The plane's board_spec starts with kScaleOnlyPrefix, which the run reports.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "gaitkit/camera/camera_model.h"
#include "gaitkit/camera/walking_plane.h"

namespace gaitkit {

inline constexpr const char* kScaleOnlyPrefix = "scale-only";

struct ScaleBar {
  Eigen::Vector2d first_px, second_px;
  double distance_m = 0;
};

// "U1,V1,U2,V2:DIST_MM". Throws Error naming the text and what was expected.
ScaleBar ParseScaleBar(const std::string& text);
// "U,V". Throws Error.
Eigen::Vector2d ParsePixel(const std::string& text, const std::string& what);

// The undistorted camera of the image's resolution used when no camera.yaml exists.
CameraModel ScaleOnlyCamera(int width_px, int height_px, const ScaleBar& bar);

// `camera_calibrated`: the camera came from a camera.yaml (what the plane says it corrects).
// `origin_px` defaults to the scale bar's first point. Throws Error for points that coincide.
WalkingPlane ScaleOnlyPlane(const CameraModel& camera, bool camera_calibrated,
                            const ScaleBar& bar, const std::optional<Eigen::Vector2d>& origin_px);

bool IsScaleOnly(const WalkingPlane& plane);
// What a scale-only plane leaves uncorrected (for summary.json).
std::string ScaleOnlyLimitations(const WalkingPlane& plane);

// camera.yaml for ScaleOnlyCamera (OpenCV FileStorage, readable by ReadCameraFile).
std::string ScaleOnlyCameraFileText(const CameraModel& camera);

}  // namespace gaitkit
