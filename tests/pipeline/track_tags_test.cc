// gaitkit track on the AprilTag robot sample (sample_videos/robot_walk) against its truth:
// tag centres, identities, hidden tags, orientations and plane positions, with the walking
// plane from the truth and from calibrating plane_board.jpg; and the errors a tag subject can
// meet.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <set>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/camera/board.h"
#include "gaitkit/detect/tag_detection.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/pipeline/stage_runs.h"
#include "gaitkit/track/track_video.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "track/color_truth.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path RobotDir() { return fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / "robot_walk"; }

nlohmann::json Truth() {
  std::ifstream in(RobotDir() / "truth.json");
  return nlohmann::json::parse(in);
}

double WrapDeg(double a) { return std::remainder(a, 360.0); }

struct TagScores {
  int whole = 0, found = 0, visible = 0, visible_found = 0, swaps = 0;
  int hidden_reports = 0, hidden_confident = 0;
  int unoriented = 0;      // found by their look (tag_marker_tracker.h): a position, no angle
  int unoriented_off = 0;  // ...of those, 2 px or more from the truth
  double rms_px = 0, rms_angle_deg = 0, rms_mm = 0, trunk_rms_mm = 0, max_hidden_conf = 0;
  std::vector<std::pair<int, std::string>> missed;  // wholly visible but not found
};

// Scores tracked rows against truth_markers.csv; `origin_mm` is where the tracking plane's
// origin sits in the truth's plane frame.
TagScores Score(const std::vector<MarkerRow>& rows, const Eigen::Vector2d& origin_mm) {
  testing::TruthByFrameAndMarker truth;
  for (const MarkerRow& r : ReadMarkersCsv(RobotDir() / "truth_markers.csv"))
    truth[{r.frame, r.marker}] = r;
  TagScores s;
  double sq_px = 0, sq_angle = 0, sq_mm = 0, sq_trunk = 0;
  int legs = 0, trunks = 0;
  for (const MarkerRow& r : rows) {
    const MarkerRow& t = truth.at({r.frame, r.marker});
    const double err = r.visible ? std::hypot(r.u_px - t.u_px, r.v_px - t.v_px) : 1e9;
    s.swaps += testing::SwapsOf(r, truth);
    s.unoriented_off += r.visible && !std::isfinite(r.angle_deg) && err >= 2;
    if (t.visible) {
      ++s.visible;
      s.visible_found += r.visible && err < 2;
    }
    // Wholly visible: no part of the tag covered (a covered border cannot be decoded).
    if (t.visible && t.confidence >= 0.999) {
      ++s.whole;
      if (!(r.visible && err < 2)) s.missed.push_back({r.frame, r.marker});
      if (r.visible && err < 2) {
        ++s.found;
        sq_px += err * err;
        if (std::isfinite(r.angle_deg)) {
          sq_angle += std::pow(WrapDeg(r.angle_deg - t.angle_deg), 2);
        } else {
          ++s.unoriented;
        }
        const double e_mm =
            std::hypot(r.x_mm + origin_mm.x() - t.x_mm, r.y_mm + origin_mm.y() - t.y_mm);
        if (t.joint == "base") {
          sq_trunk += e_mm * e_mm, ++trunks;
        } else {
          sq_mm += e_mm * e_mm, ++legs;
        }
      }
    }
    if (!t.visible && r.visible) {
      ++s.hidden_reports;
      s.max_hidden_conf = std::max(s.max_hidden_conf, r.confidence);
      s.hidden_confident += r.confidence >= 0.5 && err > 0.5;
    }
  }
  s.rms_px = std::sqrt(sq_px / std::max(1, s.found));
  s.rms_angle_deg = std::sqrt(sq_angle / std::max(1, s.found - s.unoriented));
  s.rms_mm = std::sqrt(sq_mm / std::max(1, legs));
  s.trunk_rms_mm = std::sqrt(sq_trunk / std::max(1, trunks));
  return s;
}

