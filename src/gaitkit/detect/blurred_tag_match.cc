#include "gaitkit/detect/blurred_tag_match.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "gaitkit/detect/tag_detection.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

void BlurredTagOptions::Check() const {
  gaitkit::Check(min_score > 0 && min_score <= 1 && min_lead >= 0 && turn_step_deg >= 0 &&
                     turns >= 0,
                 "blurred tag search: min_score must be in (0, 1], min_lead and turns >= 0");
  for (double s : smear_shares)
    gaitkit::Check(s >= 0 && s <= 1.5, "blurred tag search: smear shares must be in [0, 1.5]");
}

TagPattern DrawTagPattern(const AprilTagBits& bits, int cell_px) {
  Check(bits.total_width > 0 && cell_px > 0 &&
            bits.black.size() == static_cast<std::size_t>(bits.total_width * bits.total_width),
        "tag pattern: no cells");
  const int n = bits.total_width;
  TagPattern p;
  p.image.create(n * cell_px, n * cell_px, CV_32F);
  for (int y = 0; y < p.image.rows; ++y) {
    float* row = p.image.ptr<float>(y);
    for (int x = 0; x < p.image.cols; ++x) {
      row[x] = bits.black[static_cast<std::size_t>((y / cell_px) * n + x / cell_px)] ? 0.f : 1.f;
    }
  }
  // The black square's edges, with pixel centres at integers: cells b to b + width_at_border.
  const int b = (n - bits.width_at_border) / 2;
  // The data bits: the cells inside the black border's ring.
  const cv::Rect data((b + 1) * cell_px, (b + 1) * cell_px, (bits.width_at_border - 2) * cell_px,
                      (bits.width_at_border - 2) * cell_px);
  p.blank = p.image.clone();
  p.blank(data).setTo(cv::mean(p.image(data))[0]);
  const double lo = b * cell_px - 0.5, hi = (b + bits.width_at_border) * cell_px - 0.5;
  // libapriltag's order: bottom-left, bottom-right, top-right, top-left (y grows downward).
  p.corners_px = {Eigen::Vector2d(lo, hi), Eigen::Vector2d(hi, hi), Eigen::Vector2d(hi, lo),
                  Eigen::Vector2d(lo, lo)};
  return p;
}

