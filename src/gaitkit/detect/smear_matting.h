#pragma once

// A coloured dot smeared by the exposure, found as a mix of its colour and the background
// (issue 12: "a smeared marker is found as an elongated blob along the predicted path").
//
// A dot moving 30-140 px a frame under a 5-10 ms shutter spreads its colour over a streak a
// few diameters long; each pixel there is α·marker + (1 − α)·background with α well under 1,
// so its hue moves toward the background's and its saturation falls below the marker's gate
// (seed-12 stress_02: a blue foot, gate hue 121 ± 6 and saturation >= 120, smeared over a
// brown floor to hue 127-131; stress_08: a pink foot at hue 169-174, saturation 80). No
// colour gate finds such a streak. Here the background at each pixel is the median of the
// pixels around it (a box three dot widths across, which a streak one dot wide covers at most
// a third of), and α is the pixel's offset from that background projected on the marker's
// colour's offset from it, in BGR; a pixel whose offset points elsewhere (another colour) is
// no part of the streak. A streak's α summed over its pixels is the dot's area, however far it
// is smeared (the shutter spreads the colour, it does not add any), and its α-weighted centre
// is the dot at mid-exposure. Pixels under `min_alpha` are left out: the dot's anti-aliased
// rim and the streak's faded ends (a whole streak shows about 0.9 of the dot's area), and a
// dot swept over more than about 4 diameters, whose α stays under 0.2 everywhere. At 0.1
// twice as many streaks passed the tracker's checks (ColorMarkerTracker::FindSmear) on the 36
// bird stress scenes, 90 % of them within 2 px and one 32 px off (at 0.2: 45 of 45 within
// 2 px; 59 of 59 once streaks were looked for after a gap too).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace gaitkit {

struct SmearOptions {
  double dot_diameter_px = 6;  // sets the background box (3 diameters, odd, >= 7 px)
  double min_alpha = 0.2;      // a pixel holds at least this share of the marker's colour
  // The pixel's offset off the marker's direction, ÷ the marker's offset from the background.
  double max_off_axis = 0.35;
  // The marker must differ from the background by at least this (BGR distance) for α to mean
  // anything.
  double min_contrast = 40;
};

struct Smear {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // α-weighted: mid-exposure
  double alpha_mass_px = 0;                             // Σα: the dot's area when whole
  int pixels = 0;
  // SDs of α along and across the streak's axis (px), and the axis (unit).
  double major_sd_px = 0, minor_sd_px = 0;
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  // The mean off-axis share of its pixels (0 = exactly the marker's colour mixed in).
  double off_axis = 0;
};

// The streaks of `marker_bgr` inside `roi` of a BGR frame (an empty `roi`: the whole frame),
// largest α mass first.
std::vector<Smear> DetectSmears(const cv::Mat& bgr, const cv::Vec3d& marker_bgr, cv::Rect roi,
                                const SmearOptions& options);

}  // namespace gaitkit
