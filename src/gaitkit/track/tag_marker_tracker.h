#pragma once

// Tracking of AprilTag markers over time (the tracking issue). Identity is the tag's id.
// The first frame is searched whole; after it only a window around each tag's last outline
// moved to its constant-velocity prediction (windows that overlap much are merged). A tag
// lost for up to coast_frames is looked for in a window that grows with the time it has
// been lost, or near a rigidly linked tag that is being followed (within the link's reach),
// whichever is smaller; one lost for longer only near the linked tag, once every
// lost_search_interval frames, or, when no linked tag is followed, in the whole frame at most once
// every full_frame_interval frames and full_frame_wait_s. A detection is refused when its decode is weak, when it breaks
// the prediction gate, when its size is far from the tag's, or when its distance to a tag on the
// same rigid link is outside what the link allows at any joint angle (the tag in most such
// conflicts is dropped). A tag that is not found is reported as not visible: no position is
// invented.
//
// Confidence: libapriltag's decision margin (the mean grey-level distance of the data bits
// from their threshold) over `full_margin`, capped at 1, halved for each corrected bit:
// confidence = min(1, margin / full_margin) / 2^hamming.
//
// A tag followed in the last frame that no decode finds (smeared by the shutter while its
// segment swings) is looked for by its look near its prediction (detect/blurred_tag_match.h),
// for up to blurred_coast_frames frames after its last decode; a match counts as the tag's
// position only (no orientation: the outline's turn is tried in steps) and, as every
// found tag, must keep the rigid links. Its confidence comes from how clearly one place
// looks like the tag (blurred_confident_lead, below).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "gaitkit/camera/apriltag_detector.h"
#include "gaitkit/detect/blurred_tag_match.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"

namespace gaitkit {

struct TagTrackerOptions {
  AprilTagOptions detector;      // the subject file's detection.apriltag
  double px_per_m = 0;           // image scale at the walking plane (from the calibration)
  double fps = 60;               // frame rate of the video
  double gate_px = 6;            // a detection further than this (plus the terms below) is refused
  double speed_gate = 0.5;       // share of the last frame-to-frame step added to the gate
                                 // (a swinging foot speeds up by ~10 px/frame² at ~25 px/frame)
  double max_accel_m_s2 = 60;    // widens the search for a tag lost a few frames (a swinging
                                 // foot peaks near 40 m/s²)
  double max_speed_m_s = 4.0;    // the fastest a marker moves (a swinging foot peaks near 3 m/s)
  int coast_frames = 6;          // lost longer than this: searched in the whole frame
  int full_frame_interval = 6;   // at most one whole-frame search per this many frames,
  // and at least one per this long while one is wanted: every frame at 30 fps, every other at
  // 60. (At 0.1 s, robot_03's tags, at 30 fps, waited 3 frames for a whole-frame search after
  // the clip's start with a clean decode in every one, margin 160-240; 6 frames, 0.2 s, had
  // kept its far foot tag, lost in a swing with its tibia tag, until after its touchdown.)
  double full_frame_wait_s = 1.0 / 30;
  // A tag lost longer than coast_frames is looked for near its linked tags once per this many
  // frames. 1: every frame. At 6 (one frame in six, to keep a long occlusion cheap) a tag
  // coming back from behind the other leg waited up to 5 frames in plain view (robot_03 at
  // 30 fps: a tibia tag decoded on the whole frame with margin 190, not searched for 7 frames);
  // searching every frame costs sample_videos/robot_walk's `track` ~0.1 s of 0.5 s.
  int lost_search_interval = 1;
  double link_tolerance = 0.25;  // allowed error of the implied joint, share of the link
  double link_slack_px = 4;      // plus this, for blur and the tags' different depths
  double min_decision_margin = 10;  // below this a decode is too weak to trust
  double full_margin = 50;          // the margin that earns confidence 1
  bool blurred_search = true;       // look for undecoded tags by their look (above)
  BlurredTagOptions blurred;
  int blurred_coast_frames = 12;    // at most this many frames after the tag's last decode
  // A look's confidence: `blurred_confidence` when it leads the runner-up place by
  // blurred_confident_lead or more, else kNotConfident (reported, not confident). Measured on 12 robot scenes the suite does not run (generate_scenes.py
  // --robot, seeds 5 and 9): of 537 looks leading by 0.2 or more, 99.3 % within 2 px of the
  // truth and none beyond 3 px (2.7 px at most); of the 23 leading by 0.1-0.2, 3 beyond 3 px
  // (up to 32 px). On the suite's own six: 214, all within 1 px.
  double blurred_confident_lead = 0.2;
  double blurred_confidence = 0.9;
  void Check() const;
};

// The quad decimation for tags whose smallest is `smallest_tag_px` across (edge, in the
// image): what `quad_decimate: auto` in the subject file resolves to (tag_marker_tracker.cc).
double AutoQuadDecimate(double smallest_tag_px);

struct TrackedTag {
  bool visible = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // the tag's centre, OpenCV convention
  std::array<Eigen::Vector2d, 4> corners_px{};      // libapriltag's order (see AprilTagDetection)
  int hamming = 0;
  double decision_margin = 0;
  double confidence = 0;
  bool decoded = true;  // false: found by its look; corners_px are then the predicted
                        // outline moved there, and the tag's orientation is not measured
};

// What the tracker did, for reports and the benchmark.
struct TagTrackerStats {
  int frames = 0;
  int full_frame_searches = 0;
  int windows_searched = 0;
  double window_px = 0;  // pixels searched in windows, summed over frames
  int rejected_gate = 0, rejected_size = 0, rejected_link = 0, rejected_margin = 0;
  int found_by_look = 0;  // tag-frames found by their look (not decoded)
};

class TagMarkerTracker {
 public:
  // `markers` must all be tags; `chain` is the subject's leg chain (the tags' link geometry).
  // Throws Error naming the marker for an unsupported family or a tag used twice.
  TagMarkerTracker(std::vector<MarkerSpec> markers, const DhChain& chain,
                   const TagTrackerOptions& options);
  // The detector's quad decimation (options.detector's, `auto` resolved: AutoQuadDecimate).
  double quad_decimate() const { return options_.detector.quad_decimate; }
  ~TagMarkerTracker();
  TagMarkerTracker(const TagMarkerTracker&) = delete;
  TagMarkerTracker& operator=(const TagMarkerTracker&) = delete;

