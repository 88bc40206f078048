// The AprilTag tracker's parts: window detection against the real photographs' reference
// detections, the tag centre and the plane orientation against hand-worked values, and the
// tracker on drawn sequences with known answers (identity, hidden tags, a jump that breaks
// the prediction, a pair that breaks its rigid link).

#include "gaitkit/track/tag_marker_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "gaitkit/detect/tag_detection.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/track/tag_plane_pose.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The robot subject with its detection settings replaced by `apriltag` (a YAML map).
Subject RobotWithDetection(const std::string& apriltag) {
  std::string text = ReadText(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "robot.yaml");
  const std::regex line(R"(  apriltag: \{[^\n]*\})");
  EXPECT_TRUE(std::regex_search(text, line));
  text = std::regex_replace(text, line, "  apriltag: " + apriltag);
  return ParseSubject(text, "robot.yaml (test variant)");
}

std::vector<std::array<Eigen::Vector2d, 4>> ReadReferenceTags(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::array<Eigen::Vector2d, 4>> tags;
  std::string text;
  const std::regex pair(R"(\(([-0-9.]+) ([-0-9.]+)\))");
  while (std::getline(in, text)) {
    std::array<Eigen::Vector2d, 4> corners;
    int k = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pair);
         it != std::sregex_iterator() && k < 4; ++it, ++k) {
      // The references use libapriltag's pixel convention; ours is OpenCV's (0.5 px less).
      corners[k] = {std::stod((*it)[1]) - 0.5, std::stod((*it)[2]) - 0.5};
    }
    if (k == 4) tags.push_back(corners);
  }
  return tags;
}

double WorstCornerError(const AprilTagDetection& d, const std::array<Eigen::Vector2d, 4>& ref) {
  double worst = 0;
  for (int k = 0; k < 4; ++k) worst = std::max(worst, (d.corners_px[k] - ref[k]).norm());
  return worst;
}

// The real photographs (../shared/data/apriltag_photos) through the tracker's detection path
// with settings read from a subject file: the whole frame (the tracker's first frame and its
// fall-back) and a window around each tag (every later frame). The camera layer's test checks
// the detector itself on the same photos; this checks that the subject's settings reach it
// and that cropping to a window changes nothing. The photos are decoded to grey as the
// references were (decoding to colour and converting moves grey levels by one here and
// there, and corners by up to ~0.3 px on the smallest tags).
TEST(TagDetectionTest, RealPhotosThroughSubjectSettingsWholeFrameAndWindows) {
  // The settings the references were made with (the data's README): no decimation, no edge
  // refinement, libapriltag's default of 2 corrected bits.
  const Subject subject = RobotWithDetection(
      "{quad_decimate: 1, quad_sigma: 0, refine_edges: false, threads: 1, max_hamming: 2}");
  EXPECT_EQ(subject.apriltag.quad_decimate, 1.0);
  EXPECT_FALSE(subject.apriltag.refine_edges);
  const AprilTagDetector detector("tag36h11", subject.apriltag);
  const fs::path dir = fs::path(GAITKIT_SHARED_DATA_DIR) / "apriltag_photos";
  ASSERT_TRUE(fs::exists(dir));
  int references = 0, found_whole = 0, found_window = 0;
  double worst_whole = 0, worst_window = 0, worst_whole_vs_window = 0;
  cv::Mat grey;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".jpg") continue;
    const cv::Mat image = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty());
    const auto reference = ReadReferenceTags(fs::path(entry.path()).replace_extension(".txt"));
    const std::vector<AprilTagDetection> whole = DetectTagsInWindow(detector, image, {}, &grey);
    EXPECT_EQ(whole.size(), reference.size()) << entry.path();
    for (const auto& ref : reference) {
      ++references;
      // All the photos' tags are id 0, so each reference is paired with the nearest one.
      const AprilTagDetection* best = nullptr;
      for (const AprilTagDetection& d : whole) {
        if (!best || WorstCornerError(d, ref) < WorstCornerError(*best, ref)) best = &d;
      }
      ASSERT_NE(best, nullptr);
      EXPECT_EQ(best->id, 0);
      const double e_whole = WorstCornerError(*best, ref);
      found_whole += e_whole < 0.2;
      worst_whole = std::max(worst_whole, e_whole);
      // A window as the tracker makes it: the tag plus a margin, not aligned to anything.
      Eigen::Vector2d lo = ref[0], hi = ref[0];
      for (const auto& c : ref) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      const double margin = 0.4 * (hi - lo).maxCoeff() + 11;
      const cv::Rect window(static_cast<int>(lo.x() - margin), static_cast<int>(lo.y() - margin),
                            static_cast<int>(hi.x() - lo.x() + 2 * margin),
                            static_cast<int>(hi.y() - lo.y() + 2 * margin));
      const std::vector<AprilTagDetection> in_window =
          DetectTagsInWindow(detector, image, window, &grey);
      const AprilTagDetection* w = nullptr;
      for (const AprilTagDetection& d : in_window) {
        if (!w || WorstCornerError(d, ref) < WorstCornerError(*w, ref)) w = &d;
      }
      ASSERT_NE(w, nullptr) << entry.path() << " window " << window;
      const double e_window = WorstCornerError(*w, ref);
      found_window += e_window < 0.2;
      worst_window = std::max(worst_window, e_window);
      worst_whole_vs_window =
          std::max(worst_whole_vs_window, WorstCornerError(*w, best->corners_px));
    }
  }
  std::printf(
      "apriltag photos via the subject's settings: %d references; whole frame %d within 0.2 px "
      "(worst %.3f px), windows %d (worst %.3f px); window vs whole frame worst %.4f px\n",
      references, found_whole, worst_whole, found_window, worst_window, worst_whole_vs_window);
  EXPECT_GE(references, 10);
  // 0.2 px: the references come from a newer libapriltag with its own JPEG decoder (the
  // data's README); Debian's lands within ~0.15 px.
  EXPECT_EQ(found_whole, references);
  EXPECT_EQ(found_window, references);
  // The window's corner is snapped to the threshold tiles, so the window sees the tag as the
  // whole frame does; what is left is the tiles' neighbourhood cut at the window's edge.
  EXPECT_LT(worst_whole_vs_window, 0.02);
}

