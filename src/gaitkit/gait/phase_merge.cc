#include "gaitkit/gait/phase_merge.h"

#include <cmath>

#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace {

struct Run {
  int begin = 0, end = 0;  // frames [begin, end)
  bool value = false;
};

std::vector<Run> Runs(const std::vector<bool>& s) {
  std::vector<Run> runs;
  const int n = static_cast<int>(s.size());
  for (int k = 0; k < n;) {
    int end = k;
    while (end < n && s[end] == s[k]) ++end;
    runs.push_back({k, end, s[k]});
    k = end;
  }
  return runs;
}

}  // namespace

int MergeShortRuns(std::vector<bool>* state, int min_frames) {
  int merged = 0;
  // Each flip of an interior run joins it to both neighbours, so the run count drops by two
  // per pass: the loop ends after at most n / 2 passes.
  for (;;) {
    const std::vector<Run> runs = Runs(*state);
    int shortest = -1;
    for (std::size_t i = 1; i + 1 < runs.size(); ++i) {
      const int len = runs[i].end - runs[i].begin;
      if (len >= min_frames) continue;
      if (shortest < 0 || len < runs[shortest].end - runs[shortest].begin)
        shortest = static_cast<int>(i);
    }
    if (shortest < 0) return merged;
    for (int k = runs[shortest].begin; k < runs[shortest].end; ++k) (*state)[k] = !runs[shortest].value;
    ++merged;
  }
}

int MergeSameFootprint(std::vector<bool>* contact, const std::vector<Eigen::Vector2d>& foot_m,
                       double same_footprint_m) {
  int merged = 0;
  for (bool changed = true; changed;) {
    changed = false;
    const std::vector<Run> runs = Runs(*contact);
    for (std::size_t i = 1; i + 1 < runs.size(); ++i) {
      if (runs[i].value) continue;  // a swing between two stances
      auto footprint_x = [&](const Run& r) {
        std::vector<double> x;
        for (int k = r.begin; k < r.end; ++k) x.push_back(foot_m[k].x());
        return Median(x);
      };
      if (std::abs(footprint_x(runs[i + 1]) - footprint_x(runs[i - 1])) >= same_footprint_m)
        continue;
      for (int k = runs[i].begin; k < runs[i].end; ++k) (*contact)[k] = true;
      ++merged;
      changed = true;
      break;
    }
  }
  return merged;
}

}  // namespace gaitkit
