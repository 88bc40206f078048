// The smear detector (smear_matting.h) on frames rendered as an exposure is: the mean of the
// frame over 64 positions of the dot along its path, on a grained brown floor, so each pixel
// is exactly α·dot + (1 − α)·floor. Dots 6 px across (28.3 px²), blue at OpenCV HSV
// (120, 220, 220).

#include "gaitkit/detect/smear_matting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "exposure_alpha.h"
#include "gaitkit/detect/color_blob_detector.h"

namespace gaitkit {
namespace {

const cv::Vec3d kBlue(220, 30.2, 30.2);   // BGR of HSV (120, 220, 220)
const cv::Vec3d kGreen(30.2, 220, 30.2);  // HSV (60, 220, 220)
constexpr double kDotAreaPx = std::numbers::pi * 3 * 3;

// A brown floor (BGR 60, 90, 140: hue 11) with grain: stripes of ±10 every 7 rows and a fixed
// noise of SD 4.
cv::Mat3d Floor() {
  cv::Mat3d floor(160, 240, cv::Vec3d(60, 90, 140));
  cv::Mat1d noise(floor.size());
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, 4);
  for (int y = 0; y < floor.rows; ++y)
    for (int x = 0; x < floor.cols; ++x)
      floor(y, x) += cv::Vec3d::all((y / 7 % 2 ? 10 : -10) + noise(y, x));
  return floor;
}

// Adds to `frame` a dot of `colour` (6 px across) swept from `from` to `to` over the exposure.
void AddSmear(cv::Mat3d* frame, const cv::Vec3d& colour, const cv::Point2d& from,
              const cv::Point2d& to) {
  const cv::Mat1d alpha = testing::ExposureAlpha(frame->size(), from, to, 3);
  for (int y = 0; y < frame->rows; ++y)
    for (int x = 0; x < frame->cols; ++x)
      (*frame)(y, x) = (1 - alpha(y, x)) * (*frame)(y, x) + alpha(y, x) * colour;
}

cv::Mat Bgr(const cv::Mat3d& frame) {
  cv::Mat bgr;
  frame.convertTo(bgr, CV_8UC3);
  return bgr;
}

SmearOptions Options() {
  SmearOptions o;
  o.dot_diameter_px = 6;
  return o;
}

// A dot swept 20 px at 20° is one streak: its α-weighted centre the path's middle
// (mid-exposure) to 0.3 px, its axis along the path to 2°, its α mass 0.9 of the dot's area
// (to 0.1: the rim pixels under min_alpha are left out) and its length (from its SDs, as for a
// uniform smear) 16 px of the 20 (to 2: its faded ends are cut the same way). Its colour gate
// finds nothing (hue 120 ± 6, saturation and value >= 120): the mixed pixels lie below both
// floors.
TEST(SmearMattingTest, WholeSmearHasItsDotsAreaAndMidExposureCentre) {
  cv::Mat3d frame = Floor();
  const double angle = 20 * std::numbers::pi / 180;
  const cv::Point2d mid(120.3, 80.6), half(10 * std::cos(angle), 10 * std::sin(angle));
  AddSmear(&frame, kBlue, mid - half, mid + half);
  const cv::Mat bgr = Bgr(frame);
  const std::vector<Smear> smears = DetectSmears(bgr, kBlue, cv::Rect(60, 30, 120, 100), Options());
  ASSERT_FALSE(smears.empty());
  const Smear& s = smears.front();
  EXPECT_NEAR(s.alpha_mass_px / kDotAreaPx, 0.9, 0.1);
  EXPECT_NEAR(s.centre_px.x(), mid.x, 0.3);
  EXPECT_NEAR(s.centre_px.y(), mid.y, 0.3);
  EXPECT_GT(std::abs(s.axis.dot(Eigen::Vector2d(std::cos(angle), std::sin(angle)))),
            std::cos(2 * std::numbers::pi / 180));
  const double length =
      std::sqrt(12 * (s.major_sd_px * s.major_sd_px - s.minor_sd_px * s.minor_sd_px));
  EXPECT_NEAR(length, 16, 2);
  EXPECT_LT(s.off_axis, 0.2);  // FindSmear's limit; the floor's grain in the median box
  // Nothing else in the window holds a tenth of a dot.
  for (std::size_t k = 1; k < smears.size(); ++k)
    EXPECT_LT(smears[k].alpha_mass_px, 0.1 * kDotAreaPx) << "at " << smears[k].centre_px.transpose();

  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  ColorBlobOptions gate;
  gate.expected_area_px = kDotAreaPx;
  gate.min_area_px = 4;
  gate.max_area_px = 400;
  gate.opening_px = 0;
  EXPECT_TRUE(DetectColorBlobs(hsv, ColorRule{120, 6, 120, 120}, gate, cv::Rect(60, 30, 120, 100))
                  .empty());
}

// Another marker's smear beside it (green) is not a mix of the floor and blue: its pixels lie
// off the blue's line, and no streak of it is found. A blue smear half behind a grey occluder
// keeps under 0.6 of a dot's mass (FindSmear refuses it below 0.7), its centre in the visible
// half.
TEST(SmearMattingTest, OtherColoursAndHiddenPartsDoNotCount) {
  cv::Mat3d frame = Floor();
  AddSmear(&frame, kGreen, {60, 50}, {80, 50});
  AddSmear(&frame, kBlue, {140, 110}, {160, 110});
  cv::rectangle(frame, cv::Rect(150, 95, 40, 30), cv::Scalar(128, 128, 128), cv::FILLED);
  const std::vector<Smear> smears = DetectSmears(Bgr(frame), kBlue, cv::Rect(), Options());
  ASSERT_FALSE(smears.empty());
  for (const Smear& s : smears) {
    EXPECT_FALSE(s.centre_px.y() < 70 && s.alpha_mass_px > 0.1 * kDotAreaPx)
        << "a streak of the green smear at " << s.centre_px.transpose() << ", mass "
        << s.alpha_mass_px;
  }
  const Smear& s = smears.front();
  EXPECT_NEAR(s.centre_px.y(), 110, 0.5);
  EXPECT_LT(s.centre_px.x(), 150);
  EXPECT_LT(s.alpha_mass_px / kDotAreaPx, 0.6);
}

}  // namespace
}  // namespace gaitkit
