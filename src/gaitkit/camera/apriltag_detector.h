#pragma once

// A thin RAII wrapper over libapriltag (AprilTag 3): detection of one tag family in a grey
// image, and the tag bit patterns used to draw AprilTag grids.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace gaitkit {

struct AprilTagOptions {
  // 1 = full resolution: the quads are fitted on every pixel, which sub-pixel corners need.
  // kAutoDecimate: chosen from the tags' size in the image by whoever knows it (the tag
  // tracker, tag_marker_tracker.cc); a detector needs it resolved to a factor >= 1.
  static constexpr double kAutoDecimate = 0;
  double quad_decimate = 1.0;
  double quad_sigma = 0.0;
  bool refine_edges = true;
  int threads = 1;
  int max_hamming = 1;  // bits corrected; more raises false positives on small tags
  void Check() const;   // a factor >= 1 or kAutoDecimate, and the rest in range
};

struct AprilTagDetection {
  int id = 0;
  int hamming = 0;
  double decision_margin = 0;
  // libapriltag's order: counter-clockwise in the image starting at the tag's bottom-left
  // (bottom-left, bottom-right, top-right, top-left of the upright tag), in pixels, with
  // pixel centres at integer coordinates like OpenCV (libapriltag's own output is 0.5 px
  // larger in x and y: its origin is the first pixel's corner).
  std::array<Eigen::Vector2d, 4> corners_px;
};

// The families with a black border that grids can use.
bool IsSupportedAprilTagFamily(const std::string& family);

// The cells of one tag, row-major, total_width × total_width, true for black; the black
// border spans the central width_at_border cells.
struct AprilTagBits {
  int total_width = 0;
  int width_at_border = 0;
  std::vector<bool> black;
};
AprilTagBits AprilTagCells(const std::string& family, int id);
int AprilTagFamilySize(const std::string& family);

class AprilTagDetector {
 public:
  AprilTagDetector(const std::string& family, const AprilTagOptions& options);
  ~AprilTagDetector();
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;

  // `gray` is CV_8UC1.
  std::vector<AprilTagDetection> Detect(const cv::Mat& gray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitkit
