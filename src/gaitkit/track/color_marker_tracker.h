#pragma once

// Tracking of coloured markers over time (the tracking issue). Identity comes from colour;
// when several blobs of a marker's colour appear, the one nearest the constant-velocity
// prediction wins, and a candidate whose distance to an already placed neighbour on the same
// leg contradicts the link length is refused. After the first frame only a window around the
// prediction is searched; a marker lost for more than two frames is looked for in the whole
// frame again. A marker that
// is not found is reported as not visible: no position is invented (the fit bridges gaps).
// Nor is a guess reported: when a second candidate, a marker's width or more away from the
// best, agrees with the prediction and the links about as well (within a marker diameter),
// the frame is ambiguous and the marker not visible (issue 12: no confident wrong point).
// Two markers placed on one blob are resolved jointly: the one that followed its own motion
// keeps it (ResolveSharedBlobs). A blob's size gate allows for the smear of one frame's
// maximal step. The two legs' hip markers sit on one pelvis: a hip candidate further than a
// femur from the other hip (placed this frame, or seen last frame) is refused (stress_09: a
// hidden far hip was otherwise picked up on a yellowish feeder post, 240 px from the near hip,
// and followed for seven frames). Nor is a hip placed below an ankle or foot of its frame, or
// within a tarsometatarsus of the floor (HipsAboveFeet; needs ColorTrackerOptions::height_m).
// Confidence (TrackedMarker::confidence) is ColorBlob::confidence: the
// probability that the reported centre is within 2 px of the marker's true centre.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <deque>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "gaitkit/detect/color_blob_detector.h"
#include "gaitkit/geometry/marker_set.h"

namespace gaitkit {

struct TrackedMarker {
  bool visible = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double confidence = 0;  // P(within 2 px of the true centre); see ColorBlob::confidence
  // >= 0 when this detection, itself confident, follows a first detection (held below 0.5
  // while nothing confirmed it) in the previous frame: that frame's confidence in hindsight.
  double previous_confidence = -1;
};

struct ColorTrackerOptions {
  double px_per_m = 0;           // image scale at the walking plane (from the calibration)
  double window_px = 20;         // margin of the search window beyond the gate
  double gate_px = 8;            // a candidate further than this (plus the speed) is refused
  double fps = 60;               // frame rate of the video
  double max_speed_m_s = 4.0;    // the fastest a marker moves (a swinging foot peaks near 3 m/s)
  double link_tolerance = 0.35;  // allowed relative error of a neighbour distance
  // Blobs below this are not reported. 0: every blob that passes the gates is reported with
  // its confidence, since a fast foot blurred behind a leg can look cut and still be close.
  double min_confidence = 0;
  // The height (the walking plane's Y, up, in metres) of marker i's centre seen at a pixel, or
  // none where its ray misses the plane. Unset: heights are not known and the hips are not
  // checked against the feet (HipsAboveFeet).
  std::function<std::optional<double>(std::size_t marker, const Eigen::Vector2d& pixel)> height_m;
  void Check() const;
};

class ColorMarkerTracker {
 public:
  // `link_lengths_m[i][j]`: the expected distance between markers i and j in the walking
  // plane, or 0 when they are not neighbours on one rigid segment.
  // `nominal_hue`: the subject file's hue per marker, before any gate was learned from the
  // video (empty: the markers' own); markers meant to be one colour are told apart by position
  // only, however their learned gates drifted.
  ColorMarkerTracker(std::vector<MarkerSpec> markers,
                     std::vector<std::vector<double>> link_lengths_m,
                     const ColorTrackerOptions& options, std::vector<double> nominal_hue = {});

  // One frame, in time order. `bgr` is the decoded frame.
  std::vector<TrackedMarker> Track(const cv::Mat& bgr);

  // Per marker: frames left not visible because two candidates fitted about equally well.
  const std::vector<int>& AmbiguousFrames() const { return ambiguous_frames_; }
  // Per marker: frames it was left not visible because another marker claimed the same blob
  // (ResolveSharedBlobs) or a neighbour on its segment contradicted it (ResolveLinkConflicts).
  const std::vector<int>& SharedBlobFrames() const { return shared_blob_frames_; }
  // Per marker: the area its whole dot is now expected to cover ÷ the scale's disc (1, or
  // less once its clean blobs have shown it smaller: ExpectedAreaPx).
  double ExpectedAreaShare(std::size_t i) const { return states_[i].expected_area_share; }

 private:
  struct State {
    std::optional<Eigen::Vector2d> last, before_last;  // previous two positions
    int missed = 0;
    int found_streak = 0;  // frames found in a row, this one included
    double first_confidence = 0;  // the streak's first detection's own confidence
    // Colour mass ÷ the scale's disc, of its last kSizeSamples clean blobs, and the share of
    // that disc its whole dot is expected to cover from them (ExpectedAreaPx).
    std::deque<double> clean_mass_ratio;
    double expected_area_share = 1;
    // The BGR colour at the centre of its last kSizeSamples clean blobs, and their median (the
    // colour a smear mixes with the background; FindSmear).
    std::deque<cv::Vec3d> clean_bgr;
    std::optional<cv::Vec3d> colour_bgr;
  };

