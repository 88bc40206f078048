#pragma once

// Colour gates learned from the video (issue 12: "a user should not have to tune hue_tol by
// hand"). The subject file gives each coloured marker a nominal hue/saturation/value rule; the
// camera's white balance, the light and the encoder move the colours a video actually shows.
// Before tracking, the learner looks at frames spread over the start of the video, finds the
// whole, marker-sized coloured blobs in them (any hue), and from those:
//  1. the video's common hue offset: the shift of all nominal hues that lines up the most
//     blobs with some marker's nominal hue (a white-balance shift moves every hue alike; it
//     can be more than the gap between two markers' hues, which no per-marker search sees);
//  2. per colour (the markers sharing one nominal rule), the frames where it is found without
//     ambiguity: exactly as many blobs as markers of that colour inside its cell (the hues
//     nearer its shifted nominal than any other colour's, at most kMaxCellHalfWidth away);
//  3. from at least kMinLearnFrames such frames (and a quarter of those examined), the gate:
//     hue centre at the median of the blobs' core hues, tolerance from the robust spread of
//     their core pixels' hues (never narrower than the nominal tolerance, never reaching into
//     a neighbouring colour's cell). The saturation and value floors stay the subject file's
//     (lowering them tracked the background: colour_gate_learner.cc), so a dot whose colour
//     lies wholly below them is not learned: the learner moves hues, it does not rescue floors.
// It also measures what a bad colour rule needs to be reported: the share of each frame the
// nominal gate covers (a rule matching the background everywhere cannot tell the marker from
// it), and the marker-sized blob whose colour came closest to the rule (for a rule that
// matches nothing). Deterministic: the same frames give the same gates.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/geometry/marker_set.h"

namespace gaitkit {

// A colour seen in the video (OpenCV HSV, hue 0-180), where.
struct SeenColour {
  double hue = 0, saturation = 0, value = 0;
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  int frame = -1;
};

struct LearnedColourGate {
  std::string marker;
  ColorRule nominal;  // from the subject file
  ColorRule used;     // what the tracker uses
  // The area the tracker expected the marker's whole dot to cover by the end of the video, ÷
  // the scale's disc: 1, or less when its clean blobs showed it smaller (the far leg, a dot
  // seen obliquely; ColorMarkerTracker::ExpectedAreaShare). Set by TrackVideo.
  double size_share = 1;
  bool learned = false;   // `used` comes from this video's frames (else nominal, maybe shifted)
  int frames = 0;         // learning frames where its colour was found without ambiguity
  int frames_examined = 0;
  // Median share of a frame inside the nominal gate, and whether that is the background
  // (>= kBackgroundShare): such a marker is not tracked.
  double background_share = 0;
  bool matches_background = false;
  std::optional<SeenColour> background_colour;  // mean colour inside the gate, when it does
  // The marker-sized blob whose hue came closest to the nominal one in the learning frames
  // (none when no marker-sized coloured blob was seen at all).
  std::optional<SeenColour> closest;
};

class ColourGateLearner {
 public:
  // Frames needed to learn a colour's gate; fewer leave it nominal.
  static constexpr int kMinLearnFrames = 5;
  // Frames after which a colour counts as learned well enough to stop looking (Done).
  static constexpr int kEnoughFrames = 15;
  // A colour's cell reaches at most this far (OpenCV hue units) from its shifted nominal hue,
  // and the common offset is looked for within ± kMaxHueShift.
  static constexpr double kMaxCellHalfWidth = 20;
  static constexpr double kMaxHueShift = 30;
  // A nominal gate covering this share of a frame (median over the learning frames) matches
  // the background: a marker is a few hundred pixels at most.
  static constexpr double kBackgroundShare = 0.2;

  // `diameter_px`: a whole dot's diameter in the image (the largest marker's).
  ColourGateLearner(std::vector<MarkerSpec> markers, double diameter_px);

  // One frame (BGR), in any order; `frame` is its index in the video, for messages.
  void AddFrame(int frame, const cv::Mat& bgr);
  // Every colour has kEnoughFrames unambiguous frames under the current common offset.
  bool Done() const;
  int frames_examined() const { return frames_examined_; }

  // The common hue offset (OpenCV hue units) and the gates, one per marker in its order.
  double HueShift() const;
  std::vector<LearnedColourGate> Gates() const;

 private:
  struct Candidate {
    double hue = 0, saturation = 0, value = 0;  // medians (hue: of its core)
    Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
    std::vector<unsigned char> hues;  // its core pixels' hues, for the spread
  };
  struct Frame {
    int index = 0;
    std::vector<Candidate> candidates;
  };
  struct Colour {
    ColorRule nominal;
    std::vector<int> markers;  // indices into markers_
  };

  std::vector<MarkerSpec> markers_;
  std::vector<Colour> colours_;
  std::vector<int> colour_of_;  // per marker
  double expected_area_px_ = 0;
  double sat_floor_ = 0, val_floor_ = 0;  // the candidates' thresholds
  std::vector<Frame> frames_;
  std::vector<std::vector<double>> gate_share_;  // per marker, per frame
  std::vector<std::vector<SeenColour>> gate_colour_;  // per marker, per frame (mean in gate)
  int frames_examined_ = 0;

  // Per colour: centre and half width of its cell under `shift`.
  std::vector<std::pair<double, double>> Cells(double shift) const;
  // Per colour: the frames (indices into frames_) where it is unambiguous, and its candidates.
  std::vector<std::vector<const Candidate*>> Unambiguous(double shift,
                                                         std::vector<int>* frame_counts) const;
};

}  // namespace gaitkit