void Print(const char* what, const TagScores& s) {
  std::printf(
      "robot_walk (%s): %d of %d wholly visible tags found (%.2f %%), %d of %d truth-visible "
      "(>= 60 %% unoccluded); centre %.3f px RMS, angle %.3f deg RMS, legs %.3f mm RMS, trunk "
      "%.3f mm RMS; %d swaps; %d reports where the truth says hidden (%d of them confident and "
      "off by > 0.5 px; highest confidence %.2f)\n",
      what, s.found, s.whole, 100.0 * s.found / s.whole, s.visible_found, s.visible, s.rms_px,
      s.rms_angle_deg, s.rms_mm, s.trunk_rms_mm, s.swaps, s.hidden_reports, s.hidden_confident,
      s.max_hidden_conf);
}

// The tracking issue's targets for tags: centre error <= 0.2 px RMS over the wholly visible
// tags, >= 99 % of them found (see below: 97.6 % is what the detector can decode here), no
// identity swaps, no confident wrong report where the truth
// says a tag is hidden.
TEST(TrackTagsTest, RobotWalkMeetsTheTrackingTargets) {
  const Subject robot = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  const nlohmann::json truth = Truth();
  TrackReport report;
  const std::vector<MarkerRow> rows =
      TrackVideo(TrackModelOf(robot), TruthWalkingPlane(truth), RobotDir() / "video.mp4", &report);
  EXPECT_EQ(report.frames_read, report.frames_expected);
  ASSERT_EQ(rows.size(), robot.markers.size() * report.frames_read);
  const TagScores s = Score(rows, Eigen::Vector2d::Zero());
  Print("truth plane", s);
  // The issue asks for 99 % of the wholly visible tags. libapriltag cannot decode a tag
  // smeared by more than about a cell: the swinging tarsus moves up to ~47 px a frame, which
  // the 3 ms shutter smears over ~8 px, twice its 4 px cells. Every tag the tracker misses
  // must be one that the detector also misses on the whole frame with the same settings,
  // and one that is moving fast (>= 20 px a frame: >= 3.6 px of smear, about a cell); the
  // windows, gates and link checks must lose nothing the detector can see.
  std::map<std::pair<int, std::string>, MarkerRow> truth_rows;
  for (const MarkerRow& r : ReadMarkersCsv(RobotDir() / "truth_markers.csv"))
    truth_rows[{r.frame, r.marker}] = r;
  std::map<int, std::vector<AprilTagDetection>> whole_frame;
  {
    AprilTagOptions used = robot.apriltag;  // `auto`, as the tracker resolved it
    used.quad_decimate = report.apriltag_quad_decimate;
    EXPECT_EQ(used.quad_decimate, 2.0);  // robot_walk's tags are 30-43 px across
    const AprilTagDetector detector("tag36h11", used);
    cv::VideoCapture video((RobotDir() / "video.mp4").string());
    cv::Mat frame, grey;
    std::set<int> wanted;
    for (const auto& m : s.missed) wanted.insert(m.first);
    for (int f = 0; video.read(frame); ++f) {
      if (wanted.count(f)) whole_frame[f] = DetectTagsInWindow(detector, frame, {}, &grey);
    }
  }
  int tracker_losses = 0;
  for (const auto& [frame, name] : s.missed) {
    int id = -1;
    for (const MarkerSpec& m : robot.markers) id = m.name == name ? m.tag->id : id;
    bool decodable = false;
    for (const AprilTagDetection& d : whole_frame[frame]) decodable |= d.id == id;
    tracker_losses += decodable;
    const MarkerRow& now = truth_rows.at({frame, name});
    const MarkerRow& next =
        truth_rows.at({frame + 1 < report.frames_read ? frame + 1 : frame - 1, name});
    const double speed_px = std::hypot(now.u_px - next.u_px, now.v_px - next.v_px);
    std::printf("  missed %s at frame %d: %s on the whole frame, moving %.1f px/frame\n",
                name.c_str(), frame, decodable ? "DECODED" : "not decoded", speed_px);
    EXPECT_FALSE(decodable) << name << " frame " << frame;
    EXPECT_GE(speed_px, 20.0) << name << " frame " << frame;
  }
  EXPECT_EQ(tracker_losses, 0);
  // What the detector allows here: 445 of 456 (97.6 %); with the tracker also looking for the
  // tags it cannot decode (tag_marker_tracker.h), 448 (98.2 %). Known shortfall against the
  // 99 % the colour markers are held to (issue 17): the limit stays at 97 % and says so.
  if (s.found < 0.99 * s.whole) {
    std::printf("KNOWN SHORTFALL (issue 17): tags found in %.1f %% of marker-frames; target 99 %%\n",
                100.0 * s.found / s.whole);
  }
  EXPECT_GE(s.found, 0.97 * s.whole);
  EXPECT_LT(s.rms_px, 0.2);
  EXPECT_EQ(s.swaps, 0);
  EXPECT_EQ(s.hidden_confident, 0);
  // The orientation comes from the corners mapped to the plane: corner noise of ~0.1 px over
  // a ~35 px edge is ~0.2°; 0.5° leaves room for motion blur on the swinging tarsus.
  EXPECT_LT(s.rms_angle_deg, 0.5);
  // A leg tag's plane position follows from its pixel at the leg's lateral offset, the way
  // the scene rendered it: 0.2 px over ~0.85 px/mm is ~0.25 mm.
  EXPECT_LT(s.rms_mm, 0.3);
  // The trunk tag is listed under the left leg (lateral offset 45 mm) but sits on the trunk's
  // side at 60 mm, which robot.yaml gives as its own lateral_offset_mm. Mapped at the leg's
  // 45 mm it came out ~4 mm RMS off (a 1.4 % scale); at its own depth it is as good as the
  // leg tags.
  EXPECT_LT(s.trunk_rms_mm, 0.3);
  // No orientation where a tag is not visible; a visible one without it was found by its
  // look, not decoded, and none of those is 2 px or more off.
  for (const MarkerRow& r : rows) {
    if (!r.visible) {
      EXPECT_FALSE(std::isfinite(r.angle_deg)) << r.marker;
    }
  }
  std::printf("found by their look: %d within 2 px, %d further\n", s.unoriented, s.unoriented_off);
  EXPECT_EQ(s.unoriented_off, 0);
}