TEST(TagDetectionTest, CentreIsWhereTheDiagonalsCross) {
  // Hand-worked: diagonals (0,0)-(8,6) and (10,0)-(2,6) cross at s = t = 10/16: (5, 3.75),
  // not at the corners' mean (5, 3).
  AprilTagDetection tag;
  tag.corners_px = {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(8, 6),
                    Eigen::Vector2d(2, 6)};
  EXPECT_NEAR(TagCentrePx(tag).x(), 5.0, 1e-12);
  EXPECT_NEAR(TagCentrePx(tag).y(), 3.75, 1e-12);
  EXPECT_NEAR(TagEdgePx(tag), (10 + std::hypot(2, 6) + 6 + std::hypot(2, 6)) / 4, 1e-12);
}

TEST(TagDetectionTest, WindowsSnapToTheThresholdTiles) {
  const cv::Size frame(100, 80);
  EXPECT_EQ(AlignedTagWindow({13, 21, 30, 30}, frame), cv::Rect(8, 16, 35, 35));
  EXPECT_EQ(AlignedTagWindow({-5, -3, 30, 30}, frame), cv::Rect(0, 0, 25, 27));
  EXPECT_EQ(AlignedTagWindow({90, 70, 30, 30}, frame), cv::Rect(88, 64, 12, 16));
  EXPECT_EQ(AlignedTagWindow({}, frame), cv::Rect(0, 0, 100, 80));
}

// A camera 1 m in front of the plane, looking straight at it (plane X → image right, plane
// Y → image up), no distortion.
WalkingPlane FrontalPlane() {
  WalkingPlane plane;
  plane.camera.width_px = 640;
  plane.camera.height_px = 480;
  plane.camera.fx = plane.camera.fy = 800;
  plane.camera.cx = 320;
  plane.camera.cy = 240;
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  plane.camera_from_plane.linear() = r;
  plane.camera_from_plane.translation() = Eigen::Vector3d(0, 0, 1.0);
  return plane;
}

// The corners of a tag in libapriltag's order (bottom-left, bottom-right, top-right,
// top-left) with its x axis at `angle` from plane X, centre `c`, black edge `edge_m`.
std::array<Eigen::Vector2d, 4> CornersInPlane(const Eigen::Vector2d& c, double angle,
                                              double edge_m) {
  const Eigen::Vector2d x(std::cos(angle), std::sin(angle)), y(-x.y(), x.x());
  const double h = edge_m / 2;
  return {c + h * (-x - y), c + h * (x - y), c + h * (x + y), c + h * (-x + y)};
}

