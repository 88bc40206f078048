#pragma once

// joints.csv and strides.csv as per-leg series for the figures: legs in the file's order.

#include <string>
#include <vector>

#include "gaitkit/report/trial_folder.h"

namespace gaitkit {

struct LegSeries {
  std::string leg;
  std::vector<int> frame;
  std::vector<double> time_s, hip_deg, knee_deg, ankle_deg;
  std::vector<double> hip_x_mm, hip_y_mm, foot_x_mm, foot_y_mm, residual_mm;
  std::vector<bool> contact, bridged;
};

struct StrideRow {
  std::string leg;
  int stride = 0;
  double touchdown_s = 0, liftoff_s = 0, next_touchdown_s = 0;
  // "ok", or why the stride is kept out of the means (refused or an outlier); "ok" in a file
  // written before strides.csv had the column.
  std::string status = "ok";
  bool Kept() const { return status == "ok"; }
};

// Throws Error (file, line, column) for a cell that is not a number.
std::vector<LegSeries> ReadLegSeries(const CsvTable& joints);
std::vector<StrideRow> ReadStrideRows(const CsvTable& strides);
// The strides the means are over (Kept), in the file's order: what a figure shows as "the
// stride" (a refused one may be two strides read as one).
std::vector<StrideRow> KeptStrideRows(const CsvTable& strides);

// Runs of consecutive frames where `flag` holds, as [first, last] frame indices.
std::vector<std::pair<std::size_t, std::size_t>> Runs(const std::vector<bool>& flag);

// A stable colour per leg (index in the file's order), and the stance/swing colours of the
// overlay video (stance green, swing orange).
const char* LegColour(std::size_t leg_index);
inline constexpr const char* kStanceColour = "#2ca02c";
inline constexpr const char* kSwingColour = "#ff7f0e";

}  // namespace gaitkit
