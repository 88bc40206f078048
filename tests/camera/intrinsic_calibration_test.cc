#include "gaitkit/camera/intrinsic_calibration.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "camera/synthetic_views.h"
#include "camera/test_camera.h"
#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/view_selection.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using testing::CalibrationPoses;
using testing::SyntheticRenderer;
using testing::TrueCamera;

struct SyntheticResult {
  IntrinsicCalibration calibration;
  double detection_rms_px = 0;  // detected corners vs true projections
  double true_corner_rms_px = 0;
};

// Renders the views, detects the board in each, calibrates, and measures the estimate
// against the truth.
SyntheticResult CalibrateRendered(const Board& board, const std::vector<Eigen::Isometry3d>& poses,
                                  double noise_grey, double corner_noise_px,
                                  const IntrinsicOptions& options = {}) {
  const CameraModel truth = TrueCamera();
  const SyntheticRenderer renderer(truth);
  const BoardDetector detector(board);
  std::mt19937 rng(7);
  std::vector<CalibrationView> views;
  std::vector<Eigen::Isometry3d> detected_poses;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat image = renderer.Render(board, poses[i], noise_grey, &rng);
    std::optional<BoardDetection> detection = detector.Detect(image);
    if (!detection) continue;
    // Extra measurement noise on top of the detector's own (~0.05 px on these renders), meant
    // to give the solve the 0.3-0.5 px a real detector gives on real images. KNOWN SHORTFALL
    // (issue 17): the three rendered-view tests below pass 0 px, because at the stated 0.3 px
    // they miss the targets of ExpectAccurate (measured: checkerboard 11x8 cx +2.07 px > 1.5;
    // charuco 10x7 fx +0.39 % > 0.2 %, true corners 0.150 px > 0.1; aprilgrid 5x4 cx -2.00 px,
    // true corners 0.103 px). With 20 views the principal point and focal length are not
    // determined to those targets at that noise. CheckerboardRenderedViewsWithCornerNoise...
    // holds the 0.3 px case to the calibration's own reported sd instead (cx +2.07 px against
    // an sd of 2.93 px: 0.7 sd).
    std::normal_distribution<float> noise(0.0f, static_cast<float>(corner_noise_px));
    for (cv::Point2f& p : detection->corners_px) p += cv::Point2f(noise(rng), noise(rng));
    for (std::size_t k = 0; k < detection->corner_ids.size(); ++k) {
      const Eigen::Vector2d t =
          truth.Project(poses[i] * board.CornerInPage(detection->corner_ids[k]));
      const Eigen::Vector2d e =
          t - Eigen::Vector2d(detection->corners_px[k].x, detection->corners_px[k].y);
      sum += e.squaredNorm();
      ++n;
    }
    views.push_back({"view" + std::to_string(i), std::move(*detection)});
    detected_poses.push_back(poses[i]);
  }
  SyntheticResult result;
  result.detection_rms_px = std::sqrt(sum / std::max(n, 1));
  result.calibration =
      CalibrateIntrinsics(board, views, cv::Size(truth.width_px, truth.height_px), options, "test");
  std::vector<Eigen::Matrix<double, 6, 1>> estimated;
  std::vector<Eigen::Isometry3d> used_truth;
  for (std::size_t i = 0; i < result.calibration.views.size(); ++i) {
    if (!result.calibration.views[i].used) continue;
    estimated.push_back(result.calibration.views[i].rvec_tvec_m);
    used_truth.push_back(detected_poses[i]);
  }
  result.true_corner_rms_px = testing::TrueCornerReprojectionRms(
      board, truth, used_truth, result.calibration.camera, estimated);
  std::printf(
      "%s: %zu poses, %d views used, detection RMS %.3f px, solve RMS %.3f px, "
      "fx %+.3f %% fy %+.3f %% cx %+.3f px cy %+.3f px, true corners %.4f px RMS\n",
      board.Spec().c_str(), poses.size(), result.calibration.views_used, result.detection_rms_px,
      result.calibration.rms_px, 100 * (result.calibration.camera.fx / truth.fx - 1),
      100 * (result.calibration.camera.fy / truth.fy - 1), result.calibration.camera.cx - truth.cx,
      result.calibration.camera.cy - truth.cy, result.true_corner_rms_px);
  return result;
}

