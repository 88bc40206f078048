#include "gaitkit/camera/camera_file.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <thread>
#include <ctime>
#include <exception>
#include <filesystem>
#include <opencv2/core.hpp>

#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {

std::string CameraFileText(const IntrinsicCalibration& c) {
  cv::FileStorage fs("camera.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                        cv::FileStorage::FORMAT_YAML);
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  fs << "calibration_time" << stamp;
  fs << "image_width" << c.camera.width_px;
  fs << "image_height" << c.camera.height_px;
  fs << "board" << c.board_spec;
  fs << "nframes" << c.views_used;
  fs << "views_used" << c.views_used;
  fs << "flags" << c.opencv_flags;
  fs << "fix_aspect_ratio" << static_cast<int>(c.options.fix_aspect_ratio);
  fs << "zero_tangential" << static_cast<int>(c.options.zero_tangential);
  fs << "fix_k3" << static_cast<int>(c.options.fix_k3);
  cv::Mat k(3, 3, CV_64F);
  const Eigen::Matrix3d kk = c.camera.CameraMatrix();
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) k.at<double>(r, col) = kk(r, col);
  }
  fs << "camera_matrix" << k;
  cv::Mat d(5, 1, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = c.camera.distortion[i];
  fs << "distortion_coefficients" << d;
  fs.writeComment("standard deviations: fx, fy, cx, cy (px), k1, k2, p1, p2, k3");
  cv::Mat sd(9, 1, CV_64F);
  for (int i = 0; i < 9; ++i) sd.at<double>(i) = c.std_dev[i];
  fs << "intrinsics_std_dev" << sd;
  fs << "avg_reprojection_error" << c.rms_px;
  std::vector<double> errors;
  for (const ViewReport& v : c.views) {
    if (v.used) errors.push_back(v.rms_px);
  }
  fs << "per_view_reprojection_errors" << cv::Mat(errors, true);
  fs << "image_coverage" << c.coverage;
  fs << "views"
     << "[";
  for (const ViewReport& v : c.views) {
    if (v.used) fs << v.name;
  }
  fs << "]";
  fs << "dropped_views"
     << "[";
  for (const ViewReport& v : c.views) {
    if (!v.used) {
      fs << "{"
         << "view" << v.name << "reason" << v.dropped_because << "}";
    }
  }
  fs << "]";
  return fs.releaseAndGetString();
}

void WriteCameraFile(const std::string& path, const IntrinsicCalibration& calibration,
                     bool overwrite) {
  WriteFileAtomically(path, CameraFileText(calibration), overwrite);
}

namespace {

// OpenCV 4.6's YAML parser loops for ever on some malformed files (fuzz_plane_yaml found one:
// tests/fuzz/regressions/plane_yaml/reduced_parser_hang.yaml), and a parse cannot be stopped
// from inside. So the file is first parsed in a child process given a time limit (2 s plus
// 1 s per MiB; a valid calibration file of 8 MiB, the largest accepted, parses in well under
// that); one that does not finish is refused. Costs a fork (a few ms) per file.
void CheckParserFinishes(const std::string& path) {
  const pid_t child = ::fork();
  if (child < 0) return;  // no process to spare: parse directly, unguarded
  if (child == 0) {
    try {
      cv::FileStorage fs(path, cv::FileStorage::READ);
    } catch (...) {
    }
    ::_exit(0);
  }
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  const double limit_s = 2.0 + (ec ? 0.0 : static_cast<double>(bytes) / (1 << 20));
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child || (done < 0 && errno != EINTR)) return;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        limit_s) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      throw Error(path + ": not a readable OpenCV FileStorage YAML/XML file (OpenCV's parser " +
                  "did not finish within " + std::to_string(static_cast<int>(limit_s)) +
                  " s; a malformed file, e.g. a line less indented than the key before it)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

cv::FileStorage OpenFileStorage(const std::string& path) {
  Check(std::filesystem::exists(path), path + ": file not found");
  CheckFileSize(path, kMaxYamlFileBytes, "calibration file");
  CheckParserFinishes(path);
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw Error(path + ": not an OpenCV FileStorage YAML/XML file (" + e.err + ")");
  } catch (const std::exception& e) {
    // OpenCV 4.6's YAML parser lets std::length_error out of some malformed maps (an empty
    // key after a nested key, found by fuzz_camera_yaml): bad input, not an internal error.
    throw Error(path + ": not an OpenCV FileStorage YAML/XML file (" + e.what() + ")");
  }
  Check(fs.isOpened(), path + ": cannot open as an OpenCV FileStorage file");
  return fs;
}

