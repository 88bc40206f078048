#include "gaitkit/io/dltdv_xypts.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {
namespace {

std::string Where(const std::filesystem::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

struct Column {
  std::string point;
  int camera = 0;
  char axis = 'X';
};

// "<point>_cam<digits>_<X|Y>" with a non-empty point name, as DLTdv names its columns;
// nullopt otherwise. (Hand-parsed: std::regex costs a false -Wmaybe-uninitialized under
// GCC 12's ASan at -O3 and recursion depth on long cells.)
std::optional<Column> ParseColumn(const std::string& cell) {
  if (cell.size() < 8) return std::nullopt;
  const char axis = cell.back();
  if ((axis != 'X' && axis != 'Y') || cell[cell.size() - 2] != '_') return std::nullopt;
  std::size_t end = cell.size() - 2;  // one past the camera's digits
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(cell[begin - 1]))) --begin;
  if (begin == end || end - begin > 6 || begin < 5 || cell.compare(begin - 4, 4, "_cam") != 0) {
    return std::nullopt;
  }
  Column column;
  column.point = cell.substr(0, begin - 4);
  column.camera = std::stoi(cell.substr(begin, end - begin));
  column.axis = axis;
  return column;
}

}  // namespace

void DltdvOptions::Check() const {
  gaitkit::Check(camera >= 1, "DLTdv options: camera must be >= 1 (cameras count from 1), got " +
                                  std::to_string(camera));
  gaitkit::Check(y_origin == DltdvYOrigin::kTop || image_height_px > 0,
                 "DLTdv options: a bottom-origin file needs the image height in pixels");
}

PixelPoints ReadDltdvXypts(const std::filesystem::path& path, const DltdvOptions& options) {
  options.Check();
  const std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() + ": empty file");
  const CsvLine& header = lines[0];
  Check(header.number == 1, Where(path, header.number) + "expected the header on line 1");
  std::vector<Column> columns;
  for (std::size_t c = 0; c < header.cells.size(); ++c) {
    std::string cell = header.cells[c];
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    const std::optional<Column> column = ParseColumn(cell);
    Check(column.has_value(),
          Where(path, 1) + "column " + std::to_string(c + 1) +
              ": expected a DLTdv xypts column like 'pt1_cam1_X' (ptN_camM_X or _Y), got " +
              QuoteForMessage(cell));
    columns.push_back(*column);
  }
  // X then Y of one point and camera; every point with the same cameras.
  std::vector<std::string> points;
  std::set<int> cameras;
  for (std::size_t c = 0; c < columns.size(); c += 2) {
    Check(columns[c].axis == 'X' && c + 1 < columns.size() && columns[c + 1].axis == 'Y' &&
              columns[c + 1].point == columns[c].point &&
              columns[c + 1].camera == columns[c].camera,
          Where(path, 1) + "column " + std::to_string(c + 1) +
              ": expected an X column followed by the Y column of the same point and camera "
              "(" +
              columns[c].point + "_cam" + std::to_string(columns[c].camera) + "_X, " +
              columns[c].point + "_cam" + std::to_string(columns[c].camera) + "_Y)");
    if (std::find(points.begin(), points.end(), columns[c].point) == points.end()) {
      points.push_back(columns[c].point);
    }
    cameras.insert(columns[c].camera);
  }
  Check(cameras.count(options.camera), [&] {
    std::string have;
    for (int cam : cameras) have += (have.empty() ? "" : ", ") + std::to_string(cam);
    return Where(path, 1) + "no columns for camera " + std::to_string(options.camera) +
           " (the mapping's `camera`); the file has camera(s) " + have;
  }());
  std::vector<int> x_column(points.size(), -1);
  for (std::size_t c = 0; c < columns.size(); c += 2) {
    if (columns[c].camera != options.camera) continue;
    const std::size_t p =
        std::find(points.begin(), points.end(), columns[c].point) - points.begin();
    Check(x_column[p] < 0, Where(path, 1) + "column " + std::to_string(c + 1) + ": " +
                               columns[c].point + "_cam" + std::to_string(options.camera) +
                               "_X appears twice");
    x_column[p] = static_cast<int>(c);
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    Check(x_column[p] >= 0, Where(path, 1) + "point " + points[p] + " has no columns for camera " +
                                std::to_string(options.camera));
  }

  PixelPoints out;
  out.source = path;
  out.format = PointFormat::kDltdv;
  out.names = points;
  out.names_line = 1;
  out.has_likelihood = false;
  out.samples.resize(points.size());
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const CsvLine& line = lines[r];
    Check(line.cells.size() == columns.size(),
          Where(path, line.number) + "expected " + std::to_string(columns.size()) +
              " cells, as in the header, got " + std::to_string(line.cells.size()));
    // One line per frame from line 2 on; a blank line would still be a frame.
    Check(line.number - 2 <= kMaxFrameIndex,
          Where(path, line.number) + "frame " + std::to_string(line.number - 2) +
              " is beyond the " + std::to_string(kMaxFrameIndex) +
              " frames a trial may have (one line per frame)");
    out.frames.push_back(line.number - 2);
    out.lines.push_back(line.number);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const int cx = x_column[p], cy = cx + 1;
      const double x = CsvNumber(line.cells[cx], path, line.number, cx + 1, header.cells[cx]);
      const double y = CsvNumber(line.cells[cy], path, line.number, cy + 1, header.cells[cy]);
      CheckMagnitude(x, kMaxAbsPixel, Where(path, line.number) + "column " +
                                          std::to_string(cx + 1) + " (" + header.cells[cx] + ")",
                     "a pixel coordinate");
      CheckMagnitude(y, kMaxAbsPixel, Where(path, line.number) + "column " +
                                          std::to_string(cy + 1) + " (" + header.cells[cy] + ")",
                     "a pixel coordinate");
      PixelSample s;
      if (x == x && y == y) {
        s.u_px = x - 1;
        s.v_px = options.y_origin == DltdvYOrigin::kTop ? y - 1 : options.image_height_px - y;
      }
      out.samples[p].push_back(s);
    }
  }
  Check(!out.frames.empty(), path.string() + ": no data lines after the header");
  return out;
}

}  // namespace gaitkit
