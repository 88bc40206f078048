#include "gaitkit/io/joints_csv_reader.h"

#include <cmath>
#include <limits>
#include <map>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

std::vector<JointRow> ReadJointsCsv(const std::filesystem::path& path) {
  const std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() + ": empty file; expected joints.csv's header '" +
                            std::string(kJointsCsvHeader) + "'");
  std::map<std::string, int> column;
  for (std::size_t c = 0; c < lines[0].cells.size(); ++c) {
    column[lines[0].cells[c]] = static_cast<int>(c);
  }
  const char* required[] = {"frame",     "time_s",    "leg",      "hip_deg",
                            "knee_deg",  "ankle_deg", "hip_x_mm", "hip_y_mm",
                            "foot_x_mm", "foot_y_mm", "contact",  "fit_residual_mm"};
  for (const char* name : required) {
    Check(column.count(name) > 0, path.string() + ":" + std::to_string(lines[0].number) +
                                      ": no column '" + name + "'; expected joints.csv's header '" +
                                      kJointsCsvHeader + "'");
  }
  std::vector<JointRow> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const CsvLine& line = lines[i];
    Check(line.cells.size() == lines[0].cells.size(),
          path.string() + ":" + std::to_string(line.number) + ": expected " +
              std::to_string(lines[0].cells.size()) + " columns, got " +
              std::to_string(line.cells.size()));
    auto value = [&](const char* name, bool optional_nan) {
      const auto it = column.find(name);
      if (it == column.end()) return std::numeric_limits<double>::quiet_NaN();
      const double v = CsvNumber(line.cells[it->second], path, line.number, it->second + 1, name);
      Check(optional_nan || std::isfinite(v), path.string() + ":" + std::to_string(line.number) +
                                                  ": column " + std::to_string(it->second + 1) +
                                                  " (" + name + "): expected a number, got '" +
                                                  line.cells[it->second] + "'");
      return v;
    };
    auto flag = [&](const char* name) {
      const auto it = column.find(name);
      if (it == column.end()) return false;
      const std::string& cell = line.cells[it->second];
      Check(cell == "0" || cell == "1", path.string() + ":" + std::to_string(line.number) +
                                            ": column " + std::to_string(it->second + 1) + " (" +
                                            name + "): expected 0 or 1, got '" + cell + "'");
      return cell == "1";
    };
    JointRow r;
    const double frame = value("frame", false);
    Check(frame >= 0 && frame == std::floor(frame),
          path.string() + ":" + std::to_string(line.number) +
              ": frame: expected a whole number >= 0, got '" + line.cells[column["frame"]] + "'");
    r.frame = static_cast<int>(frame);
    r.time_s = value("time_s", false);
    r.leg = line.cells[column["leg"]];
    r.hip_deg = value("hip_deg", false), r.knee_deg = value("knee_deg", false);
    r.ankle_deg = value("ankle_deg", false);
    r.hip_x_mm = value("hip_x_mm", false), r.hip_y_mm = value("hip_y_mm", false);
    r.foot_x_mm = value("foot_x_mm", false), r.foot_y_mm = value("foot_y_mm", false);
    r.contact = flag("contact");
    r.fit_residual_mm = value("fit_residual_mm", true);
    r.bridged = flag("bridged");
    r.hip_sd_deg = value("hip_sd_deg", true), r.knee_sd_deg = value("knee_sd_deg", true);
    r.ankle_sd_deg = value("ankle_sd_deg", true);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gaitkit
