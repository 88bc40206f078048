#include "gaitkit/detect/blurred_tag_match.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "gaitkit/detect/tag_detection.h"

namespace gaitkit {
namespace {

// The outline (libapriltag's corner order) of a tag with its black square `edge_px` across,
// centred at `centre`, turned by `turn_deg`.
std::array<Eigen::Vector2d, 4> Outline(const Eigen::Vector2d& centre, double edge_px,
                                       double turn_deg) {
  const Eigen::Rotation2Dd r(turn_deg * M_PI / 180);
  const double h = 0.5 * edge_px;
  return {centre + r * Eigen::Vector2d(-h, h), centre + r * Eigen::Vector2d(h, h),
          centre + r * Eigen::Vector2d(h, -h), centre + r * Eigen::Vector2d(-h, -h)};
}

// A 240×160 frame on a grey, noisy background with the tag `id` drawn at `outline`, smeared by
// a box of `smear_px` along `direction` (as a shutter open while it moves): drawn here with
// OpenCV's own warp and a box filter, not with the code under test.
cv::Mat Frame(int id, const std::array<Eigen::Vector2d, 4>& outline, double smear_px,
              const Eigen::Vector2d& direction, int seed) {
  const TagPattern cells = DrawTagPattern(AprilTagCells("tag36h11", id), 16);
  std::vector<cv::Point2f> from(4), to(4);
  for (int k = 0; k < 4; ++k) {
    from[k] = {float(cells.corners_px[k].x()), float(cells.corners_px[k].y())};
    to[k] = {float(outline[k].x()), float(outline[k].y())};
  }
  const cv::Mat h = cv::getPerspectiveTransform(from, to);
  cv::Mat smooth;
  cv::GaussianBlur(cells.image, smooth, cv::Size(), 4);
  cv::Mat tag, cover;
  cv::warpPerspective(smooth, tag, h, cv::Size(240, 160), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::warpPerspective(cv::Mat::ones(cells.image.size(), CV_32F), cover, h, cv::Size(240, 160),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::Mat frame = tag + (1 - cover) * 0.55;  // the background's grey
  // The smear: the mean of 41 copies along the step.
  cv::Mat smeared = cv::Mat::zeros(frame.size(), CV_32F);
  for (int s = 0; s <= 40; ++s) {
    const Eigen::Vector2d d = (s / 40.0 - 0.5) * smear_px * direction;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, d.x(), 0, 1, d.y());
    cv::Mat moved;
    cv::warpAffine(frame, moved, shift, frame.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    smeared += moved / 41.0;
  }
  cv::Mat noise(frame.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, 0.02);
  cv::Mat grey;
  cv::Mat(smeared + noise).convertTo(grey, CV_8U, 255);
  return grey;
}

// A tag smeared by 12 px (a swinging tarsus at 100 fps with a 5 ms shutter) is found at its
// mid-exposure centre from an outline predicted 3 px and 4° off: within 1 px (the turns are
// tried in 6° steps, so 2° are left; the confidence's promise is 2 px; 0.54 px here).
TEST(BlurredTagMatchTest, FindsASmearedTagAtItsMidExposureCentre) {
  const Eigen::Vector2d centre(120.4, 80.7), direction = Eigen::Vector2d(1, 0.3).normalized();
  const cv::Mat grey = Frame(3, Outline(centre, 24, 10), 12, direction, 1);
  const TagPattern own = DrawTagPattern(AprilTagCells("tag36h11", 3));
  const TagPattern other = DrawTagPattern(AprilTagCells("tag36h11", 4));
  const auto m = MatchBlurredTag(grey, own, Outline(centre + Eigen::Vector2d(2.5, -1.7), 24, 6),
                                 15 * direction, 8, {&other}, BlurredTagOptions{});
  ASSERT_TRUE(m.has_value());
  EXPECT_LT((m->centre_px - centre).norm(), 1.0) << m->centre_px.transpose();
  EXPECT_GT(m->score, 0.9);
  EXPECT_GT(m->lead, 0.2);
  EXPECT_GT(m->identity_margin, 0.05);
}

// Another tag of the family where this one was predicted is not this one: its own cells
// explain the pixels better than this id's, so nothing is found.
TEST(BlurredTagMatchTest, AnotherIdIsNotTakenForIt) {
  const Eigen::Vector2d centre(120, 80), direction(1, 0);
  const cv::Mat grey = Frame(4, Outline(centre, 24, 0), 6, direction, 2);
  const TagPattern own = DrawTagPattern(AprilTagCells("tag36h11", 3));
  const TagPattern other = DrawTagPattern(AprilTagCells("tag36h11", 4));
  const auto m = MatchBlurredTag(grey, own, Outline(centre, 24, 0), 8 * direction, 8, {&other},
                                 BlurredTagOptions{});
  EXPECT_FALSE(m.has_value()) << "score " << m->score << ", identity margin "
                              << m->identity_margin;
}

// Nothing where the tag is not: a plain background, or the tag leaving the frame.
TEST(BlurredTagMatchTest, NothingWhereNoTagIs) {
  const TagPattern own = DrawTagPattern(AprilTagCells("tag36h11", 3));
  const cv::Mat blank = Frame(3, Outline({-200, -200}, 24, 0), 0, {1, 0}, 3);
  EXPECT_FALSE(MatchBlurredTag(blank, own, Outline({120, 80}, 24, 0), {10, 0}, 8, {},
                               BlurredTagOptions{}));
  const cv::Mat edge = Frame(3, Outline({8, 80}, 24, 0), 0, {1, 0}, 4);
  EXPECT_FALSE(MatchBlurredTag(edge, own, Outline({8, 80}, 24, 0), {10, 0}, 8, {},
                               BlurredTagOptions{}));
}

}  // namespace
}  // namespace gaitkit
