#include "gaitkit/detect/color_blob_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// Completeness thresholds (see DetectColorBlobs): full credit at or beyond the "whole" value,
// none at the "none" value, linear between. Measured on the twelve scenes drawn by
// tests/stress/generate_scenes.py --seed 99 (not the suite's seed 12), from the blob nearest
// each marker's true centre: wholly visible dots (8984) have a minor-axis ratio of 0.85 or
// more (5th percentile 0.88) and a colour mass of 0.8 or more of a disc's area (5th
// percentile 0.83; a blurred dot keeps its mass); dots cut by an occluder whose centroid lies
// beyond 2 px have a ratio of 0.60 (median) and a mass of 0.46 (median). The asymmetry of a
// whole dot grows as it gets smaller (the pixel grid and H.264's halved chroma): its 95th
// percentile is 0.05 + 1.4 / diameter in px (0.13-0.33 over 13-5 px dots), so the fixed 0.14 /
// 0.22 of the 7-14 px dove samples gave every third 5-7 px dot a confidence under 0.5.
constexpr double kMinorRatioWhole = 0.85, kMinorRatioNone = 0.6;
constexpr double kMassRatioWhole = 0.8, kMassRatioNone = 0.45;
constexpr double kAsymmetryWholeBase = 0.05, kAsymmetryWholePx = 1.4, kAsymmetryGap = 0.08;
constexpr double kUnknownDiameterPx = 6;  // a dot of radius 3 px when the size is not known
// A sliver: narrower than a cut dot gets credit for and lighter than this share of a dot.
constexpr double kSliverMassRatio = 0.6;
// A faint dot: its gated pixels cover less than this share of a dot of at least
// kFaintMinDiameterPx, its colour mass is under kFaintMassRatio (see DetectColorBlobs).
constexpr double kFaintAreaRatio = 0.55, kFaintMassRatio = 0.9, kFaintMinDiameterPx = 7;

// Full credit at or beyond `whole`, none at `none`, linear between (either order).
double Credit(double value, double none, double whole) {
  return std::clamp((value - none) / (whole - none), 0.0, 1.0);
}

// The standard deviations of the weight along its narrowest and widest axes, about `centre`.
std::pair<double, double> AxisSds(const cv::Mat1f& weight, const Eigen::Vector2d& centre) {
  double sw = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < weight.rows; ++y) {
    for (int x = 0; x < weight.cols; ++x) {
      const double w = weight(y, x), dx = x - centre.x(), dy = y - centre.y();
      sw += w, sxx += w * dx * dx, syy += w * dy * dy, sxy += w * dx * dy;
    }
  }
  if (sw <= 0) return {0.0, 0.0};
  const double a = sxx / sw, b = syy / sw, c = sxy / sw;
  const double half_gap = std::sqrt(std::max(0.0, 0.25 * (a - b) * (a - b) + c * c));
  return {std::sqrt(std::max(0.0, 0.5 * (a + b) - half_gap)), std::sqrt(0.5 * (a + b) + half_gap)};
}

// The share of the weight that does not match its reflection through `centre` (bilinear, zero
// outside the box): about 0.1 for a whole dot after H.264, 0.2 and more for a dot cut by an
// occluder.
double PointAsymmetry(const cv::Mat1f& weight, const Eigen::Vector2d& centre, double total) {
  auto at = [&](int x, int y) -> double {
    return x < 0 || y < 0 || x >= weight.cols || y >= weight.rows ? 0.0 : weight(y, x);
  };
  double mismatch = 0;
  for (int y = 0; y < weight.rows; ++y) {
    for (int x = 0; x < weight.cols; ++x) {
      const double qx = 2 * centre.x() - x, qy = 2 * centre.y() - y;
      const int x0 = static_cast<int>(std::floor(qx)), y0 = static_cast<int>(std::floor(qy));
      const double fx = qx - x0, fy = qy - y0;
      const double mirrored = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                              fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
      mismatch += std::abs(weight(y, x) - mirrored);
    }
  }
  return mismatch / (2 * total);
}

}  // namespace

double HueDistance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 180.0 - d);
}

