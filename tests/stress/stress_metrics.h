#pragma once

// What the stress suite measures on one scene (a `gaitkit synth` folder with its truth and
// the `gaitkit run` folder made from it), the issue-12 targets with each scene's known
// shortfalls, and the per-scene result files the summary reads.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gaitkit::testing {

struct StressMetrics {
  // Every reported point (visible = 1) whose true position lies in the image:
  // (confidence, distance to the truth in px).
  std::vector<std::pair<double, double>> points;
  int confident_points = 0;       // confidence >= 0.5
  int confident_wrong = 0;        // ... more than 3 px from the truth
  double confident_max_error_px = 0;
  int near_wholly_visible = 0;    // near-leg marker-frames wholly in view
  double near_found_share = 0;    // ... reported with confidence >= 0.5
  int wholly_visible = 0;         // all markers' wholly visible marker-frames
  double wholly_confident_share = 0;  // ... with confidence >= 0.5
  double stride_error = 0, frequency_error = 0, velocity_error = 0;  // relative, signed
  double duty_error = 0;                                             // signed
  int strides = 0;
  double angle_rms_deg = 0;       // knee and ankle, worst leg, observed frames
  double bridged_visible_share = 0;  // worst leg: bridged share of its wholly visible frames
  int silent_bad_strides = 0;     // kept strides > 5 % off with no warning at all
  int warnings = 0;
  bool gait_measured = false;     // summary.json has stride means
};

StressMetrics MeasureStressRun(const std::filesystem::path& synth_dir,
                               const std::filesystem::path& run_dir, const std::string& near_leg);

struct TargetCheck {
  std::string metric;
  double value = 0;
  std::string target;
  bool shortfall = false;  // a known miss: the looser `guard` is checked instead
  std::string guard;
  bool passed = false;
};

std::vector<TargetCheck> CheckTargets(const std::string& scene, const StressMetrics& m);

void PrintStressRow(const std::string& scene, const StressMetrics& m);
void WriteStressResult(const std::string& scene, const StressMetrics& m,
                       const std::filesystem::path& file);
StressMetrics ReadStressResult(const std::filesystem::path& file);

}  // namespace gaitkit::testing
