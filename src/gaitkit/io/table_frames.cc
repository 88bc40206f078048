#include "gaitkit/io/table_frames.h"

#include <cmath>
#include <cstdio>

#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"

namespace gaitkit {

TableFrames CollectFrames(const std::vector<std::pair<int, double>>& frame_times,
                          const std::string& what) {
  Check(!frame_times.empty(), what + ": no rows to export");
  std::map<int, double> times;
  for (const auto& [frame, t] : frame_times) {
    auto [it, inserted] = times.emplace(frame, t);
    Check(inserted || it->second == t,
          what + ": frame " + std::to_string(frame) + " has two different times (" +
              std::to_string(it->second) + " and " + std::to_string(t) + " s)");
  }
  TableFrames out;
  for (const auto& [frame, t] : times) {
    if (!out.time_s.empty()) {
      Check(t > out.time_s.back(), what + ": time " + std::to_string(t) + " s of frame " +
                                       std::to_string(frame) + " does not increase");
    }
    out.index[frame] = out.frames.size();
    out.frames.push_back(frame);
    out.time_s.push_back(t);
  }
  if (out.frames.size() > 1) {
    out.fps = (out.frames.back() - out.frames.front()) / (out.time_s.back() - out.time_s.front());
  }
  return out;
}

std::string ExportNumber(double value) {
  if (std::isnan(value)) return "";
  return FormatSignificant(value, 10);
}

}  // namespace gaitkit
