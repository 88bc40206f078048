#include "stress/stress_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gaitkit::testing {
namespace {

namespace fs = std::filesystem;

// A CSV with a header row, read by column name.
struct Csv {
  std::map<std::string, int> column;
  std::vector<std::vector<std::string>> rows;
  const std::string& At(const std::vector<std::string>& row, const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error("no column " + name);
    return row.at(it->second);
  }
  double Number(const std::vector<std::string>& row, const std::string& name) const {
    return std::stod(At(row, name));
  }
};

Csv ReadCsv(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot open");
  Csv csv;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header) {
      for (std::size_t i = 0; i < cells.size(); ++i) csv.column[cells[i]] = static_cast<int>(i);
      header = false;
    } else {
      csv.rows.push_back(std::move(cells));
    }
  }
  return csv;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A marker wholly in view: the truth's visible share (its `confidence` column) is 1 within
// the rasteriser's anti-aliasing, and the marker is in the image.
constexpr double kWhollyVisible = 0.999;

// Known misses of today's tracker and gait stage on this suite's scenes (scene, metric) and
// the looser bound guarded instead: 1.5 x the value measured when the suite was first run
// with the calibrated confidence (rounded up to two digits; counts + 2 for confident wrong
// points, + 1 for silent strides), so a regression of half as much again fails. Each is a
// target still to reach (issue 12), printed as a KNOWN SHORTFALL on every run. Causes, as far
// as they are known (see the report of issue 12's stress suite): near-leg markers missed or
// under 0.5 while swinging fast or smeared (the tracker); duty factor and frequency off at
// low frame rates and with the sin^1.5 and linear-descent swings (the gait events); stress_09
// (a bird entering at 100 fps behind an occluder, CRF 30) gave no whole stride until the floor
// level came from seen frames only (its bridged feet were drawn up to 57 mm below the floor).
struct Shortfall {
  const char* scene;
  const char* metric;
  double bound;
};
constexpr Shortfall kShortfalls[] = {
    // stress_00's stride_frequency_error entry (0.018) is gone, and stress_01's, stress_10's
    // and robot_04's duty_factor_error and stress_09's stride_frequency_error entries: the
    // event shape shared by the two feet (event_shape_fit.h) times their 30-100 fps events
    // (stress_00 +1.17 -> -0.08 %; duty 0.033 -> 0.009, 0.035 -> 0.010, 0.022 -> 0.013;
    // stress_09 +1.98 -> +0.48 %).
    {"stress_00", "duty_factor_error", 0.054},  // 0.0358 (shared shape; 0.0823 before)
    // Near-leg markers found: stress_00, 02, 04 and 05 meet the 98 % since first detections are
    // confirmed in hindsight (100, 98.8, 99.2, 98.1 %), and stress_03's duty factor meets its
    // 0.02 (0.015), so their entries are gone.
    // "bridged" = pose not determined (fit/pose_determination.h): stress_00 now 0, so its
    // entry is gone. Its knee_ankle_rms_deg entry (9.52: an unconfirmed hip_R 72 mm off bent the
    // knee 59°) is gone too: doubtful points are vetted before the fit (h26), 0.49 now.
    // 0.024 (smears found by matting; 0.032 with first detections confirmed in hindsight,
    // 0.0514 before)
    {"stress_01", "near_leg_missed_share", 0.036},
    // stress_01's and stress_07's bridged_visible_share entries are gone: 0.036 and 0.041 with
    // smears found by matting (0.071 and 0.095 before).
    // stress_02's and stress_09's confident_wrong_points entries are gone: their one confident
    // point beyond 3 px each (a far-leg ankle moving 94 px a frame at 30 fps, 4.5 px behind its
    // centre, 0.77; a foot at 100 fps, 3.0 px behind, 1.0) was the gated core of a smear that
    // H.264 washed out toward its leading end, now under 0.5 (color_blob_detector.cc, "faint").
    // stress_02's stride_frequency_error, velocity_error, duty_factor_error and
    // silent_bad_strides entries are gone: at 30 fps its events were timed by the speed
    // threshold (lift-offs 17-27 ms early, touchdowns as late) or by a shape fitted to windows
    // with nothing clear of the stance level (30-48 ms late); bracketed by the last frame on
    // the level and the first clear of it, and the shape not tested on such windows, they are
    // within half a frame: frequency -3.86 -> -0.16 %, velocity +0.27 -> -0.11 %, duty
    // -0.146 -> -0.017. (Its silent bad stride, a touchdown timed by √h from a frame the fit
    // bridged, was gone since events come from observed frames only.)
    {"stress_02", "bridged_visible_share", 0.15},  // 0.1 today
    // stress_07's near_leg_missed_share entry is gone: 0.018 with smears found by matting, also
    // after a gap (0.033 with first detections confirmed in hindsight, 0.086 before).
    {"stress_08", "near_leg_missed_share", 0.12},  // 0.080 (hindsight; 0.0908 before)
    {"stress_08", "bridged_visible_share", 0.19},  // 0.1206 (h26; 0.1631 h22)
    // Its linear-descent touchdowns come 6-11 ms late at 120 fps: the fitted foot settles
    // over the last 0.4 mm for two frames after the true landing (the leg fit, not the event
    // rule); timed by the shared shape now (+9.8 ms) instead of √h (+6.2 ms): 0.019 -> 0.026.
    {"stress_08", "duty_factor_error", 0.04},      // 0.0262 (shared shape; 0.019 before)
    {"stress_09", "near_leg_missed_share", 0.15},  // 0.0966 (h26; 0.256 before)
    {"stress_09", "bridged_visible_share", 0.22},  // 0.1429 (h26; 0.1538 h22)
    // stress_09's knee_ankle_rms_deg entry (2.06) is gone: 0.94 with doubtful points vetted and
    // the one-pelvis gate on the far hip (h26).
    // stress_11's velocity_error entry (0.025) is gone: 0.0004 with stride velocity from hips the
    // markers placed (a hip bridged at a touchdown gave 0.0162).
    {"stress_10", "near_leg_missed_share", 0.071},  // 0.047 (hindsight; 0.0596 before)
    // The robot scenes (generate_scenes.py --robot, first run 2026-12-24). Every confident
    // point is within 3 px, angles within 0.8° RMS, and lengths, frequencies and velocities
    // within 0.7 % wherever strides were measured, except robot_03. The misses share one
    // cause: AprilTags smeared by a 4-8 ms shutter through the swing are not decoded; found
    // by their look as well (tag_marker_tracker.h), the near leg's tags are missed in 1-15 %
    // of their wholly visible frames (5-16 % decoded alone) and the fit bridges 1-25 % of a
    // leg's frames (4-30 %). robot_03 (30 fps, 7.9 ms) had one stride whose touchdowns came
    // 3.2 frames late, after the foot was unseen for 8 frames; with a lost tag's whole-frame
    // search at most 0.1 s apart (track_video.cc) it has two, frequency -0.56 % (its entry is
    // gone), duty still 0.059 low. A tag lost longer than coast_frames was then looked for
    // near its linked tags in one frame of six, and a tag never seen in the whole frame at
    // most every 0.1 s: tags decoded cleanly (margin 160-240) went unfound for up to 5 frames
    // in plain view. Searched every frame (and the whole frame every 1/30 s), the near leg's
    // tags found rose 85.7 -> 88.4 % on robot_03, 93.1 -> 95.9 % on robot_05, 93.9 -> 94.8
    // % on robot_01, and robot_04 meets the 98 % (97.9 -> 98.7 %: its entry is gone); robot_03
    // has three strides, its duty 0.042 -> 0.022 low. robot_03 and robot_05 (leaving the
    // view behind an occluder) have few whole strides seen, at the margin: a build's rounding
    // may lose them, so no_strides is guarded at 1 there. Bounds: 1.5 x the values measured.
    {"robot_01", "near_leg_missed_share", 0.079},  // 0.0523 (0.0615 at one search in six)
    {"robot_01", "bridged_visible_share", 0.29},   // 0.193 (0.230)
    {"robot_03", "near_leg_missed_share", 0.18},   // 0.116 (0.143)
    {"robot_03", "duty_factor_error", 0.034},      // 0.0222 (0.042)
    {"robot_03", "bridged_visible_share", 0.28},   // 0.182 (0.227)
    {"robot_03", "no_strides", 1},                 // 3 strides (2)
    {"robot_05", "near_leg_missed_share", 0.061},  // 0.0406 (0.0688)
    {"robot_05", "bridged_visible_share", 0.084},  // 0.0556 (0.0556)
    {"robot_05", "no_strides", 1},                 // 1 stride (none decoded alone)
};

