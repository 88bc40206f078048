#include "gaitkit/track/color_marker_tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "gaitkit/detect/smear_matting.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

void ColorTrackerOptions::Check() const {
  gaitkit::Check(px_per_m > 0, "tracker: the image scale (px per m) must be > 0");
  gaitkit::Check(window_px > 0 && gate_px > 0 && link_tolerance > 0 && fps > 0 && max_speed_m_s > 0,
                 "tracker: window, gate, link tolerance, fps and max speed must be > 0");
}

namespace {
// Dots narrower than this (px) are thresholded without the opening (see the constructor).
constexpr double kNoOpeningBelowPx = 6;
// A marker's expected size from its own clean blobs (ExpectedAreaPx): the last this many, and
// no fewer than this many before they count.
constexpr int kSizeSamples = 31, kMinSizeSamples = 10;
// A marker's colour from its clean blobs (AddColourSample): no fewer than this many (a dot's
// colour, unlike its size, does not depend on how it is seen).
constexpr int kMinColourSamples = 3;
// A smear found by FindSmear: the confidence it is given, and the least α mass (÷ the dot's
// area) of a whole one (FindSmear).
constexpr double kSmearConfidence = 0.9, kWholeSmearMass = 0.7;
}  // namespace

ColorMarkerTracker::ColorMarkerTracker(std::vector<MarkerSpec> markers,
                                       std::vector<std::vector<double>> link_lengths_m,
                                       const ColorTrackerOptions& options,
                                       std::vector<double> nominal_hue)
    : markers_(std::move(markers)),
      nominal_hue_(std::move(nominal_hue)),
      options_(options),
      states_(markers_.size()),
      ambiguous_frames_(markers_.size(), 0),
      shared_blob_frames_(markers_.size(), 0) {
  options_.Check();
  if (nominal_hue_.empty()) {
    for (const MarkerSpec& m : markers_) nominal_hue_.push_back(m.color ? m.color->hue : 0.0);
  }
  Check(nominal_hue_.size() == markers_.size(), "tracker: one nominal hue per marker is needed");
  link_px_ = std::move(link_lengths_m);
  for (auto& row : link_px_) {
    for (double& d : row) d *= options_.px_per_m;
  }
  // Area gates from the marker size at this scale: a quarter of a dot (partly hidden) up to a
  // dot smeared over a few diameters by motion blur.
  double diameter_px = 0;
  for (const MarkerSpec& m : markers_) {
    Check(m.color.has_value(), "tracker: marker '" + m.name + "' has no colour rule");
    diameter_px = std::max(diameter_px, m.size_m * options_.px_per_m);
  }
  diameter_px_ = diameter_px;
  const double area = std::numbers::pi * diameter_px * diameter_px / 4;
  blob_options_.expected_area_px = area;
  blob_options_.min_area_px = std::max(4.0, 0.2 * area);
  // A dot smeared by the exposure covers up to its diameter times the smear more: the smear
  // is at most one maximal step between frames (the shutter is open at most a frame), so a
  // fast foot at a low frame rate with a long exposure (issue 12: 30-45 px a frame) is kept.
  max_step_px_ = options_.max_speed_m_s / options_.fps * options_.px_per_m;
  blob_options_.max_area_px = 4 * area + diameter_px * max_step_px_;
  blob_options_.min_circularity = 0.35;
  // A dot under 6 px across thresholds to a blob 2-4 px wide (H.264 halves the chroma), which
  // the 3 × 3 opening erases: on the 4.5-4.9 px dots of the seed-12 scenes it removed 5-12 % of
  // the wholly visible ones. Without it, specks of the marker's colour survive, so the area
  // gate rises to 0.4 of a dot (6-8 px; whole dots there threshold to 8 px or more in 99 %).
  if (diameter_px < kNoOpeningBelowPx) {
    blob_options_.opening_px = 0;
    blob_options_.min_area_px = std::max(4.0, 0.4 * area);
  }
  PelvisPartners();
  LowerLegJoints();
}

// The joints two links or more below the hip in the legs' chain (the ankle and the foot of a
// bird's), which stand below the hips in any walking posture (HipsAboveFeet). The legs share
// one chain, so a leg whose hip marker is missing has its lower joints known as well.
void ColorMarkerTracker::LowerLegJoints() {
  const std::size_t n = markers_.size();
  below_knee_.assign(n, false);
  std::optional<int> hip_frame;
  for (std::size_t h = 0; h < n; ++h) {
    if (hip_[h]) hip_frame = std::min(hip_frame.value_or(markers_[h].frame), markers_[h].frame);
  }
  for (std::size_t k = 0; k < n && hip_frame; ++k)
    below_knee_[k] = markers_[k].offset_m.isZero() && markers_[k].frame >= *hip_frame + 2;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      if (!below_knee_[i] || !below_knee_[k] || link_px_[i][k] <= 0) continue;
      const double link_m = link_px_[i][k] / options_.px_per_m;
      if (shortest_lower_link_m_ == 0 || link_m < shortest_lower_link_m_)
        shortest_lower_link_m_ = link_m;
    }
  }
}

