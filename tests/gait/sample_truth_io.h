#pragma once

// The bundled samples' truth (sample_videos/*/truth_joints.csv and truth.json) as gait input:
// the exact foot and hip paths and joint angles per frame, in the sagittal frame.

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/source_paths.h"

namespace gaitkit::test {

inline std::filesystem::path SampleDir(const std::string& sample) {
  return std::filesystem::path(GAITKIT_SOURCE_DIR) / "sample_videos" / sample;
}

inline nlohmann::json SampleTruth(const std::string& sample) {
  std::ifstream in(SampleDir(sample) / "truth.json");
  return nlohmann::json::parse(in);
}

inline GaitInput TruthGaitInput(const std::string& sample) {
  std::ifstream in(SampleDir(sample) / "truth_joints.csv");
  std::string line;
  std::getline(in, line);
  GaitInput g;
  std::map<std::string, int> leg_index;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    const int frame = std::stoi(c[0]);
    if (!leg_index.count(c[2])) {
      leg_index[c[2]] = static_cast<int>(g.legs.size());
      g.legs.push_back(LegTrack{c[2], {}, {}, {}, {}, {}, {}});
    }
    LegTrack& leg = g.legs[leg_index[c[2]]];
    if (leg_index[c[2]] == 0) g.time_s.push_back(std::stod(c[1]));
    (void)frame;
    const double d = 3.14159265358979323846 / 180, mm = 1e-3;
    leg.q_rad.emplace_back(std::stod(c[3]) * d, std::stod(c[4]) * d, std::stod(c[5]) * d);
    leg.hip_m.emplace_back(std::stod(c[6]) * mm, std::stod(c[7]) * mm);
    leg.foot_m.emplace_back(std::stod(c[8]) * mm, std::stod(c[9]) * mm);
  }
  g.right_to_left = SampleTruth(sample)["gait_requested"]["direction"] == "left";
  return g;
}

}  // namespace gaitkit::test
