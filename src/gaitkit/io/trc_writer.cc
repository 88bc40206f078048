#include "gaitkit/io/trc_writer.h"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

#include "gaitkit/io/table_frames.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

std::string TrcText(const std::vector<MarkerRow>& rows, const Subject& subject,
                    const std::string& file_name) {
  std::vector<std::pair<int, double>> frame_times;
  for (const MarkerRow& r : rows) frame_times.emplace_back(r.frame, r.time_s);
  const TableFrames frames = CollectFrames(frame_times, "TRC export");

  // Marker order and each marker's depth (lateral offset, mm).
  std::vector<std::string> names;
  std::map<std::string, double> z_mm;
  for (const MarkerSpec& m : subject.markers) {
    names.push_back(m.name);
    z_mm[m.name] = MarkerLateralOffsetM(subject, m) * kMToMm;
  }
  for (const MarkerRow& r : rows) {
    if (std::find(names.begin(), names.end(), r.marker) != names.end()) continue;
    names.push_back(r.marker);
    double offset_m = 0;  // a marker the subject does not name: its leg's offset, if any
    for (const LegSpec& leg : subject.legs) {
      if (leg.name == r.leg) offset_m = leg.lateral_offset_m;
    }
    z_mm[r.marker] = offset_m * kMToMm;
  }
  // Keep only markers that appear in the rows (a subject marker never tracked has no column).
  std::vector<std::string> present;
  for (const std::string& n : names) {
    if (std::any_of(rows.begin(), rows.end(), [&](const MarkerRow& r) { return r.marker == n; })) {
      present.push_back(n);
    }
  }
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < present.size(); ++i) column[present[i]] = i;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> xyz(frames.frames.size(),
                                       std::vector<double>(3 * present.size(), nan));
  for (const MarkerRow& r : rows) {
    if (!r.visible) continue;
    double* cell = &xyz[frames.index.at(r.frame)][3 * column.at(r.marker)];
    cell[0] = r.x_mm, cell[1] = r.y_mm, cell[2] = z_mm.at(r.marker);
  }

  std::ostringstream out;
  const std::string rate = ExportNumber(frames.fps);
  const std::string n_frames = std::to_string(frames.frames.size());
  out << "PathFileType\t4\t(X/Y/Z)\t" << file_name << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
         "OrigNumFrames\n";
  out << rate << "\t" << rate << "\t" << n_frames << "\t" << present.size() << "\tmm\t" << rate
      << "\t" << frames.frames.front() + 1 << "\t" << n_frames << "\n";
  out << "Frame#\tTime";
  for (const std::string& n : present) out << "\t" << n << "\t\t";
  out << "\n\t";
  for (std::size_t i = 1; i <= present.size(); ++i) {
    out << "\tX" << i << "\tY" << i << "\tZ" << i;
  }
  out << "\n\n";
  for (std::size_t f = 0; f < frames.frames.size(); ++f) {
    out << frames.frames[f] + 1 << "\t" << ExportNumber(frames.time_s[f]);
    for (double v : xyz[f]) out << "\t" << ExportNumber(v);
    out << "\n";
  }
  return out.str();
}

}  // namespace gaitkit