// The centroid of a disc of radius R cut by an occluder moves away from the cut: by 0.42 R
// for a half disc, about 0.25 R with 72 % showing, up to about 0.8 R for a sliver. A blob of
// completeness 0 may be any of these, so its offset is taken as 0.6 R, falling linearly to
// none for a whole dot, plus 0.3 px for the centring noise of a whole dot after H.264 (the
// stress scenes' wholly visible dots of 4-14 px: within 1 px on > 99 % of frames). The
// probability of lying within 2 px is 1 up to an estimated offset of 1.2 px and falls
// linearly to 0 at 2.8 px, which puts 0.5 at 2 px. Calibrated on six scenes drawn by
// tests/stress/generate_scenes.py --seed 99 (not the suite's seed 12): of 2650 points given
// >= 0.5, 99.96 % lay within 2 px; points at 0.4-0.5 were still 99.5 % within 2 px, so the
// first cut (0.5 at 1.8 px) was moved out to 2 px. A small dot (4-5 px) keeps >= 0.5 even
// when cut, since no part of it lies more than 2.5 px from its centre; a 14 px dot needs about
// 60 % completeness. The colour factor only
// discounts blobs whose core is barely as saturated as the gate (sat >= 128 counts fully).
double ConfidenceWithin2Px(double completeness, double expected_area_px, double core_saturation) {
  const double radius_px =
      expected_area_px > 0 ? std::sqrt(expected_area_px / std::numbers::pi) : 3.0;
  const double offset_px = 0.6 * radius_px * (1 - std::clamp(completeness, 0.0, 1.0)) + 0.3;
  const double within = std::clamp((2.8 - offset_px) / 1.6, 0.0, 1.0);
  return within * std::clamp(core_saturation / 128.0, 0.0, 1.0);
}

void ColorBlobOptions::Check() const {
  gaitkit::Check(min_area_px > 0 && max_area_px > min_area_px,
                 "colour detector: expected 0 < min_area_px < max_area_px");
  gaitkit::Check(min_circularity >= 0 && min_circularity <= 1,
                 "colour detector: min_circularity must lie in [0, 1]");
  gaitkit::Check(opening_px >= 0, "colour detector: opening_px must be >= 0");
  gaitkit::Check(expected_area_px >= 0, "colour detector: expected_area_px must be >= 0");
}

