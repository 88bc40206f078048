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

}  // namespace gaitkit