TEST(TagPlanePoseTest, OrientationIsTheTagsXAxisInThePlaneCounterClockwise) {
  // A tilted view, so the axis must be taken in the plane, not the image.
  WalkingPlane plane = FrontalPlane();
  plane.camera_from_plane.linear() =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      plane.camera_from_plane.linear();
  plane.camera.distortion = {-0.1, 0.02, 0, 0, 0};
  for (double angle_deg : {0.0, 30.0, 90.0, 179.0, -120.0, -45.0}) {
    for (double offset_m : {0.0, 0.045, -0.045}) {
      const Eigen::Vector2d c(0.05, -0.02);
      const auto corners_m = CornersInPlane(c, angle_deg * kPi / 180, 0.04);
      std::array<Eigen::Vector2d, 4> corners_px;
      for (int k = 0; k < 4; ++k) corners_px[k] = plane.PlaneToPixel(corners_m[k], offset_m);
      AprilTagDetection d;
      d.corners_px = corners_px;
      const TagPlanePose pose = TagPoseInPlane(plane, corners_px, TagCentrePx(d), offset_m);
      // Exact up to the undistortion's iterations (~1e-9 rad) and the centre's small shift
      // under distortion (straight lines bend by ~1e-4 over a 40 mm tag: < 10 µm).
      EXPECT_NEAR(std::remainder(pose.angle_rad * 180 / kPi - angle_deg, 360.0), 0.0, 1e-6)
          << angle_deg << " deg at " << offset_m;
      EXPECT_NEAR((pose.centre_m - c).norm(), 0.0, 1e-5);
    }
  }
}

