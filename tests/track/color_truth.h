#pragma once

// Scores tracked coloured markers against a synthetic clip's truth_markers.csv, and builds the
// walking plane from its truth.json, for the colour-tracking tests (samples and scenes
// rendered inside the tests).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/track/colour_gate_learner.h"

namespace gaitkit::testing {

// The camera and plane pose the clip was rendered with (truth.json), so plane millimetres
// compare directly with truth_markers.csv.
inline WalkingPlane TruthPlane(const std::filesystem::path& clip_dir) {
  return ReadTruthWalkingPlane(clip_dir / "truth.json");
}

// The partial-occlusion rule (ColorBlob::confidence): a marker the truth calls partly hidden
// (visible, 60-95 % of it unoccluded) is either within kPartialTolerancePx of its true centre
// or reported with confidence below kPartialConfidence.
// Confidence is the probability of lying within 2 px (issue 12, ColorBlob::confidence), so a
// partly hidden dot reported with confidence >= 0.5 must be within 2 px.
constexpr double kPartialTolerancePx = 2.0;
constexpr double kPartialConfidence = 0.5;

struct TrackScore {
  int whole = 0, found = 0;  // wholly visible (>= 95 %) markers, and those found within 2 px
  double rms_px = 0, rms_mm = 0;
  int swaps = 0;  // reported at another marker's true position
  // Reported where the truth says not visible (< 60 % shows), and of those the ones off by more
  // than kPartialTolerancePx with confidence >= kPartialConfidence. The truth's visible share
  // is for the middle of the exposure; a swinging foot blurred across the exposure can show
  // whole in the image while the truth calls it hidden, and is then found where it is.
  int hidden_reports = 0;
  int hidden_confident = 0;
  int partial = 0, partial_reported = 0, partial_off = 0;  // off: rule broken
  std::vector<std::string> partial_off_rows;  // these and the confident hidden reports, for the log
};

using TruthByFrameAndMarker = std::map<std::pair<int, std::string>, MarkerRow>;

// An identity swap: a visible report more than 5 px from its own marker's truth that sits
// within 5 px of another marker's true position in the same frame.
inline int SwapsOf(const MarkerRow& r, const TruthByFrameAndMarker& truth) {
  const MarkerRow& t = truth.at({r.frame, r.marker});
  if (!r.visible || std::hypot(r.u_px - t.u_px, r.v_px - t.v_px) <= 5) return 0;
  int swaps = 0;
  for (const auto& [key, other] : truth) {
    if (key.first == r.frame && key.second != r.marker &&
        std::hypot(r.u_px - other.u_px, r.v_px - other.v_px) < 5) {
      ++swaps;
    }
  }
  return swaps;
}

inline TrackScore ScoreTracking(const std::vector<MarkerRow>& rows,
                                const std::filesystem::path& truth_csv) {
  TruthByFrameAndMarker truth;
  for (const MarkerRow& r : ReadMarkersCsv(truth_csv)) truth[{r.frame, r.marker}] = r;
  TrackScore s;
  double sum_sq_px = 0, sum_sq_mm = 0;
  for (const MarkerRow& r : rows) {
    const MarkerRow& t = truth.at({r.frame, r.marker});
    const double err = r.visible ? std::hypot(r.u_px - t.u_px, r.v_px - t.v_px) : 1e9;
    s.swaps += SwapsOf(r, truth);
    if (t.visible && t.confidence >= 0.95) {
      ++s.whole;
      if (err < 2) {
        ++s.found, sum_sq_px += err * err;
        sum_sq_mm += std::pow(std::hypot(r.x_mm - t.x_mm, r.y_mm - t.y_mm), 2);
      }
    } else if (t.visible) {
      ++s.partial;
      if (r.visible) {
        ++s.partial_reported;
        if (err > kPartialTolerancePx && r.confidence >= kPartialConfidence) {
          ++s.partial_off;
          char row[160];
          std::snprintf(row, sizeof row, "frame %d %s: %.0f %% visible, %.2f px off, conf %.2f",
                        r.frame, r.marker.c_str(), 100 * t.confidence, err, r.confidence);
          s.partial_off_rows.push_back(row);
        }
      }
    } else if (r.visible) {
      ++s.hidden_reports;
      if (err > kPartialTolerancePx && r.confidence >= kPartialConfidence) {
        ++s.hidden_confident;
        char row[160];
        std::snprintf(row, sizeof row,
                      "frame %d %s: %.0f %% visible (hidden), %.2f px off, conf %.2f", r.frame,
                      r.marker.c_str(), 100 * t.confidence, err, r.confidence);
        s.partial_off_rows.push_back(row);
      }
    }
  }
  s.rms_px = std::sqrt(sum_sq_px / std::max(1, s.found));
  s.rms_mm = std::sqrt(sum_sq_mm / std::max(1, s.found));
  return s;
}

// Every warning of a clean clip is about a marker the truth never shows (the far hip behind
// the body), found nowhere by the tracker either.
inline void ExpectOnlyHiddenMarkerWarnings(const std::vector<std::string>& warnings,
                                           const std::filesystem::path& truth_csv) {
  std::map<std::string, int> seen;
  for (const MarkerRow& r : ReadMarkersCsv(truth_csv)) seen[r.marker] += r.visible;
  for (const std::string& w : warnings) {
    bool explained = false;
    for (const auto& [marker, frames] : seen) {
      explained = explained || (frames == 0 && w.find("marker '" + marker + "' matched nothing") !=
                                                   std::string::npos);
    }
    EXPECT_TRUE(explained) << w;
  }
}

// The colour gates a track used (nominal → used, frames learned from), for the log.
inline void PrintGates(const std::vector<LearnedColourGate>& gates) {
  for (const LearnedColourGate& g : gates) {
    std::printf("  gate %s: hue %.1f ± %.1f, sat %.0f, val %.0f -> hue %.1f ± %.1f, sat %.0f, "
                "val %.0f (%s, %d frames)\n",
                g.marker.c_str(), g.nominal.hue, g.nominal.hue_tol, g.nominal.sat_min,
                g.nominal.val_min, g.used.hue, g.used.hue_tol, g.used.sat_min, g.used.val_min,
                g.learned ? "learned" : "not learned", g.frames);
  }
}

inline void PrintScore(const std::string& name, const TrackScore& s) {
  std::printf(
      "%s: %d of %d wholly visible found (%.2f %%), %.3f px and %.3f mm RMS, %d swaps; "
      "%d reports where hidden (%d with confidence >= %.1f); %d partly hidden, %d reported, "
      "%d off by > %.1f px with confidence >= %.1f\n",
      name.c_str(), s.found, s.whole, 100.0 * s.found / std::max(1, s.whole), s.rms_px, s.rms_mm,
      s.swaps, s.hidden_reports, s.hidden_confident, kPartialConfidence, s.partial,
      s.partial_reported, s.partial_off, kPartialTolerancePx, kPartialConfidence);
  for (const std::string& row : s.partial_off_rows) std::printf("  %s\n", row.c_str());
}

}  // namespace gaitkit::testing