// The hips: a joint-centre marker (no offset) linked to the next chain frame and to no earlier
// one, i.e. the first linked joint of its leg; two such on different legs at the same chain
// frame are one pelvis seen from two sides. In the rendered scenes (24 of them, seeds 12 and
// 99) the two hips lie at most 0.53 of a femur apart in the image (the depth between the legs
// seen in perspective), so one femur (about twice that) bounds them.
void ColorMarkerTracker::PelvisPartners() {
  const std::size_t n = markers_.size();
  pelvis_partner_.assign(n, -1);
  pelvis_max_px_.assign(n, 0);
  std::vector<double> femur_px(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!markers_[i].offset_m.isZero()) continue;
    bool proximal_link = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (link_px_[i][k] <= 0) continue;
      if (markers_[k].frame == markers_[i].frame + 1) femur_px[i] = link_px_[i][k];
      if (markers_[k].frame < markers_[i].frame) proximal_link = true;
    }
    if (proximal_link) femur_px[i] = 0;
  }
  hip_.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) hip_[i] = femur_px[i] > 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || femur_px[i] <= 0 || femur_px[j] <= 0 || markers_[i].leg == markers_[j].leg ||
          markers_[i].frame != markers_[j].frame)
        continue;
      pelvis_partner_[i] = static_cast<int>(j);
      pelvis_max_px_[i] = std::max(femur_px[i], femur_px[j]);
    }
  }
}

namespace {
// A marker lost for kLongLostFrames or more with nothing to search near is looked for in the
// whole frame every kLostSearchEveryFrames frames; lost for less, every frame. Over the 60
// bird stress scenes (seeds 12, 7, 3, 21, 33) the skipped frames of markers lost for under 15
// held 94 of the 110 wholly visible markers skipped so; on the bench clip `track` took the
// same time (3.36-3.70 s against 3.37-3.78 s).
constexpr int kLostSearchEveryFrames = 2, kLongLostFrames = 15;
// A marker seen within this many frames is known to lie within a maximal step per frame of
// where it was (PlacedElsewhere); the motion prediction is kept as long (Track).
constexpr int kRecentFrames = 3;
}  // namespace

// Another candidate that passed every gate, lies a marker diameter or more from the best (so
// it is not a piece of the same smeared or cut dot), and is no more than a diameter (at least
// 3 px) further from the prediction, makes the frame ambiguous.
bool ColorMarkerTracker::Ambiguous(const std::vector<std::pair<double, const ColorBlob*>>& passed,
                                   const ColorBlob& best, double best_score) const {
  const double margin = std::max(3.0, diameter_px_);
  for (const auto& [score, blob] : passed) {
    if (blob == &best) continue;
    if ((blob->centre_px - best.centre_px).norm() < diameter_px_) continue;
    if (score - best_score <= margin) return true;
  }
  return false;
}

