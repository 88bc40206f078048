#include "gaitkit/io/trial_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "gaitkit/util/error.h"

namespace gaitkit {

std::string MarkersCsv(const std::vector<MarkerRow>& rows) {
  const bool with_angle = std::any_of(
      rows.begin(), rows.end(), [](const MarkerRow& r) { return std::isfinite(r.angle_deg); });
  std::string out = std::string(kMarkersCsvHeader) +
                    (with_angle ? std::string(",") + kMarkersAngleColumn : std::string()) + "\n";
  char line[512];
  for (const MarkerRow& r : rows) {
    std::snprintf(line, sizeof line, "%d,%.6f,%s,%s,%s,%.4f,%.4f,%.4f,%.4f,%d,%.3f", r.frame,
                  r.time_s, r.marker.c_str(), r.leg.c_str(), r.joint.c_str(), r.u_px, r.v_px,
                  r.x_mm, r.y_mm, r.visible ? 1 : 0, r.confidence);
    out += line;
    if (with_angle) {
      if (std::isfinite(r.angle_deg)) {
        std::snprintf(line, sizeof line, ",%.4f", r.angle_deg);
        out += line;
      } else {
        out += ",";
      }
    }
    out += "\n";
  }
  return out;
}

std::string JointsCsv(const std::vector<JointRow>& rows, bool with_sd) {
  std::string out = std::string(kJointsCsvHeader) +
                    (with_sd ? std::string(",") + kJointsSdColumns : std::string()) + "\n";
  char line[512];
  for (const JointRow& r : rows) {
    std::snprintf(line, sizeof line, "%d,%.6f,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.4f,%d",
                  r.frame, r.time_s, r.leg.c_str(), r.hip_deg, r.knee_deg, r.ankle_deg, r.hip_x_mm,
                  r.hip_y_mm, r.foot_x_mm, r.foot_y_mm, r.contact ? 1 : 0, r.fit_residual_mm,
                  r.bridged ? 1 : 0);
    out += line;
    if (with_sd) {
      for (double sd : {r.hip_sd_deg, r.knee_sd_deg, r.ankle_sd_deg}) {
        if (std::isfinite(sd)) {
          std::snprintf(line, sizeof line, ",%.4f", sd);
          out += line;
        } else {
          out += ",";
        }
      }
    }
    out += "\n";
  }
  return out;
}

std::vector<MarkerRow> ReadMarkersCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  Check(static_cast<bool>(in), path.string() + ": cannot be read (missing file?)");
  std::string line;
  Check(static_cast<bool>(std::getline(in, line)), path.string() + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string with_angle_header = std::string(kMarkersCsvHeader) + "," + kMarkersAngleColumn;
  const bool with_angle = line == with_angle_header;
  Check(line == kMarkersCsvHeader || with_angle,
        path.string() + ":1: expected the header '" + std::string(kMarkersCsvHeader) +
            "' (optionally with '," + kMarkersAngleColumn + "'), got '" + line + "'");
  const std::size_t columns = with_angle ? 12 : 11;
  std::vector<MarkerRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    Check(cells.size() == columns, where + "expected " + std::to_string(columns) +
                                       " columns, got " + std::to_string(cells.size()));
    auto number_at = [&](int column, const char* name, bool allow_nan) {
      const std::string& cell = cells[column];
      if (allow_nan && (cell.empty() || cell == "nan" || cell == "NaN")) {
        return std::numeric_limits<double>::quiet_NaN();
      }
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      Check(used == cell.size() && !cell.empty() && std::isfinite(value),
            where + name + ": expected a number, got '" + cell + "'");
      return value;
    };
    MarkerRow r;
    r.frame = static_cast<int>(number_at(0, "frame", false));
    r.time_s = number_at(1, "time_s", false);
    r.marker = cells[2], r.leg = cells[3], r.joint = cells[4];
    Check(cells[9] == "0" || cells[9] == "1",
          where + "visible: expected 0 or 1, got '" + cells[9] + "'");
    r.visible = cells[9] == "1";
    r.u_px = number_at(5, "u_px", !r.visible);
    r.v_px = number_at(6, "v_px", !r.visible);
    r.x_mm = number_at(7, "x_mm", !r.visible);
    r.y_mm = number_at(8, "y_mm", !r.visible);
    r.confidence = number_at(10, "confidence", true);
    if (with_angle) r.angle_deg = number_at(11, kMarkersAngleColumn, true);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gaitkit