namespace {

// A normalised line kernel of length `length_px` along `direction` (unit), bilinearly
// splatted so a fractional length smears by exactly that much.
cv::Mat LineKernel(const Eigen::Vector2d& direction, double length_px) {
  const int half = static_cast<int>(std::ceil(0.5 * length_px)) + 1;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  const int samples = std::max(2, static_cast<int>(std::ceil(4 * length_px)));
  for (int s = 0; s < samples; ++s) {
    const double t = (s + 0.5) / samples - 0.5;
    const Eigen::Vector2d p = Eigen::Vector2d(half, half) + t * length_px * direction;
    const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
    const double fx = p.x() - x0, fy = p.y() - y0;
    k.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    k.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    k.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    k.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  return k / cv::sum(k)[0];
}

// The vertex of the parabola through (-1, a), (0, b), (1, c): in [-0.5, 0.5].
double ParabolaPeak(double a, double b, double c) {
  const double d = a - 2 * b + c;
  if (!(d < 0)) return 0;
  return std::clamp(0.5 * (a - c) / d, -0.5, 0.5);
}

// One version of the tag as the frame would show it: its cells warped onto the outline turned
// by `turn_rad` about its centre, smeared by `smear_px` along `direction`, in a patch whose
// top-left pixel is `origin` in the frame; `mask` marks the pixels the tag covers for the
// whole exposure.
struct PlacedTag {
  cv::Mat image, mask;
  cv::Point origin;
  std::array<Eigen::Vector2d, 4> corners_px{};
};

PlacedTag PlaceTag(const cv::Mat& cells, const TagPattern& pattern,
                   const std::array<Eigen::Vector2d, 4>& outline_px, const Eigen::Vector2d& centre,
                   double turn_rad, const Eigen::Vector2d& direction, double smear_px) {
  PlacedTag out;
  const Eigen::Rotation2Dd rotation(turn_rad);
  std::vector<cv::Point2f> from(4), to(4);
  for (int k = 0; k < 4; ++k) {
    out.corners_px[k] = centre + rotation * (outline_px[k] - centre);
    from[k] = {float(pattern.corners_px[k].x()), float(pattern.corners_px[k].y())};
    to[k] = {float(out.corners_px[k].x()), float(out.corners_px[k].y())};
  }
  const cv::Mat h = cv::getPerspectiveTransform(from, to);
  const float w = static_cast<float>(cells.cols) - 0.5f;
  const std::vector<cv::Point2f> outer_cells = {{-0.5f, -0.5f}, {w, -0.5f}, {w, w}, {-0.5f, w}};
  std::vector<cv::Point2f> outer;
  cv::perspectiveTransform(outer_cells, outer, h);
  cv::Point2f lo = outer[0], hi = outer[0];
  for (const cv::Point2f& p : outer) {
    lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y);
    hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y);
  }
  const double pad = 0.5 * smear_px + 2;
  out.origin = {static_cast<int>(std::floor(lo.x - pad)), static_cast<int>(std::floor(lo.y - pad))};
  const cv::Size size(static_cast<int>(std::ceil(hi.x + pad)) - out.origin.x + 1,
                      static_cast<int>(std::ceil(hi.y + pad)) - out.origin.y + 1);
  const cv::Mat into_patch =
      (cv::Mat_<double>(3, 3) << 1, 0, -out.origin.x, 0, 1, -out.origin.y, 0, 0, 1);
  const cv::Mat warp = into_patch * h;
  cv::Mat cover;
  cv::warpPerspective(cells, out.image, warp, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::warpPerspective(cv::Mat::ones(cells.size(), CV_32F), cover, warp, size, cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, 0);
  if (smear_px >= 1) {
    const cv::Mat kernel = LineKernel(direction, smear_px);
    cv::filter2D(out.image, out.image, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
    cv::filter2D(cover, cover, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
  }
  // Only the pixels the tag covers for the whole exposure: their grey is the tag's alone.
  cv::threshold(cover, out.mask, 0.98, 1.0, cv::THRESH_BINARY);
  return out;
}

// The normalised cross-correlation of `patch` (over `mask`'s pixels, 0 or 1) with every
// placement inside `image`: OpenCV's masked TM_CCOEFF_NORMED, from three plain
// correlations (matchTemplate's masked path took ~20 ms for a 60 px tag in a 110 px window,
// these ~1 ms). With T' the patch less its masked mean, zero off the mask: the numerator is
// corr(image, T'), the image's masked sums corr(image, mask) and corr(image², mask).
// Placements over a flat image (no variance) score -1.
cv::Mat MaskedNccMap(const cv::Mat& image, const cv::Mat& patch, const cv::Mat& mask) {
  const double n = cv::sum(mask)[0];
  const double mean = cv::sum(patch.mul(mask))[0] / n;
  const cv::Mat centred = (patch - mean).mul(mask);
  const double centred_sq = cv::sum(centred.mul(centred))[0];
  cv::Mat num, sum_i, sum_ii;
  cv::matchTemplate(image, centred, num, cv::TM_CCORR);
  cv::matchTemplate(image, mask, sum_i, cv::TM_CCORR);
  cv::matchTemplate(image.mul(image), mask, sum_ii, cv::TM_CCORR);
  cv::Mat out(num.size(), CV_32F);
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      const double si = sum_i.at<float>(y, x);
      const double var = sum_ii.at<float>(y, x) - si * si / n;
      const double d = std::sqrt(std::max(0.0, var) * centred_sq);
      const double r = d > 1e-9 ? std::clamp(num.at<float>(y, x) / d, -1.0, 1.0) : -1.0;
      out.at<float>(y, x) = static_cast<float>(r);
    }
  }
  return out;
}

// The normalised cross-correlation of `patch` with `image` over `mask`'s pixels.
double MaskedNcc(const cv::Mat& image, const cv::Mat& patch, const cv::Mat& mask) {
  double sa = 0, sb = 0, n = 0;
  for (int y = 0; y < patch.rows; ++y) {
    for (int x = 0; x < patch.cols; ++x) {
      if (mask.at<float>(y, x) <= 0) continue;
      sa += image.at<float>(y, x), sb += patch.at<float>(y, x), ++n;
    }
  }
  if (n < 2) return -1;
  const double ma = sa / n, mb = sb / n;
  double ab = 0, aa = 0, bb = 0;
  for (int y = 0; y < patch.rows; ++y) {
    for (int x = 0; x < patch.cols; ++x) {
      if (mask.at<float>(y, x) <= 0) continue;
      const double a = image.at<float>(y, x) - ma, b = patch.at<float>(y, x) - mb;
      ab += a * b, aa += a * a, bb += b * b;
    }
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : -1;
}

}  // namespace

std::optional<BlurredTagMatch> MatchBlurredTag(const cv::Mat& grey, const TagPattern& pattern,
                                               const std::array<Eigen::Vector2d, 4>& outline_px,
                                               const Eigen::Vector2d& step_px, double search_px,
                                               const std::vector<const TagPattern*>& rivals,
                                               const BlurredTagOptions& options) {
  Check(grey.type() == CV_8UC1, "blurred tag search: expected a grey frame");
  AprilTagDetection as_detection;
  as_detection.corners_px = outline_px;
  const Eigen::Vector2d centre = TagCentrePx(as_detection);
  if (!(TagEdgePx(as_detection) >= 6) || !centre.allFinite() || !step_px.allFinite()) {
    return std::nullopt;
  }
  const int search = std::max(1, static_cast<int>(std::ceil(search_px)));
  const double step = step_px.norm();
  const Eigen::Vector2d direction = step > 1e-9 ? Eigen::Vector2d(step_px / step)
                                                : Eigen::Vector2d(1, 0);
  // The drawn cells shrink several times onto the frame: smoothed first by the shrink's
  // share, as the camera's pixels average them, so the warp does not alias.
  const double shrink =
      (pattern.corners_px[1] - pattern.corners_px[0]).norm() / TagEdgePx(as_detection);
  auto smoothed = [&](const cv::Mat& cells) {
    if (shrink <= 1.5) return cells;
    cv::Mat out;
    cv::GaussianBlur(cells, out, cv::Size(), 0.5 * shrink);
    return out;
  };
  const cv::Mat cells = smoothed(pattern.image);
  const cv::Rect frame(0, 0, grey.cols, grey.rows);
  cv::Mat grey_roi;
  constexpr int kDirectRadius = 3;
  // One version's scores over the places within `radius` px of the outline moved by `shift`
  // (whole px): the map, and the frame pixel where its patch starts at the map's (0, 0).
  // Empty when the tag would leave the frame or too few of its pixels stay clear of the smear.
  struct Scores {
    cv::Mat map;
    cv::Point origin;
    PlacedTag placed;
  };
  auto score = [&](const cv::Mat& drawn, double turn_rad, double smear, const cv::Point& shift,
                   int radius) -> std::optional<Scores> {
    std::array<Eigen::Vector2d, 4> moved_outline = outline_px;
    for (Eigen::Vector2d& c : moved_outline) c += Eigen::Vector2d(shift.x, shift.y);
    Scores s;
    s.placed = PlaceTag(drawn, pattern, moved_outline, centre + Eigen::Vector2d(shift.x, shift.y),
                        turn_rad, direction, smear);
    const cv::Rect roi(s.placed.origin.x - radius, s.placed.origin.y - radius,
                       s.placed.image.cols + 2 * radius, s.placed.image.rows + 2 * radius);
    if ((roi & frame) != roi || cv::countNonZero(s.placed.mask) < 30) return std::nullopt;
    grey(roi).convertTo(grey_roi, CV_32F, 1.0 / 255);
    if (radius > kDirectRadius) {
      s.map = MaskedNccMap(grey_roi, s.placed.image, s.placed.mask);
    } else {  // a few places: directly, cheaper than three correlations
      s.map.create(2 * radius + 1, 2 * radius + 1, CV_32F);
      for (int y = 0; y < s.map.rows; ++y) {
        for (int x = 0; x < s.map.cols; ++x) {
          const cv::Rect at(x, y, s.placed.image.cols, s.placed.image.rows);
          s.map.at<float>(y, x) =
              static_cast<float>(MaskedNcc(grey_roi(at), s.placed.image, s.placed.mask));
        }
      }
    }
    s.origin = roi.tl();
    return s;
  };
  // Coarse: the predicted outline, smeared by the middle share, over the whole search; then
  // every turn and smear within 2 px of its best place (one full search instead of 15).
  const double mid_share = options.smear_shares[options.smear_shares.size() / 2];
  const std::optional<Scores> coarse = score(cells, 0, mid_share * step, {0, 0}, search);
  if (!coarse) return std::nullopt;
  cv::Point coarse_at;
  cv::minMaxLoc(coarse->map, nullptr, nullptr, nullptr, &coarse_at);
  const cv::Point coarse_shift = coarse_at - cv::Point(search, search);
  std::optional<BlurredTagMatch> best;
  double best_turn = 0, best_smear = 0;
  cv::Point best_at;
  constexpr int kFine = 2;
  for (int turn = -options.turns; turn <= options.turns; ++turn) {
    for (double share : options.smear_shares) {
      const double turn_rad = turn * options.turn_step_deg * kDegToRad, smear = share * step;
      const std::optional<Scores> fine = score(cells, turn_rad, smear, coarse_shift, kFine);
      if (!fine) continue;
      double value_at = 0;
      cv::Point at;
      cv::minMaxLoc(fine->map, nullptr, &value_at, nullptr, &at);
      if (!(value_at >= options.min_score) || (best && value_at <= best->score)) continue;
      auto value = [&](int x, int y) { return double(fine->map.at<float>(y, x)); };
      double dx = 0, dy = 0;
      if (at.x > 0 && at.x + 1 < fine->map.cols)
        dx = ParabolaPeak(value(at.x - 1, at.y), value(at.x, at.y), value(at.x + 1, at.y));
      if (at.y > 0 && at.y + 1 < fine->map.rows)
        dy = ParabolaPeak(value(at.x, at.y - 1), value(at.x, at.y), value(at.x, at.y + 1));
      const Eigen::Vector2d moved(coarse_shift.x + at.x + dx - kFine,
                                  coarse_shift.y + at.y + dy - kFine);
      BlurredTagMatch m;
      m.centre_px = centre + moved;
      for (int k = 0; k < 4; ++k)
        m.corners_px[k] = fine->placed.corners_px[k] +
                          (moved - Eigen::Vector2d(coarse_shift.x, coarse_shift.y));
      m.score = value_at;
      best = m;
      best_turn = turn_rad, best_smear = smear;
      best_at = fine->origin + at;
    }
  }
  if (!best) return best;
  // The runner-up: the best version's score at any place of the search further than a third
  // of the tag's edge from the match. Two places that both look like the tag (the other leg's
  // tag under the smear, a joint's dark ball next to it) make the frame ambiguous.
  // (The coarse search's map when the best version is the one it scored.)
  std::optional<Scores> other_version;
  if (best_turn != 0 || best_smear != mid_share * step) {
    other_version = score(cells, best_turn, best_smear, {0, 0}, search);
    if (!other_version) return std::nullopt;
  }
  const Scores* spread = other_version ? &*other_version : &*coarse;
  const Eigen::Vector2d best_moved = best->centre_px - centre;
  const double apart = TagEdgePx(as_detection) / 3;
  double runner_up = -1;
  for (int y = 0; y < spread->map.rows; ++y) {
    const float* row = spread->map.ptr<float>(y);
    for (int x = 0; x < spread->map.cols; ++x) {
      const Eigen::Vector2d moved(x - search, y - search);
      if ((moved - best_moved).norm() > apart) runner_up = std::max(runner_up, double(row[x]));
    }
  }
  best->lead = best->score - runner_up;
  if (!(best->lead >= options.min_lead)) return std::nullopt;
  // Which tag the pixels show: the same placement scored with each rival's cells (the
  // subject's other tags) and with the data bits greyed out (any tag smeared beyond
  // reading). A match the tag's own bits do not explain better than those is not this tag.
  double rival = -1;
  std::vector<const cv::Mat*> others = {&pattern.blank};
  for (const TagPattern* r : rivals) others.push_back(&r->image);
  for (const cv::Mat* other : others) {
    const PlacedTag placed =
        PlaceTag(smoothed(*other), pattern, outline_px, centre, best_turn, direction, best_smear);
    const cv::Rect at(best_at, placed.image.size());
    if ((at & frame) != at) return std::nullopt;
    grey(at).convertTo(grey_roi, CV_32F, 1.0 / 255);
    rival = std::max(rival, MaskedNcc(grey_roi, placed.image, placed.mask));
  }
  best->identity_margin = best->score - rival;
  if (!(best->identity_margin > 0)) return std::nullopt;
  return best;
}

}  // namespace gaitkit
