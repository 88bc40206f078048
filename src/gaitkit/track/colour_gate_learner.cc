#include "gaitkit/track/colour_gate_learner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace {

// a − b on the 0-180 hue circle, in [−90, 90].
double HueOffset(double a, double b) { return std::remainder(a - b, 180.0); }
double WrapHue(double h) {
  const double w = std::fmod(h, 180.0);
  return w < 0 ? w + 180 : w;
}

// A component is a candidate marker when it is about a dot's area, fills its box like a disc
// (π/4 = 0.79; ≥ 0.45 allows pixel rounding of 4 px dots) and is not elongated: whole,
// unsmeared dots only, whose pixels carry the marker's own colour. Its pixels must be one
// colour (robust hue spread <= kMaxCandidateHueSigma): two touching dots of different hues are
// not a candidate.
constexpr double kMinAreaFraction = 0.3, kMaxAreaFraction = 3.0;
constexpr double kMinBoxFill = 0.45, kMaxAspect = 1.8;
constexpr double kMaxCandidateHueSigma = 6;
// The common offset is looked for on this grid (OpenCV hue units).
constexpr double kShiftStep = 0.5;
// ... and is taken only when it scores this much better than no shift.
constexpr double kShiftGain = 1.25;
// A candidate this close (hue units) to the edge of a colour's cell is ambiguous.
constexpr double kBoundaryMargin = 2.5;
// A spread of σ in the dots' core hues makes the gate 3σ + 1 wide (3σ: nearly all of the core;
// 1: the blob medians' own scatter after H.264), but never narrower than the nominal
// tolerance. Wider than needed is not free: on color_tracking_test's wide scene a gate
// widened from 6 to 7.5 (from every pixel's spread, rim included) took in enough of a
// neighbouring dot's rim that a 59 %-hidden foot looked whole, 3.3 px off at confidence 1.
constexpr double kTolSigmas = 3, kTolMargin = 1;
// At most this many pixel hues per colour go into the spread (every k-th, deterministic).
constexpr std::size_t kMaxPixelSamples = 20000;
// A colour is learned only from unambiguous frames that are at least this share of the frames
// examined (and at least kMinLearnFrames).
constexpr double kMinLearnShare = 0.25;

}  // namespace

ColourGateLearner::ColourGateLearner(std::vector<MarkerSpec> markers, double diameter_px)
    : markers_(std::move(markers)) {
  Check(diameter_px > 0, "colour gate learner: the dot diameter in pixels must be > 0");
  expected_area_px_ = std::numbers::pi * diameter_px * diameter_px / 4;
  double sat = 255, val = 255;
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    Check(markers_[i].color.has_value(),
          "colour gate learner: marker '" + markers_[i].name + "' has no colour rule");
    const ColorRule& r = *markers_[i].color;
    sat = std::min(sat, r.sat_min), val = std::min(val, r.val_min);
    int found = -1;
    for (std::size_t c = 0; c < colours_.size() && found < 0; ++c) {
      const ColorRule& n = colours_[c].nominal;
      if (n.hue == r.hue && n.hue_tol == r.hue_tol && n.sat_min == r.sat_min &&
          n.val_min == r.val_min)
        found = static_cast<int>(c);
    }
    if (found < 0) {
      found = static_cast<int>(colours_.size());
      colours_.push_back({r, {}});
    }
    colours_[found].markers.push_back(static_cast<int>(i));
    colour_of_.push_back(found);
  }
  // Candidates are taken at the subject file's floors: lower ones let the background's
  // weaker colours (a wooden floor's planks) merge with the dots standing on them.
  sat_floor_ = sat, val_floor_ = val;
  gate_share_.resize(markers_.size());
  gate_colour_.resize(markers_.size());
}