const Shortfall* FindShortfall(const std::string& scene, const std::string& metric) {
  for (const Shortfall& s : kShortfalls) {
    if (scene == s.scene && metric == s.metric) return &s;
  }
  return nullptr;
}

}  // namespace

StressMetrics MeasureStressRun(const fs::path& synth_dir, const fs::path& run_dir,
                               const std::string& near_leg) {
  StressMetrics m;
  const nlohmann::json truth = ReadJson(synth_dir / "truth.json");
  const int width = truth["camera"]["image_width"], height = truth["camera"]["image_height"];
  const Csv truth_markers = ReadCsv(synth_dir / "truth_markers.csv");
  const Csv markers = ReadCsv(run_dir / "markers.csv");
  struct TruthPoint {
    double u, v, share;
    std::string leg;
    bool in_image;
  };
  std::map<std::pair<int, std::string>, TruthPoint> truth_at;
  for (const auto& r : truth_markers.rows) {
    const double u = truth_markers.Number(r, "u_px"), v = truth_markers.Number(r, "v_px");
    truth_at[{std::stoi(truth_markers.At(r, "frame")), truth_markers.At(r, "marker")}] = {
        u, v, truth_markers.Number(r, "confidence"), truth_markers.At(r, "leg"),
        u >= 0 && v >= 0 && u <= width - 1 && v <= height - 1};
  }
  // Per leg and frame: is every marker of the leg wholly visible?
  std::map<std::pair<std::string, int>, bool> leg_wholly;
  for (const auto& [key, t] : truth_at) {
    auto [it, fresh] = leg_wholly.try_emplace({t.leg, key.first}, true);
    it->second = it->second && t.in_image && t.share >= kWhollyVisible;
  }
  int near_found = 0, wholly_confident = 0;
  for (const auto& r : markers.rows) {
    const auto it = truth_at.find({std::stoi(markers.At(r, "frame")), markers.At(r, "marker")});
    if (it == truth_at.end()) continue;
    const TruthPoint& t = it->second;
    const bool visible = markers.At(r, "visible") == "1";
    const double confidence = visible ? markers.Number(r, "confidence") : 0.0;
    if (t.in_image && t.share >= kWhollyVisible) {
      ++m.wholly_visible;
      wholly_confident += confidence >= 0.5;
      if (t.leg == near_leg) {
        ++m.near_wholly_visible;
        near_found += confidence >= 0.5;
      }
    }
    // Every reported point counts, its marker in the image or not: a point reported inside the
    // image for a marker outside it is as wrong as any (seed-7 scene 10: an ankle out of view
    // reported 40-53 px off with confidence 1 was missed while only markers in view counted).
    if (!visible) continue;
    const double error =
        std::hypot(markers.Number(r, "u_px") - t.u, markers.Number(r, "v_px") - t.v);
    m.points.emplace_back(confidence, error);
    if (confidence >= 0.5) {
      ++m.confident_points;
      m.confident_wrong += error > 3.0;
      m.confident_max_error_px = std::max(m.confident_max_error_px, error);
    }
  }
  m.near_found_share = m.near_wholly_visible ? double(near_found) / m.near_wholly_visible : 1.0;
  m.wholly_confident_share = m.wholly_visible ? double(wholly_confident) / m.wholly_visible : 1.0;

  const nlohmann::json s = ReadJson(run_dir / "summary.json");
  const nlohmann::json& tg = truth["summary"]["gait"];
  const nlohmann::json& g = s["gait"];
  m.warnings = static_cast<int>(s["quality"]["warnings"].size());
  m.gait_measured = g["stride_length_mm"].is_number();
  if (m.gait_measured) {
    m.stride_error = double(g["stride_length_mm"]) / double(tg["stride_length_mm"]) - 1;
    m.frequency_error = double(g["stride_frequency_hz"]) / double(tg["stride_frequency_hz"]) - 1;
    m.velocity_error = double(g["velocity_mm_s"]) / double(tg["velocity_mm_s"]) - 1;
    m.duty_error = double(g["duty_factor"]) - double(tg["duty_factor"]);
    m.strides = g["strides"];
  }

  // Knee and ankle over observed frames; bridged share of each leg's wholly visible frames.
  // "Bridged" is joints.csv's column: the frame's markers did not determine every joint angle
  // (fit/pose_determination.h), not merely "a marker was missing".
  const Csv joints = ReadCsv(run_dir / "joints.csv");
  const Csv truth_joints = ReadCsv(synth_dir / "truth_joints.csv");
  std::map<std::pair<std::string, int>, const std::vector<std::string>*> truth_joint_at;
  for (const auto& r : truth_joints.rows)
    truth_joint_at[{truth_joints.At(r, "leg"), std::stoi(truth_joints.At(r, "frame"))}] = &r;
  std::map<std::string, std::pair<double, int>> sq;            // per leg: sum of squares, count
  std::map<std::string, std::pair<int, int>> bridged_visible;  // per leg: bridged, wholly visible
  for (const auto& r : joints.rows) {
    const std::string leg = joints.At(r, "leg");
    const int frame = std::stoi(joints.At(r, "frame"));
    const bool bridged = joints.At(r, "bridged") == "1";
    const auto wholly = leg_wholly.find({leg, frame});
    if (wholly != leg_wholly.end() && wholly->second) {
      auto& [b, n] = bridged_visible[leg];
      b += bridged, ++n;
    }
    if (bridged) continue;
    const auto t = truth_joint_at.find({leg, frame});
    if (t == truth_joint_at.end()) continue;
    for (const char* col : {"knee_deg", "ankle_deg"}) {
      const double d = joints.Number(r, col) - truth_joints.Number(*t->second, col);
      sq[leg].first += d * d, ++sq[leg].second;
    }
  }
  for (const auto& [leg, acc] : sq) {
    if (acc.second > 0)
      m.angle_rms_deg = std::max(m.angle_rms_deg, std::sqrt(acc.first / acc.second));
  }
  for (const auto& [leg, bn] : bridged_visible) {
    // A leg wholly in view for under 10 frames says nothing about bridging.
    if (bn.second >= 10)
      m.bridged_visible_share = std::max(m.bridged_visible_share, double(bn.first) / bn.second);
  }

  // No stride more than 5 % off without a warning, and a warning that names that stride
  // ("stride 2 of leg 'left'", stride_plausibility.cc): a warning about something else (the
  // floor line, a bridged leg) does not excuse it.
  const Csv strides = ReadCsv(run_dir / "strides.csv");
  for (const auto& r : strides.rows) {
    if (strides.At(r, "status") != "ok") continue;
    const double length = strides.Number(r, "stride_length_mm");
    const bool off =
        std::abs(length / double(tg["stride_length_mm"]) - 1) > 0.05 ||
        std::abs(strides.Number(r, "stride_duration_s") * double(tg["stride_frequency_hz"]) - 1) >
            0.05;
    const std::string name =
        "stride " + strides.At(r, "stride") + " of leg '" + strides.At(r, "leg") + "'";
    bool named = false;
    for (const auto& w : s["quality"]["warnings"])
      named = named || (w.is_string() && w.get<std::string>().find(name) != std::string::npos);
    m.silent_bad_strides += off && !named;
  }
  return m;
}

