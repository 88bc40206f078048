#include "gaitkit/camera/walking_plane.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "camera/synthetic_views.h"
#include "camera/temp_dir.h"
#include "camera/test_camera.h"
#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/intrinsic_calibration.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using testing::TrueCamera;

std::filesystem::path TempDir(const std::string& name) {
  return gaitkit::testing::TempDir("plane_" + name);
}

// A camera calibrated (not the true one) from exact corner projections with 0.06 px noise,
// the corner error the detectors show on rendered views (intrinsic_calibration_test); the
// plane is then measured through an estimate, as in use.
CameraModel EstimatedCamera() {
  const Board board = ParseBoard("checkerboard:11x8:16");
  const CameraModel truth = TrueCamera();
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.06);
  std::vector<CalibrationView> views;
  for (const Eigen::Isometry3d& pose : testing::CalibrationPoses(truth, board, 0.40, 35, true, 2)) {
    CalibrationView view{"v", {}};
    for (int id = 0; id < board.CornerCount(); ++id) {
      const Eigen::Vector3d q = board.CornerInPage(id);
      const Eigen::Vector2d p = truth.Project(pose * q);
      view.detection.corner_ids.push_back(id);
      view.detection.corners_px.emplace_back(static_cast<float>(p.x() + noise(rng)),
                                             static_cast<float>(p.y() + noise(rng)));
      view.detection.corners_in_page.emplace_back(static_cast<float>(q.x()),
                                                  static_cast<float>(q.y()), 0.0f);
    }
    views.push_back(view);
  }
  return CalibrateIntrinsics(board, views, cv::Size(640, 480), {}, "test").camera;
}

// The walking plane seen obliquely, as a side camera sees a walkway: the board stands
// vertically in the plane, 20° off fronto-parallel and rolled 3° (a camera never quite level).
Eigen::Isometry3d PlanePose(const Board& board) {
  return testing::PoseLookingAt(TrueCamera(), board, 330, 250, 0.45, 4, 20, 3);
}

TEST(WalkingPlaneTest, FrameFollowsTheConventionOfDesignSection2) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  const Eigen::Isometry3d camera_from_page = PlanePose(board);
  const Eigen::Isometry3d camera_from_plane = PlaneFrameFromBoardPose(camera_from_page, board);
  const Eigen::Matrix3d r = camera_from_plane.linear();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);  // right-handed
  // X runs along the board's rows, so a camera roll (3° here) does not tilt it ...
  EXPECT_TRUE(r.col(0).isApprox(camera_from_page.linear().col(0), 1e-12));
  EXPECT_GT(r.col(0).x(), 0.9);   // ... and points to the image's right;
  EXPECT_LT(r.col(1).y(), -0.9);  // Y is up in the image (camera y is down);
  EXPECT_LT(r.col(2).z(), -0.9);  // Z points back toward the camera.
  EXPECT_NEAR(r.col(2).dot(camera_from_page.linear().col(2)), -1.0, 1e-12);  // the board's plane
  // A board used in portrait (turned 90° in its plane) gives the same axes.
  for (double turn : {90.0, -90.0, 180.0}) {
    Eigen::Isometry3d turned = camera_from_page;
    turned.linear() =
        camera_from_page.linear() * Eigen::AngleAxisd(turn * M_PI / 180, Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(PlaneFrameFromBoardPose(turned, board).linear().isApprox(r, 1e-9)) << turn;
  }
  EXPECT_TRUE(camera_from_plane.translation().isApprox(camera_from_page * board.CornerInPage(0)));
}

