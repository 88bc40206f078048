// ReadMarkersCsv (declared in io/trial_tables.h): our own markers.csv, through the one CSV
// reader (io/csv_cells.h), held to the bounds of util/input_limits.h.

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {
namespace {

bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool SameRow(const MarkerRow& a, const MarkerRow& b) {
  return a.leg == b.leg && a.joint == b.joint && a.visible == b.visible &&
         SameNumber(a.time_s, b.time_s) && SameNumber(a.u_px, b.u_px) &&
         SameNumber(a.v_px, b.v_px) && SameNumber(a.x_mm, b.x_mm) && SameNumber(a.y_mm, b.y_mm) &&
         SameNumber(a.confidence, b.confidence) && SameNumber(a.angle_deg, b.angle_deg);
}

std::string FormatSeconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", s);
  return text;
}

}  // namespace

std::vector<MarkerRow> ReadMarkersCsv(const std::filesystem::path& path) {
  const std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() + ": empty file; expected the header '" +
                            std::string(kMarkersCsvHeader) + "'");
  std::string header;
  for (const std::string& cell : lines[0].cells) header += (header.empty() ? "" : ",") + cell;
  const std::string with_angle_header = std::string(kMarkersCsvHeader) + "," + kMarkersAngleColumn;
  const bool with_angle = header == with_angle_header;
  Check(lines[0].number == 1 && (header == kMarkersCsvHeader || with_angle),
        path.string() + ":" + std::to_string(lines[0].number) + ": expected the header '" +
            std::string(kMarkersCsvHeader) + "' (optionally with '," + kMarkersAngleColumn +
            "'), got " + QuoteForMessage(header));
  const std::size_t columns = with_angle ? 12 : 11;

  std::vector<MarkerRow> rows;
  // The rows of the frame being read, by marker, with their line: a marker listed twice.
  std::map<std::string, std::pair<std::size_t, int>> in_frame;
  int last_line = 0;
  double first_step_s = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const CsvLine& line = lines[i];
    const std::vector<std::string>& cells = line.cells;
    const std::string where = path.string() + ":" + std::to_string(line.number) + ": ";
    Check(cells.size() == columns, where + "expected " + std::to_string(columns) +
                                       " columns, as in the header, got " +
                                       std::to_string(cells.size()));
    auto number_at = [&](std::size_t column, const char* name, bool allow_nan) {
      const double value = CsvNumber(cells[column], path, line.number,
                                     static_cast<int>(column) + 1, name);
      Check(allow_nan || !std::isnan(value),
            where + name + ": expected a number, got " + QuoteForMessage(cells[column]));
      return value;
    };
    MarkerRow r;
    const double frame = number_at(0, "frame", false);
    Check(frame == std::floor(frame) && frame >= 0 && frame <= kMaxFrameIndex,
          where + "frame: expected a whole number from 0 to " + std::to_string(kMaxFrameIndex) +
              ", got " + QuoteForMessage(cells[0]));
    r.frame = static_cast<int>(frame);
    r.time_s = number_at(1, "time_s", false);
    r.marker = cells[2], r.leg = cells[3], r.joint = cells[4];
    Check(!r.marker.empty(), where + "marker: expected a marker name, got an empty cell");
    Check(cells[9] == "0" || cells[9] == "1",
          where + "visible: expected 0 or 1, got " + QuoteForMessage(cells[9]));
    r.visible = cells[9] == "1";
    r.u_px = number_at(5, "u_px", !r.visible);
    r.v_px = number_at(6, "v_px", !r.visible);
    r.x_mm = number_at(7, "x_mm", !r.visible);
    r.y_mm = number_at(8, "y_mm", !r.visible);
    CheckMagnitude(r.u_px, kMaxAbsPixel, where + "u_px", "a pixel coordinate");
    CheckMagnitude(r.v_px, kMaxAbsPixel, where + "v_px", "a pixel coordinate");
    CheckMagnitude(r.x_mm, kMaxAbsPlaneMm, where + "x_mm", "a plane coordinate in mm");
    CheckMagnitude(r.y_mm, kMaxAbsPlaneMm, where + "y_mm", "a plane coordinate in mm");
    r.confidence = number_at(10, "confidence", !r.visible);
    Check(std::isnan(r.confidence) || (r.confidence >= 0 && r.confidence <= 1),
          where + "confidence: expected a number in [0, 1], got " + QuoteForMessage(cells[10]));
    if (with_angle) {
      r.angle_deg = number_at(11, kMarkersAngleColumn, true);
      CheckMagnitude(r.angle_deg, 360, where + kMarkersAngleColumn, "an angle in deg");
    }

    // Frames run 0, 1, 2, ... in order, each with one time.
    if (rows.empty()) {
      Check(r.frame == 0, where + "frame: the first row is frame " + std::to_string(r.frame) +
                              "; expected 0 (markers.csv lists every frame from 0, in order)");
    } else {
      const MarkerRow& previous = rows.back();
      const std::string previous_at =
          " (frame " + std::to_string(previous.frame) + ", line " + std::to_string(last_line) + ")";
      Check(r.frame == previous.frame || r.frame == previous.frame + 1,
            where + "frame: expected frame " + std::to_string(previous.frame) + " or " +
                std::to_string(previous.frame + 1) + " after the row before" + previous_at +
                ", got " + std::to_string(r.frame) +
                " (markers.csv lists every frame from 0, in order, without gaps)");
      if (r.frame == previous.frame) {
        Check(r.time_s == previous.time_s,
              where + "time_s: expected " + cells[1] + " to equal the time of the frame's rows" +
                  previous_at);
      } else {
        Check(r.time_s > previous.time_s,
              where + "time_s: expected a time after frame " + std::to_string(previous.frame) +
                  "'s, got " + QuoteForMessage(cells[1]) + previous_at);
        // Evenly spaced, as the energy stage's derivatives need (to 0.1 %, the same rule; the
        // file's 6 decimals round a 60 fps step by 3e-5 of itself).
        const double step_s = r.time_s - previous.time_s;
        if (r.frame == 1) first_step_s = step_s;
        Check(std::abs(step_s - first_step_s) <= 1e-3 * first_step_s,
              where + "time_s: frame " + std::to_string(r.frame) + " comes " +
                  FormatSeconds(step_s) + " after frame " + std::to_string(previous.frame) +
                  "; expected the step of frames 0-1, " + FormatSeconds(first_step_s) +
                  " (frames evenly spaced in time)");
        in_frame.clear();
      }
    }
    const auto found = in_frame.find(r.marker);
    if (found != in_frame.end()) {
      Check(SameRow(rows[found->second.first], r),
            where + "marker '" + r.marker + "' in frame " + std::to_string(r.frame) +
                " again with different values (first on line " +
                std::to_string(found->second.second) + "); expected one row per marker and frame");
      continue;  // an exact repeat changes nothing
    }
    in_frame[r.marker] = {rows.size(), line.number};
    rows.push_back(r);
    last_line = line.number;
  }
  Check(!rows.empty(), path.string() + ": no data rows after the header");
  return rows;
}

}  // namespace gaitkit
