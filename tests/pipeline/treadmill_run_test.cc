// Issue 13 end to end on rendered scenes: treadmill trials at two belt speeds and one whose
// belt speeds up by 5 % mid-trial, a 5° ramp beside the same walk on the level, a
// scale-only plane beside the full calibration, and the trial file. Each scene is rendered
// (synth), its truth markers get 0.15 mm of noise (the tracker finds the bundled samples'
// markers within 0.3 px RMS, 0.12 mm at their 0.4 mm/px) and go through `gaitkit run`'s library call from the markers; the numbers are
// compared with the scene's truth (truth.json) at the tolerances: stride length,
// frequency and velocity within 1 %, duty factor within 0.02, belt speed within 0.5 %.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "camera/temp_dir.h"
#include "fit_truth.h"
#include "gaitkit/camera/scale_plane.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/config/trial_config.h"
#include "gaitkit/io/joints_csv_reader.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/pipeline/trial_run.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Overground the dove crosses 1.1 m in 6 strides: a camera 1.4 m away, facing the plane
// squarely (the truth markers need only be in the image; nothing is tracked).
const char* const kWideCamera =
    "{width_px: 320, height_px: 180, fps: 60, fx: 300, fy: 300, cx: 160, cy: 90, distortion: "
    "[0, 0, 0, 0, 0], position_mm: [0, 80, 1400], look_at_mm: [0, 80, 0]}";

