#include "gaitkit/io/trial_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "gaitkit/util/csv_writer.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

std::string MarkersCsv(const std::vector<MarkerRow>& rows) {
  const bool with_angle = std::any_of(
      rows.begin(), rows.end(), [](const MarkerRow& r) { return std::isfinite(r.angle_deg); });
  CsvWriter csv(std::string(kMarkersCsvHeader) +
                (with_angle ? std::string(",") + kMarkersAngleColumn : std::string()));
  for (const MarkerRow& r : rows) {
    csv.Int(r.frame).Fixed(r.time_s, 6).Text(r.marker).Text(r.leg).Text(r.joint);
    csv.Fixed(r.u_px, 4).Fixed(r.v_px, 4).Fixed(r.x_mm, 4).Fixed(r.y_mm, 4);
    csv.Int(r.visible ? 1 : 0).Fixed(r.confidence, 3);
    if (with_angle) std::isfinite(r.angle_deg) ? csv.Fixed(r.angle_deg, 4) : csv.Empty();
    csv.EndRow();
  }
  return csv.Take();
}

std::string JointsCsv(const std::vector<JointRow>& rows, bool with_sd) {
  CsvWriter csv(std::string(kJointsCsvHeader) +
                (with_sd ? std::string(",") + kJointsSdColumns : std::string()));
  for (const JointRow& r : rows) {
    csv.Int(r.frame).Fixed(r.time_s, 6).Text(r.leg);
    for (double v :
         {r.hip_deg, r.knee_deg, r.ankle_deg, r.hip_x_mm, r.hip_y_mm, r.foot_x_mm, r.foot_y_mm})
      csv.Fixed(v, 4);
    csv.Int(r.contact ? 1 : 0).Fixed(r.fit_residual_mm, 4).Int(r.bridged ? 1 : 0);
    if (with_sd) {
      for (double sd : {r.hip_sd_deg, r.knee_sd_deg, r.ankle_sd_deg})
        std::isfinite(sd) ? csv.Fixed(sd, 4) : csv.Empty();
    }
    csv.EndRow();
  }
  return csv.Take();
}

}  // namespace gaitkit