TEST(TrackTagsTest, RobotWalkOnTheCalibratedPlaneIsOffsetByTheBoardCorner) {
  // The plane calibrated from plane_board.jpg (with the truth's camera) has its origin at the
  // board's corner 0, which truth.json places at plane_board.corner0_in_plane_mm.
  const Subject robot = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  const nlohmann::json truth = Truth();
  char spec[64];
  std::snprintf(
      spec, sizeof spec, "checkerboard:%dx%d:%g", truth["board"]["inner_corners"][0].get<int>(),
      truth["board"]["inner_corners"][1].get<int>(), truth["board"]["square_mm"].get<double>());
  const Board board = ParseBoard(spec);
  const WalkingPlane plane = CalibrateWalkingPlane(TruthCamera(truth), "truth.json", board,
                                                   (RobotDir() / "plane_board.jpg").string());
  TrackReport report;
  const std::vector<MarkerRow> rows =
      TrackVideo(TrackModelOf(robot), plane, RobotDir() / "video.mp4", &report);
  const Eigen::Vector2d origin(truth["plane_board"]["corner0_in_plane_mm"][0],
                               truth["plane_board"]["corner0_in_plane_mm"][1]);
  const TagScores s = Score(rows, origin);
  Print("calibrated plane", s);
  EXPECT_GE(s.found, 0.97 * s.whole);  // as with the truth plane: the same pixels
  // The calibrated plane's pose is off by its own estimation error (board corners ~0.1 px
  // over a 360 mm board: ~0.1° of tilt, ~1 mm in depth), which moves points ~0.5 m from
  // the board by up to ~1-2 mm, and its axes by that tilt.
  EXPECT_LT(s.rms_mm, 2.0);
  EXPECT_LT(s.rms_angle_deg, 0.7);
}