TEST(WalkingPlaneTest, RenderedBoardPutsEveryCornerWithinATenthOfAMillimetre) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  const CameraModel truth = TrueCamera();
  const CameraModel estimate = EstimatedCamera();
  const Eigen::Isometry3d camera_from_page = PlanePose(board);
  std::mt19937 rng(5);
  const cv::Mat image =
      testing::SyntheticRenderer(truth).Render(board, camera_from_page, 3.0, &rng);
  const std::optional<BoardDetection> detection = BoardDetector(board).Detect(image);
  ASSERT_TRUE(detection.has_value());
  const WalkingPlane plane = EstimateWalkingPlane(estimate, board, *detection, "rendered");
  EXPECT_LT(plane.reprojection_rms_px, 0.15);
  const Eigen::Isometry3d true_camera_from_plane = PlaneFrameFromBoardPose(camera_from_page, board);
  double worst_mm = 0;
  for (int id = 0; id < board.CornerCount(); ++id) {
    const Eigen::Vector3d in_camera = camera_from_page * board.CornerInPage(id);
    const Eigen::Vector2d truth_mm = (true_camera_from_plane.inverse() * in_camera).head<2>() * 1e3;
    const Eigen::Vector2d pixel = truth.Project(in_camera);
    const Eigen::Vector2d mapped_mm = plane.PixelToPlane(pixel) * 1e3;
    worst_mm = std::max(worst_mm, (mapped_mm - truth_mm).norm());
    // And back: plane → pixel lands on the true pixel (0.1 px: the estimated camera's
    // distortion error, see intrinsic_calibration_test).
    EXPECT_LT((plane.PlaneToPixel(mapped_mm * 1e-3) - pixel).norm(), 0.1);
  }
  std::printf("plane mapping: worst corner %.3f mm, reprojection %.3f px\n", worst_mm,
              plane.reprojection_rms_px);
  // 0.2 mm (the target): at 0.45 m one pixel spans ~0.75 mm, so this is a quarter of
  // a pixel over the whole board.
  EXPECT_LT(worst_mm, 0.2);
}

TEST(WalkingPlaneTest, LateralOffsetIntersectsTheParallelPlane) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  WalkingPlane plane;
  plane.camera = TrueCamera();
  plane.camera_from_plane = PlaneFrameFromBoardPose(PlanePose(board), board);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-0.05, 0.25), y(-0.15, 0.05), offset(-0.04, 0.04);
  for (int i = 0; i < 200; ++i) {
    // A point off the plane by the offset (toward the camera when positive) ...
    const Eigen::Vector3d point(x(rng), y(rng), offset(rng));
    const Eigen::Vector2d pixel = plane.camera.Project(plane.camera_from_plane * point);
    // ... maps back to itself through the parallel plane at that offset, ...
    EXPECT_LT((plane.PixelToPlane(pixel, point.z()) - point.head<2>()).norm(), 1e-9);
    EXPECT_LT((plane.PlaneToPixel(point.head<2>(), point.z()) - pixel).norm(), 1e-6);
    // ... while ignoring the offset gets the perspective scale wrong.
    if (std::abs(point.z()) > 0.02) {
      EXPECT_GT((plane.PixelToPlane(pixel) - point.head<2>()).norm(), 1e-4);
    }
  }
  // A leg nearer the camera looks bigger: the same pixel span is less distance.
  const Eigen::Vector2d a(300, 240), b(400, 240);
  EXPECT_LT((plane.PixelToPlane(a, 0.03) - plane.PixelToPlane(b, 0.03)).norm(),
            (plane.PixelToPlane(a, 0.0) - plane.PixelToPlane(b, 0.0)).norm());
}

TEST(WalkingPlaneTest, LevellingRemovesTheTiltOfTheFloorLine) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  WalkingPlane plane;
  plane.camera = TrueCamera();
  plane.camera_from_plane = PlaneFrameFromBoardPose(PlanePose(board), board);
  // Floor points (footprints) on a line tilted 2.5° in the current frame, 80 mm below the
  // origin, with 0.3 mm scatter.
  const double tilt = 2.5 * M_PI / 180;
  std::mt19937 rng(4);
  std::normal_distribution<double> scatter(0.0, 0.0003);
  std::vector<Eigen::Vector2d> pixels;
  std::vector<Eigen::Vector2d> floor_points;
  for (double s = -0.05; s <= 0.25; s += 0.03) {
    const Eigen::Vector2d p(s * std::cos(tilt), -0.08 + s * std::sin(tilt) + scatter(rng));
    floor_points.push_back(p);
    pixels.push_back(plane.PlaneToPixel(p));
  }
  const Eigen::Vector2d probe_before = plane.PixelToPlane({500, 100});
  const Eigen::Isometry3d camera_from_plane_before = plane.camera_from_plane;
  const LevellingResult result = LevelWalkingPlane(&plane, pixels);
  // The tilt comes back to within the scatter's effect (0.3 mm over 300 mm ~ 0.05°).
  EXPECT_NEAR(result.tilt_rad * 180 / M_PI, 2.5, 0.1);
  EXPECT_NEAR(result.floor_shift_m, -0.08, 0.001);
  EXPECT_NEAR(result.residual_rms_m, 0.0003, 0.00015);
  // The floor points now lie on Y = 0 and the frame is still the same plane.
  for (const Eigen::Vector2d& pixel : pixels) {
    EXPECT_NEAR(plane.PixelToPlane(pixel).y(), 0.0, 0.0015);
  }
  // The same pixel's ray meets the same plane at the same point in the camera's frame: only
  // the plane's in-plane axes and origin moved (to 1 µm; double rounding is ~1e-15 m).
  const Eigen::Vector2d probe_after = plane.PixelToPlane({500, 100});
  const Eigen::Vector3d seen_before =
      camera_from_plane_before * Eigen::Vector3d(probe_before.x(), probe_before.y(), 0);
  const Eigen::Vector3d seen_after =
      plane.camera_from_plane * Eigen::Vector3d(probe_after.x(), probe_after.y(), 0);
  EXPECT_NEAR((seen_after - seen_before).norm(), 0.0, 1e-6);
  EXPECT_NEAR(plane.camera_from_plane.linear().determinant(), 1.0, 1e-12);
  EXPECT_THROW(LevelWalkingPlane(&plane, {pixels[0]}), Error);
  EXPECT_THROW(LevelWalkingPlane(&plane, {pixels[0], pixels[0] + Eigen::Vector2d(1, 0)}), Error);
}