std::string DovePath() { return (fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml").string(); }

// A small dove scene (320×180 at 60 fps, 6 slow strides: 2.6 s). `gait_extra` adds keys to
// the gait block (treadmill, incline); `camera` replaces the default camera.
fs::path RenderScene(const fs::path& dir, const std::string& name, const std::string& gait_extra,
                     const std::string& direction = "right", const std::string& start_x = "0",
                     const std::string& camera =
                         "{width_px: 320, height_px: 180, fps: 60, fx: 300, fy: 300, cx: 160, "
                         "cy: 90, distortion: [0, 0, 0, 0, 0], position_mm: [0, 80, 450], "
                         "look_at_mm: [0, 70, 0]}") {
  const fs::path scene = dir / (name + ".yaml");
  std::ofstream(scene) << "name: " << name << "\nsubject: {file: " << DovePath() << "}\n"
                       << "gait:\n  preset: slow\n  strides: 6\n  direction: " << direction
                       << "\n  start_x_mm: " << start_x
                       << "\n  posture: {hip_height_mm: 100}\n"
                       << gait_extra << "camera: " << camera << "\n"
                       << "imaging: {seed: 4, noise_sd: 1, blur_subframes: 1, supersample: 2}\n"
                          "calibration: {board: checkerboard:7x5:20, views: 3, "
                          "plane_board_corner0_mm: [-60, 130]}\n";
  const fs::path out = dir / name;
  RunSynth(LoadScene(scene), {out, false});
  return out;
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The truth markers with noise, as a markers.csv the run reads.
fs::path NoisyMarkers(const fs::path& out, unsigned seed) {
  std::vector<MarkerRow> rows = ReadMarkersCsv(out / "truth_markers.csv");
  testing::AddPositionNoise(0.15, seed, &rows);
  const fs::path file = out / "noisy_markers.csv";
  std::ofstream(file) << MarkersCsv(rows);
  return file;
}

nlohmann::json RunMarkers(const fs::path& markers, const fs::path& out_dir,
                          RunOptions options = {}) {
  options.subject = DovePath();
  options.markers = markers;
  options.out_dir = out_dir;
  return RunTrial(options).summary;
}

double Num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

void ExpectGaitAsTruth(const nlohmann::json& s, const nlohmann::json& truth,
                       const std::string& what) {
  const nlohmann::json& g = s["gait"];
  const nlohmann::json& t = truth["summary"]["gait"];
  ASSERT_GE(g["strides"].get<int>(), 6) << what;
  for (const char* key : {"stride_length_mm", "stride_frequency_hz", "velocity_mm_s"}) {
    EXPECT_NEAR(Num(g[key]), t[key].get<double>(), 0.01 * t[key].get<double>())
        << what << " " << key;
  }
  EXPECT_NEAR(Num(g["duty_factor"]), t["duty_factor"].get<double>(), 0.02) << what;
  std::printf("%s: stride %.2f mm (truth %.2f), %.4f Hz (%.4f), velocity %.1f mm/s (%.1f), duty "
              "%.4f (%.4f)\n",
              what.c_str(), Num(g["stride_length_mm"]), t["stride_length_mm"].get<double>(),
              Num(g["stride_frequency_hz"]), t["stride_frequency_hz"].get<double>(),
              Num(g["velocity_mm_s"]), t["velocity_mm_s"].get<double>(), Num(g["duty_factor"]),
              t["duty_factor"].get<double>());
}

TEST(TreadmillRunTest, RenderedTreadmillsAtTwoBeltSpeedsAndABeltChange) {
  const fs::path dir = testing::TempDir("treadmill_run");
  struct Case {
    std::string name, treadmill, direction, start_x;
    double speed_mm_s, after_mm_s;
  };
  // 414 mm/s: the dove's slow walk, it stays in place; 480 mm/s: it drifts back 66 mm/s
  // (walking left, so the direction must come from the belt); 480 → 504 at 1.6 s (+5 %; the
  // trial's median is then the first speed).
  const std::vector<Case> cases = {
      {"belt414", "{belt_speed_mm_s: 413.6}", "right", "0", 413.6, 413.6},
      {"belt480", "{belt_speed_mm_s: 480}", "left", "-90", 480, 480},
      {"belt_change", "{belt_speed_mm_s: 480, change_at_s: 1.6, speed_after_mm_s: 504}", "right",
       "90", 480, 504}};
  for (const Case& c : cases) {
    const fs::path out = RenderScene(dir, c.name, "  treadmill: " + c.treadmill + "\n",
                                     c.direction, c.start_x);
    const nlohmann::json truth = ReadJson(out / "truth.json");
    const nlohmann::json s = RunMarkers(NoisyMarkers(out, 31), dir / (c.name + "_run"));
    EXPECT_EQ(s["direction"], c.direction) << c.name;
    const nlohmann::json& b = s["treadmill"];
    ASSERT_TRUE(b["treadmill"].get<bool>()) << c.name << ": " << b["decision"];
    ExpectGaitAsTruth(s, truth, c.name);
    const double median_truth = c.speed_mm_s;
    if (c.after_mm_s == c.speed_mm_s) {
      EXPECT_NEAR(Num(b["belt_speed_mm_s"]), median_truth, 0.005 * median_truth) << c.name;
    }
    const bool warned = s["quality"]["warnings"].dump().find("varies by") != std::string::npos;
    EXPECT_EQ(warned, c.after_mm_s != c.speed_mm_s) << c.name << ": " << s["quality"]["warnings"];
    if (c.after_mm_s != c.speed_mm_s) {
      // A changing belt has no one speed: the windows before and after the change have.
      // A 1 s window's median of ~70 stance samples scattered 8 mm/s: 1.2 mm/s (0.25 %).
      EXPECT_NEAR(Num(b["window_min_mm_s"]), c.speed_mm_s, 0.005 * c.speed_mm_s);
      EXPECT_NEAR(Num(b["window_max_mm_s"]), c.after_mm_s, 0.005 * c.after_mm_s);
    }
    EXPECT_THAT(s["gait"]["definitions"].get<std::string>(), HasSubstr("belt speed x stride"));
    EXPECT_THAT(s["energy"]["definitions"].get<std::string>(), HasSubstr("relative to the belt"));
    EXPECT_TRUE(s["energy"]["metabolic_power_w"].is_number()) << c.name;
    EXPECT_TRUE(s["energy"]["efficiency"].is_number()) << c.name;
    std::printf("%s: belt %.2f mm/s (truth %.1f), measured sd %.2f, variation %.2f %%\n",
                c.name.c_str(), Num(b["belt_speed_mm_s"]), median_truth,
                Num(b["measured_belt_speed_sd_mm_s"]), Num(b["variation_percent"]));
  }
}

TEST(TreadmillRunTest, OvergroundSceneIsNotATreadmill) {
  const fs::path dir = testing::TempDir("treadmill_ground");
  const fs::path out = RenderScene(dir, "ground", "", "right", "-550", kWideCamera);
  const nlohmann::json truth = ReadJson(out / "truth.json");
  const fs::path markers = NoisyMarkers(out, 32);
  const nlohmann::json s = RunMarkers(markers, dir / "run");
  EXPECT_FALSE(s["treadmill"]["treadmill"].get<bool>()) << s["treadmill"]["decision"];
  ExpectGaitAsTruth(s, truth, "overground");
  // Stating "none" gives exactly the same numbers: the detector changed nothing.
  RunOptions none;
  none.treadmill.mode = TreadmillMode::kNone;
  const nlohmann::json n = RunMarkers(markers, dir / "run_none", none);
  EXPECT_EQ(n["gait"], s["gait"]);
  EXPECT_EQ(n["energy"], s["energy"]);
}

TEST(TreadmillRunTest, RampAtFiveDegreesMatchesTheLevelWalkAndUsesTrueVertical) {
  const fs::path dir = testing::TempDir("treadmill_ramp");
  const fs::path level = RenderScene(dir, "level", "", "right", "-550", kWideCamera);
  const fs::path ramp = RenderScene(dir, "ramp", "  incline_deg: 5\n", "right", "-550", kWideCamera);
  const nlohmann::json truth = ReadJson(level / "truth.json");
  const nlohmann::json l = RunMarkers(NoisyMarkers(level, 33), dir / "level_run");
  RunOptions stated;
  stated.incline_deg = 5;
  const nlohmann::json r = RunMarkers(NoisyMarkers(ramp, 33), dir / "ramp_run", stated);
  ExpectGaitAsTruth(r, truth, "ramp");
  EXPECT_NEAR(Num(r["gait"]["floor"]["tilt_deg"]), 5, 0.5);
  EXPECT_EQ(r["quality"]["warnings"].dump().find("incline"), std::string::npos)
      << r["quality"]["warnings"];
  // The same strides and joint angles relative to the ramp as on the level (the knee and
  // ankle are relative angles, the same in both truths; each fit is within 1° of its truth,
  // so the two within 2°). The angles are compared frame by frame over the frames observed
  // (not bridged) in both walks: the summary's ranges cover each walk's own observed frames,
  // and the ramp hides other frames than the level walk does.
  for (const char* key : {"stride_length_mm", "stride_frequency_hz", "duty_factor"}) {
    const double level_value = Num(l["gait"][key]);
    EXPECT_NEAR(Num(r["gait"][key]), level_value, 0.01 * std::abs(level_value) + 0.005) << key;
  }
  const std::vector<JointRow> level_joints = ReadJointsCsv(dir / "level_run" / "joints.csv");
  const std::vector<JointRow> ramp_joints = ReadJointsCsv(dir / "ramp_run" / "joints.csv");
  ASSERT_EQ(level_joints.size(), ramp_joints.size());
  int compared = 0;
  double knee_sq = 0, ankle_sq = 0;
  for (std::size_t i = 0; i < level_joints.size(); ++i) {
    const JointRow& a = level_joints[i];
    const JointRow& b = ramp_joints[i];
    ASSERT_EQ(a.frame, b.frame);
    ASSERT_EQ(a.leg, b.leg);
    if (a.bridged || b.bridged) continue;
    ++compared;
    knee_sq += (b.knee_deg - a.knee_deg) * (b.knee_deg - a.knee_deg);
    ankle_sq += (b.ankle_deg - a.ankle_deg) * (b.ankle_deg - a.ankle_deg);
  }
  ASSERT_GT(compared, static_cast<int>(level_joints.size()) / 2);
  // RMS over the frames, as the 1° per fit is an RMS.
  EXPECT_LE(std::sqrt(knee_sq / compared), 2.0);
  EXPECT_LE(std::sqrt(ankle_sq / compared), 2.0);
  std::printf("ramp vs level over %d frames: knee %.2f deg RMS, ankle %.2f deg RMS\n", compared,
              std::sqrt(knee_sq / compared), std::sqrt(ankle_sq / compared));
  // True vertical: climbing at 414 mm/s × sin 5° lifts the 310 g bird's weight at
  // m g v sin θ = 110 mW, work the levelled (ramp) frame would not see. Adding a steady rise c
  // to every frame's energy change d adds Σ max(0, d + c) − Σ max(0, d) to the positive work:
  // at most the whole climb, and about half of it or more when the walk's own changes are
  // symmetric about zero.
  const double climb_mw = 0.310 * 9.81 * 0.4136 * std::sin(5 * M_PI / 180) * 1000;
  const double extra = Num(r["energy"]["mechanical_power_mw"]) - Num(l["energy"]["mechanical_power_mw"]);
  EXPECT_GT(extra, 0.4 * climb_mw);
  EXPECT_LT(extra, 1.05 * climb_mw);
  std::printf("ramp: tilt %.2f deg; mechanical power %.1f mW vs level %.1f (climb %.1f mW)\n",
              Num(r["gait"]["floor"]["tilt_deg"]), Num(r["energy"]["mechanical_power_mw"]),
              Num(l["energy"]["mechanical_power_mw"]), climb_mw);
  // A wrong stated incline is warned about.
  RunOptions wrong;
  wrong.incline_deg = 0;
  const nlohmann::json w = RunMarkers(NoisyMarkers(ramp, 33), dir / "ramp_wrong", wrong);
  EXPECT_NE(w["quality"]["warnings"].dump().find("incline"), std::string::npos);
  // Stated as level, the energy is taken in the levelled (ramp) frame: no climbing work.
  EXPECT_LT(Num(w["energy"]["mechanical_power_mw"]) - Num(l["energy"]["mechanical_power_mw"]),
            0.25 * climb_mw);
}

TEST(TreadmillRunTest, ScaleOnlyPlaneGivesTheFullCalibrationsStrides) {
  const fs::path dir = testing::TempDir("treadmill_scale");
  const fs::path out = RenderScene(dir, "square", "", "right", "-550", kWideCamera);
  const nlohmann::json truth = ReadJson(out / "truth.json");
  const WalkingPlane full = TruthWalkingPlane(truth);
  // A 200 mm scale bar lying in the plane, as a user would click it on the video.
  const Eigen::Vector2d a = full.PlaneToPixel({-0.1, 0.0}), b = full.PlaneToPixel({0.1, 0.0});
  char spec[160];
  std::snprintf(spec, sizeof spec, "%.3f,%.3f,%.3f,%.3f:200", a.x(), a.y(), b.x(), b.y());
  const WalkingPlane scale = ScaleOnlyPlane(full.camera, true, ParseScaleBar(spec), a);
  EXPECT_TRUE(IsScaleOnly(scale));
  const Subject subject = LoadSubject(DovePath());
  std::vector<MarkerRow> rows = ReadMarkersCsv(out / "truth_markers.csv");
  auto strides = [&](const WalkingPlane& plane) {
    std::vector<MarkerRow> mapped = rows;
    for (MarkerRow& r : mapped) {
      double offset = 0;
      for (const MarkerSpec& m : subject.markers)
        if (m.name == r.marker) offset = MarkerLateralOffsetM(subject, m);
      const Eigen::Vector2d p = plane.PixelToPlane({r.u_px, r.v_px}, offset) * 1000;
      r.x_mm = p.x(), r.y_mm = p.y();
    }
    TrialFit fit = FitTrial(subject, mapped, subject.fit);
    return AnalyseTrialGait(subject, mapped, fit);
  };
  const GaitAnalysis with_full = strides(full), with_scale = strides(scale);
  ASSERT_EQ(with_full.strides.size(), with_scale.strides.size());
  ASSERT_GE(with_full.strides.size(), 6u);
  for (std::size_t i = 0; i < with_full.strides.size(); ++i) {
    EXPECT_NEAR(with_scale.strides[i].length_m, with_full.strides[i].length_m,
                0.005 * with_full.strides[i].length_m)
        << "stride " << i;
  }
  std::printf("scale-only: mean stride %.3f mm vs full %.3f mm\n",
              with_scale.summary.stride_length_m.mean * 1e3,
              with_full.summary.stride_length_m.mean * 1e3);
  EXPECT_THAT(ScaleOnlyLimitations(scale), HasSubstr("perspective"));
  EXPECT_THROW(ParseScaleBar("1,2,3:200"), Error);
  EXPECT_THROW(ParseScaleBar("1,2,3,4:-5"), Error);
}

TEST(TreadmillRunTest, TrialFileRunsTheTrialAndIsRecorded) {
  const fs::path dir = testing::TempDir("treadmill_trial");
  const fs::path out = RenderScene(dir, "belt", "  treadmill: {belt_speed_mm_s: 450}\n");
  NoisyMarkers(out, 34);
  const std::string text =
      "subject: " + DovePath() +
      "\nmarkers: belt/noisy_markers.csv\ntreadmill: {belt_speed_mm_s: 450}\nfps: 60\n"
      "notes: 'rendered belt, 450 mm/s'\n";
  std::ofstream(dir / "trial.yaml") << text;
  RunOptions cli;
  cli.out_dir = dir / "run";
  const RunOptions o = WithTrialFile(dir / "trial.yaml", cli, false);
  const nlohmann::json s = RunTrial(o).summary;
  EXPECT_EQ(s["trial"]["contents"], text);
  EXPECT_EQ(s["treadmill"]["mode"], "given");
  EXPECT_NEAR(Num(s["treadmill"]["measured_belt_speed_mm_s"]), 450, 0.005 * 450);
  ExpectGaitAsTruth(s, ReadJson(out / "truth.json"), "trial file");
  // The command line overrides the file.
  cli.treadmill.mode = TreadmillMode::kNone;
  EXPECT_EQ(WithTrialFile(dir / "trial.yaml", cli, true).treadmill.mode, TreadmillMode::kNone);
}

TEST(TrialConfigTest, BadTrialFilesNameTheFileKeyAndExpectedValue) {
  const fs::path dir = testing::TempDir("trial_config");
  auto error_of = [&](const std::string& text) {
    std::ofstream(dir / "t.yaml") << text;
    try {
      LoadTrialConfig(dir / "t.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir / "t.yaml").string();
  std::string e = error_of("subject: " + DovePath() + "\nbelt: 3\n");
  EXPECT_THAT(e, HasSubstr(file));
  EXPECT_THAT(e, HasSubstr("belt"));
  e = error_of("subject: nowhere/dove.yaml\n");
  EXPECT_THAT(e, HasSubstr(file));
  EXPECT_THAT(e, HasSubstr("subject"));
  EXPECT_THAT(e, HasSubstr("does not exist"));
  e = error_of("treadmill: {belt_speed_mm_s: -480}\n");
  EXPECT_THAT(e, HasSubstr(file));
  EXPECT_THAT(e, HasSubstr("treadmill.belt_speed_mm_s"));
  EXPECT_THAT(e, HasSubstr("> 0"));
  e = error_of("treadmill: {belt_speed_mm_s: fast}\n");
  EXPECT_THAT(e, HasSubstr("treadmill.belt_speed_mm_s"));
  EXPECT_THAT(e, HasSubstr("a belt speed in mm/s"));
  e = error_of("treadmill: sometimes\n");
  EXPECT_THAT(e, HasSubstr("expected auto, none or {belt_speed_mm_s"));
  EXPECT_THAT(error_of("frames: [10, 5]\n"), HasSubstr("frames"));
  EXPECT_THAT([&] {
    try {
      LoadTrialConfig(dir / "missing.yaml");
    } catch (const Error& err) {
      return std::string(err.what());
    }
    return std::string();
  }(), HasSubstr("missing.yaml"));
}

}  // namespace
}  // namespace gaitkit
