// Colour gates learned from the video (issue 12, track/colour_gate_learner.h): a scene whose
// markers wear hues off the subject file's by more than its hue_tol is tracked after learning,
// with each learned gate centred on the rendered colour; and the bad colour rules: one that
// matches nothing names the closest colour the video shows, one that matches the background
// everywhere is refused (near leg) or left untracked (far leg), never tracked on the background.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "camera/temp_dir.h"
#include "cli/run_gaitkit.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/config/stage_models.h"
#include "gaitkit/pipeline/stage_runs.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/track/track_video.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "track/color_truth.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The rendered hues (the dove's own set, whose neighbours are 15 apart: a per-marker search
// wider than ±7.5 would meet the next marker's colour).
constexpr int kRenderedHues[8] = {0, 30, 60, 120, 15, 90, 140, 165};
// The subject file's: every hue 10 off (a white-balance shift, more than the hue_tol of 6 and
// more than half the gap to the neighbouring hue), with a few units of per-marker difference
// on top (dyes differ). The far hip (hidden behind the body throughout) has none, since it
// can only follow the common shift.
constexpr int kNominalOffset[8] = {10, 12, 8, 11, 10, 9, 13, 10};

// The hue the renderer's marker colour has in OpenCV HSV (synth draws hue h at saturation 240,
// value 235, so the BGR round trip rounds it).
double RenderedHue(int hue) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 240, 235)), bgr, back;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  cv::cvtColor(bgr, back, cv::COLOR_BGR2HSV);
  return back.at<cv::Vec3b>(0, 0)[0];
}

std::string MarkerLines(const int (&hues)[8], double size_mm) {
  const char* joints[4] = {"hip", "knee", "ankle", "foot"};
  std::string text = "  markers:\n";
  for (int i = 0; i < 8; ++i) {
    const std::string leg = i < 4 ? "left" : "right";
    text += "    - {name: " + std::string(joints[i % 4]) + (i < 4 ? "_L" : "_R") + ", leg: " + leg +
            ", joint: " + joints[i % 4] + ", size_mm: " + std::to_string(size_mm) +
            ", color: {hue: " + std::to_string(hues[i]) +
            ", hue_tol: 6, sat_min: 120, val_min: 120}}\n";
  }
  return text;
}

struct Rendered {
  fs::path dir;
  LoadedScene scene;
};

// 480×270, 6 mm dots of about 7 px, the slow walk, one stride (about 40 frames at 60 fps).
const Rendered& Scene() {
  static const Rendered r = [] {
    const fs::path dir = gaitkit::testing::TempDir("colour_gate");
    fs::create_directories(dir);
    std::ofstream(dir / "scene.yaml")
        << "name: colour_gate\n"
           "subject:\n  file: " + DefaultDoveSubjectPath().string() + "\n" +
               MarkerLines(kRenderedHues, 6) +
               "gait: {preset: slow, strides: 1, direction: right, start_x_mm: -90,\n"
               "       posture: {hip_height_mm: 100}}\n"
               "camera: {width_px: 480, height_px: 270, fps: 60, fx: 520, fy: 520, cx: 241, cy: 134,\n"
               "         distortion: [-0.08, 0.01, 0, 0, 0], position_mm: [0, 80, 450],\n"
               "         look_at_mm: [0, 70, 0]}\n"
               "imaging: {seed: 11, noise_sd: 2, exposure_ms: 3, blur_subframes: 2, supersample: 3,\n"
               "          crf: 23}\n"
               "calibration: {board: checkerboard:7x5:20, views: 3, plane_board_corner0_mm: [-60, "
               "130]}\n";
    Rendered out{dir / "clip", LoadScene(dir / "scene.yaml")};
    RunSynth(out.scene, {out.dir, false});
    return out;
  }();
  return r;
}