  // One frame, in time order. `bgr` is the decoded frame (CV_8UC3) or a grey one.
  std::vector<TrackedTag> Track(const cv::Mat& bgr);

  const TagTrackerStats& Stats() const { return stats_; }

 private:
  struct State {
    std::optional<Eigen::Vector2d> last;
    std::optional<Eigen::Vector2d> velocity;      // px per frame, when the last two frames had it
    int missed = 0;                               // frames since it was last seen
    double edge_px = 0;                           // its size when last seen
    std::array<Eigen::Vector2d, 4> corners_px{};  // its outline when last seen
    int since_decode = 1 << 20;                   // frames since it was last decoded
    double turn_rad = 0;  // its outline's turn per frame, when the last two frames had it
  };
  // Two tags whose frames are rigidly linked (no joint between them but the second's own):
  // their centres stay between min_m and max_m apart whatever the joint angle.
  struct Link {
    int first = 0, second = 0;
    double min_m = 0, max_m = 0;
  };
  struct Request {
    cv::Rect window;
    std::vector<int> tags;
  };

  // Where each tag is looked for this frame: its predicted centre and gate, the windows
  // (around its own prediction, or around a rigidly linked tag that is followed when it is
  // lost), or the whole frame every full_frame_interval frames while some tag has no window.
  struct SearchPlan {
    std::vector<std::optional<Eigen::Vector2d>> prediction;
    std::vector<double> gate;
    std::vector<Request> requests;
    bool full = false;
  };
  // The steps of Track, in order.
  SearchPlan PlanSearch(const cv::Size& frame_size) const;
  std::vector<std::vector<AprilTagDetection>> Detect(const cv::Mat& bgr, SearchPlan* plan);
  // The best detection of each tag that passes its margin, size and gate checks.
  std::vector<std::optional<AprilTagDetection>> Choose(
      const SearchPlan& plan, const std::vector<std::vector<AprilTagDetection>>& candidates);
  // Drops tags until every rigid link between chosen tags holds.
  void DropLinkViolations(std::vector<std::optional<AprilTagDetection>>* chosen);
  // Tags followed in the last frame that no decode found this frame, looked for by their
  // look (their match's lead in `look_lead`; empty for a decoded tag).
  void FindByLook(const cv::Mat& bgr, const SearchPlan& plan,
                  std::vector<std::optional<AprilTagDetection>>* chosen,
                  std::vector<std::optional<double>>* look_lead);
  // The frame's result, and each tag's state (last sighting, velocity, size) moved on.
  std::vector<TrackedTag> Update(const std::vector<std::optional<AprilTagDetection>>& chosen,
                                 const std::vector<std::optional<double>>& look_lead);

  std::optional<Eigen::Vector2d> Prediction(const State& st) const;
  double Gate(const State& st) const;
  double MaxStepPx() const;  // the fastest marker's step between frames
  // Half the width of the square that holds tag i, white border included, turned any way.
  double TagHalfExtentPx(int i, double edge_px) const;

  std::vector<MarkerSpec> markers_;
  TagTrackerOptions options_;
  std::vector<std::unique_ptr<AprilTagDetector>> detectors_;  // one per family
  std::vector<int> detector_of_;                              // per marker
  std::vector<double> border_ratio_;  // per marker: white-border square ÷ black square
  std::vector<TagPattern> patterns_;  // per marker: its drawn cells, for FindByLook
  std::vector<std::vector<const TagPattern*>> rivals_;  // per marker: its family's others
  std::vector<Link> links_;
  std::vector<State> states_;
  int frame_ = 0;
  int last_full_frame_ = -1000000;
  int full_frame_every_ = 1;  // frames between whole-frame searches (full_frame_interval, _wait_s)
  cv::Mat grey_;
  cv::Mat whole_grey_;  // the frame in grey, for FindByLook
  TagTrackerStats stats_;
};

}  // namespace gaitkit
