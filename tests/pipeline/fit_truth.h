#pragma once

// Test helpers for the trial fit against a synthetic scene's truth: the truth joint angles,
// the tags' orientations as the renderer draws them, marker noise, gaps and outliers, and the
// angle errors split into frames the markers saw and frames the fit bridged.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitkit/config/scene_config.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/synth/scene_geometry.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace gaitkit::testing {

// truth_joints.csv: θ2-θ4 in degrees per (frame, leg).
inline std::map<std::pair<int, std::string>, Eigen::Vector3d> ReadTruthJoints(
    const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::pair<int, std::string>, Eigen::Vector3d> q_deg;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    q_deg[{std::stoi(c[0]), c[2]}] =
        Eigen::Vector3d(std::stod(c[3]), std::stod(c[4]), std::stod(c[5]));
  }
  return q_deg;
}

// Every tag row gets the orientation of the tag's x axis in the plane frame (deg, CCW), taken
// from the renderer's own geometry (the axis AddTag draws the tag along), plus Gaussian noise.
inline void AddTagAngles(const LoadedScene& loaded, double noise_deg, unsigned seed,
                         std::vector<MarkerRow>* rows) {
  const SyntheticGait gait(loaded.scene.subject.chain, loaded.scene.motion.gait,
                           loaded.scene.motion.posture);
  const SceneGeometry geometry(loaded.scene, gait);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_deg);
  std::map<std::string, const MarkerSpec*> spec_of;
  for (const MarkerSpec& m : loaded.scene.subject.markers) spec_of[m.name] = &m;
  for (MarkerRow& r : *rows) {
    const MarkerSpec& spec = *spec_of.at(r.marker);
    if (!spec.tag) continue;
    const Eigen::Vector3d axis =
        spec.frame == 0
            ? Eigen::Vector3d(geometry.SagittalToPlane({1, 0}, 0) -
                              geometry.SagittalToPlane({0, 0}, 0))
            : geometry.FrameAxisInPlane(geometry.LegFrames(geometry.LegIndex(spec.leg), r.time_s),
                                        spec.frame);
    r.angle_deg = std::atan2(axis.y(), axis.x()) * 180 / M_PI + noise(rng);
  }
}

inline void AddPositionNoise(double sd_mm, unsigned seed, std::vector<MarkerRow>* rows) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sd_mm);
  for (MarkerRow& r : *rows) {
    if (r.visible) r.x_mm += noise(rng), r.y_mm += noise(rng);
  }
}

// Hides `marker` for `frames` frames from `first`: an occlusion gap.
inline void HideMarker(const std::string& marker, int first, int frames,
                       std::vector<MarkerRow>* rows) {
  for (MarkerRow& r : *rows) {
    if (r.marker == marker && r.frame >= first && r.frame < first + frames) r.visible = false;
  }
}

struct AngleErrors {
  double knee_seen_deg = 0, ankle_seen_deg = 0;  // RMS over frames with every marker seen
  double knee_gap_deg = 0, ankle_gap_deg = 0;    // RMS over bridged frames in short gaps
  // Frame counts; long_gap: bridged frames in runs longer than max_gap_frames, or at either
  // end of the trial (extrapolated beyond the first or last sighting).
  int seen = 0, gap = 0, long_gap = 0;
};

// The fitted θ3, θ4 of one leg against the truth. A bridged frame counts as a gap frame when
// its run of bridged frames is at most max_gap_frames long and has seen frames on both sides
// (other runs are counted apart).
inline AngleErrors CompareAngles(
    const TrialFit& fit, int leg,
    const std::map<std::pair<int, std::string>, Eigen::Vector3d>& truth, int max_gap_frames) {
  const LegFitResult& r = fit.legs[leg];
  const int n = static_cast<int>(fit.time_s.size());
  std::vector<int> run(n, 0);
  for (int k = 0; k < n;) {
    if (!r.bridged[k]) {
      ++k;
      continue;
    }
    int e = k;
    while (e < n && r.bridged[e]) ++e;
    // A run that reaches the trial's first or last frame is extrapolated, not bridged.
    for (int j = k; j < e; ++j) run[j] = (k == 0 || e == n) ? n + 1 : e - k;
    k = e;
  }
  double s[4] = {0, 0, 0, 0};
  AngleErrors out;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d err = r.q[k] * 180 / M_PI - truth.at({k, r.leg});
    if (!r.bridged[k]) {
      if (std::isnan(r.residual_m[k])) continue;  // no marker at all: not a seen frame
      s[0] += err[1] * err[1], s[1] += err[2] * err[2], ++out.seen;
    } else if (run[k] <= max_gap_frames) {
      s[2] += err[1] * err[1], s[3] += err[2] * err[2], ++out.gap;
    } else {
      ++out.long_gap;
    }
  }
  if (out.seen)
    out.knee_seen_deg = std::sqrt(s[0] / out.seen), out.ankle_seen_deg = std::sqrt(s[1] / out.seen);
  if (out.gap)
    out.knee_gap_deg = std::sqrt(s[2] / out.gap), out.ankle_gap_deg = std::sqrt(s[3] / out.gap);
  return out;
}

}  // namespace gaitkit::testing