std::vector<ColorBlob> DetectColorBlobs(const cv::Mat& hsv, const ColorRule& rule,
                                        const ColorBlobOptions& options, cv::Rect roi) {
  options.Check();
  Check(hsv.type() == CV_8UC3, "colour detector: expected an 8-bit, 3-channel HSV image");
  if (roi.empty()) roi = cv::Rect(0, 0, hsv.cols, hsv.rows);
  roi &= cv::Rect(0, 0, hsv.cols, hsv.rows);
  std::vector<ColorBlob> blobs;
  if (roi.empty()) return blobs;
  cv::Mat view = hsv(roi);

  // Threshold, with the hue range split in two where it wraps at red.
  const double lo = rule.hue - rule.hue_tol, hi = rule.hue + rule.hue_tol;
  cv::Mat mask;
  auto range = [&](double h0, double h1, cv::Mat* out) {
    cv::inRange(view, cv::Scalar(std::max(0.0, h0), rule.sat_min, rule.val_min),
                cv::Scalar(std::min(180.0, h1), 255, 255), *out);
  };
  range(lo, hi, &mask);
  if (lo < 0 || hi > 180) {
    cv::Mat wrapped;
    range(lo < 0 ? lo + 180 : 0, lo < 0 ? 180 : hi - 180, &wrapped);
    mask |= wrapped;
  }
  // The rest only needs the pixels around the mask's set ones: the opening and the rim sampled
  // 2 px beyond a blob reach no further than this margin, so the blobs are the same as over
  // the whole view. A whole-frame search (a lost marker) then labels a small box, not 0.9 Mpx.
  {
    const cv::Rect set_pixels = cv::boundingRect(mask);
    if (set_pixels.empty()) return blobs;
    const int margin = std::max(0, options.opening_px) + 3;
    const cv::Rect keep =
        cv::Rect(set_pixels.x - margin, set_pixels.y - margin, set_pixels.width + 2 * margin,
                 set_pixels.height + 2 * margin) &
        cv::Rect(0, 0, view.cols, view.rows);
    mask = mask(keep);
    view = view(keep);
    roi = cv::Rect(roi.x + keep.x, roi.y + keep.y, keep.width, keep.height);
  }
  if (options.opening_px > 0) {
    const int k = 2 * options.opening_px + 1;
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int label = 1; label < n; ++label) {
    const double area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < options.min_area_px || area > options.max_area_px) continue;
    const cv::Rect box(
        stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
        stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(labels(box) == label, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    const double perimeter = cv::arcLength(contours[0], true);
    // The pixel contour's perimeter runs through pixel centres, so add one pixel's worth of
    // rim (π) to compare with the blob's area fairly for small discs.
    const double circularity =
        std::min(1.0, 4 * std::numbers::pi * area / std::pow(perimeter + std::numbers::pi, 2));
    if (circularity < options.min_circularity) continue;

    // Sub-pixel centre: around the blob (grown by two pixels), weight each pixel of the
    // marker's hue by its saturation between the surround's and the blob's median, which
    // tracks how much of the pixel the marker covers.
    const cv::Rect grown = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) &
                           cv::Rect(0, 0, view.cols, view.rows);
    std::vector<double> core_sat;
    double hue_c = 0, hue_s = 0;  // the hue circle's mean direction
    for (int y = box.y; y < box.y + box.height; ++y) {
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (labels.at<int>(y, x) != label) continue;
        const cv::Vec3b p = view.at<cv::Vec3b>(y, x);
        core_sat.push_back(p[1]);
        hue_c += std::cos(p[0] * std::numbers::pi / 90), hue_s += std::sin(p[0] * std::numbers::pi / 90);
      }
    }
    std::nth_element(core_sat.begin(), core_sat.begin() + core_sat.size() / 2, core_sat.end());
    // The surround's own saturation (the median on the grown box's border) is the zero level:
    // a floor or leg of similar hue must not pull the centre toward itself.
    std::vector<double> rim_sat;
    for (int x = grown.x; x < grown.x + grown.width; ++x) {
      rim_sat.push_back(view.at<cv::Vec3b>(grown.y, x)[1]);
      rim_sat.push_back(view.at<cv::Vec3b>(grown.y + grown.height - 1, x)[1]);
    }
    for (int y = grown.y; y < grown.y + grown.height; ++y) {
      rim_sat.push_back(view.at<cv::Vec3b>(y, grown.x)[1]);
      rim_sat.push_back(view.at<cv::Vec3b>(y, grown.x + grown.width - 1)[1]);
    }
    std::nth_element(rim_sat.begin(), rim_sat.begin() + rim_sat.size() / 2, rim_sat.end());
    const double s_hi = core_sat[core_sat.size() / 2];
    const double s_lo =
        std::min(std::max(0.5 * rule.sat_min, rim_sat[rim_sat.size() / 2]), s_hi - 1);
    cv::Mat1f weight(grown.size(), 0.0f);
    double sx = 0, sy = 0, sw = 0;
    for (int y = grown.y; y < grown.y + grown.height; ++y) {
      for (int x = grown.x; x < grown.x + grown.width; ++x) {
        const cv::Vec3b p = view.at<cv::Vec3b>(y, x);
        if (HueDistance(p[0], rule.hue) > 2 * rule.hue_tol) continue;
        const double w = std::clamp((p[1] - s_lo) / std::max(1.0, s_hi - s_lo), 0.0, 1.0);
        weight(y - grown.y, x - grown.x) = static_cast<float>(w);
        sx += w * x, sy += w * y, sw += w;
      }
    }
    if (sw <= 0) continue;
    ColorBlob blob;
    blob.centre_px = Eigen::Vector2d(roi.x + sx / sw, roi.y + sy / sw);
    blob.area_px = area;
    blob.circularity = circularity;
    const Eigen::Vector2d centre_in_box(sx / sw - grown.x, sy / sw - grown.y);
    std::tie(blob.minor_sd_px, blob.major_sd_px) = AxisSds(weight, centre_in_box);
    blob.colour_mass_px = sw;
    blob.core_saturation = s_hi;
    blob.mean_hue = std::fmod(std::atan2(hue_s, hue_c) * 90 / std::numbers::pi + 180, 180.0);
    blob.asymmetry = PointAsymmetry(weight, centre_in_box, sw);
    // Completeness: a partly hidden disc is narrower across its cut than a whole one (a blurred
    // disc keeps its width across the motion), lopsided about its centroid (a whole or blurred
    // disc is point-symmetric) and lighter (less colour mass than a disc's area; a blurred disc
    // spreads its colour but keeps its mass). Thresholds: see kMinorRatioWhole.
    const double diameter_px = options.expected_area_px > 0
                                   ? 2 * std::sqrt(options.expected_area_px / std::numbers::pi)
                                   : kUnknownDiameterPx;
    const double asymmetry_whole = kAsymmetryWholeBase + kAsymmetryWholePx / diameter_px;
    blob.point_symmetric = blob.asymmetry <= asymmetry_whole;
    double completeness =
        Credit(blob.asymmetry, asymmetry_whole + kAsymmetryGap, asymmetry_whole);
    if (options.expected_area_px > 0) {
      // A disc of radius R has a standard deviation of R/2 along any axis.
      const double expected_sd = 0.25 * diameter_px;
      blob.minor_ratio = blob.minor_sd_px / expected_sd;
      completeness *= Credit(blob.minor_ratio, kMinorRatioNone, kMinorRatioWhole);
      completeness *=
          Credit(blob.colour_mass_px / options.expected_area_px, kMassRatioNone, kMassRatioWhole);
    }
    blob.completeness = completeness;
    blob.confidence = ConfidenceWithin2Px(completeness, options.expected_area_px, s_hi);
    // A blob both narrow and light holds too little of a dot to say it is one: a sliver of a
    // cut dot, a speck, or the fading copy of a dot that H.264 left where a foot had stood.
    // For dots under ~6 px the offset model above keeps even completeness 0 at 0.67, but of
    // the 7 confident such blobs over 30 stress scenes (seeds 12, 7, 3) 4 lay 88-200 px off
    // (seed-3 scene 10: a 4.8 px foot dot's ghost at its footprint, minor ratio 0.42, mass
    // 0.43) and none was a wholly visible dot; larger dots score under 0.5 here anyway.
    if (options.expected_area_px > 0 && blob.minor_ratio < kMinorRatioNone &&
        blob.colour_mass_px < kSliverMassRatio * options.expected_area_px)
      blob.confidence = std::min(blob.confidence, kNotConfident);
    // Nor does a dot of which the colour gate passed only the core: fewer gated pixels than
    // kFaintAreaRatio of the dot's area and less colour mass than kFaintMassRatio of it. That
    // is a dot smeared by the exposure and washed out by H.264 (CRF 28-30), whose faint ends
    // fall below the gate unevenly, so that its centroid lies toward the end that passed. Over
    // the 36 bird stress scenes (seed 12 committed, unseen seeds 7 and 3) such blobs were 85 %
    // within 2 px (56 of 66), where all confident blobs were 99.8 %; capping them took the
    // confident points beyond 3 px from 8 to 3 (seed-12 stress_02 frame 14: an 11.9 px ankle
    // smeared over 15 px at 30 fps, 4.4 px behind along the motion; stress_09 frame 65: a
    // 9.1 px foot, 2.6 px behind) for 0.06-0.26 points of the wholly visible markers given
    // >= 0.5. Dots under 7 px are left out: H.264's halved chroma alone takes half their gated
    // area, and no part of them lies far from their centre (75 such blobs, all within 2 px).
    if (diameter_px >= kFaintMinDiameterPx &&
        area < kFaintAreaRatio * options.expected_area_px &&
        blob.colour_mass_px < kFaintMassRatio * options.expected_area_px)
      blob.confidence = std::min(blob.confidence, kNotConfident);
    // A blob reaching the image's border may have any part of it beyond, whatever its shape
    // says: a smear along the motion keeps its width and its symmetry when the border cuts its
    // end (seed-12 stress_02: a foot entering at 125 px a frame, 4.2 px off with confidence 1),
    // and even a small dot, blurred, is not within 2 px then (seed-3 stress_10: a 4.8 px knee
    // 3.6 px off; completeness 0 alone still gives such a dot 0.67). Reported, never confident.
    if (roi.x + box.x == 0 || roi.y + box.y == 0 || roi.x + box.x + box.width == hsv.cols ||
        roi.y + box.y + box.height == hsv.rows) {
      blob.completeness = 0;
      blob.confidence = std::min(blob.confidence, kNotConfident);
    }
    blobs.push_back(blob);
  }
  std::sort(blobs.begin(), blobs.end(),
            [](const ColorBlob& a, const ColorBlob& b) { return a.area_px > b.area_px; });
  return blobs;
}

}  // namespace gaitkit
