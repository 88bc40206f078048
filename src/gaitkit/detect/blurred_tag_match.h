#pragma once

// A tag the decoder missed, found by its look (issue 12, "lost markers"): an AprilTag smeared
// by the shutter while its segment swings cannot be decoded (its bits run into each other),
// but its pattern is known. The tag's own cells (its id's code, white border included) are
// drawn where the tracker predicts its outline, turned by a few angles about that outline
// and smeared along the predicted step by a few shares of it (the shutter's share of the
// frame is not known), and each version is matched against the frame by normalised
// cross-correlation over the pixels the tag covers for the whole exposure. The best match's
// peak, refined to sub-pixel, gives the tag's centre at mid-exposure. Nothing is found when
// the best score is low, when another place scores nearly as well (the other leg's tag, a
// joint's ball under the smear), or when another tag's cells, or the bits greyed out,
// explain the pixels as well as this id's.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "gaitkit/camera/apriltag_detector.h"

namespace gaitkit {

struct BlurredTagOptions {
  double min_score = 0.8;       // normalised cross-correlation below this finds nothing
  // ...and so does a best place that leads the runner-up place (BlurredTagMatch::lead) by
  // less than this: on the six robot stress scenes every match leading by 0.08 or more was
  // within 2 px, and 5 of the 12 leading by less were 3-24 px off (the other leg's tag, a
  // joint's ball under the smear). The tracker's confidence uses the lead as well.
  double min_lead = 0.1;
  double turn_step_deg = 6;     // the predicted outline is tried turned by 0 and ±1 step
  int turns = 1;
  // Smears tried, as shares of the step between frames (0: none).
  std::array<double, 3> smear_shares = {0.0, 0.4, 0.8};
  void Check() const;
};

struct BlurredTagMatch {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // OpenCV convention
  std::array<Eigen::Vector2d, 4> corners_px{};  // the predicted outline, turned and moved there
  double score = 0;                              // its normalised cross-correlation
  // score minus the best of the same placement with a rival's cells or the data bits greyed
  // out: how much better this id's own pattern explains the pixels.
  double identity_margin = 0;
  // score minus the best score more than a third of the edge away: how clearly one place
  // looks like the tag.
  double lead = 0;
};

// The drawn cells of one tag (AprilTagCells) at `cell_px` pixels a cell, 0 black to 1 white,
// CV_32F, and the black square's corners in it (libapriltag's order, as AprilTagDetection).
struct TagPattern {
  cv::Mat image;
  cv::Mat blank;  // the same with the data bits (inside the black border) at their mean grey
  std::array<Eigen::Vector2d, 4> corners_px{};
};
TagPattern DrawTagPattern(const AprilTagBits& bits, int cell_px = 4);

// The tag of `pattern` in `grey` (CV_8UC1, the whole frame) near `outline_px` (its predicted
// black-square corners), moving `step_px` a frame, searched `search_px` around the
// prediction; `rivals` are the other tags it could be taken for (the same cell grid).
// Nothing when the best score is under options.min_score, its lead under options.min_lead,
// a rival or the greyed-out bits explain the pixels as well (identity_margin <= 0), the tag
// would leave the frame, or it is too small (under 6 px across) to tell.
std::optional<BlurredTagMatch> MatchBlurredTag(const cv::Mat& grey, const TagPattern& pattern,
                                               const std::array<Eigen::Vector2d, 4>& outline_px,
                                               const Eigen::Vector2d& step_px, double search_px,
                                               const std::vector<const TagPattern*>& rivals,
                                               const BlurredTagOptions& options);

}  // namespace gaitkit