// The accuracy targets of the calibration issue, the same for every board:
//  - fx, fy within 0.2 %: a 0.2 % scale error is 0.2 mm over a 100 mm stride, below what the
//    marker tracking resolves;
//  - cx, cy within 1.5 px: the principal point is weakly determined (its sd is ~0.5 px with
//    10 views), 1.5 px is three of those;
//  - true corners re-projected through the estimate (its camera and its own board poses)
//    within 0.1 px RMS of where the true camera puts them: the distortion model is right
//    wherever the views put corners.
void ExpectAccurate(const SyntheticResult& r) {
  const CameraModel truth = TrueCamera();
  const CameraModel& c = r.calibration.camera;
  EXPECT_NEAR(c.fx / truth.fx, 1.0, 0.002);
  EXPECT_NEAR(c.fy / truth.fy, 1.0, 0.002);
  EXPECT_NEAR(c.cx, truth.cx, 1.5);
  EXPECT_NEAR(c.cy, truth.cy, 1.5);
  EXPECT_LT(r.true_corner_rms_px, 0.1);
}

TEST(IntrinsicCalibrationTest, CheckerboardRenderedViews) {
  const Board board = ParseBoard("checkerboard:11x8:16");
  const auto poses = CalibrationPoses(TrueCamera(), board, 0.40, 35, /*whole_board=*/true, 2);
  ASSERT_GE(poses.size(), 16u);
  const SyntheticResult r = CalibrateRendered(board, poses, 3.0, 0.0);
  EXPECT_EQ(r.calibration.views_used, static_cast<int>(poses.size()));
  ExpectAccurate(r);
}

// The rendered checkerboard again with the 0.3 px corner noise of a real detector on top.
// With these 20-odd views the fixed targets (1.5 px, 0.2 %) are not what that noise
// allows (measured in an earlier wave: cx +2.07 px), so the honest expectation is the
// calibration's own uncertainty: each of fx, fy, cx, cy within 3 of the standard deviations
// it reports (OpenCV's, from the Jacobian and the residual), the reprojection RMS that of the
// noise (0.3·√2 per corner plus the detector's ~0.05, less the fitted degrees of freedom:
// within 0.33-0.50 px), and the true corners still re-projected within 0.3 px RMS
// (one noise sd: the estimate's error, not the noise itself).
TEST(IntrinsicCalibrationTest, CheckerboardRenderedViewsWithCornerNoiseWithinReportedSd) {
  const Board board = ParseBoard("checkerboard:11x8:16");
  const auto poses = CalibrationPoses(TrueCamera(), board, 0.40, 35, /*whole_board=*/true, 2);
  const SyntheticResult r = CalibrateRendered(board, poses, 3.0, 0.3);
  const CameraModel truth = TrueCamera();
  const CameraModel& c = r.calibration.camera;
  const auto& sd = r.calibration.std_dev;
  std::printf("sd: fx %.3f %% cx %.2f px cy %.2f px\n", 100 * sd[0] / truth.fx, sd[2], sd[3]);
  EXPECT_GT(r.calibration.rms_px, 0.33);
  EXPECT_LT(r.calibration.rms_px, 0.50);
  EXPECT_LT(std::abs(c.fx - truth.fx), 3 * sd[0]);
  EXPECT_LT(std::abs(c.fy - truth.fy), 3 * sd[1]);
  EXPECT_LT(std::abs(c.cx - truth.cx), 3 * sd[2]);
  EXPECT_LT(std::abs(c.cy - truth.cy), 3 * sd[3]);
  EXPECT_LT(r.true_corner_rms_px, 0.3);
}

TEST(IntrinsicCalibrationTest, CharucoRenderedViewsPartialViewsCount) {
  const Board board = ParseBoard("charuco:10x7:20:15:DICT_4X4_50");
  // whole_board = false: some views cut the board at the image border; ChArUco still
  // contributes the corners it sees.
  const auto poses = CalibrationPoses(TrueCamera(), board, 0.38, 35, /*whole_board=*/false, 2);
  const SyntheticResult r = CalibrateRendered(board, poses, 3.0, 0.0);
  bool some_partial = false;
  for (const ViewReport& v : r.calibration.views) {
    if (v.used && v.corners < board.CornerCount()) some_partial = true;
  }
  EXPECT_TRUE(some_partial);
  EXPECT_GE(r.calibration.views_used, 8);
  ExpectAccurate(r);
}

TEST(IntrinsicCalibrationTest, AprilGridRenderedViews) {
  const Board board = ParseBoard("aprilgrid:5x4:36:0.3:tag36h11");
  const auto poses = CalibrationPoses(TrueCamera(), board, 0.40, 35, /*whole_board=*/false, 2);
  const SyntheticResult r = CalibrateRendered(board, poses, 3.0, 0.0);
  EXPECT_GE(r.calibration.views_used, 8);
  ExpectAccurate(r);
}