std::vector<TrackedMarker> ColorMarkerTracker::Track(const cv::Mat& bgr) {
  // Only the pixels a search reads are turned into HSV: the windows around the predictions,
  // or the whole frame once when some marker needs it. The whole-frame conversion alone costs
  // about as much as decoding a 720p frame.
  if (hsv_.size() != bgr.size()) hsv_.create(bgr.size(), CV_8UC3);
  bool whole_frame_converted = false;
  auto convert = [&](const cv::Rect& roi) {
    if (whole_frame_converted) return;
    if (roi.empty()) {
      cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
      whole_frame_converted = true;
      return;
    }
    const cv::Rect clipped = roi & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (clipped.empty()) return;
    cv::Mat window = hsv_(clipped);
    cv::cvtColor(bgr(clipped), window, cv::COLOR_BGR2HSV);
  };
  std::vector<TrackedMarker> out(markers_.size());
  std::vector<bool> predicted(markers_.size(), false);  // placed near its own prediction
  std::vector<double> placed_hue(markers_.size(), 0.0);  // the mean hue of its blob
  std::vector<double> clean_mass_now(markers_.size(), -1.0);  // of a clean blob placed
  std::vector<std::optional<cv::Vec3d>> clean_bgr_now(markers_.size());
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    State& st = states_[i];
    // Constant-velocity prediction; its uncertainty grows with the speed (a swinging foot
    // accelerates hard) and is wide when only one earlier position is known.
    std::optional<Eigen::Vector2d> prediction;
    double gate = options_.gate_px;
    if (st.last && st.missed == 0 && st.before_last) {
      const Eigen::Vector2d velocity = *st.last - *st.before_last;
      prediction = *st.last + velocity;
      gate += velocity.norm();
    } else if (st.last && st.missed < kRecentFrames) {
      prediction = *st.last;
      gate += max_step_px_ * (st.missed + 1);
    }
    // First the window around the prediction; when nothing fits there (a foot leaving the
    // ground accelerates by tens of pixels a frame), a wider search accepting anything within
    // one maximal step of the prediction. The wider search is the disc a neighbour already
    // placed this frame allows (a knee lies within a femur of the hip), else the whole frame;
    // a marker long lost with no placed neighbour (the dove's far hip, behind the body) gets
    // the whole frame only every kLostSearchEveryFrames frames (kLongLostFrames), since that
    // search costs several times a decoded frame.
    // A neighbour placed this frame, or else one seen in the previous frame (then the disc
    // also allows for one maximal step).
    std::optional<cv::Rect> neighbour_roi;
    // Where marker j is known to be: placed this frame, or else seen in the last one (then
    // within one maximal step of there, the slack).
    struct Known {
      Eigen::Vector2d centre;
      double slack_px;
    };
    auto known = [&](std::size_t j) -> std::optional<Known> {
      if (j < i && out[j].visible) return Known{out[j].pixel, 0.0};
      if (j > i && states_[j].last && states_[j].missed == 0)
        return Known{*states_[j].last, max_step_px_};
      return std::nullopt;
    };
    // The square around marker j holding every point within `reach_px` of it.
    auto around = [&](std::size_t j, double reach_px) -> std::optional<cv::Rect> {
      const std::optional<Known> k = known(j);
      if (!k) return std::nullopt;
      const int w = static_cast<int>(reach_px + k->slack_px + options_.window_px);
      return cv::Rect(static_cast<int>(k->centre.x()) - w, static_cast<int>(k->centre.y()) - w,
                      2 * w, 2 * w);
    };
    for (std::size_t j = 0; j < markers_.size() && !neighbour_roi; ++j) {
      if (link_px_[i][j] > 0)
        neighbour_roi = around(j, link_px_[i][j] * (1 + options_.link_tolerance));
    }
    // A hip with no link neighbour to go by has its pelvis partner: a candidate further from
    // the other hip than the pelvis check below allows is refused anyway, so the search need
    // not reach beyond that disc. The dove's far hip, hidden behind the body all trial, was
    // otherwise searched for in the whole frame every second frame: ~0.3 CPU-s of 600 frames
    // at 720p (bench/speed.sh).
    if (const int j = pelvis_partner_[i]; !neighbour_roi && j >= 0)
      neighbour_roi = around(static_cast<std::size_t>(j), pelvis_max_px_[i]);
    const ColorBlob* best = nullptr;
    bool ambiguous = false;
    std::vector<ColorBlob> blobs;
    // Followed without a gap for a while, so its constant-velocity prediction is tight.
    const bool on_own_track = prediction && st.missed == 0 && st.before_last &&
                              st.found_streak >= kRecentFrames;
    for (int attempt = 0; attempt < 2 && !best; ++attempt) {
      cv::Rect roi;  // empty: the whole frame
      if (prediction && attempt == 0) {
        const int w = static_cast<int>(gate + options_.window_px);
        roi = cv::Rect(static_cast<int>(prediction->x()) - w, static_cast<int>(prediction->y()) - w,
                       2 * w, 2 * w);
      } else if (prediction) {
        gate = std::max(
            gate, max_step_px_ * (st.missed + 1));
        if (neighbour_roi) roi = *neighbour_roi;
      } else if (attempt == 1) {
        break;  // already searched
      } else if (neighbour_roi) {
        roi = *neighbour_roi;
      } else if (st.last.has_value() || st.missed > 0) {
        if (st.missed >= kLongLostFrames && (st.missed + 1) % kLostSearchEveryFrames != 0) break;
      }
      convert(roi);
      ColorBlobOptions blob_options = blob_options_;
      blob_options.expected_area_px = ExpectedAreaPx(i);
      blobs = DetectColorBlobs(hsv_, *markers_[i].color, blob_options, roi);
      double best_score = 1e18;
      std::vector<std::pair<double, const ColorBlob*>> passed;
      for (const ColorBlob& b : blobs) {
        if (b.confidence < options_.min_confidence) continue;
        if (prediction && (b.centre_px - *prediction).norm() > gate) continue;
        // A neighbour already placed this frame must sit at the right distance.
        bool consistent = true;
        for (std::size_t j = 0; j < i && consistent; ++j) {
          if (link_px_[i][j] <= 0 || !out[j].visible) continue;
          const double d = (b.centre_px - out[j].pixel).norm();
          consistent = std::abs(d - link_px_[i][j]) <= options_.link_tolerance * link_px_[i][j];
        }
        // Colours assigned jointly: a blob whose hue lies nearer another marker's colour is
        // that marker's (or a blend at its rim), not this one's (seed-99 scene 9: a hidden
        // red ankle followed a magenta foot's blob 130 px off for eight frames). Unless the
        // blob is where this marker's own motion puts it, followed for kRecentFrames frames
        // or more: learned gates of near colours can drift within a few hue units of each
        // other, and then the hue alone does not say whose a dot is (seed-33 stress_05: a red
        // hip refused its own blob, 0.3 px from its prediction, as a hidden magenta foot's).
        if (NearerOtherColour(i, b, out) &&
            !(on_own_track && (b.centre_px - *prediction).norm() <= options_.gate_px))
          continue;
        // One pelvis: the other leg's hip, placed this frame or else seen in the last one (on
        // top of the link checks above, never instead of them).
        if (const int j = pelvis_partner_[i]; j >= 0) {
          if (const std::optional<Known> k = known(static_cast<std::size_t>(j)))
            consistent = consistent &&
                         (b.centre_px - k->centre).norm() <= pelvis_max_px_[i] + k->slack_px;
        }
        // A hip stands above the floor (HipsAboveFeet): refused here, the blob is left free
        // for the foot whose colour it may be.
        consistent = consistent && !(hip_[i] && BelowTheHipsFloor(i, b.centre_px));
        if (!consistent) continue;
        const double score = prediction ? (b.centre_px - *prediction).norm() : -b.confidence;
        passed.emplace_back(score, &b);
        if (score < best_score) best_score = score, best = &b;
      }
      if (best && prediction) ambiguous = Ambiguous(passed, *best, best_score);
    }
    // No blob of its colour: the dot may be smeared past its colour gate (FindSmear). Only for
    // a marker with a prediction (seen within the last 3 frames), so that its motion since
    // then says where and which way.
    std::optional<Eigen::Vector2d> smear;
    if (!best && !ambiguous && prediction && st.colour_bgr) {
      // One maximal step around the prediction at most: after a gap the gate grows a step a
      // missed frame, and a median box over a window three steps wide (nearly a 720p frame)
      // made `track` 9 % slower on the bench clip for the far leg's frequent misses.
      const int w = static_cast<int>(std::min(gate, max_step_px_) + options_.window_px);
      cv::Rect roi(static_cast<int>(prediction->x()) - w, static_cast<int>(prediction->y()) - w,
                   2 * w, 2 * w);
      if (neighbour_roi) roi &= *neighbour_roi;
      roi &= cv::Rect(0, 0, bgr.cols, bgr.rows);
      // (An empty window is no search: DetectSmears reads an empty roi as the whole frame.)
      if (!roi.empty()) smear = FindSmear(bgr, i, roi, *prediction, gate, out);
    }
    if (ambiguous) {
      // Two candidates of the marker's colour agree with its motion and its links about as
      // well: report none rather than a guess (the fit bridges the frame).
      ++ambiguous_frames_[i];
      best = nullptr;
    }
    if (best) {
      st.found_streak = st.missed == 0 ? st.found_streak + 1 : 1;
      // A marker found again after a gap (or for the first time) has no motion to agree with
      // yet: its blob may be a fringe of another colour (the seed-99 calibration scenes' only
      // confident points beyond 3 px were such, a far hip hidden behind the body picked up in
      // the whole frame). Below 0.5 until a second frame follows it; when that one is
      // confident, the first gets its own confidence back in hindsight (previous_confidence):
      // over the 18 stress scenes at hand, wholly visible markers given >= 0.5 94.0 -> 95.4 %,
      // near-leg markers found 95.7 -> 96.5 %, confident points beyond 3 px 6 -> 5 (with
      // blobs at the image border given no completeness, color_blob_detector.cc; without that
      // a foot entering the view at 125 px a frame became one more).
      // Nor does a blob whose hue lies about as near another marker's colour as its own: it
      // may be that marker, or a blend at its rim (seed-7 scene 10: a magenta foot entering
      // the view, hue 174 between its gate's 168 and a red ankle's 179, was taken for the
      // ankle, out of view, and reported 40-53 px off with confidence 1).
      const double own = BetweenColours(i, *best) || LongerThanItsMotion(i, *best)
                             ? std::min(best->confidence, kNotConfident)
                             : best->confidence;
      const double confidence =
          st.found_streak < 2 ? std::min(own, kNotConfident) : own;
      if (st.found_streak == 1) st.first_confidence = own;
      out[i] = {true, best->centre_px, confidence};
      placed_hue[i] = best->mean_hue;
      if (best->point_symmetric && prediction && st.found_streak >= 3) {
        clean_mass_now[i] = best->colour_mass_px / blob_options_.expected_area_px;
        const cv::Point c(static_cast<int>(std::lround(best->centre_px.x())),
                          static_cast<int>(std::lround(best->centre_px.y())));
        const cv::Rect core = cv::Rect(c.x - 1, c.y - 1, 3, 3) & cv::Rect(0, 0, bgr.cols, bgr.rows);
        if (!core.empty()) {
          const cv::Scalar m = cv::mean(bgr(core));
          clean_bgr_now[i] = cv::Vec3d(m[0], m[1], m[2]);
        }
      }
      predicted[i] = prediction.has_value();
      st.before_last = st.missed == 0 ? st.last : std::nullopt;
      st.last = best->centre_px;
      st.missed = 0;
    } else if (smear) {
      // Confident as a blob is, from the second frame of a streak: after a gap, under 0.5 until
      // the next frame finds the marker again confidently (then in hindsight; over the 36 bird
      // stress scenes 14 such, all within 2 px).
      st.found_streak = st.missed == 0 ? st.found_streak + 1 : 1;
      if (st.found_streak == 1) st.first_confidence = kSmearConfidence;
      out[i] = {true, *smear, st.found_streak >= 2 ? kSmearConfidence : kNotConfident};
      placed_hue[i] = markers_[i].color->hue;
      predicted[i] = true;
      st.before_last = st.missed == 0 ? st.last : std::nullopt;
      st.last = *smear;
      st.missed = 0;
    } else {
      ++st.missed;
    }
  }
  // The heights of the hips, ankles and feet placed (none without height_m): the checks
  // below only unplace markers, so they hold for the floor's update after them.
  std::vector<std::optional<double>> height(out.size());
  for (std::size_t k = 0; k < out.size() && options_.height_m; ++k) {
    if (out[k].visible && (hip_[k] || below_knee_[k]))
      height[k] = options_.height_m(k, out[k].pixel);
  }
  HipsAboveFeet(height, &out);
  ResolveSharedBlobs(&out, predicted);
  ResolveLinkConflicts(&out);
  ClaimableByMissing(placed_hue, &out);
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out[k].visible && below_knee_[k] && height[k])
      floor_m_ = floor_m_ ? std::min(*floor_m_, *height[k]) : *height[k];
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].visible && clean_mass_now[i] >= 0) AddSizeSample(&states_[i], clean_mass_now[i]);
    if (out[i].visible && clean_bgr_now[i]) AddColourSample(&states_[i], *clean_bgr_now[i]);
  }
  // A first detection followed by a confident second one (the motion then agrees) gets its
  // own confidence back in hindsight: TrackVideo rewrites the previous frame's row.
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].visible && states_[i].found_streak == 2 && out[i].confidence >= 0.5)
      out[i].previous_confidence = states_[i].first_confidence;
  }
  return out;
}