void ColourGateLearner::AddFrame(int frame, const cv::Mat& bgr) {
  Check(bgr.type() == CV_8UC3, "colour gate learner: expected an 8-bit BGR frame");
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  ++frames_examined_;

  // Each nominal gate's share of the frame (and the colour it covers when that is large), once
  // per colour, on every 4th pixel of every 4th row: a share and a mean colour need no more
  // (a 720p frame still gives 57 600 samples), and it keeps this pass a small part of `track`.
  constexpr int kSampleStep = 4;
  cv::Mat sampled;
  cv::resize(hsv, sampled, cv::Size((hsv.cols + kSampleStep - 1) / kSampleStep,
                                    (hsv.rows + kSampleStep - 1) / kSampleStep),
             0, 0, cv::INTER_NEAREST);
  const double samples = static_cast<double>(sampled.total());
  std::vector<double> colour_share(colours_.size());
  std::vector<SeenColour> colour_seen(colours_.size());
  for (std::size_t c = 0; c < colours_.size(); ++c) {
    const ColorRule& r = colours_[c].nominal;
    const double lo = r.hue - r.hue_tol, hi = r.hue + r.hue_tol;
    cv::Mat mask, wrapped;
    cv::inRange(sampled, cv::Scalar(std::max(0.0, lo), r.sat_min, r.val_min),
                cv::Scalar(std::min(180.0, hi), 255, 255), mask);
    if (lo < 0 || hi > 180) {
      cv::inRange(sampled, cv::Scalar(lo < 0 ? lo + 180 : 0, r.sat_min, r.val_min),
                  cv::Scalar(lo < 0 ? 180 : hi - 180, 255, 255), wrapped);
      mask |= wrapped;
    }
    const double share = cv::countNonZero(mask) / samples;
    colour_share[c] = share;
    SeenColour& seen = colour_seen[c];
    seen.frame = frame;
    if (share >= 0.01) {
      // The mean colour inside the gate: hue as a circular mean.
      double cs = 0, sn = 0, sat = 0, val = 0, n = 0, sx = 0, sy = 0;
      for (int y = 0; y < sampled.rows; ++y) {
        const unsigned char* m = mask.ptr<unsigned char>(y);
        const cv::Vec3b* px = sampled.ptr<cv::Vec3b>(y);
        for (int x = 0; x < sampled.cols; ++x) {
          if (!m[x]) continue;
          const double angle = px[x][0] * std::numbers::pi / 90;
          cs += std::cos(angle), sn += std::sin(angle), sat += px[x][1], val += px[x][2], ++n;
          sx += x * kSampleStep, sy += y * kSampleStep;
        }
      }
      if (n > 0) {
        seen.hue = WrapHue(std::atan2(sn, cs) * 90 / std::numbers::pi);
        seen.saturation = sat / n, seen.value = val / n;
        seen.pixel_px = Eigen::Vector2d(sx / n, sy / n);
      }
    }
  }
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    gate_share_[i].push_back(colour_share[colour_of_[i]]);
    gate_colour_[i].push_back(colour_seen[colour_of_[i]]);
  }

  // Whole, marker-sized blobs of any colour.
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, sat_floor_, val_floor_), cv::Scalar(180, 255, 255), mask);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  Frame f;
  f.index = frame;
  const double min_area = std::max(4.0, kMinAreaFraction * expected_area_px_);
  const double max_area = kMaxAreaFraction * expected_area_px_;
  for (int label = 1; label < n; ++label) {
    const double area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < min_area || area > max_area) continue;
    const int bx = stats.at<int>(label, cv::CC_STAT_LEFT), by = stats.at<int>(label, cv::CC_STAT_TOP);
    const int bw = stats.at<int>(label, cv::CC_STAT_WIDTH), bh = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    if (area / (double(bw) * bh) < kMinBoxFill) continue;
    if (std::max(bw, bh) > kMaxAspect * std::min(bw, bh)) continue;
    Candidate cand;
    std::vector<double> sats, vals;
    double c = 0, s = 0;
    for (int y = by; y < by + bh; ++y) {
      for (int x = bx; x < bx + bw; ++x) {
        if (labels.at<int>(y, x) != label) continue;
        const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
        cand.hues.push_back(p[0]);
        sats.push_back(p[1]), vals.push_back(p[2]);
        const double a = p[0] * std::numbers::pi / 90;
        c += std::cos(a), s += std::sin(a);
      }
    }
    const double reference = WrapHue(std::atan2(s, c) * 90 / std::numbers::pi);
    std::vector<double> offsets, core_offsets;
    offsets.reserve(cand.hues.size());
    for (unsigned char h : cand.hues) offsets.push_back(HueOffset(h, reference));
    if (RobustSigma(offsets) > kMaxCandidateHueSigma) continue;
    // The dot's own hue from its core (the pixels at least as saturated as its median): the
    // rim blends with the surround, whose hue pulls the median of all pixels.
    const double median_sat = Median(sats);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      if (sats[k] >= median_sat) core_offsets.push_back(offsets[k]);
    }
    cand.hue = WrapHue(reference + Median(core_offsets));
    // Only the core's hues are kept for the spread: the rim's follow the surround.
    std::vector<unsigned char> core_hues;
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      if (sats[k] >= median_sat) core_hues.push_back(cand.hues[k]);
    }
    cand.hues = std::move(core_hues);
    cand.saturation = median_sat, cand.value = Median(vals);
    cand.centre_px = Eigen::Vector2d(centroids.at<double>(label, 0), centroids.at<double>(label, 1));
    f.candidates.push_back(std::move(cand));
  }
  frames_.push_back(std::move(f));
}