  std::vector<MarkerSpec> markers_;
  std::vector<double> nominal_hue_;
  std::vector<std::vector<double>> link_px_;
  ColorTrackerOptions options_;
  ColorBlobOptions blob_options_;
  std::vector<State> states_;
  std::vector<int> ambiguous_frames_;
  std::vector<int> shared_blob_frames_;
  double diameter_px_ = 0;
  double max_step_px_ = 0;  // the furthest a marker moves between frames (max_speed_m_s)
  // Per marker: the other leg's hip when this is a hip (one pelvis, see PelvisPartners), and
  // the furthest the two may lie apart in the image; -1 when it has none.
  std::vector<int> pelvis_partner_;
  std::vector<double> pelvis_max_px_;
  // Per marker: a hip (the first linked joint of its leg), or a joint two links or more below
  // its leg's hip (an ankle, a foot); the shortest link between two such (the tarsometatarsus),
  // metres; and the lowest height any of those has been placed at so far (the floor).
  std::vector<bool> hip_, below_knee_;
  double shortest_lower_link_m_ = 0;
  std::optional<double> floor_m_;
  cv::Mat hsv_;

  void PelvisPartners();
  void LowerLegJoints();
  // The area marker i's whole dot covers in this video: the scale's, or less when its clean
  // blobs have been consistently lighter (ExpectedAreaPx in the .cc).
  double ExpectedAreaPx(std::size_t i) const;
  // Adds a clean blob's colour mass ÷ the scale's disc and updates expected_area_share.
  static void AddSizeSample(State* st, double mass_ratio);
  // Adds a clean blob's centre colour and updates colour_bgr.
  static void AddColourSample(State* st, const cv::Vec3d& bgr);
  // Marker i's dot smeared past its colour gate, found as a mix of its colour and the
  // background (smear_matting.h) in `roi`, near its prediction and consistent with its motion
  // and the neighbours placed this frame (`out`); none when no streak, or more than one,
  // qualifies. Needs a prediction (the marker seen within the last 3 frames) and its colour.
  std::optional<Eigen::Vector2d> FindSmear(const cv::Mat& bgr, std::size_t i, const cv::Rect& roi,
                                           const Eigen::Vector2d& prediction, double gate,
                                           const std::vector<TrackedMarker>& out);
  // The blob's mean hue lies nearer the colour of another marker than marker i's, and that
  // marker is not placed elsewhere (`out`: this frame's placements so far).
  bool NearerOtherColour(std::size_t i, const ColorBlob& blob,
                         const std::vector<TrackedMarker>& out) const;
  // Marker k's own blob lies away from `at`: placed this frame, or seen in the last
  // kRecentFrames too far away to have moved there (`out`: this frame's placements so far,
  // those of markers before i).
  bool PlacedElsewhere(std::size_t k, std::size_t i, const Eigen::Vector2d& at,
                       const std::vector<TrackedMarker>& out) const;
  // How far from a dot's centre its colour fringe can reach: a diameter, and one chroma
  // sample of H.264's 4:2:0 (2 px).
  double FringeReachPx() const { return std::max(2.0, diameter_px_) + 2.0; }
  // The blob is longer than marker i's step since the last frame allows a smear to be.
  bool LongerThanItsMotion(std::size_t i, const ColorBlob& blob) const;
  // The subject file gives markers i and k (nearly) one colour: position tells them apart.
  bool OneNominalColour(std::size_t i, std::size_t k) const;
  // Its mean hue is not clearly nearer marker i's colour than another marker's.
  bool BetweenColours(std::size_t i, const ColorBlob& blob) const;
  void Unplace(std::size_t k, std::vector<TrackedMarker>* out);
  void ClaimableByMissing(const std::vector<double>& placed_hue, std::vector<TrackedMarker>* out);
  void ResolveLinkConflicts(std::vector<TrackedMarker>* out);
  // A hip at this height, or marker i's at `pixel`, would lie less than a tarsometatarsus
  // above the floor (HipsAboveFeet).
  bool BelowTheHipsFloor(double height_m) const;
  bool BelowTheHipsFloor(std::size_t i, const Eigen::Vector2d& pixel) const;
  // `height`: per marker, the height of a placed hip, ankle or foot (none otherwise).
  void HipsAboveFeet(const std::vector<std::optional<double>>& height,
                     std::vector<TrackedMarker>* out);
  void ResolveSharedBlobs(std::vector<TrackedMarker>* out, const std::vector<bool>& predicted);
  bool Ambiguous(const std::vector<std::pair<double, const ColorBlob*>>& passed,
                 const ColorBlob& best, double best_score) const;
};

}  // namespace gaitkit