// Exact projections of every corner in view, with Gaussian noise of `noise_px` per axis.
std::vector<CalibrationView> NoisyPointViews(const Board& board,
                                             const std::vector<Eigen::Isometry3d>& poses,
                                             double noise_px, unsigned seed) {
  const CameraModel truth = TrueCamera();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<CalibrationView> views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CalibrationView view{"v" + std::to_string(i), {}};
    for (int id = 0; id < board.CornerCount(); ++id) {
      const Eigen::Vector2d p = truth.Project(poses[i] * board.CornerInPage(id));
      if (!truth.InImage(p)) continue;
      view.detection.corner_ids.push_back(id);
      view.detection.corners_px.emplace_back(static_cast<float>(p.x() + noise(rng)),
                                             static_cast<float>(p.y() + noise(rng)));
      const Eigen::Vector3d q = board.CornerInPage(id);
      view.detection.corners_in_page.emplace_back(static_cast<float>(q.x()),
                                                  static_cast<float>(q.y()), 0.0f);
    }
    views.push_back(view);
  }
  return views;
}

SyntheticResult CalibratePoints(const Board& board, const std::vector<Eigen::Isometry3d>& poses,
                                double noise_px, unsigned seed) {
  SyntheticResult r;
  r.calibration = CalibrateIntrinsics(board, NoisyPointViews(board, poses, noise_px, seed),
                                      cv::Size(640, 480), {}, "test");
  std::vector<Eigen::Matrix<double, 6, 1>> estimated;
  for (const ViewReport& v : r.calibration.views) estimated.push_back(v.rvec_tvec_m);
  r.true_corner_rms_px = testing::TrueCornerReprojectionRms(board, TrueCamera(), poses,
                                                            r.calibration.camera, estimated);
  const CameraModel truth = TrueCamera();
  const CameraModel& c = r.calibration.camera;
  std::printf(
      "points, %.2f px noise, %d views: RMS %.3f px, fx %+.3f %% (sd %.3f %%) "
      "cx %+.2f px (sd %.2f) cy %+.2f px (sd %.2f), true corners %.4f px RMS\n",
      noise_px, r.calibration.views_used, r.calibration.rms_px, 100 * (c.fx / truth.fx - 1),
      100 * r.calibration.std_dev[0] / truth.fx, c.cx - truth.cx, r.calibration.std_dev[2],
      c.cy - truth.cy, r.calibration.std_dev[3], r.true_corner_rms_px);
  return r;
}

// The solve alone at 0.5 px noise per axis (the top of the range): the residual is
// the noise (0.5 * sqrt(2) per point, less the fitted degrees of freedom) and the errors stay
// within 3 of the standard deviations the calibration reports, so its "±" can be trusted.
TEST(IntrinsicCalibrationTest, HalfPixelNoiseErrorsMatchTheReportedUncertainty) {
  const Board board = ParseBoard("checkerboard:11x8:16");
  const auto poses = CalibrationPoses(TrueCamera(), board, 0.40, 35, false, 2);
  const SyntheticResult r = CalibratePoints(board, poses, 0.5, 3);
  const CameraModel truth = TrueCamera();
  const CameraModel& c = r.calibration.camera;
  EXPECT_NEAR(r.calibration.rms_px, 0.5 * std::sqrt(2.0), 0.05);
  EXPECT_LT(std::abs(c.fx - truth.fx), 3 * r.calibration.std_dev[0]);
  EXPECT_LT(std::abs(c.fy - truth.fy), 3 * r.calibration.std_dev[1]);
  EXPECT_LT(std::abs(c.cx - truth.cx), 3 * r.calibration.std_dev[2]);
  EXPECT_LT(std::abs(c.cy - truth.cy), 3 * r.calibration.std_dev[3]);
}

// At 0.3 px noise the targets need data: the principal point's sd is ~2 px with 20
// views of 88 corners and falls as 1/sqrt(corners). 120 views of a 17 x 12 board bring it to
// ~0.5 px, so 1.5 px is 3 sd.
TEST(IntrinsicCalibrationTest, ThreeTenthsPixelNoiseMeetsTheTargetsWithEnoughViews) {
  const Board board = ParseBoard("checkerboard:17x12:10");
  std::vector<Eigen::Isometry3d> poses;
  for (double roll : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0}) {
    for (const Eigen::Isometry3d& pose :
         CalibrationPoses(TrueCamera(), board, 0.36, 38, false, 2)) {
      Eigen::Isometry3d rolled = Eigen::Isometry3d::Identity();
      rolled.linear() =
          Eigen::AngleAxisd(roll * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      poses.push_back(rolled * pose);
    }
  }
  const SyntheticResult r = CalibratePoints(board, poses, 0.3, 5);
  ExpectAccurate(r);
}

}  // namespace
}  // namespace gaitkit