// The shift of every nominal hue under which the most colours are found: per frame and
// colour, its best candidate scores 1 within the nominal tolerance, falling linearly to 0 at
// 1.5 × it (a codec moves a hue by a few units: the rendered 165 decodes near 169). One
// colour counts once per frame however many blobs match it, so background blobs cannot add
// up. A shift is taken only when it finds clearly more colours than none does (kShiftGain
// times as many, and at least one more colour per frame on average): a set of hues spaced
// evenly (the dove's 0, 30, 60, 90, 120) lines up with itself under a shift of one spacing,
// less one colour. Ties go to the smallest shift.
double ColourGateLearner::HueShift() const {
  if (frames_.empty()) return 0;
  auto score_of = [&](double shift) {
    double score = 0;
    for (const Frame& f : frames_) {
      for (const Colour& col : colours_) {
        const double tol = std::max(2.0, col.nominal.hue_tol);
        double best = 0;
        for (const Candidate& c : f.candidates) {
          const double d = std::abs(HueOffset(c.hue, col.nominal.hue + shift));
          best = std::max(best, std::clamp((1.5 * tol - d) / (0.5 * tol), 0.0, 1.0));
        }
        score += best;
      }
    }
    return score;
  };
  const double zero_score = score_of(0);
  double best_shift = 0, best_score = zero_score;
  const int steps = static_cast<int>(std::lround(kMaxHueShift / kShiftStep));
  for (int k = 1; k <= 2 * steps; ++k) {
    const double shift = (k % 2 == 0 ? 1 : -1) * ((k + 1) / 2) * kShiftStep;
    const double score = score_of(shift);
    if (score > best_score + 1e-9) best_score = score, best_shift = shift;
  }
  const bool clearly_more = best_score > kShiftGain * zero_score &&
                            best_score - zero_score >= static_cast<double>(frames_.size());
  return clearly_more ? best_shift : 0.0;
}

std::vector<std::pair<double, double>> ColourGateLearner::Cells(double shift) const {
  std::vector<std::pair<double, double>> cells;
  for (std::size_t a = 0; a < colours_.size(); ++a) {
    double half = kMaxCellHalfWidth;
    for (std::size_t b = 0; b < colours_.size(); ++b) {
      if (a == b) continue;
      half = std::min(half,
                      0.5 * std::abs(HueOffset(colours_[a].nominal.hue, colours_[b].nominal.hue)));
    }
    cells.emplace_back(WrapHue(colours_[a].nominal.hue + shift), half);
  }
  return cells;
}

std::vector<std::vector<const ColourGateLearner::Candidate*>> ColourGateLearner::Unambiguous(
    double shift, std::vector<int>* frame_counts) const {
  const auto cells = Cells(shift);
  std::vector<std::vector<const Candidate*>> out(colours_.size());
  frame_counts->assign(colours_.size(), 0);
  for (const Frame& f : frames_) {
    for (std::size_t c = 0; c < colours_.size(); ++c) {
      std::vector<const Candidate*> in_cell;
      for (const Candidate& cand : f.candidates) {
        // Not within kBoundaryMargin of the cell's edge: a hue there is as near the neighbour
        // as itself, once the codec has moved it (a decoded 165 reaches 169, near a 0's cell).
        if (std::abs(HueOffset(cand.hue, cells[c].first)) <= cells[c].second - kBoundaryMargin)
          in_cell.push_back(&cand);
      }
      // As many blobs as markers of this colour: each is one of them. More is ambiguous (a
      // background patch or another marker of a near hue), fewer may be a stray blob.
      if (in_cell.size() != colours_[c].markers.size()) continue;
      ++(*frame_counts)[c];
      out[c].insert(out[c].end(), in_cell.begin(), in_cell.end());
    }
  }
  return out;
}

