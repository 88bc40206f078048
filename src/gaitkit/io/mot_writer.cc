#include "gaitkit/io/mot_writer.h"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

#include "gaitkit/io/table_frames.h"

namespace gaitkit {

std::string MotLegSuffix(const std::string& leg) {
  if (leg == "left") return "l";
  if (leg == "right") return "r";
  return leg;
}

std::string MotText(const std::vector<JointRow>& rows, const std::string& name) {
  std::vector<std::pair<int, double>> frame_times;
  std::vector<std::string> legs;
  for (const JointRow& r : rows) {
    frame_times.emplace_back(r.frame, r.time_s);
    if (std::find(legs.begin(), legs.end(), r.leg) == legs.end()) legs.push_back(r.leg);
  }
  const TableFrames frames = CollectFrames(frame_times, "MOT export");
  std::map<std::string, std::size_t> leg_index;
  for (std::size_t i = 0; i < legs.size(); ++i) leg_index[legs[i]] = i;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> values(frames.frames.size(),
                                          std::vector<double>(3 * legs.size(), nan));
  for (const JointRow& r : rows) {
    double* cell = &values[frames.index.at(r.frame)][3 * leg_index.at(r.leg)];
    cell[0] = r.hip_deg, cell[1] = r.knee_deg, cell[2] = r.ankle_deg;
  }

  std::ostringstream out;
  out << name << "\nversion=1\nnRows=" << frames.frames.size()
      << "\nnColumns=" << 1 + 3 * legs.size() << "\ninDegrees=yes\nendheader\ntime";
  for (const std::string& leg : legs) {
    const std::string s = MotLegSuffix(leg);
    out << "\thip_flexion_" << s << "\tknee_angle_" << s << "\tankle_angle_" << s;
  }
  out << "\n";
  for (std::size_t f = 0; f < frames.frames.size(); ++f) {
    out << ExportNumber(frames.time_s[f]);
    for (double v : values[f]) out << "\t" << (v == v ? ExportNumber(v) : "NaN");
    out << "\n";
  }
  return out.str();
}

}  // namespace gaitkit
