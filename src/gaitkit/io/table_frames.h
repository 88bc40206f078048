#pragma once

// Helpers the export writers share: the frames of a tidy table in order, their times, and
// the frame rate they imply.

#include <map>
#include <string>
#include <vector>

namespace gaitkit {

struct TableFrames {
  std::vector<int> frames;           // ascending
  std::vector<double> time_s;        // one per frame
  std::map<int, std::size_t> index;  // frame -> position
  double fps = 0;                    // (frames spanned) / (time spanned); 0 for one frame
};

// `what` names the table in messages. Throws Error for an empty table, a frame given two
// different times, or times that do not increase with the frame.
TableFrames CollectFrames(const std::vector<std::pair<int, double>>& frame_times,
                          const std::string& what);

// A number for a text export: 10 significant digits (round trips to 1e-9 relative), or an
// empty string for NaN.
std::string ExportNumber(double value);

}  // namespace gaitkit