// A frame of `size` with tags drawn on a mid-grey floor: each at `centre` (px), its x axis
// turned `angle` counter-clockwise as seen on screen, black square `edge_px` wide. Drawn 4×
// larger and shrunk by area averaging, so edges are anti-aliased like a camera's.
struct DrawnTag {
  int id = 0;
  Eigen::Vector2d centre;
  double angle = 0;
  double edge_px = 30;
};
cv::Mat DrawTags(cv::Size size, const std::vector<DrawnTag>& tags) {
  constexpr int kUp = 4;
  cv::Mat big(size.height * kUp, size.width * kUp, CV_8UC1, cv::Scalar(128));
  for (const DrawnTag& t : tags) {
    const AprilTagBits bits = AprilTagCells("tag36h11", t.id);
    const double cell = t.edge_px * kUp / bits.width_at_border;
    // Cell (row, col) centred on the tag: x along the tag's x axis, y down the tag's rows.
    const Eigen::Vector2d x(std::cos(t.angle), -std::sin(t.angle)),
        y(std::sin(t.angle), std::cos(t.angle));
    const Eigen::Vector2d c = kUp * (t.centre + Eigen::Vector2d(0.5, 0.5));  // pixel edges
    const double half = 0.5 * bits.total_width;
    for (int row = 0; row < bits.total_width; ++row) {
      for (int col = 0; col < bits.total_width; ++col) {
        std::vector<cv::Point> quad;
        for (const auto& [u, v] :
             {std::pair{col, row}, {col + 1, row}, {col + 1, row + 1}, {col, row + 1}}) {
          const Eigen::Vector2d p = c + cell * ((u - half) * x + (v - half) * y);
          quad.emplace_back(static_cast<int>(std::lround(p.x() * 16)),
                            static_cast<int>(std::lround(p.y() * 16)));
        }
        cv::fillConvexPoly(big, quad,
                           cv::Scalar(bits.black[row * bits.total_width + col] ? 20 : 235),
                           cv::LINE_8, 4);
      }
    }
  }
  cv::Mat small, bgr;
  cv::resize(big, small, size, 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

TEST(TagDetectionTest, CornerOrderAndCentreOnADrawnTag) {
  // libapriltag's corners run bottom-left, bottom-right, top-right, top-left of the upright
  // tag, so corner 1 - corner 0 is the tag's x axis: checked on a tag turned 30° on screen.
  const double angle = 30 * kPi / 180;
  const cv::Mat frame = DrawTags({200, 160}, {{3, {97.3, 81.6}, angle, 40}});
  AprilTagOptions options;
  const AprilTagDetector detector("tag36h11", options);
  cv::Mat grey;
  const std::vector<AprilTagDetection> found = DetectTagsInWindow(detector, frame, {}, &grey);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 3);
  const Eigen::Vector2d axis = (found[0].corners_px[1] - found[0].corners_px[0]).normalized();
  EXPECT_NEAR(axis.x(), std::cos(angle), 0.01);   // ~0.5°: corner noise over a 40 px edge
  EXPECT_NEAR(axis.y(), -std::sin(angle), 0.01);  // screen y is down
  // The drawn centre, within the detector's sub-pixel precision on a clean edge.
  EXPECT_NEAR((TagCentrePx(found[0]) - Eigen::Vector2d(97.3, 81.6)).norm(), 0.0, 0.1);
  EXPECT_NEAR(TagEdgePx(found[0]), 40.0, 0.3);
}

// Two tags of one leg on a straight segment: femur tag (id 1) 50 mm along the hip frame,
// tibia tag (id 2) 30 mm along the knee frame, the knee 100 mm from the hip. Their centres
// are then 50 ± 30 mm apart, at 1000 px/m 20-80 px.
struct LegScene {
  DhChain chain;
  std::vector<MarkerSpec> markers;
  TagTrackerOptions options;
};
LegScene TwoTagLeg() {
  LegScene s;
  DhRow hip, knee, foot;
  hip.name = "hip", hip.type = JointType::kRevolute;
  knee.name = "knee", knee.type = JointType::kRevolute, knee.a_prev_m = 0.1;
  foot.name = "foot", foot.a_prev_m = 0.1;
  s.chain = DhChain({hip, knee, foot});
  for (int id : {1, 2}) {
    MarkerSpec m;
    m.name = id == 1 ? "femur" : "tibia";
    m.leg = "left";
    m.joint = id == 1 ? "hip" : "knee";
    m.frame = id;
    m.offset_m = Eigen::Vector2d(id == 1 ? 0.05 : 0.03, 0);
    m.size_m = 0.03;
    m.tag = TagRule{"tag36h11", id};
    s.markers.push_back(m);
  }
  s.options.px_per_m = 1000;
  s.options.fps = 60;
  return s;
}

TEST(TagMarkerTrackerTest, FollowsTagsHidesWhatIsHiddenAndRefindsIt) {
  LegScene s = TwoTagLeg();
  TagMarkerTracker tracker(s.markers, s.chain, s.options);
  // Big enough that the window near the femur (the tibia's link reach, ~400 px square) is
  // under half the frame: it, not the whole frame, is searched for the lost tibia.
  const cv::Size size(960, 640);
  int frames_windowed = 0;
  for (int f = 0; f < 40; ++f) {
    // Femur tag moving steadily right; tibia tag 60 px below it, hidden in frames 10-24.
    const Eigen::Vector2d femur(100 + 4.0 * f, 100 + 0.5 * f),
        tibia = femur + Eigen::Vector2d(0, 60);
    std::vector<DrawnTag> drawn = {{1, femur, 0.2, 30}};
    const bool tibia_shown = f < 10 || f >= 25;
    if (tibia_shown) drawn.push_back({2, tibia, -0.4, 30});
    const int full_before = tracker.Stats().full_frame_searches;
    const std::vector<TrackedTag> out = tracker.Track(DrawTags(size, drawn));
    frames_windowed += tracker.Stats().full_frame_searches == full_before;
    ASSERT_EQ(out.size(), 2u);
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    // Anti-aliased drawing, clean: the centre within 0.1 px.
    EXPECT_LT((out[0].pixel - femur).norm(), 0.1) << "frame " << f;
    EXPECT_GT(out[0].confidence, 0.9);
    if (!tibia_shown) {
      EXPECT_FALSE(out[1].visible) << "frame " << f;  // hidden: no invented position
    } else {
      // Back after 15 frames (lost longer than coast_frames): found in the first frame it is
      // in view again, by the search near the femur tag it is linked to, made every frame
      // (one frame in six used to leave it unfound for up to 5 frames in plain view).
      ASSERT_TRUE(out[1].visible) << "frame " << f;
      EXPECT_LT((out[1].pixel - tibia).norm(), 0.1);
    }
  }
  // Windows only (around each tag, and near the femur for the lost tibia), except the first
  // frame: with the femur followed, the tibia never wants the whole frame.
  EXPECT_EQ(frames_windowed, 39);
  EXPECT_EQ(tracker.Stats().full_frame_searches, 1);
}

TEST(TagMarkerTrackerTest, RefusesAJumpThatBreaksThePrediction) {
  LegScene s = TwoTagLeg();
  s.markers.pop_back();  // the femur tag alone: no link to help
  TagMarkerTracker tracker(s.markers, s.chain, s.options);
  const cv::Size size(480, 320);
  // Steady motion, then the tag reappears 150 px away: more than the fastest marker moves in
  // a frame (4 m/s at 1000 px/m and 60 fps: 67 px) and far outside the prediction's gate.
  for (int f = 0; f < 5; ++f) {
    const Eigen::Vector2d p(100 + 3.0 * f, 150);
    ASSERT_TRUE(tracker.Track(DrawTags(size, {{1, p, 0, 30}}))[0].visible);
  }
  // Refused while the gate, grown by the fastest acceleration (60 m/s², 16.7 px/frame²) over
  // the frames it has been lost, is shorter than the jump: 7.5, 41 and 83 px in the first
  // three frames (the fourth's, 141 px, just reaches it from the prediction, 141 px away).
  const Eigen::Vector2d jumped(265, 150);
  for (int f = 5; f < 8; ++f) {
    EXPECT_FALSE(tracker.Track(DrawTags(size, {{1, jumped, 0, 30}}))[0].visible) << f;
  }
  // Then the gate covers it (216 px after 4 frames lost) and the whole-frame search (the
  // window around the prediction would cover over half the frame) finds it where it is.
  bool refound = false;
  for (int f = 0; f < s.options.coast_frames + s.options.full_frame_interval && !refound; ++f) {
    const TrackedTag t = tracker.Track(DrawTags(size, {{1, jumped, 0, 30}}))[0];
    refound = t.visible && (t.pixel - jumped).norm() < 0.1;
  }
  EXPECT_TRUE(refound);
}

TEST(TagMarkerTrackerTest, RefusesAPairThatBreaksItsRigidLink) {
  LegScene s = TwoTagLeg();
  TagMarkerTracker tracker(s.markers, s.chain, s.options);
  const cv::Size size(480, 320);
  // First frame: the tags 200 px apart, while the link allows at most 80 px (+25 %, +4 px):
  // one of them must be wrong, and the weaker decode (here the same strength: the later
  // one, by the tie rule on margins) is dropped, so never both are reported.
  const std::vector<TrackedTag> apart =
      tracker.Track(DrawTags(size, {{1, {100, 100}, 0, 30}, {2, {300, 100}, 0, 30}}));
  EXPECT_FALSE(apart[0].visible && apart[1].visible);
  EXPECT_GE(tracker.Stats().rejected_link, 1);
  // A consistent pair, 60 px apart, is kept.
  TagMarkerTracker fresh(s.markers, s.chain, s.options);
  const std::vector<TrackedTag> near =
      fresh.Track(DrawTags(size, {{1, {100, 100}, 0, 30}, {2, {160, 100}, 0, 30}}));
  EXPECT_TRUE(near[0].visible && near[1].visible);
  EXPECT_EQ(fresh.Stats().rejected_link, 0);
}

TEST(TagMarkerTrackerTest, ConfidenceFollowsTheDecisionMargin) {
  LegScene s = TwoTagLeg();
  s.markers.pop_back();
  TagMarkerTracker tracker(s.markers, s.chain, s.options);
  // A faint tag (grey levels 110-146 instead of 20-235) decodes with a small margin.
  cv::Mat frame = DrawTags({240, 200}, {{1, {120, 100}, 0, 40}});
  frame.convertTo(frame, -1, 36.0 / 215, 128 - 36.0 / 215 * 127.5);
  const TrackedTag t = tracker.Track(frame)[0];
  ASSERT_TRUE(t.visible);
  EXPECT_EQ(t.hamming, 0);
  EXPECT_NEAR(t.confidence, std::min(1.0, t.decision_margin / s.options.full_margin), 1e-12);
  EXPECT_LT(t.confidence, 0.9);
}

TEST(TagMarkerTrackerTest, UnsupportedFamilyNamesTheMarkerAndTheFamiliesKnown) {
  LegScene s = TwoTagLeg();
  s.markers[1].tag->family = "tagCircle21h7";
  try {
    TagMarkerTracker tracker(s.markers, s.chain, s.options);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("marker 'tibia'"), std::string::npos) << what;
    EXPECT_NE(what.find("tagCircle21h7"), std::string::npos) << what;
    EXPECT_NE(what.find("tag36h11, tag25h9 or tag16h5"), std::string::npos) << what;
  }
}

// quad_decimate auto: half resolution only when every tag is at least 28 px across (the
// bundled robot_walk's smallest are 30 px; tags of 17-27 px were mostly lost at half
// resolution, run_cli_test.cc RobotOfAnotherBuildKeepsItsSmallTags).
TEST(TagMarkerTrackerTest, AutoDecimationFollowsTheSmallestTag) {
  EXPECT_EQ(AutoQuadDecimate(17), 1.0);
  EXPECT_EQ(AutoQuadDecimate(27.9), 1.0);
  EXPECT_EQ(AutoQuadDecimate(28), 2.0);
  EXPECT_EQ(AutoQuadDecimate(43), 2.0);
}

}  // namespace
}  // namespace gaitkit