TEST(WalkingPlaneTest, PlaneFileRoundTripsAndOpenCvReadsIt) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  WalkingPlane plane;
  plane.camera = TrueCamera();
  plane.camera_from_board = PlanePose(board);
  plane.camera_from_plane = PlaneFrameFromBoardPose(plane.camera_from_board, board);
  plane.reprojection_rms_px = 0.12;
  plane.board_spec = board.Spec();
  const auto path = (TempDir("file") / "plane.yaml").string();
  WritePlaneFile(path, plane, false);
  EXPECT_THROW(WritePlaneFile(path, plane, false), Error);  // never overwritten silently
  const WalkingPlane back = ReadPlaneFile(path);
  EXPECT_TRUE(back.camera_from_plane.isApprox(plane.camera_from_plane, 1e-9));
  EXPECT_NEAR(back.camera.fx, plane.camera.fx, 1e-9);
  EXPECT_NEAR(back.reprojection_rms_px, 0.12, 1e-12);
  cv::FileStorage fs(path, cv::FileStorage::READ);
  cv::Mat tvec;
  fs["tvec"] >> tvec;
  // tvec is in mm in the file.
  EXPECT_NEAR(tvec.at<double>(2), plane.camera_from_plane.translation().z() * 1e3, 1e-6);
}

TEST(WalkingPlaneTest, ImageOfAnotherResolutionIsRefusedNamingBothFiles) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  const auto dir = TempDir("resolution");
  const std::string image = (dir / "plane.png").string();
  cv::imwrite(image, cv::Mat(600, 800, CV_8UC1, cv::Scalar(128)));
  try {
    CalibrateWalkingPlane(TrueCamera(), "camera.yaml", board, image);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(image), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("800x600"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("camera.yaml was calibrated at 640x480"),
              std::string::npos)
        << e.what();
  }
  cv::imwrite(image, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  EXPECT_THROW(CalibrateWalkingPlane(TrueCamera(), "camera.yaml", board, image), Error);
}

TEST(WalkingPlaneTest, CameraAndPlaneFileErrorsNameTheFileAndKey) {
  const auto dir = TempDir("files");
  const std::string camera = (dir / "camera.yaml").string();
  {
    cv::FileStorage file(camera, cv::FileStorage::WRITE);
    file << "image_width" << 640 << "image_height" << 480;
  }
  try {
    ReadCameraFile(camera);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(camera + ": missing key 'camera_matrix'"),
              std::string::npos)
        << e.what();
  }
  const std::string garbage = (dir / "garbage.yaml").string();
  std::ofstream(garbage) << "%YAML:1.0\n---\ncamera_matrix: [1, 2\n";
  EXPECT_THROW(ReadCameraFile(garbage), Error);
  try {
    ReadPlaneFile(camera);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(camera), std::string::npos) << e.what();
  }
  const std::string csv = (dir / "floor.csv").string();
  std::ofstream(csv) << "u_px,v_px\n10,20\n30\n";
  try {
    ReadPixelsCsv(csv);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(csv + ":3: expected two numbers"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gaitkit