// A dot smeared by the exposure is at most as long as its path over one frame (the shutter
// is open at most that long) plus its own width; the blob's length along its major axis, from
// its SDs as for a uniform smear (L² = 12 (major² - minor²)), beyond that by more than half a
// diameter holds something else as well: a trail or a second dot of the colour, which pulls
// its centroid off (seed-3 scene 11: a foot's smear joined by the encoder's trail behind it,
// 23 px long after a 6.7 px step, 7 px off with confidence 1; over the 30 stress scenes at
// hand no wholly visible confident blob came within that margin). Known only for a marker
// found in the frame before.
bool ColorMarkerTracker::LongerThanItsMotion(std::size_t i, const ColorBlob& blob) const {
  const State& st = states_[i];
  if (!st.last || st.missed != 0) return false;
  const double step_px = (blob.centre_px - *st.last).norm();
  const double length_px = std::sqrt(
      12 * std::max(0.0, blob.major_sd_px * blob.major_sd_px - blob.minor_sd_px * blob.minor_sd_px));
  return length_px > step_px + 1.5 * diameter_px_;
}

// A dot seen obliquely, or on the far leg (further from the camera than the walking plane the
// scale is for), covers less than the scale's disc: the committed seed-12 stress_05's far
// ankle and foot (13.7 px dots) showed 0.6 of its colour mass and 0.73 of its width in every
// frame, point-symmetric and within 0.2 px of their centres, and were all given confidence 0
// as if cut by an occluder (125 wholly visible points). So a marker whose clean blobs (point-
// symmetric, followed by its motion for 3 frames or more) have been lighter is expected that
// size: the median of the last kSizeSamples, once kMinSizeSamples are in, from 0.4 of the
// scale's area up; within 0.9 of it the scale's area stands. A cut dot stays lighter than its
// own marker's clean ones, and lopsided, so it is still found incomplete.
void ColorMarkerTracker::AddSizeSample(State* st, double mass_ratio) {
  std::deque<double>& samples = st->clean_mass_ratio;
  samples.push_back(mass_ratio);
  if (static_cast<int>(samples.size()) > kSizeSamples) samples.pop_front();
  if (static_cast<int>(samples.size()) < kMinSizeSamples) return;
  std::vector<double> sorted(samples.begin(), samples.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  st->expected_area_share = median >= 0.9 ? 1.0 : std::max(0.4, median);
}

// The colour a smear mixes with the background: the median BGR at the centre of the marker's
// clean blobs (point-symmetric, followed by its motion for 3 frames or more: the whole dot in
// view, not a fringe), per channel over the last kSizeSamples.
void ColorMarkerTracker::AddColourSample(State* st, const cv::Vec3d& bgr) {
  std::deque<cv::Vec3d>& samples = st->clean_bgr;
  samples.push_back(bgr);
  if (static_cast<int>(samples.size()) > kSizeSamples) samples.pop_front();
  if (static_cast<int>(samples.size()) < kMinColourSamples) return;
  cv::Vec3d median;
  std::vector<double> channel(samples.size());
  for (int c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < samples.size(); ++k) channel[k] = samples[k][c];
    std::nth_element(channel.begin(), channel.begin() + channel.size() / 2, channel.end());
    median[c] = channel[channel.size() / 2];
  }
  st->colour_bgr = median;
}