// The hue each marker shows in the decoded video: the median over the wholly visible frames
// (truth: >= 95 % unoccluded) of the 3×3 pixels at its true centre. H.264 moves colours (the
// renderer's hue 165 decodes near 169), so this, not the rendered value, is what a learned
// gate should find.
std::map<std::string, double> DecodedHues(const Rendered& r) {
  std::map<std::string, std::vector<double>> offsets;
  std::map<std::string, double> nominal;
  for (const MarkerSpec& m : r.scene.subject.markers) nominal[m.name] = m.color->hue;
  const std::vector<MarkerRow> truth = ReadMarkersCsv(r.dir / "truth_markers.csv");
  cv::VideoCapture video((r.dir / "video.mp4").string());
  cv::Mat bgr, hsv;
  for (int f = 0; video.read(bgr); ++f) {
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    for (const MarkerRow& t : truth) {
      if (t.frame != f || !t.visible || t.confidence < 0.95) continue;
      const int u = static_cast<int>(std::lround(t.u_px)), v = static_cast<int>(std::lround(t.v_px));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (u + dx < 0 || v + dy < 0 || u + dx >= hsv.cols || v + dy >= hsv.rows) continue;
          const double h = hsv.at<cv::Vec3b>(v + dy, u + dx)[0];
          offsets[t.marker].push_back(std::remainder(h - nominal[t.marker], 180.0));
        }
      }
    }
  }
  std::map<std::string, double> hues;
  for (const auto& [marker, o] : offsets) {
    const double h = nominal[marker] + Median(o);
    hues[marker] = h < 0 ? h + 180 : h;
  }
  return hues;
}

// Hue distance on the 0-180 circle.
double HueDistance(double a, double b) { return std::abs(std::remainder(a - b, 180.0)); }

Subject OffNominalSubject() {
  Subject subject = Scene().scene.subject;
  for (int i = 0; i < 8; ++i) {
    subject.markers[i].color->hue = kRenderedHues[i] + kNominalOffset[i];
    if (subject.markers[i].color->hue >= 180) subject.markers[i].color->hue -= 180;
  }
  return subject;
}

// Learned gates: every marker's centre within 1.5 hue units of the rendered colour (the
// rendered hue is exact; H.264 at CRF 23 and the noise move a dot's median hue by under a
// unit, and the centre is a median over the learning frames), and the tracking meets the
// same targets as scenes tracked with exact nominal colours (color_tracking_test.cc).
TEST(ColourGateTest, HuesOffTheSubjectFileAreLearnedAndTracked) {
  const Rendered& r = Scene();
  const Subject subject = OffNominalSubject();
  for (int i = 0; i < 8; ++i) {
    // The test means something: no nominal gate contains its marker's rendered colour.
    ASSERT_GT(std::abs(subject.markers[i].color->hue - RenderedHue(kRenderedHues[i])),
              subject.markers[i].color->hue_tol);
  }
  TrackReport report;
  const std::vector<MarkerRow> rows =
      TrackVideo(TrackModelOf(subject), testing::TruthPlane(r.dir), r.dir / "video.mp4", &report);
  ASSERT_EQ(report.colour_gates.size(), 8u);
  const std::map<std::string, double> decoded = DecodedHues(r);
  EXPECT_NEAR(report.colour_hue_shift, -10, 2.5);  // the common part of the offsets
  for (int i = 0; i < 8; ++i) {
    const LearnedColourGate& g = report.colour_gates[i];
    SCOPED_TRACE(g.marker);
    EXPECT_EQ(g.nominal.hue, subject.markers[i].color->hue);
    EXPECT_FALSE(g.matches_background);
    // Within 5 of the rendered hue (the codec's shift, up to 4 here, plus 1)...
    EXPECT_LE(HueDistance(g.used.hue, RenderedHue(kRenderedHues[i])), 5);
    if (g.marker == "hip_R") continue;  // hidden behind the body: only the common shift
    // ...and within 1.5 of the hue the video shows at the dot's centre: both are medians of
    // the same dots' cores, on the half-unit grid of the learner's median.
    ASSERT_TRUE(decoded.count(g.marker));
    EXPECT_LE(HueDistance(g.used.hue, decoded.at(g.marker)), 1.5) << decoded.at(g.marker);
    EXPECT_TRUE(g.learned);
    EXPECT_GE(g.frames, ColourGateLearner::kMinLearnFrames);
    EXPECT_GE(g.used.hue_tol, g.nominal.hue_tol);
    // Never into a neighbouring colour's cell: half the gap between nominal hues.
    double half_gap = 90;
    for (int j = 0; j < 8; ++j) {
      if (j != i) {
        half_gap = std::min(half_gap, 0.5 * HueDistance(subject.markers[i].color->hue,
                                                        subject.markers[j].color->hue));
      }
    }
    EXPECT_LE(g.used.hue_tol, half_gap + 1e-9);
  }
  testing::ExpectOnlyHiddenMarkerWarnings(report.warnings, r.dir / "truth_markers.csv");
  const testing::TrackScore s = testing::ScoreTracking(rows, r.dir / "truth_markers.csv");
  testing::PrintScore("colour_gate (learned from hues 8-13 off)", s);
  // As well as with the subject file that names the rendered colours: as many wholly visible
  // dots found (to 1 %), their centres as close (RMS within 10 % + 0.02 px: the learned gates
  // are a little wider, so they take in a little more of each dot's rim), and the targets of
  // the other rendered scenes (color_tracking_test.cc) but for the RMS, which depends on the
  // scene's dot size and codec.
  TrackReport exact_report;
  const testing::TrackScore exact = testing::ScoreTracking(
      TrackVideo(TrackModelOf(r.scene.subject), testing::TruthPlane(r.dir), r.dir / "video.mp4",
                 &exact_report),
      r.dir / "truth_markers.csv");
  testing::PrintScore("colour_gate (exact colours)", exact);
  EXPECT_GT(s.whole, 0.5 * rows.size());
  EXPECT_GE(s.found, 0.99 * s.whole);
  EXPECT_GE(s.found, exact.found - 0.01 * exact.whole);
  EXPECT_LE(s.rms_px, 1.1 * exact.rms_px + 0.02);
  EXPECT_LT(s.rms_px, 0.5);
  EXPECT_EQ(s.swaps, 0);
  EXPECT_EQ(s.hidden_confident, 0);
  EXPECT_EQ(s.partial_off, 0);
}