std::vector<TargetCheck> CheckTargets(const std::string& scene, const StressMetrics& m) {
  std::vector<TargetCheck> checks;
  // `value` must be <= `limit` (the target) or, for a known shortfall, <= its bound.
  auto add = [&](const std::string& metric, double value, double limit, const std::string& target) {
    TargetCheck c{metric, value, target, false, "", false};
    const Shortfall* s = FindShortfall(scene, metric);
    c.passed = value <= limit;
    if (s && !c.passed) {
      c.shortfall = true;
      char guard[64];
      std::snprintf(guard, sizeof guard, "<= %.4g", s->bound);
      c.guard = guard;
      c.passed = value <= s->bound;
    }
    checks.push_back(c);
  };
  add("confident_wrong_points", m.confident_wrong, 0,
      "0 points with confidence >= 0.5 beyond 3 px");
  add("near_leg_missed_share", 1 - m.near_found_share, 0.02,
      "<= 0.02 of wholly visible near-leg markers");
  add("no_strides", m.gait_measured ? 0 : 1, 0, "stride means in summary.json");
  if (m.gait_measured) {
    add("stride_length_error", std::abs(m.stride_error), 0.01, "<= 0.01");
    add("stride_frequency_error", std::abs(m.frequency_error), 0.01, "<= 0.01");
    add("velocity_error", std::abs(m.velocity_error), 0.01, "<= 0.01");
    add("duty_factor_error", std::abs(m.duty_error), 0.02, "<= 0.02");
  }
  add("knee_ankle_rms_deg", m.angle_rms_deg, 2.0, "<= 2 deg");
  add("bridged_visible_share", m.bridged_visible_share, 0.05,
      "<= 0.05 of a wholly visible leg's frames");
  add("silent_bad_strides", m.silent_bad_strides, 0, "0 strides > 5 % off without a warning");
  return checks;
}

