#pragma once

// camera.yaml: OpenCV FileStorage YAML shaped like OpenCV's calibration sample (DESIGN.md §4),
// readable by cv::FileStorage: image_width, image_height, camera_matrix,
// distortion_coefficients, avg_reprojection_error, per_view_reprojection_errors, the board and
// the views used, plus the intrinsics' standard deviations and the views dropped and why.

#include <opencv2/core.hpp>
#include <string>

#include "gaitkit/camera/camera_model.h"
#include "gaitkit/camera/intrinsic_calibration.h"

namespace gaitkit {

std::string CameraFileText(const IntrinsicCalibration& calibration);
void WriteCameraFile(const std::string& path, const IntrinsicCalibration& calibration,
                     bool overwrite);

// Reads image size, camera matrix and distortion from any OpenCV-style calibration file
// (ours or OpenCV's sample). Throws Error naming the file and the key.
CameraModel ReadCameraFile(const std::string& path);

// Opens an OpenCV FileStorage file for reading; throws Error naming the file when it is
// missing or not FileStorage YAML/XML. Shared by the camera and plane readers.
cv::FileStorage OpenFileStorage(const std::string& path);

// The numbers under `key` as a CV_64F matrix, checked before OpenCV sees them: an
// !!opencv-matrix whose rows x cols disagree with its data makes cv::FileNode's >> fail an
// assertion. Accepts an !!opencv-matrix (rows, cols, dt, data), a list of numbers (a column)
// or a single number. Throws Error "<path>: <key>: expected ..." for a missing key (when
// `required`), a shape that does not match the data, more than 10^4 values, or a value that is
// not a finite number. An absent optional key gives an empty matrix.
cv::Mat ReadNumbers(const cv::FileStorage& fs, const std::string& path, const std::string& key,
                    bool required = true);

// An integer under `key` (image_width, ...). Throws Error naming the file and key when it is
// missing or is not an integer in [lo, hi].
int ReadInteger(const cv::FileStorage& fs, const std::string& path, const std::string& key, int lo,
                int hi);

}  // namespace gaitkit