cv::Mat ReadNumbers(const cv::FileStorage& fs, const std::string& path, const std::string& key,
                    bool required) {
  const cv::FileNode node = fs[key];
  const std::string where = path + ": " + key + ": ";
  if (node.empty() || node.isNone()) {
    Check(!required, path + ": missing key '" + key + "'");
    return cv::Mat();
  }
  constexpr int kMaxValues = 10000;
  auto value_of = [&](const cv::FileNode& item, int i) {
    Check(item.isReal() || item.isInt(),
          where + "value " + std::to_string(i + 1) + ": expected a number");
    const double v = static_cast<double>(item);
    Check(std::isfinite(v), where + "value " + std::to_string(i + 1) +
                                ": expected a finite number, got " + std::to_string(v));
    return v;
  };
  if (node.isReal() || node.isInt()) return cv::Mat(1, 1, CV_64F, cv::Scalar(value_of(node, 0)));
  cv::FileNode data = node;
  int rows = 0, cols = 1;
  if (node.isMap()) {
    const cv::FileNode r = node["rows"], c = node["cols"];
    data = node["data"];
    Check(r.isInt() && c.isInt() && data.isSeq(),
          where + "expected a matrix (!!opencv-matrix with integer rows, cols and a data list)");
    rows = static_cast<int>(r), cols = static_cast<int>(c);
    Check(rows >= 1 && cols >= 1 && rows <= kMaxValues && cols <= kMaxValues &&
              static_cast<long long>(rows) * cols <= kMaxValues,
          where + "expected rows and cols from 1 with at most " + std::to_string(kMaxValues) +
              " values, got " + std::to_string(rows) + "x" + std::to_string(cols));
    Check(static_cast<long long>(data.size()) == static_cast<long long>(rows) * cols,
          where + "rows x cols is " + std::to_string(rows) + "x" + std::to_string(cols) + " = " +
              std::to_string(static_cast<long long>(rows) * cols) + " values, but data has " +
              std::to_string(data.size()));
  } else {
    Check(node.isSeq(), where + "expected a matrix or a list of numbers");
    Check(node.size() >= 1 && node.size() <= static_cast<std::size_t>(kMaxValues),
          where + "expected 1 to " + std::to_string(kMaxValues) + " numbers, got " +
              std::to_string(node.size()));
    rows = static_cast<int>(node.size());
  }
  cv::Mat m(rows, cols, CV_64F);
  int i = 0;
  for (cv::FileNodeIterator it = data.begin(); it != data.end(); ++it, ++i) {
    m.at<double>(i / cols, i % cols) = value_of(*it, i);
  }
  return m;
}

int ReadInteger(const cv::FileStorage& fs, const std::string& path, const std::string& key, int lo,
                int hi) {
  const cv::FileNode node = fs[key];
  Check(!node.empty() && !node.isNone(), path + ": missing key '" + key + "'");
  Check(node.isInt() && static_cast<int>(node) >= lo && static_cast<int>(node) <= hi,
        path + ": " + key + ": expected an integer from " + std::to_string(lo) + " to " +
            std::to_string(hi));
  return static_cast<int>(node);
}

CameraModel ReadCameraFile(const std::string& path) {
  cv::FileStorage fs = OpenFileStorage(path);
  CameraModel camera;
  try {
    camera.width_px = ReadInteger(fs, path, "image_width", 1, 100000);
    camera.height_px = ReadInteger(fs, path, "image_height", 1, 100000);
    cv::Mat k = ReadNumbers(fs, path, "camera_matrix");
    cv::Mat d = ReadNumbers(fs, path, "distortion_coefficients");
    Check(k.rows == 3 && k.cols == 3, path + ": camera_matrix must be a 3x3 matrix");
    camera.fx = k.at<double>(0, 0);
    camera.fy = k.at<double>(1, 1);
    camera.cx = k.at<double>(0, 2);
    camera.cy = k.at<double>(1, 2);
    Check(k.at<double>(0, 1) == 0, path + ": camera_matrix has a skew term; expected 0");
    d = d.reshape(1, static_cast<int>(d.total()));
    Check(d.total() >= 4, path + ": distortion_coefficients needs 4 or 5 values (k1 k2 p1 p2 k3)");
    for (int i = 0; i < std::min<int>(5, static_cast<int>(d.total())); ++i) {
      camera.distortion[i] = d.at<double>(i);
    }
    for (int i = 5; i < static_cast<int>(d.total()); ++i) {
      Check(d.at<double>(i) == 0,
            path + ": distortion_coefficients has " + std::to_string(d.total()) +
                " terms; only the 5-term model (k1 k2 p1 p2 k3) is supported");
    }
  } catch (const cv::Exception& e) {
    throw Error(path + ": malformed calibration (" + e.err + ")");
  }
  camera.Check(path);
  return camera;
}

}  // namespace gaitkit