bool ColourGateLearner::Done() const {
  std::vector<int> counts;
  Unambiguous(HueShift(), &counts);
  return std::all_of(counts.begin(), counts.end(), [](int n) { return n >= kEnoughFrames; });
}

std::vector<LearnedColourGate> ColourGateLearner::Gates() const {
  const double shift = HueShift();
  const auto cells = Cells(shift);
  std::vector<int> counts;
  const auto found = Unambiguous(shift, &counts);
  std::vector<ColorRule> used(colours_.size());
  std::vector<bool> learned(colours_.size(), false);
  for (std::size_t c = 0; c < colours_.size(); ++c) {
    const ColorRule& nominal = colours_[c].nominal;
    used[c] = nominal;
    used[c].hue = WrapHue(nominal.hue + shift);
    // Seen in too few frames, or in too small a share of them: a colour found now and then
    // may be stray blobs (a hidden marker's cell catching the background), not its dots.
    if (counts[c] < kMinLearnFrames || counts[c] < kMinLearnShare * frames_examined_) continue;
    std::vector<double> offsets;
    std::size_t pixels = 0;
    for (const Candidate* cand : found[c]) {
      offsets.push_back(HueOffset(cand->hue, nominal.hue));
      pixels += cand->hues.size();
    }
    const double centre = WrapHue(nominal.hue + Median(offsets));
    const std::size_t stride = std::max<std::size_t>(1, pixels / kMaxPixelSamples + 1);
    std::vector<double> pixel_offsets;
    std::size_t k = 0;
    for (const Candidate* cand : found[c]) {
      for (unsigned char h : cand->hues) {
        if (k++ % stride == 0) pixel_offsets.push_back(HueOffset(h, centre));
      }
    }
    // Never into a neighbouring colour's cell (measured from the learned centre), never
    // narrower than the subject file's tolerance.
    const double room = cells[c].second - std::abs(HueOffset(centre, cells[c].first));
    const double tol = std::max(nominal.hue_tol,
                                std::min(kTolSigmas * RobustSigma(pixel_offsets) + kTolMargin, room));
    used[c].hue = centre;
    used[c].hue_tol = tol;
    // The saturation and value floors stay the subject file's. Lowering them when the dots
    // looked dim was tried and tracked the background: on stress_09 (CRF 30) the far hip,
    // hidden behind the body, was "learned" from 8 frames of floor-plank fragments at hue 19,
    // its floor dropped to 97, and its gate then matched the floor (points 500 px off).
    learned[c] = true;
  }

  std::vector<LearnedColourGate> gates;
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const int c = colour_of_[i];
    LearnedColourGate g;
    g.marker = markers_[i].name;
    g.nominal = colours_[c].nominal;
    g.used = used[c];
    g.learned = learned[c];
    g.frames = counts[c];
    g.frames_examined = frames_examined_;
    if (!gate_share_[i].empty()) {
      g.background_share = Median(gate_share_[i]);
      g.matches_background = g.background_share >= kBackgroundShare;
      if (g.matches_background) {
        for (std::size_t f = 0; f < gate_share_[i].size(); ++f) {
          if (gate_share_[i][f] >= kBackgroundShare) {
            g.background_colour = gate_colour_[i][f];
            break;
          }
        }
        // A gate over the background learns nothing from it: the nominal rule is reported.
        g.used = g.nominal, g.learned = false;
      }
    }
    // The closest colour seen: the smallest hue distance, then the stronger colour.
    double best = 1e18;
    for (const Frame& f : frames_) {
      for (const Candidate& cand : f.candidates) {
        const double d = std::abs(HueOffset(cand.hue, g.nominal.hue)) -
                         1e-3 * std::min(cand.saturation, cand.value);
        if (d < best) {
          best = d;
          g.closest = SeenColour{cand.hue, cand.saturation, cand.value, cand.centre_px, f.index};
        }
      }
    }
    gates.push_back(g);
  }
  return gates;
}

}  // namespace gaitkit