// The subject file's own colours: no common shift, centres within 1.5 of the decoded hues,
// and track.json reports them, nominal and used, with their frames.
TEST(ColourGateTest, MatchingColoursStayAndAreReportedInTrackJson) {
  const Rendered& r = Scene();
  const fs::path out = gaitkit::testing::TempDir("colour_gate_json");
  const TrackReport report = RunTrack(r.scene.subject, testing::TruthPlane(r.dir),
                                      r.dir / "video.mp4", out / "track", false);
  EXPECT_EQ(report.colour_hue_shift, 0);
  std::ifstream in(out / "track" / "track.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& gates = j.at("colour_gates");
  EXPECT_GT(gates.at("frames_examined").get<int>(), ColourGateLearner::kMinLearnFrames);
  ASSERT_EQ(gates.at("markers").size(), 8u);
  const std::map<std::string, double> decoded = DecodedHues(r);
  for (int i = 0; i < 8; ++i) {
    const nlohmann::json& g = gates.at("markers")[i];
    SCOPED_TRACE(g.dump());
    EXPECT_EQ(g.at("marker"), r.scene.subject.markers[i].name);
    EXPECT_EQ(g.at("nominal").at("hue").get<double>(), kRenderedHues[i]);
    EXPECT_FALSE(g.at("matches_background").get<bool>());
    // The tracker's expected dot size ÷ the scale's disc (ColorMarkerTracker::ExpectedAreaShare):
    // these dots are drawn at the scale's size, so whole ones keep the disc.
    EXPECT_EQ(g.at("size_share").get<double>(), 1.0);
    if (g.at("marker") == "hip_R") continue;
    EXPECT_LE(HueDistance(g.at("used").at("hue").get<double>(), decoded.at(g.at("marker"))), 1.5);
    EXPECT_TRUE(g.at("learned").get<bool>());
    EXPECT_GE(g.at("frames").get<int>(), ColourGateLearner::kMinLearnFrames);
  }
}

// A rule that matches nothing: the error names the marker and the closest colour in the video.
// knee_L looked for at hue 105 ± 5: the nearest dots are foot_L (120) and knee_R (90).
TEST(ColourGateTest, ColourMatchingNothingNamesTheClosestColourFound) {
  const Rendered& r = Scene();
  Subject subject = r.scene.subject;
  subject.markers[1].color = ColorRule{105, 5, 120, 120};
  try {
    TrackReport report;
    TrackVideo(TrackModelOf(subject), testing::TruthPlane(r.dir), r.dir / "video.mp4", &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("marker 'knee_L' matched nothing"));
    EXPECT_THAT(e.what(), HasSubstr("hue 105 ± 5"));
    const std::string text = e.what();
    const std::size_t at = text.find("the closest colour found was hue ");
    ASSERT_NE(at, std::string::npos) << text;
    const double hue = std::stod(text.substr(at + 33));
    EXPECT_TRUE(std::abs(hue - RenderedHue(120)) <= 1.5 || std::abs(hue - RenderedHue(90)) <= 1.5)
        << text;
  }
}

// A rule that covers the whole frame (every hue, no saturation or value floor): on the near
// leg an error naming the marker, the share and the colour found; on the far leg a warning,
// and the marker is never reported (it must not track the background).
TEST(ColourGateTest, ColourMatchingTheBackgroundEverywhereIsRefused) {
  const Rendered& r = Scene();
  const ColorRule everything{90, 90, 0, 0};
  {
    Subject subject = r.scene.subject;
    subject.markers[2].color = everything;  // ankle_L, near leg
    try {
      TrackReport report;
      TrackVideo(TrackModelOf(subject), testing::TruthPlane(r.dir), r.dir / "video.mp4", &report);
      FAIL();
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("marker 'ankle_L': its colour rule (hue 90 ± 90"));
      EXPECT_THAT(e.what(), HasSubstr("matches the background: 100 % of a frame"));
      EXPECT_THAT(e.what(), HasSubstr("the colour found there is hue "));
      EXPECT_THAT(e.what(), HasSubstr("check its color rule in"));
    }
  }
  Subject subject = r.scene.subject;
  subject.markers[6].color = everything;  // ankle_R, far leg
  TrackReport report;
  const std::vector<MarkerRow> rows =
      TrackVideo(TrackModelOf(subject), testing::TruthPlane(r.dir), r.dir / "video.mp4", &report);
  int reported = 0, warned = 0;
  for (const MarkerRow& row : rows) reported += row.marker == "ankle_R" && row.visible;
  for (const std::string& w : report.warnings) {
    warned += w.find("marker 'ankle_R': its colour rule") != std::string::npos &&
              w.find("so it is not tracked") != std::string::npos;
  }
  EXPECT_EQ(reported, 0);
  EXPECT_EQ(warned, 1) << ::testing::PrintToString(report.warnings);
}

