#include "gaitkit/camera/plane_scale_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "camera/synthetic_views.h"
#include "camera/test_camera.h"
#include "gaitkit/camera/board.h"
#include "gaitkit/camera/walking_plane.h"

namespace gaitkit {
namespace {

// The length in the plane of the 100 px horizontal segment through the image centre: the
// quantity whose relative SD PlaneScaleRelativeSd predicts.
double CentreSegmentM(const WalkingPlane& plane) {
  const Eigen::Vector2d c(plane.camera.width_px / 2.0, plane.camera.height_px / 2.0);
  return (plane.PixelToPlane(c + Eigen::Vector2d(50, 0)) - plane.PixelToPlane(c - Eigen::Vector2d(50, 0)))
      .norm();
}

// The predicted SD against the spread over repeated noisy views of one board pose: the
// corners get Gaussian noise of a known SD, the plane is solved each time, and the SD of
// the measured length over 400 draws is compared with the mean predicted SD. 400 draws give
// the empirical SD to about ±3.5 % (1/√(2·400)); the first-order propagation and the
// residual-based σ add a few %: ±15 % holds both with room, and a prediction off by the
// factor of √2 a wrong degrees-of-freedom count or a missing term gives would fail.
void CheckAgainstMonteCarlo(const Board& board, const Eigen::Isometry3d& pose, double noise_px) {
  const CameraModel camera = testing::TrueCamera();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<double> lengths, predicted;
  for (int draw = 0; draw < 400; ++draw) {
    BoardDetection detection;
    for (int id = 0; id < board.CornerCount(); ++id) {
      const Eigen::Vector3d q = board.CornerInPage(id);
      const Eigen::Vector2d p = camera.Project(pose * q);
      detection.corner_ids.push_back(id);
      detection.corners_px.emplace_back(static_cast<float>(p.x() + noise(rng)),
                                        static_cast<float>(p.y() + noise(rng)));
      detection.corners_in_page.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                             0.0f);
    }
    const WalkingPlane plane = EstimateWalkingPlane(camera, board, detection, "synthetic");
    ASSERT_TRUE(std::isfinite(plane.scale_relative_sd));
    lengths.push_back(CentreSegmentM(plane));
    predicted.push_back(plane.scale_relative_sd);
  }
  double mean = 0, mean_predicted = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) mean += lengths[i], mean_predicted += predicted[i];
  mean /= lengths.size(), mean_predicted /= predicted.size();
  double ss = 0;
  for (double l : lengths) ss += (l - mean) * (l - mean);
  const double empirical = std::sqrt(ss / (lengths.size() - 1)) / mean;
  std::printf("noise %.2f px: scale SD predicted %.4f %%, over 400 views %.4f %%\n", noise_px,
              100 * mean_predicted, 100 * empirical);
  EXPECT_NEAR(mean_predicted / empirical, 1.0, 0.15);
}

TEST(PlaneScaleUncertainty, MatchesTheSpreadOfRepeatedViews) {
  const Board board = ParseBoard("checkerboard:9x6:25");
  // Oblique (20°) and rolled, as a side camera sees a walkway; and nearly square-on.
  CheckAgainstMonteCarlo(board, testing::PoseLookingAt(testing::TrueCamera(), board, 330, 250,
                                                       0.45, 4, 20, 3),
                         0.3);
  CheckAgainstMonteCarlo(board, testing::PoseLookingAt(testing::TrueCamera(), board, 300, 240,
                                                       0.60, 1, 2, 0),
                         0.1);
}

TEST(PlaneScaleUncertainty, NotMeasuredFromTooFewCorners) {
  const CameraModel camera = testing::TrueCamera();
  BoardDetection detection;
  detection.corners_px = {{100, 100}, {200, 100}, {100, 200}};
  detection.corners_in_page = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}};
  cv::Mat rvec = cv::Mat::zeros(3, 1, CV_64F), tvec = (cv::Mat_<double>(3, 1) << 0, 0, 1);
  EXPECT_TRUE(std::isnan(PlaneScaleRelativeSd(camera, detection, rvec, tvec)));
}

}  // namespace
}  // namespace gaitkit
