#include "gaitkit/report/leg_series.h"

#include <cmath>

namespace gaitkit {

std::vector<LegSeries> ReadLegSeries(const CsvTable& j) {
  std::vector<LegSeries> legs;
  for (std::size_t r = 0; r < j.Rows(); ++r) {
    const std::string& name = j.Text(r, "leg");
    LegSeries* leg = nullptr;
    for (LegSeries& l : legs) {
      if (l.leg == name) leg = &l;
    }
    if (!leg) {
      legs.push_back({});
      leg = &legs.back();
      leg->leg = name;
    }
    leg->frame.push_back(static_cast<int>(j.Number(r, "frame")));
    leg->time_s.push_back(j.Number(r, "time_s"));
    leg->hip_deg.push_back(j.Number(r, "hip_deg"));
    leg->knee_deg.push_back(j.Number(r, "knee_deg"));
    leg->ankle_deg.push_back(j.Number(r, "ankle_deg"));
    leg->hip_x_mm.push_back(j.Number(r, "hip_x_mm"));
    leg->hip_y_mm.push_back(j.Number(r, "hip_y_mm"));
    leg->foot_x_mm.push_back(j.Number(r, "foot_x_mm"));
    leg->foot_y_mm.push_back(j.Number(r, "foot_y_mm"));
    leg->residual_mm.push_back(j.Number(r, "fit_residual_mm"));
    leg->contact.push_back(j.Number(r, "contact") == 1);
    leg->bridged.push_back(j.Number(r, "bridged") == 1);
  }
  return legs;
}

std::vector<StrideRow> ReadStrideRows(const CsvTable& s) {
  std::vector<StrideRow> rows;
  for (std::size_t r = 0; r < s.Rows(); ++r) {
    rows.push_back({s.Text(r, "leg"), static_cast<int>(s.Number(r, "stride")),
                    s.Number(r, "touchdown_s"), s.Number(r, "liftoff_s"),
                    s.Number(r, "next_touchdown_s"),
                    s.Has("status") ? s.Text(r, "status") : std::string("ok")});
  }
  return rows;
}

std::vector<StrideRow> KeptStrideRows(const CsvTable& s) {
  std::vector<StrideRow> kept;
  for (StrideRow& r : ReadStrideRows(s)) {
    if (r.Kept()) kept.push_back(std::move(r));
  }
  return kept;
}

std::vector<std::pair<std::size_t, std::size_t>> Runs(const std::vector<bool>& flag) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < flag.size(); ++i) {
    if (!flag[i]) continue;
    std::size_t end = i;
    while (end + 1 < flag.size() && flag[end + 1]) ++end;
    runs.emplace_back(i, end);
    i = end;
  }
  return runs;
}

const char* LegColour(std::size_t leg_index) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#9467bd", "#8c564b"};
  return kColours[leg_index % 4];
}

}  // namespace gaitkit