// A dot moving 30-140 px a frame under a 5-10 ms shutter is a streak whose pixels mix its
// colour with the floor's, outside its colour gate (seed-12 stress_02: a blue foot, gate hue
// 121 ± 6, smeared over a brown floor to hue 127-131, missed for two frames of each swing at
// 30 fps; its first streak shows 0.53 of the dot, so it stays missed, and the next then has no
// seen frame before it). Found by matting (smear_matting.h) in the window around the prediction, a streak is
// taken only when all of these hold, so that it is the whole dot and nothing else:
//  - within the gate of the motion prediction, and at the right distance from the neighbours
//    placed this frame (as a blob is);
//  - its α mass 0.7-1.5 of the dot's area (ExpectedAreaPx): the shutter spreads the dot's
//    colour, it does not add or remove any. A lighter streak has lost part of its length (to
//    the leg in front of it, or where the median box took the leg for the background), and
//    its centre lies toward the rest: over the 36 bird stress scenes (seed 12, unseen 7 and 3),
//    streaks of mass 0.4-0.7 were 87 % within 2 px (12 of 90 beyond, up to 56 px), of 0.7 and
//    more 45 of 45 (at most 2.0 px);
//  - as wide as the dot (its SD across 0.6-1.5 of a disc's), its pixels' colour off the
//    marker's line by at most 0.2 of the contrast (the good ones: 0.19 at most);
//  - moving: a step a frame since the marker was last seen of at least a diameter, a length of
//    at least a diameter and no more than that step plus 1.5 diameters (LongerThanItsMotion),
//    and its axis within 26° of the step's direction (the good ones: within 16°). A dot at rest is not
//    smeared; if its colour gate misses it, matting is no better guide.
// Two or more such streaks apart by a diameter: none (as Ambiguous).
std::optional<Eigen::Vector2d> ColorMarkerTracker::FindSmear(const cv::Mat& bgr, std::size_t i,
                                                             const cv::Rect& roi,
                                                             const Eigen::Vector2d& prediction,
                                                             double gate,
                                                             const std::vector<TrackedMarker>& out) {
  const State& st = states_[i];
  const double area = ExpectedAreaPx(i);
  const double diameter = 2 * std::sqrt(area / std::numbers::pi);
  SmearOptions options;
  options.dot_diameter_px = diameter;
  std::vector<Eigen::Vector2d> passed;
  for (const Smear& s : DetectSmears(bgr, *st.colour_bgr, roi, options)) {
    const double mass = s.alpha_mass_px / area, width = s.minor_sd_px / (0.25 * diameter);
    const Eigen::Vector2d motion = s.centre_px - *st.last;
    const double step = motion.norm() / (st.missed + 1);  // per frame, over a gap too
    const double length = std::sqrt(12 * std::max(0.0, s.major_sd_px * s.major_sd_px -
                                                       s.minor_sd_px * s.minor_sd_px));
    if ((s.centre_px - prediction).norm() > gate) continue;
    if (mass < kWholeSmearMass || mass > 1.5 || width < 0.6 || width > 1.5) continue;
    if (s.off_axis > 0.2) continue;
    if (step < diameter || length < diameter || length > step + 1.5 * diameter) continue;
    if (std::abs(s.axis.dot(motion)) < 0.9 * motion.norm()) continue;
    bool consistent = true;
    for (std::size_t j = 0; j < i && consistent; ++j) {
      if (link_px_[i][j] <= 0 || !out[j].visible) continue;
      const double d = (s.centre_px - out[j].pixel).norm();
      consistent = std::abs(d - link_px_[i][j]) <= options_.link_tolerance * link_px_[i][j];
    }
    if (!consistent) continue;
    bool same = false;
    for (const Eigen::Vector2d& p : passed) same = same || (p - s.centre_px).norm() < diameter;
    if (!same) passed.push_back(s.centre_px);
  }
  if (passed.size() != 1) return std::nullopt;
  return passed.front();
}

