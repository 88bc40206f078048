#pragma once

// For tests: the share α of an exposure during which a disc covered each pixel, the disc swept
// at constant speed from `from` to `to` while the shutter was open (the mean of 64 positions,
// each drawn anti-aliased at 1/16 px). A frame is then α·disc colour + (1 − α)·floor, as a
// camera integrates it; from == to is a sharp disc.

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace gaitkit::testing {

inline cv::Mat1d ExposureAlpha(cv::Size size, const cv::Point2d& from, const cv::Point2d& to,
                               double radius_px) {
  constexpr int kSteps = 64;
  cv::Mat1d alpha(size, 0.0);
  for (int k = 0; k < kSteps; ++k) {
    const cv::Point2d p = from + (to - from) * ((k + 0.5) / kSteps);
    cv::Mat1b disc(size, 0);
    cv::circle(disc, cv::Point(static_cast<int>(std::lround(p.x * 16)),
                               static_cast<int>(std::lround(p.y * 16))),
               static_cast<int>(std::lround(radius_px * 16)), 255, cv::FILLED, cv::LINE_AA, 4);
    cv::Mat1d d;
    disc.convertTo(d, CV_64F, 1.0 / 255 / kSteps);
    alpha += d;
  }
  return alpha;
}

}  // namespace gaitkit::testing