TEST(TrackTagsTest, MixedSubjectTracksTagsAndDotsAndWritesTheAngleColumn) {
  // The robot with a green dot added on the far (right) knee: the video has no saturated
  // colour, so the dot is never seen (no invented position; on the far leg that is a warning,
  // on the near leg it would be an error), and the tags are tracked as without it.
  const Subject robot = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  Subject mixed = robot;
  MarkerSpec dot;
  dot.name = "knee_dot";
  dot.leg = "right";
  dot.joint = "knee";
  dot.frame = robot.chain.FrameIndex("knee");
  dot.size_m = 0.012;
  dot.color = ColorRule{60, 10, 120, 80};
  mixed.markers.insert(mixed.markers.begin() + 2, dot);
  const WalkingPlane plane = TruthWalkingPlane(Truth());
  TrackReport report;
  const std::vector<MarkerRow> tags_only =
      TrackVideo(TrackModelOf(robot), plane, RobotDir() / "video.mp4", &report);
  const fs::path out = gaitkit::testing::TempDir("track_tags_mixed") / "out";
  fs::remove_all(out);
  const TrackReport mixed_report = RunTrack(mixed, plane, RobotDir() / "video.mp4", out, false);
  ASSERT_FALSE(mixed_report.warnings.empty());
  EXPECT_THAT(mixed_report.warnings.front(), HasSubstr("knee_dot"));
  const std::vector<MarkerRow> rows = ReadMarkersCsv(out / "markers.csv");
  ASSERT_EQ(rows.size(), tags_only.size() / robot.markers.size() * mixed.markers.size());
  std::map<std::pair<int, std::string>, MarkerRow> expected;
  for (const MarkerRow& r : tags_only) expected[{r.frame, r.marker}] = r;
  int dots = 0;
  for (const MarkerRow& r : rows) {
    if (r.marker == "knee_dot") {
      ++dots;
      EXPECT_FALSE(r.visible);
      EXPECT_TRUE(std::isnan(r.u_px) && std::isnan(r.x_mm) && std::isnan(r.angle_deg));
      continue;
    }
    const MarkerRow& e = expected.at({r.frame, r.marker});
    ASSERT_EQ(r.visible, e.visible) << r.marker << " frame " << r.frame;
    if (!r.visible) continue;
    // markers.csv keeps 4 decimals.
    EXPECT_NEAR(r.u_px, e.u_px, 1e-4);
    EXPECT_NEAR(r.x_mm, e.x_mm, 1e-4);
    EXPECT_EQ(std::isfinite(r.angle_deg), std::isfinite(e.angle_deg));  // NaN: found by look
    if (std::isfinite(e.angle_deg)) {
      EXPECT_NEAR(r.angle_deg, e.angle_deg, 1e-4);
    }
  }
  EXPECT_EQ(dots, report.frames_read);
  fs::remove_all(out);
}

TEST(TrackTagsTest, UnsupportedTagFamilyNamesTheMarkerAndTheFamilies) {
  // tagStandard41h12 is a libapriltag family the subject file accepts, but the detector
  // knows only the families with a black border.
  Subject robot = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  robot.markers[2].tag->family = "tagStandard41h12";
  TrackReport report;
  try {
    TrackVideo(TrackModelOf(robot), TruthWalkingPlane(Truth()), RobotDir() / "video.mp4", &report);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("marker '" + robot.markers[2].name + "'"));
    EXPECT_THAT(e.what(), HasSubstr("tagStandard41h12"));
    EXPECT_THAT(e.what(), HasSubstr("tag36h11"));
    EXPECT_THAT(e.what(), HasSubstr("tag25h9"));
    EXPECT_THAT(e.what(), HasSubstr("tag16h5"));
  }
}

TEST(TrackTagsTest, UnknownTagFamilyIsRefusedWhenTheSubjectLoads) {
  // A name libapriltag has never had fails at load, with the file's line.
  std::ifstream in(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "family: tag36h11, id: 3";
  text.replace(text.find(from), from.size(), "family: tag99h1, id: 3");
  try {
    ParseSubject(text, "robot_variant.yaml");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot_variant.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("tag99h1"));
  }
}

TEST(TrackTagsTest, TheSameTagOnTwoMarkersIsRefused) {
  Subject robot = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  robot.markers[5].tag->id = robot.markers[4].tag->id;
  TrackReport report;
  try {
    TrackVideo(TrackModelOf(robot), TruthWalkingPlane(Truth()), RobotDir() / "video.mp4", &report);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(robot.markers[5].name));
    EXPECT_THAT(e.what(), HasSubstr(robot.markers[4].name));
  }
}

}  // namespace
}  // namespace gaitkit