// Through the command line, on the bundled dove_slow clip and camera, with knee_L's rule
// covering every colour: exit 1 (bad input), the marker and the subject file named, and no
// output. The refusal comes after the learning frames, before any tracking.
TEST(ColourGateTest, BackgroundColourFailsTheCommand) {
  const fs::path dir = gaitkit::testing::TempDir("colour_gate_cli");
  fs::create_directories(dir);
  const fs::path root = GAITKIT_SOURCE_DIR;
  std::ifstream in(DefaultDoveSubjectPath());
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string knee =
      "joint: knee,  size_mm: 6, color: {hue: 30,  hue_tol: 6, sat_min: 120, val_min: 120}";
  ASSERT_NE(text.find(knee), std::string::npos);
  text.replace(text.find(knee), knee.size(),
               "joint: knee,  size_mm: 6, color: {hue: 90,  hue_tol: 90, sat_min: 0, val_min: 0}");
  std::ofstream(dir / "dove.yaml") << text;
  const auto result = testing::Gaitkit(
      "track --subject " + (dir / "dove.yaml").string() + " --camera " +
      (root / "calib" / "sample_camera.yaml").string() + " --plane " +
      (root / "calib" / "sample_plane.yaml").string() + " --video " +
      (root / "sample_videos" / "dove_slow" / "video.mp4").string() + " -o " +
      (dir / "out").string());
  EXPECT_EQ(result.code, 1) << result.out;  // kExitBadInput
  EXPECT_THAT(result.out, HasSubstr("marker 'knee_L': its colour rule (hue 90 ± 90"));
  EXPECT_THAT(result.out, HasSubstr("matches the background"));
  EXPECT_THAT(result.out, HasSubstr("dove.yaml"));
  EXPECT_FALSE(fs::exists(dir / "out" / "markers.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "track.json"));
}

}  // namespace
}  // namespace gaitkit
