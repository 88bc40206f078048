#pragma once

// The coloured-marker detector (the tracking issue): an HSV threshold from the subject file's
// colour rule (hue wrapping at red), a small morphological opening, connected components
// gated by area and circularity, and a sub-pixel centre weighted by each pixel's share of
// marker colour, so the anti-aliased rim counts by how much of it is marker. A dot partly
// hidden by an occluder (or cut by the image edge) keeps a blob whose centroid is not its
// centre; its confidence is lowered from the blob's width and lopsidedness (ColorBlob).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "gaitkit/geometry/marker_set.h"

namespace gaitkit {

struct ColorBlobOptions {
  double min_area_px = 8;         // from the expected marker size: about ¼ of its area
  double max_area_px = 2000;      // and about 3× it
  double min_circularity = 0.55;  // 4π·area/perimeter²: 1 for a disc, lower for smears
  int opening_px = 1;             // radius of the opening that removes single-pixel specks
  // The area a whole, unblurred marker covers (from its size and the camera's scale); 0 when
  // unknown. A blob narrower than a disc of this area is a partly hidden marker: lower
  // confidence.
  double expected_area_px = 0;
  void Check() const;
};

struct ColorBlob {
  Eigen::Vector2d centre_px =
      Eigen::Vector2d::Zero();  // OpenCV convention: pixel centres at integers
  double area_px = 0;
  double circularity = 0;
  double minor_sd_px = 0;  // spread of the marker colour across the blob's narrowest axis
  double major_sd_px = 0;  // and along its widest (a smear lengthens it)
  double colour_mass_px = 0;   // the colour weights' sum: about the dot's area, smeared or not
  double core_saturation = 0;  // the median saturation of the blob's pixels
  double mean_hue = 0;         // their circular mean hue (OpenCV's 0-180)
  double minor_ratio = 0;  // minor_sd_px ÷ that of a whole disc of the expected area (0: unknown)
  double asymmetry = 0;    // share of the colour not matched by its point reflection
  // Its asymmetry is no more than a whole dot of the expected size shows: uncut, however
  // large (a dot seen obliquely or further away is smaller, and still centred).
  bool point_symmetric = false;
  // 0-1, from minor_ratio and asymmetry: 1 for a whole (or motion-blurred) dot, falling to 0
  // for one cut to about half by an occluder, whose centroid is then off; 0 for a blob that
  // reaches the image's border (whose confidence then stays under 0.5).
  double completeness = 0;
  // Confidence (issue 12: it means something): the probability that the reported centre lies
  // within 2 px of the marker's true centre, from how much of the dot the blob shows
  // (completeness), the dot's size in pixels (a cut small dot is still close) and its colour
  // strength: ConfidenceWithin2Px. Calibrated on rendered scenes (tests/stress, seeds other
  // than the suite's): of points reported with confidence >= 0.5, >= 99 % are within 2 px.
  double confidence = 0;
};

// The cap on a point that is reported but must not count as confident (just under 0.5): a
// blob at the image border or a sliver (DetectColorBlobs), a marker found without a frame
// before it or on a doubtful blob (color_marker_tracker.cc), a tag found by its look with no
// clear lead (tag_marker_tracker.cc).
inline constexpr double kNotConfident = 0.49;

// Distance between two OpenCV hues on their 0-180 circle.
double HueDistance(double a, double b);

// The confidence model of ColorBlob::confidence (see color_blob_detector.cc for its numbers).
// `expected_area_px` 0: a dot of radius 3 px is assumed.
double ConfidenceWithin2Px(double completeness, double expected_area_px, double core_saturation);

// Blobs of `rule`'s colour inside `roi` of an image already converted to HSV (CV_8UC3, hue
// 0-180), largest first. The HSV image is shared by all markers of a frame.
std::vector<ColorBlob> DetectColorBlobs(const cv::Mat& hsv, const ColorRule& rule,
                                        const ColorBlobOptions& options, cv::Rect roi = {});

}  // namespace gaitkit
