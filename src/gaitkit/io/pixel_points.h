#pragma once

// 2D points as another tool wrote them (DeepLabCut, DLTdv), read into one table before they
// are matched to the subject's markers. Pixels are in OpenCV's convention: origin at the
// centre of the top-left pixel, u to the right, v down, so that a pixel's centre has integer
// coordinates counted from 0. Each reader converts its tool's convention to this one.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace gaitkit {

enum class PointFormat { kGaitkit, kDeepLabCut, kDltdv };

inline std::string PointFormatName(PointFormat format) {
  switch (format) {
    case PointFormat::kGaitkit:
      return "gaitkit markers.csv";
    case PointFormat::kDeepLabCut:
      return "DeepLabCut CSV";
    case PointFormat::kDltdv:
      return "DLTdv xypts CSV";
  }
  return "?";
}

struct PixelSample {
  double u_px = std::numeric_limits<double>::quiet_NaN();
  double v_px = std::numeric_limits<double>::quiet_NaN();
  // The tool's own score in [0, 1] (DeepLabCut's likelihood); NaN when the tool has none.
  double likelihood = std::numeric_limits<double>::quiet_NaN();

  bool Present() const { return u_px == u_px && v_px == v_px; }
};

struct PixelPoints {
  std::filesystem::path source;
  PointFormat format = PointFormat::kDeepLabCut;
  std::vector<std::string> names;  // DeepLabCut bodyparts, or DLTdv points "pt1", "pt2", ...
  int names_line = 0;              // the header line that names them
  bool has_likelihood = false;
  std::vector<int> frames;                        // the 0-based video frame of each data row
  std::vector<int> lines;                         // the file line of each data row
  std::vector<std::vector<PixelSample>> samples;  // [point][data row]

  // Index into names, or -1.
  int Find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
};

}  // namespace gaitkit