void PrintStressRow(const std::string& scene, const StressMetrics& m) {
  std::printf(
      "| %s | %d/%d | %.3f | %.1f%% | %+.2f%% | %+.2f%% | %+.2f%% | %+.3f | %d | %.2f | %.1f%% | "
      "%d "
      "| %d |\n",
      scene.c_str(), m.confident_wrong, m.confident_points, m.confident_max_error_px,
      100 * m.near_found_share, 100 * m.stride_error, 100 * m.frequency_error,
      100 * m.velocity_error, m.duty_error, m.strides, m.angle_rms_deg,
      100 * m.bridged_visible_share, m.silent_bad_strides, m.warnings);
}

void WriteStressResult(const std::string& scene, const StressMetrics& m, const fs::path& file) {
  nlohmann::json j;
  j["scene"] = scene;
  j["confident_points"] = m.confident_points;
  j["confident_wrong"] = m.confident_wrong;
  j["confident_max_error_px"] = m.confident_max_error_px;
  j["near_wholly_visible"] = m.near_wholly_visible;
  j["near_found_share"] = m.near_found_share;
  j["wholly_visible"] = m.wholly_visible;
  j["wholly_confident_share"] = m.wholly_confident_share;
  j["stride_error"] = m.stride_error;
  j["frequency_error"] = m.frequency_error;
  j["velocity_error"] = m.velocity_error;
  j["duty_error"] = m.duty_error;
  j["strides"] = m.strides;
  j["angle_rms_deg"] = m.angle_rms_deg;
  j["bridged_visible_share"] = m.bridged_visible_share;
  j["silent_bad_strides"] = m.silent_bad_strides;
  j["warnings"] = m.warnings;
  j["gait_measured"] = m.gait_measured;
  nlohmann::json points = nlohmann::json::array();
  for (const auto& [c, e] : m.points) points.push_back({c, e});
  j["points"] = points;
  std::ofstream(file) << j.dump();
}

StressMetrics ReadStressResult(const fs::path& file) {
  const nlohmann::json j = ReadJson(file);
  StressMetrics m;
  m.confident_points = j["confident_points"];
  m.confident_wrong = j["confident_wrong"];
  m.confident_max_error_px = j["confident_max_error_px"];
  m.near_wholly_visible = j["near_wholly_visible"];
  m.near_found_share = j["near_found_share"];
  m.wholly_visible = j["wholly_visible"];
  m.wholly_confident_share = j["wholly_confident_share"];
  m.stride_error = j["stride_error"];
  m.frequency_error = j["frequency_error"];
  m.velocity_error = j["velocity_error"];
  m.duty_error = j["duty_error"];
  m.strides = j["strides"];
  m.angle_rms_deg = j["angle_rms_deg"];
  m.bridged_visible_share = j["bridged_visible_share"];
  m.silent_bad_strides = j["silent_bad_strides"];
  m.warnings = j["warnings"];
  m.gait_measured = j["gait_measured"];
  for (const auto& p : j["points"]) m.points.emplace_back(p[0], p[1]);
  return m;
}

}  // namespace gaitkit::testing
