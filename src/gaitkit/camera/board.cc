#include "gaitkit/camera/board.h"

#include <charconv>
#include <filesystem>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <sstream>

#include "gaitkit/camera/apriltag_detector.h"
#include "gaitkit/camera/charuco_board.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/yaml_reader.h"

namespace gaitkit {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

bool ParseInt(const std::string& text, int* value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

bool ParseDouble(const std::string& text, double* value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

// "9x6" → (9, 6).
void ParseSize(const std::string& spec, const std::string& text, int* cols, int* rows) {
  const std::vector<std::string> parts = Split(text, 'x');
  if (parts.size() != 2 || !ParseInt(parts[0], cols) || !ParseInt(parts[1], rows)) {
    throw Error("board spec '" + spec + "': '" + text +
                "' is not a size; expected COLSxROWS, e.g. 9x6");
  }
}

double ParseLength(const std::string& spec, const std::string& text, const std::string& what) {
  double value = 0;
  if (!ParseDouble(text, &value)) {
    throw Error("board spec '" + spec + "': " + what + " '" + text + "' is not a number");
  }
  return value;
}

constexpr const char* kInlineForms =
    "expected checkerboard:COLSxROWS:SQUARE_MM (inner corners, e.g. checkerboard:9x6:25), "
    "charuco:SQUARES_XxSQUARES_Y:SQUARE_MM:MARKER_MM[:DICT] or "
    "aprilgrid:COLSxROWS:TAG_MM[:SPACING[:FAMILY]], or a board YAML file";

Board ParseInline(const std::string& spec) {
  const std::vector<std::string> parts = Split(spec, ':');
  Board board;
  board.source = spec;
  const std::string& type = parts[0];
  if (type == "checkerboard") {
    if (parts.size() != 3) throw Error("board spec '" + spec + "': " + kInlineForms);
    board.type = BoardType::kCheckerboard;
    ParseSize(spec, parts[1], &board.cols, &board.rows);
    board.square_mm = ParseLength(spec, parts[2], "square size (mm)");
  } else if (type == "charuco") {
    if (parts.size() != 4 && parts.size() != 5) {
      throw Error("board spec '" + spec + "': " + kInlineForms);
    }
    board.type = BoardType::kCharuco;
    ParseSize(spec, parts[1], &board.cols, &board.rows);
    board.square_mm = ParseLength(spec, parts[2], "square size (mm)");
    board.marker_mm = ParseLength(spec, parts[3], "marker size (mm)");
    if (parts.size() == 5) board.dictionary = parts[4];
  } else if (type == "aprilgrid") {
    if (parts.size() < 3 || parts.size() > 5) {
      throw Error("board spec '" + spec + "': " + kInlineForms);
    }
    board.type = BoardType::kAprilGrid;
    ParseSize(spec, parts[1], &board.cols, &board.rows);
    board.tag_mm = ParseLength(spec, parts[2], "tag size (mm)");
    if (parts.size() >= 4) board.tag_spacing = ParseLength(spec, parts[3], "tag spacing");
    if (parts.size() == 5) board.family = parts[4];
  } else {
    throw Error("board spec '" + spec + "': unknown board type '" + type + "'; " + kInlineForms);
  }
  board.Check();
  return board;
}

}  // namespace

std::string Board::TypeName() const {
  switch (type) {
    case BoardType::kCheckerboard:
      return "checkerboard";
    case BoardType::kCharuco:
      return "charuco";
    case BoardType::kAprilGrid:
      return "aprilgrid";
  }
  return "?";
}

std::string Board::Spec() const {
  std::ostringstream out;
  out << TypeName() << ":" << cols << "x" << rows << ":";
  switch (type) {
    case BoardType::kCheckerboard:
      out << square_mm;
      break;
    case BoardType::kCharuco:
      out << square_mm << ":" << marker_mm << ":" << dictionary;
      break;
    case BoardType::kAprilGrid:
      out << tag_mm << ":" << tag_spacing << ":" << family;
      break;
  }
  return out.str();
}

void Board::Check() const {
  const std::string where = "board '" + source + "'";
  const auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw Error(where + ": " + what);
  };
  require(margin_mm >= 0 && margin_mm <= 1e4, "margin_mm must be from 0 to 10000 mm");
  // Bounds before anything is allocated: a board drawn or detected is cols x rows cells, so
  // 100000x99999 would ask for gigabytes. No printable target has more than 200 a side, nor
  // cells above 10 m.
  constexpr int kMaxCells = 200;
  require(cols <= kMaxCells && rows <= kMaxCells,
          "expected at most " + std::to_string(kMaxCells) + " columns and rows, got " +
              std::to_string(cols) + "x" + std::to_string(rows));
  for (double size_mm : {square_mm, marker_mm, tag_mm}) {
    require(!(size_mm > 1e4), "expected cell, marker and tag sizes up to 10000 mm");
  }
  switch (type) {
    case BoardType::kCheckerboard:
      // findChessboardCornersSB needs at least 3 inner corners each way to fit its grid.
      require(cols >= 3 && rows >= 3, "a checkerboard needs at least 3x3 inner corners, got " +
                                          std::to_string(cols) + "x" + std::to_string(rows));
      // A square board is ambiguous under 90° rotations, so the corner ids would flip.
      require(cols != rows, "a checkerboard needs different column and row counts (" +
                                std::to_string(cols) + "x" + std::to_string(rows) +
                                " is ambiguous under rotation)");
      require(square_mm > 0, "square_mm must be positive");
      break;
    case BoardType::kCharuco:
      require(cols >= 3 && rows >= 3, "a ChArUco board needs at least 3x3 squares");
      require(square_mm > 0, "square_mm must be positive");
      require(marker_mm > 0 && marker_mm < square_mm,
              "marker_mm must be positive and smaller than square_mm");
      CharucoDictionary(*this);  // throws for an unknown dictionary or too few markers
      break;
    case BoardType::kAprilGrid:
      require(cols >= 1 && rows >= 1 && cols * rows >= 2, "an aprilgrid needs at least 2 tags");
      require(tag_mm > 0, "tag_size_mm must be positive");
      // libapriltag needs the tag's white border (one cell) clear of the next tag.
      require(tag_spacing > 0 && tag_spacing <= 2, "tag_spacing must be in (0, 2]");
      require(IsSupportedAprilTagFamily(family),
              "family '" + family + "' is not supported; expected tag36h11, tag25h9 or tag16h5");
      require(first_id >= 0 && first_id + cols * rows <= AprilTagFamilySize(family),
              "tags " + std::to_string(first_id) + ".." +
                  std::to_string(first_id + cols * rows - 1) + " do not all exist in " + family);
      {
        const AprilTagBits bits = AprilTagCells(family, 0);
        const double border =
            tag_mm / bits.width_at_border * (bits.total_width - bits.width_at_border) / 2.0;
        require(tag_spacing * tag_mm >= 2 * border,
                "tag_spacing must leave room for the tags' white borders (>= " +
                    std::to_string(2 * border / tag_mm) + ")");
      }
      break;
  }
}

int Board::CornerCount() const {
  switch (type) {
    case BoardType::kCheckerboard:
      return cols * rows;
    case BoardType::kCharuco:
      return (cols - 1) * (rows - 1);
    case BoardType::kAprilGrid:
      return 4 * cols * rows;
  }
  return 0;
}

Eigen::Vector2d Board::PatternSizeMm() const {
  switch (type) {
    case BoardType::kCheckerboard:
      return {(cols + 1) * square_mm, (rows + 1) * square_mm};
    case BoardType::kCharuco:
      return {cols * square_mm, rows * square_mm};
    case BoardType::kAprilGrid: {
      // Kalibr draws a black square of the spacing's size at every gap crossing, the outer
      // ones included, so the pattern reaches one spacing beyond the tags.
      const double pitch = tag_mm * (1 + tag_spacing);
      const double spacing = tag_mm * tag_spacing;
      return {cols * pitch + spacing, rows * pitch + spacing};
    }
  }
  return {0, 0};
}

Eigen::Vector3d Board::CornerInPage(int id) const {
  assert(id >= 0 && id < CornerCount());
  switch (type) {
    case BoardType::kCheckerboard: {
      const int col = id % cols, row = id / cols;
      return Eigen::Vector3d((col + 1) * square_mm, (row + 1) * square_mm, 0) * 1e-3;
    }
    case BoardType::kCharuco: {
      const int inner = cols - 1;
      const int col = id % inner, row = id / inner;
      return Eigen::Vector3d((col + 1) * square_mm, (row + 1) * square_mm, 0) * 1e-3;
    }
    case BoardType::kAprilGrid: {
      const int tag = id / 4, k = id % 4;
      const int col = tag % cols, row_from_bottom = tag / cols;
      const double pitch = tag_mm * (1 + tag_spacing);
      const double spacing = tag_mm * tag_spacing;
      const double left = spacing + col * pitch;
      const double top = spacing + (rows - 1 - row_from_bottom) * pitch;
      // k: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left (libapriltag's order).
      const double x = (k == 1 || k == 2) ? left + tag_mm : left;
      const double y = (k == 0 || k == 1) ? top + tag_mm : top;
      return Eigen::Vector3d(x, y, 0) * 1e-3;
    }
  }
  return Eigen::Vector3d::Zero();
}

std::vector<Eigen::Vector4d> Board::BlackRectanglesMm() const {
  std::vector<Eigen::Vector4d> rects;
  switch (type) {
    case BoardType::kCheckerboard:
      for (int row = 0; row <= rows; ++row) {
        for (int col = 0; col <= cols; ++col) {
          if ((row + col) % 2 == 0) {
            rects.emplace_back(col * square_mm, row * square_mm, square_mm, square_mm);
          }
        }
      }
      break;
    case BoardType::kCharuco: {
      // OpenCV 4.6's layout: the top-left square is black and the markers fill the white
      // squares row by row from the top; its board frame is our page frame (y down).
      const cv::Ptr<cv::aruco::CharucoBoard> charuco = MakeCharucoBoard(*this);
      for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
          if ((row + col) % 2 == 0) {
            rects.emplace_back(col * square_mm, row * square_mm, square_mm, square_mm);
          }
        }
      }
      const cv::Ptr<cv::aruco::Dictionary> dict = charuco->dictionary;
      const int cells = dict->markerSize + 2;
      const double cell_mm = marker_mm / cells;
      for (std::size_t m = 0; m < charuco->ids.size(); ++m) {
        cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(
            dict->bytesList.rowRange(charuco->ids[m], charuco->ids[m] + 1), dict->markerSize);
        const cv::Point3f top_left = charuco->objPoints[m][0];
        for (int y = 0; y < cells; ++y) {
          for (int x = 0; x < cells; ++x) {
            const bool border = x == 0 || y == 0 || x == cells - 1 || y == cells - 1;
            if (border || bits.at<uchar>(y - 1, x - 1) == 0) {
              rects.emplace_back(top_left.x * 1e3 + x * cell_mm, top_left.y * 1e3 + y * cell_mm,
                                 cell_mm, cell_mm);
            }
          }
        }
      }
      break;
    }
    case BoardType::kAprilGrid: {
      const double pitch = tag_mm * (1 + tag_spacing);
      const double spacing = tag_mm * tag_spacing;
      for (int row = 0; row <= rows; ++row) {
        for (int col = 0; col <= cols; ++col) {
          rects.emplace_back(col * pitch, row * pitch, spacing, spacing);
        }
      }
      for (int tag = 0; tag < cols * rows; ++tag) {
        const AprilTagBits bits = AprilTagCells(family, first_id + tag);
        const double cell_mm = tag_mm / bits.width_at_border;
        const int border_cells = (bits.total_width - bits.width_at_border) / 2;
        const Eigen::Vector3d top_left = CornerInPage(4 * tag + 3) * 1e3;
        for (int y = 0; y < bits.total_width; ++y) {
          for (int x = 0; x < bits.total_width; ++x) {
            if (!bits.black[static_cast<std::size_t>(y * bits.total_width + x)]) continue;
            rects.emplace_back(top_left.x() + (x - border_cells) * cell_mm,
                               top_left.y() + (y - border_cells) * cell_mm, cell_mm, cell_mm);
          }
        }
      }
      break;
    }
  }
  return rects;
}