double ColorMarkerTracker::ExpectedAreaPx(std::size_t i) const {
  const double nominal = blob_options_.expected_area_px;
  const double share = states_[i].expected_area_share;
  return share == 1.0 ? nominal : nominal * share;
}

bool ColorMarkerTracker::OneNominalColour(std::size_t i, std::size_t k) const {
  return HueDistance(nominal_hue_[k], nominal_hue_[i]) <= markers_[i].color->hue_tol;
}

bool ColorMarkerTracker::BetweenColours(std::size_t i, const ColorBlob& blob) const {
  // Nearer its own colour by less than a quarter of the two distances' sum, i.e. more than
  // 3/8 of the way to the other: against a neighbour 15 hue units away (the closest of the
  // stress suite's hue sets) a blob within 5.6 of its own hue passes. The margin was the
  // smallest that caught the seed-7 scene-10 ankle (40 % of the way): on the 18 stress
  // scenes at hand (seeds 12 and 7) confident points beyond 3 px went 11 -> 6, wholly visible
  // markers given >= 0.5 94.34 -> 94.02 %. Markers the subject file gives (nearly) one colour
  // are told apart by position only, so they do not count here.
  constexpr double kColourMargin = 0.25;
  const ColorRule& mine = *markers_[i].color;
  const double own = HueDistance(blob.mean_hue, mine.hue);
  for (std::size_t k = 0; k < markers_.size(); ++k) {
    if (k == i || OneNominalColour(i, k)) continue;
    const double other = HueDistance(blob.mean_hue, markers_[k].color->hue);
    if (other - own < kColourMargin * (other + own)) return true;
  }
  return false;
}

