#pragma once

// How well one board view fixes the walking plane's scale (issue 12: the calibration's share
// of a length's uncertainty). Lengths measured in the plane scale with its distance from the
// camera, so an error in the board's pose is an error in every link length and stride length.
//
// The board pose's covariance is the usual least-squares one, σ² (JᵀJ)⁻¹, with J the
// reprojection Jacobian with respect to the pose (rvec, tvec) and σ² the corners' residual
// variance (sum of squares over 2N - 6 degrees of freedom). It is propagated, to first order,
// to the length in the plane of a horizontal segment through the image centre (the mm per px
// there). Intrinsics are taken as exact: their own error is the intrinsic calibration's.

#include <opencv2/core.hpp>

#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/camera_model.h"

namespace gaitkit {

// The relative SD (a fraction) of lengths measured in the plane of the board at pose
// (rvec, tvec) (board page -> camera, OpenCV's convention, metres), from the detection it was
// solved from. NaN when the pose is not determined (fewer than 4 corners, a singular J).
double PlaneScaleRelativeSd(const CameraModel& camera, const BoardDetection& detection,
                            const cv::Mat& rvec, const cv::Mat& tvec);

}  // namespace gaitkit