Board LoadBoardFile(const std::string& path) {
  const YamlReader yaml = YamlReader::LoadFile(path);
  Board board;
  board.source = path;
  const std::string type = yaml["type"].String();
  if (type == "checkerboard") {
    yaml.CheckKeys({"type", "cols", "rows", "square_mm", "margin_mm"});
    board.type = BoardType::kCheckerboard;
    board.cols = yaml["cols"].Integer("the number of inner corners along a row");
    board.rows = yaml["rows"].Integer("the number of inner corners along a column");
    board.square_mm = yaml["square_mm"].PositiveNumber("the square side in mm");
  } else if (type == "charuco") {
    yaml.CheckKeys(
        {"type", "squares_x", "squares_y", "square_mm", "marker_mm", "dictionary", "margin_mm"});
    board.type = BoardType::kCharuco;
    board.cols = yaml["squares_x"].Integer("the number of squares along a row");
    board.rows = yaml["squares_y"].Integer("the number of squares along a column");
    board.square_mm = yaml["square_mm"].PositiveNumber("the square side in mm");
    board.marker_mm = yaml["marker_mm"].PositiveNumber("the marker side in mm");
    if (auto dict = yaml.Optional("dictionary")) board.dictionary = dict->String();
  } else if (type == "aprilgrid") {
    yaml.CheckKeys({"type", "tag_cols", "tag_rows", "tag_size_mm", "tag_spacing", "family",
                    "first_id", "margin_mm"});
    board.type = BoardType::kAprilGrid;
    board.cols = yaml["tag_cols"].Integer("the number of tags along a row");
    board.rows = yaml["tag_rows"].Integer("the number of tags along a column");
    board.tag_mm = yaml["tag_size_mm"].PositiveNumber("the tag's black-border side in mm");
    if (auto s = yaml.Optional("tag_spacing")) {
      board.tag_spacing = s->PositiveNumber("the gap between tags divided by the tag size");
    }
    if (auto f = yaml.Optional("family")) board.family = f->String();
    if (auto f = yaml.Optional("first_id")) board.first_id = f->Integer("a tag id >= 0");
  } else {
    yaml["type"].Fail("unknown board type '" + type +
                      "'; expected checkerboard, charuco or aprilgrid");
  }
  if (auto m = yaml.Optional("margin_mm")) board.margin_mm = m->NonNegativeNumber("mm >= 0");
  board.Check();
  return board;
}

Board ParseBoard(const std::string& spec) {
  Check(!spec.empty(), std::string("empty board spec; ") + kInlineForms);
  const std::string type = spec.substr(0, spec.find(':'));
  if (spec.find(':') != std::string::npos &&
      (type == "checkerboard" || type == "charuco" || type == "aprilgrid")) {
    return ParseInline(spec);
  }
  // The error_code form: a spec that is no valid path at all (fuzzing found a 260-byte one:
  // "File name too long") must be the error below, not an uncaught filesystem_error.
  std::error_code ec;
  if (std::filesystem::exists(spec, ec)) return LoadBoardFile(spec);
  throw Error("board '" + spec + "': neither a board file nor an inline spec; " + kInlineForms);
}

}  // namespace gaitkit