// Colours assigned jointly, once every marker is placed: a blob whose hue lies inside the gate
// of another marker that was placed nowhere this frame may be that marker's, whichever gate
// found it, and is not confident. Gates learned from a video can drift together: seed-3 scene
// 8 (CRF 29, 5.8 px dots) learned a red hip at hue 175 and a magenta foot at 170, and the hip,
// unplaced, was taken for the foot (out of view) and reported 155 px off with confidence 1. A
// marker placed elsewhere accounts for itself, so two near colours both in view stay
// confident. Markers the subject file gives (nearly) one colour are exempt, as in
// BetweenColours.
void ColorMarkerTracker::ClaimableByMissing(const std::vector<double>& placed_hue,
                                            std::vector<TrackedMarker>* out) {
  for (std::size_t i = 0; i < out->size(); ++i) {
    TrackedMarker& m = (*out)[i];
    if (!m.visible) continue;
    for (std::size_t k = 0; k < out->size(); ++k) {
      if (k == i || (*out)[k].visible || OneNominalColour(i, k)) continue;
      const ColorRule& theirs = *markers_[k].color;
      if (HueDistance(placed_hue[i], theirs.hue) > theirs.hue_tol) continue;
      // Seen lately too far away to be there (every marker is searched by now).
      if (PlacedElsewhere(k, out->size(), m.pixel, *out)) continue;
      m.confidence = std::min(m.confidence, kNotConfident);
      State& st = states_[i];
      if (st.found_streak == 1) st.first_confidence = std::min(st.first_confidence, m.confidence);
      break;
    }
  }
}

// A marker whose own blob lies elsewhere does not claim this one, however near its colour: on
// a small dot after H.264 the colour blends with what lies around it (seed-3 scene 8, CRF 29:
// a magenta foot on a brown floor at hue 174, nearer the red hip's 175 on the grey body than
// its own 170), and a far foot standing in plain view was refused for 30 frames while the hip
// was placed 150 px above it.
bool ColorMarkerTracker::NearerOtherColour(std::size_t i, const ColorBlob& blob,
                                           const std::vector<TrackedMarker>& out) const {
  auto distance = [&](std::size_t k) { return HueDistance(blob.mean_hue, markers_[k].color->hue); };
  const double own = distance(i);
  for (std::size_t k = 0; k < markers_.size(); ++k) {
    if (k != i && distance(k) < own && !PlacedElsewhere(k, i, blob.centre_px, out)) return true;
  }
  return false;
}

// Marker k is placed this frame (before marker i) further than a fringe's reach from `at`, or
// was seen in the last kRecentFrames frames further than a maximal step per frame since and
// that reach, or is a hip and `at` by the floor: it cannot be there. The frames since count this one for a marker after
// i (not searched yet) or one not found in it. Unseen for longer, it may be anywhere. Seed-33
// stress_05 (CRF 29, 4 px dots) learned a red hip at hue 176 and a magenta foot at 168.5: the
// hip's own blob, 0.3 px from its prediction at hue 171.7, was refused as the foot's (hidden
// two frames, last seen 127 px away, 67 px a frame at most), and the hip, lost, then took
// the foot's ghost 100 px below for six frames with confidence 0.9-1.
bool ColorMarkerTracker::PlacedElsewhere(std::size_t k, std::size_t i, const Eigen::Vector2d& at,
                                         const std::vector<TrackedMarker>& out) const {
  // Nor is a hip ever this near the floor (HipsAboveFeet): seed-33 stress_09's magenta far
  // foot, swinging into view, was refused for four frames as the red hip's, hidden all along.
  if (hip_[k] && BelowTheHipsFloor(k, at)) return true;
  const double reach_px = FringeReachPx();
  if (k < i && out[k].visible) return (out[k].pixel - at).norm() > reach_px;
  const State& st = states_[k];
  const int frames_since = st.missed + (k < i ? 0 : 1);
  return st.last && frames_since <= kRecentFrames &&
         (*st.last - at).norm() > max_step_px_ * frames_since + reach_px;
}

// Marker k is reported not visible this frame after all, and the state it moved to is undone
// (it counts as missed).
void ColorMarkerTracker::Unplace(std::size_t k, std::vector<TrackedMarker>* out) {
  (*out)[k].visible = false;
  (*out)[k].confidence = 0;
  State& st = states_[k];
  st.last = st.before_last, st.before_last.reset();
  st.missed = 1;
  st.found_streak = 0;
  ++shared_blob_frames_[k];
}

