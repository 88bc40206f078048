#pragma once

// A DeepLabCut-style CSV of the tracked pixels, written from markers.csv rows: the layout
// DeepLabCut's analyze_videos writes with save_as_csv=True (a pandas table with MultiIndex
// columns), which io/deeplabcut_csv reads back:
//
//   scorer,gaitkit,gaitkit,gaitkit,...
//   bodyparts,hip_L,hip_L,hip_L,knee_L,...
//   coords,x,y,likelihood,x,y,likelihood,...
//   0,512.3,300.1,0.998,...
//
// one row per frame (the first cell the 0-based video frame), bodyparts named as the
// subject's markers so that `gaitkit fit --markers` maps them by name. Pixels stay in
// OpenCV's convention, which is DeepLabCut's (no conversion). likelihood is gaitkit's
// confidence; a marker not seen in a frame has empty cells, as pandas writes NaN.

#include <string>
#include <vector>

#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// Bodyparts in order of first appearance. Throws Error for no rows, a frame with two times,
// or times that do not increase.
std::string DeepLabCutCsvText(const std::vector<MarkerRow>& rows,
                              const std::string& scorer = "gaitkit");

}  // namespace gaitkit
