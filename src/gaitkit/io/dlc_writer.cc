#include "gaitkit/io/dlc_writer.h"

#include <algorithm>
#include <limits>
#include <map>

#include "gaitkit/io/table_frames.h"
#include "gaitkit/util/csv_writer.h"

namespace gaitkit {

std::string DeepLabCutCsvText(const std::vector<MarkerRow>& rows, const std::string& scorer) {
  std::vector<std::pair<int, double>> frame_times;
  std::vector<std::string> names;
  for (const MarkerRow& r : rows) {
    frame_times.emplace_back(r.frame, r.time_s);
    if (std::find(names.begin(), names.end(), r.marker) == names.end()) names.push_back(r.marker);
  }
  const TableFrames frames = CollectFrames(frame_times, "DeepLabCut export");
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < names.size(); ++i) column[names[i]] = i;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> cells(frames.frames.size(),
                                         std::vector<double>(3 * names.size(), nan));
  for (const MarkerRow& r : rows) {
    if (!r.visible) continue;
    double* cell = &cells[frames.index.at(r.frame)][3 * column.at(r.marker)];
    cell[0] = r.u_px, cell[1] = r.v_px, cell[2] = r.confidence;
  }

  // DeepLabCut's three header rows, then one row per frame (numbers as the other exports).
  CsvWriter csv;
  csv.Text("scorer");
  for (std::size_t i = 0; i < 3 * names.size(); ++i) csv.Text(scorer);
  csv.EndRow().Text("bodyparts");
  for (const std::string& n : names) csv.Text(n).Text(n).Text(n);
  csv.EndRow().Text("coords");
  for (std::size_t i = 0; i < names.size(); ++i) csv.Text("x").Text("y").Text("likelihood");
  csv.EndRow();
  for (std::size_t f = 0; f < frames.frames.size(); ++f) {
    csv.Int(frames.frames[f]);
    for (double v : cells[f]) csv.Text(ExportNumber(v));
    csv.EndRow();
  }
  return csv.Take();
}

}  // namespace gaitkit