// A marker is checked while it is placed only against the neighbours placed before it (see
// Track); a later one (a knee against its ankle) is checked here. Two neighbours on one rigid
// segment at the wrong distance cannot both be right: the one followed for fewer frames is
// dropped (stress_08: a hidden far knee picked up on a speck 200 px from its leg, and followed
// by its own motion while its hip stayed hidden). A tie drops the less confident one.
void ColorMarkerTracker::ResolveLinkConflicts(std::vector<TrackedMarker>* out) {
  for (std::size_t i = 0; i < out->size(); ++i) {
    for (std::size_t j = i + 1; j < out->size(); ++j) {
      TrackedMarker &a = (*out)[i], &b = (*out)[j];
      if (link_px_[i][j] <= 0 || !a.visible || !b.visible) continue;
      const double d = (a.pixel - b.pixel).norm();
      if (std::abs(d - link_px_[i][j]) <= options_.link_tolerance * link_px_[i][j]) continue;
      const int si = states_[i].found_streak, sj = states_[j].found_streak;
      const std::size_t k = si != sj ? (si < sj ? i : j) : (a.confidence < b.confidence ? i : j);
      Unplace(k, out);
    }
  }
}

// A hip stands above the lower leg: above every ankle and foot placed this frame, and at least
// a tarsometatarsus above the lowest any of them has been (the floor, in the walking plane,
// whose Y is up). A hip candidate nearer the floor is refused while it is searched for
// (BelowTheHipsFloor); a hip placed below an ankle or foot of its frame is on something else
// and is reported not visible here.
// Over the 60 bird stress scenes of seeds 12, 7, 3, 21 and 33 every hip placed below an ankle
// or foot of that frame was the wrong one (13 frames, 120-420 px off; the ankles and feet
// within 3 px), and so was every hip within half a tarsometatarsus of the floor (11 frames;
// seed-33 stress_05: the far hip, hidden all trial, found on a feeder post's orange core at
// the floor after the bird had left the view, 200-240 px off with confidence 0.95). Correct
// hips stood 2.8 tarsometatarsi or more above the floor, and the real ostrich run's pelvis
// (../shared/data/ostrich_rankin2016) 1.09-1.23 m over a 0.426 m tarsometatarsus (2.6-2.9):
// one leaves room for a deep crouch.
bool ColorMarkerTracker::BelowTheHipsFloor(double height_m) const {
  return floor_m_ && height_m < *floor_m_ + shortest_lower_link_m_;
}

bool ColorMarkerTracker::BelowTheHipsFloor(std::size_t i, const Eigen::Vector2d& pixel) const {
  if (!options_.height_m || !floor_m_) return false;
  const std::optional<double> h = options_.height_m(i, pixel);
  return h && BelowTheHipsFloor(*h);
}

void ColorMarkerTracker::HipsAboveFeet(const std::vector<std::optional<double>>& height,
                                       std::vector<TrackedMarker>* out) {
  for (std::size_t i = 0; i < out->size(); ++i) {
    if (!hip_[i] || !height[i]) continue;
    bool below = BelowTheHipsFloor(*height[i]);  // a smear is not checked while searched for
    for (std::size_t k = 0; k < out->size() && !below; ++k)
      below = below_knee_[k] && height[k] && *height[k] > *height[i];
    if (below) Unplace(i, out);
  }
}

// Joint assignment (issue 12: no confident wrong point): two markers placed on one blob (their
// centres within a marker diameter) cannot both be right. A colour fringe of one marker can
// pass another's gate where two hues blend, or ring beside it: H.264 halves the chroma
// resolution, so a fringe reaches a chroma sample (2 px) further (seed-3 scene 8, CRF 29: an
// orange ring under a 5.8 px blue foot dot, 5.9 px from its centre, taken up by the hidden far
// hip at confidence 0.54, 185 px from the hip). So a marker just found, with no motion to
// agree with, is not placed within a diameter and 2 px of another; two markers both followed
// by their motion are told apart down to a diameter (the near and far leg crossing). A marker
// hidden for long (the far hip behind the body) is looked for in the whole frame, where such
// a fringe may be the only candidate. The marker that followed its own motion prediction
// keeps the blob; with both or neither predicted, the more confident keeps it. The other is
// reported not visible, and the state it moved to is undone (it counts as missed).
void ColorMarkerTracker::ResolveSharedBlobs(std::vector<TrackedMarker>* out,
                                            const std::vector<bool>& predicted) {
  const double too_close = std::max(2.0, diameter_px_), fringe_reach = FringeReachPx();
  for (std::size_t i = 0; i < out->size(); ++i) {
    for (std::size_t j = i + 1; j < out->size(); ++j) {
      TrackedMarker &a = (*out)[i], &b = (*out)[j];
      if (!a.visible || !b.visible) continue;
      const double d = (a.pixel - b.pixel).norm();
      if (d >= fringe_reach || (d >= too_close && predicted[i] && predicted[j])) continue;
      bool drop_a = predicted[i] == predicted[j] ? a.confidence < b.confidence : !predicted[i];
      const std::size_t k = drop_a ? i : j;
      Unplace(k, out);
    }
  }
}

}  // namespace gaitkit
