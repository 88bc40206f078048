#include "gaitkit/track/tag_marker_tracker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>

#include "gaitkit/detect/color_blob_detector.h"
#include "gaitkit/detect/tag_detection.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

void TagTrackerOptions::Check() const {
  detector.Check();
  gaitkit::Check(px_per_m > 0, "tag tracker: the image scale (px per m) must be > 0");
  gaitkit::Check(fps > 0 && gate_px > 0 && speed_gate >= 0 && max_accel_m_s2 > 0 &&
                     max_speed_m_s > 0 && link_tolerance > 0 && link_slack_px >= 0,
                 "tag tracker: fps, gates, speed, acceleration and link tolerance must be > 0");
  gaitkit::Check(coast_frames >= 0 && full_frame_interval >= 1 && lost_search_interval >= 1 &&
                     full_frame_wait_s > 0,
                 "tag tracker: coast_frames must be >= 0, full_frame_interval and "
                 "lost_search_interval >= 1, full_frame_wait_s > 0");
  gaitkit::Check(min_decision_margin >= 0 && full_margin > 0,
                 "tag tracker: the decision margins must be >= 0 (and full_margin > 0)");
  blurred.Check();
  gaitkit::Check(blurred_coast_frames >= 0 && blurred_confident_lead >= 0 &&
                     blurred_confidence >= 0 && blurred_confidence <= 1,
                 "tag tracker: blurred_coast_frames and the lead must be >= 0, "
                 "blurred_confidence in [0, 1]");
}

// Half resolution for the quads (edges refined on the full image) when every tag is at least
// kMinDecimatedTagPx across, else full resolution. On sample_videos/robot_walk (tags 30-43 px)
// half resolution decodes a few more motion-blurred tags (tarsus_L in 78 of 83 frames against
// 76, tarsus_R 73 against 72) and is ~3x faster; on a robot of another build seen from further
// away (tags 17-27 px: 105/150/80 mm legs, 28-44 mm tags, 960x540 at 50 fps, CRF 26) it found
// the tarsus tag in 8 of 71 frames, full resolution in 48 (tibia 30 against 53).
double AutoQuadDecimate(double smallest_tag_px) {
  constexpr double kMinDecimatedTagPx = 28;
  return smallest_tag_px >= kMinDecimatedTagPx ? 2.0 : 1.0;
}

TagMarkerTracker::TagMarkerTracker(std::vector<MarkerSpec> markers, const DhChain& chain,
                                   const TagTrackerOptions& options)
    : markers_(std::move(markers)), options_(options), states_(markers_.size()) {
  options_.Check();
  const int wait_frames = static_cast<int>(std::lround(options_.full_frame_wait_s * options_.fps));
  full_frame_every_ = std::clamp(wait_frames, 1, options_.full_frame_interval);
  if (options_.detector.quad_decimate == AprilTagOptions::kAutoDecimate) {
    double smallest_m = std::numeric_limits<double>::infinity();
    for (const MarkerSpec& m : markers_) smallest_m = std::min(smallest_m, m.size_m);
    options_.detector.quad_decimate = AutoQuadDecimate(smallest_m * options_.px_per_m);
  }
  std::map<std::string, int> family_index;
  std::map<std::pair<std::string, int>, std::string> used;
  for (const MarkerSpec& m : markers_) {
    Check(m.tag.has_value(), "tag tracker: marker '" + m.name + "' is not an AprilTag");
    const TagRule& tag = *m.tag;
    auto it = family_index.find(tag.family);
    if (it == family_index.end()) {
      try {
        detectors_.push_back(std::make_unique<AprilTagDetector>(tag.family, options_.detector));
      } catch (const Error& e) {
        throw Error("marker '" + m.name + "': " + e.what());
      }
      it = family_index.emplace(tag.family, static_cast<int>(detectors_.size()) - 1).first;
    }
    Check(tag.id >= 0 && tag.id < AprilTagFamilySize(tag.family),
          "marker '" + m.name + "': " + tag.family + " has no tag id " + std::to_string(tag.id));
    const auto [prev, fresh] = used.emplace(std::make_pair(tag.family, tag.id), m.name);
    Check(fresh, "marker '" + m.name + "': " + tag.family + " id " + std::to_string(tag.id) +
                     " is also marker '" + prev->second +
                     "'; each tag needs its own id to be told apart");
    Check(m.size_m > 0, "marker '" + m.name + "': the tag size must be > 0");
    detector_of_.push_back(it->second);
    const AprilTagBits bits = AprilTagCells(tag.family, tag.id);
    border_ratio_.push_back(double(bits.total_width) / bits.width_at_border);
    patterns_.push_back(DrawTagPattern(bits));
  }

  // Each tag's rivals for FindByLook: the other tags of its family (the same cell grid).
  rivals_.resize(markers_.size());
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    for (std::size_t j = 0; j < markers_.size(); ++j) {
      if (j != i && detector_of_[j] == detector_of_[i]) rivals_[i].push_back(&patterns_[j]);
    }
  }

  // Rigid pairs: tag b's frame hangs off tag a's frame through fixed rows only (frame 0, the
  // trunk, is shared by both legs). Their centres are then a bounded distance apart whatever
  // the joint angle: |v - o_a| ± |o_b|, with v frame b's origin in frame a.
  if (chain.IsPlanar()) {
    const std::vector<Eigen::Isometry3d> zero =
        ForwardKinematics(chain, Eigen::VectorXd::Zero(chain.NumJoints()));
    for (std::size_t a = 0; a < markers_.size(); ++a) {
      for (std::size_t b = 0; b < markers_.size(); ++b) {
        const MarkerSpec &ma = markers_[a], &mb = markers_[b];
        if (a == b || ma.frame > mb.frame || (ma.frame == mb.frame && a > b)) continue;
        if (ma.frame != 0 && ma.leg != mb.leg) continue;
        if (ma.frame >= chain.NumFrames() || mb.frame >= chain.NumFrames()) continue;
        bool rigid = true;
        for (int k = ma.frame + 1; k < mb.frame; ++k) rigid &= chain.JointOfFrame(k) < 0;
        if (!rigid) continue;
        const Eigen::Vector2d v =
            (zero[ma.frame].inverse() * zero[mb.frame]).translation().head<2>();
        const double r1 = (v - ma.offset_m).norm(), r2 = mb.offset_m.norm();
        links_.push_back({static_cast<int>(a), static_cast<int>(b), std::abs(r1 - r2), r1 + r2});
      }
    }
  }
}

TagMarkerTracker::~TagMarkerTracker() = default;

double TagMarkerTracker::TagHalfExtentPx(int i, double edge_px) const {
  return 0.5 * std::sqrt(2.0) * border_ratio_[i] * edge_px;
}

double TagMarkerTracker::MaxStepPx() const {
  return options_.max_speed_m_s / options_.fps * options_.px_per_m;
}

std::optional<Eigen::Vector2d> TagMarkerTracker::Prediction(const State& st) const {
  if (!st.last || st.missed > options_.coast_frames) return std::nullopt;
  if (!st.velocity) return *st.last;
  return Eigen::Vector2d(*st.last + (st.missed + 1) * *st.velocity);
}

double TagMarkerTracker::Gate(const State& st) const {
  const int m = st.missed;
  if (!st.velocity) return options_.gate_px + MaxStepPx() * (m + 1);
  // Constant velocity plus what the fastest acceleration adds over the frames since the
  // tag was last seen, but never more than the fastest marker can move.
  const double accel_px =
      options_.max_accel_m_s2 / (options_.fps * options_.fps) * options_.px_per_m;
  const double speed = st.velocity->norm();
  const double grow = m == 0 ? options_.speed_gate * speed
                             : options_.speed_gate * speed + 0.5 * accel_px * (m + 1) * (m + 1);
  return options_.gate_px + std::min(grow, MaxStepPx() * (m + 1));
}

TagMarkerTracker::SearchPlan TagMarkerTracker::PlanSearch(const cv::Size& frame_size) const {
  const int n = static_cast<int>(markers_.size());
  const double frame_area = double(frame_size.width) * frame_size.height;
  SearchPlan plan;
  std::vector<std::optional<Eigen::Vector2d>>& prediction = plan.prediction;
  std::vector<double>& gate = plan.gate;
  std::vector<Request>& requests = plan.requests;  // one window per tag and reason, merged below
  prediction.resize(n);
  gate.assign(n, 0);
  std::vector<bool> searched(n, false);
  std::vector<int> own_request(n, -1);  // index of the window around a tag's own prediction
  const double max_window_area = 0.5 * frame_area;  // beyond this the frame costs as much
  auto square = [](const Eigen::Vector2d& p, double half) {
    return cv::Rect(static_cast<int>(std::floor(p.x() - half)),
                    static_cast<int>(std::floor(p.y() - half)),
                    static_cast<int>(std::ceil(2 * half)), static_cast<int>(std::ceil(2 * half)));
  };
  for (int i = 0; i < n; ++i) {
    const State& st = states_[i];
    prediction[i] = Prediction(st);
    if (!prediction[i]) continue;
    gate[i] = Gate(st);
    // The window holds the tag's last outline moved to the prediction, its white border,
    // the gate around it and a threshold tile of context.
    const Eigen::Vector2d shift = *prediction[i] - *st.last;
    Eigen::Vector2d lo = st.corners_px[0] + shift, hi = lo;
    for (const Eigen::Vector2d& c : st.corners_px) {
      lo = lo.cwiseMin(c + shift), hi = hi.cwiseMax(c + shift);
    }
    const double grow = 0.5 * (border_ratio_[i] - 1) * st.edge_px + gate[i] + 4;
    const cv::Rect window(static_cast<int>(std::floor(lo.x() - grow)),
                          static_cast<int>(std::floor(lo.y() - grow)),
                          static_cast<int>(std::ceil(hi.x() - lo.x() + 2 * grow)),
                          static_cast<int>(std::ceil(hi.y() - lo.y() + 2 * grow)));
    if (window.area() > max_window_area) continue;
    own_request[i] = static_cast<int>(requests.size());
    requests.push_back({window, {i}});
    searched[i] = true;
  }
  // A lost tag is also looked for around a rigidly linked tag that is being followed (the
  // one with the shortest reach, when several are): it can only be within the link's reach
  // of it (the far leg's tags come back from behind the near leg there, wherever their own
  // motion would have taken them).
  std::vector<std::optional<cv::Rect>> near_anchor(n);
  for (const Link& l : links_) {
    for (const auto& [lost, anchor] : {std::pair{l.first, l.second}, {l.second, l.first}}) {
      const State &sl = states_[lost], &sa = states_[anchor];
      if (sl.missed == 0 && sl.last) continue;  // not lost
      if (!prediction[anchor] || sa.missed != 0) continue;
      const double scale = sa.edge_px / markers_[anchor].size_m;
      const double edge = sl.last ? sl.edge_px : markers_[lost].size_m * scale;
      const double half = l.max_m * (1 + options_.link_tolerance) * scale + options_.link_slack_px +
                          gate[anchor] + TagHalfExtentPx(lost, edge) + 8;
      const cv::Rect window = square(*prediction[anchor], half);
      if (window.area() > max_window_area) continue;
      if (!near_anchor[lost] || window.area() < near_anchor[lost]->area()) {
        near_anchor[lost] = window;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!near_anchor[i]) continue;
    searched[i] = true;
    // Long lost (often a far-leg tag behind the trunk): once per lost_search_interval frames,
    // each tag in its own turn.
    const State& st = states_[i];
    if ((!st.last || st.missed > options_.coast_frames) &&
        (frame_ + i) % options_.lost_search_interval != 0) {
      continue;
    }
    // Recently lost: the smaller of the two bounds, the motion's or the link's, is searched.
    if (own_request[i] >= 0) {
      Request& own = requests[own_request[i]];
      if (own.window.area() <= near_anchor[i]->area()) continue;
      own.window = *near_anchor[i];
      continue;
    }
    requests.push_back({*near_anchor[i], {i}});
  }
  bool wants_full = false;
  for (int i = 0; i < n; ++i) wants_full |= !searched[i];
  plan.full = wants_full && frame_ - last_full_frame_ >= full_frame_every_;
  return plan;
}

// Detections of each tag: from the whole frame, or from the windows it asked for (merged
// where one search costs less than two).
std::vector<std::vector<AprilTagDetection>> TagMarkerTracker::Detect(const cv::Mat& bgr,
                                                                     SearchPlan* plan) {
  const int n = static_cast<int>(markers_.size());
  std::vector<Request>& requests = plan->requests;
  std::vector<std::vector<AprilTagDetection>> candidates(n);
  auto collect = [&](const std::vector<AprilTagDetection>& found, int detector,
                     const std::vector<int>& tags) {
    for (const AprilTagDetection& d : found) {
      for (int i : tags) {
        if (detector_of_[i] == detector && d.id == markers_[i].tag->id) {
          candidates[i].push_back(d);
        }
      }
    }
  };
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  if (plan->full) {
    last_full_frame_ = frame_;
    ++stats_.full_frame_searches;
    for (int d = 0; d < static_cast<int>(detectors_.size()); ++d) {
      collect(DetectTagsInWindow(*detectors_[d], bgr, {}, &grey_), d, all);
    }
  } else {
    // Windows that overlap so much that one search costs less than two are merged.
    for (Request& r : requests) r.window = AlignedTagWindow(r.window, bgr.size());
    std::erase_if(requests, [](const Request& r) { return r.window.empty(); });
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t a = 0; a < requests.size() && !merged; ++a) {
        for (std::size_t b = a + 1; b < requests.size() && !merged; ++b) {
          const cv::Rect u = requests[a].window | requests[b].window;
          if (u.area() <= requests[a].window.area() + requests[b].window.area()) {
            requests[a].window = u;
            requests[a].tags.insert(requests[a].tags.end(), requests[b].tags.begin(),
                                    requests[b].tags.end());
            requests.erase(requests.begin() + static_cast<std::ptrdiff_t>(b));
            merged = true;
          }
        }
      }
    }
    for (const Request& r : requests) {
      ++stats_.windows_searched;
      stats_.window_px += r.window.area();
      std::vector<bool> family_needed(detectors_.size(), false);
      for (int i : r.tags) family_needed[detector_of_[i]] = true;
      for (int d = 0; d < static_cast<int>(detectors_.size()); ++d) {
        if (family_needed[d])
          collect(DetectTagsInWindow(*detectors_[d], bgr, r.window, &grey_), d, r.tags);
      }
    }
  }
  return candidates;
}

std::vector<std::optional<AprilTagDetection>> TagMarkerTracker::Choose(
    const SearchPlan& plan, const std::vector<std::vector<AprilTagDetection>>& candidates) {
  // The best detection of each tag that passes its own gates: nearest the prediction, or
  // with the strongest decode when there is none.
  const int n = static_cast<int>(markers_.size());
  const std::vector<std::optional<Eigen::Vector2d>>& prediction = plan.prediction;
  const std::vector<double>& gate = plan.gate;
  std::vector<std::optional<AprilTagDetection>> chosen(n);
  for (int i = 0; i < n; ++i) {
    const State& st = states_[i];
    double best = 1e300;
    for (const AprilTagDetection& d : candidates[i]) {
      if (d.decision_margin < options_.min_decision_margin) {
        ++stats_.rejected_margin;
        continue;
      }
      // Its size: close to the last one seen (a tag's scale changes slowly), or within a
      // factor 2.5 of what the calibration's scale says when it has not been seen.
      const double edge = TagEdgePx(d);
      const double ref = st.last ? st.edge_px : markers_[i].size_m * options_.px_per_m;
      const double ratio = edge / ref;
      if (st.last ? (ratio < 0.7 || ratio > 1.4) : (ratio < 0.4 || ratio > 2.5)) {
        ++stats_.rejected_size;
        continue;
      }
      const Eigen::Vector2d c = TagCentrePx(d);
      if (prediction[i] && (c - *prediction[i]).norm() > gate[i]) {
        ++stats_.rejected_gate;
        continue;
      }
      const double score = prediction[i] ? (c - *prediction[i]).norm() : -d.decision_margin;
      if (score < best) best = score, chosen[i] = d;
    }
  }
  return chosen;
}

void TagMarkerTracker::DropLinkViolations(
    std::vector<std::optional<AprilTagDetection>>* chosen_in_out) {
  const int n = static_cast<int>(markers_.size());
  std::vector<std::optional<AprilTagDetection>>& chosen = *chosen_in_out;
  // Rigid links: a pair of tags further apart (or closer) than the link allows means one of
  // them is wrong. Drop the tag in most such pairs (the weaker decode on a tie) until none
  // is left.
  for (;;) {
    std::vector<int> bad(n, 0);
    for (const Link& l : links_) {
      if (!chosen[l.first] || !chosen[l.second]) continue;
      const AprilTagDetection &a = *chosen[l.first], &b = *chosen[l.second];
      // Each tag's own scale (edge px per metre) accounts for its depth.
      const double scale = 0.5 * (TagEdgePx(a) / markers_[l.first].size_m +
                                  TagEdgePx(b) / markers_[l.second].size_m);
      const double d = (TagCentrePx(a) - TagCentrePx(b)).norm();
      const double lo = l.min_m * (1 - options_.link_tolerance) * scale - options_.link_slack_px;
      const double hi = l.max_m * (1 + options_.link_tolerance) * scale + options_.link_slack_px;
      if (d < lo || d > hi) ++bad[l.first], ++bad[l.second];
    }
    int worst = -1;
    for (int i = 0; i < n; ++i) {
      if (bad[i] == 0) continue;
      if (worst < 0 || bad[i] > bad[worst] ||
          (bad[i] == bad[worst] && chosen[i]->decision_margin < chosen[worst]->decision_margin)) {
        worst = i;
      }
    }
    if (worst < 0) break;
    chosen[worst].reset();
    ++stats_.rejected_link;
  }
}

void TagMarkerTracker::FindByLook(const cv::Mat& bgr, const SearchPlan& plan,
                                  std::vector<std::optional<AprilTagDetection>>* chosen,
                                  std::vector<std::optional<double>>* look_lead) {
  const int n = static_cast<int>(markers_.size());
  look_lead->assign(n, std::nullopt);
  if (!options_.blurred_search) return;
  bool grey_ready = false;
  for (int i = 0; i < n; ++i) {
    const State& st = states_[i];
    // Followed up to the last frame, with a step to smear along.
    if ((*chosen)[i] || !st.last || !st.velocity || st.missed != 0 || !plan.prediction[i] ||
        st.since_decode >= options_.blurred_coast_frames) {
      continue;
    }
    if (!grey_ready) {
      if (bgr.type() == CV_8UC3) {
        cv::cvtColor(bgr, whole_grey_, cv::COLOR_BGR2GRAY);
      } else {
        whole_grey_ = bgr;
      }
      grey_ready = true;
    }
    // The last outline moved and turned on as over the last frame.
    const Eigen::Rotation2Dd turn(st.turn_rad);
    std::array<Eigen::Vector2d, 4> outline;
    for (int k = 0; k < 4; ++k)
      outline[k] = *st.last + *st.velocity + turn * (st.corners_px[k] - *st.last);
    const std::optional<BlurredTagMatch> m = MatchBlurredTag(whole_grey_, patterns_[i], outline,
                                                             *st.velocity, plan.gate[i],
                                                             rivals_[i], options_.blurred);
    if (!m) continue;
    AprilTagDetection d;
    d.id = markers_[i].tag->id;
    d.corners_px = m->corners_px;
    d.decision_margin = 0;  // loses every tie in the link check to a decoded tag
    (*chosen)[i] = d;
    (*look_lead)[i] = m->lead;
  }
}

std::vector<TrackedTag> TagMarkerTracker::Update(
    const std::vector<std::optional<AprilTagDetection>>& chosen,
    const std::vector<std::optional<double>>& look_lead) {
  const int n = static_cast<int>(markers_.size());
  std::vector<TrackedTag> out(n);
  for (int i = 0; i < n; ++i) {
    State& st = states_[i];
    ++st.since_decode;
    if (!chosen[i]) {
      ++st.missed;
      continue;
    }
    const AprilTagDetection& d = *chosen[i];
    TrackedTag& t = out[i];
    t.visible = true;
    t.pixel = TagCentrePx(d);
    t.corners_px = d.corners_px;
    t.hamming = d.hamming;
    t.decision_margin = d.decision_margin;
    t.decoded = !look_lead[i];
    if (t.decoded) {
      t.confidence = std::min(1.0, d.decision_margin / options_.full_margin) / (1 << d.hamming);
      st.since_decode = 0;
    } else {
      t.confidence = *look_lead[i] >= options_.blurred_confident_lead
                         ? options_.blurred_confidence
                         : kNotConfident;
      ++stats_.found_by_look;
    }
    // The step from the last sighting, spread over the frames in between when only a couple
    // were missed; after a longer gap the old motion says little.
    if (st.last && st.missed <= 2) {
      st.velocity = (t.pixel - *st.last) / (st.missed + 1);
    } else {
      st.velocity.reset();
    }
    // The outline's turn per frame, from its bottom edge then and now.
    if (st.last && st.missed == 0) {
      const Eigen::Vector2d a = st.corners_px[1] - st.corners_px[0];
      const Eigen::Vector2d b = t.corners_px[1] - t.corners_px[0];
      st.turn_rad = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    } else {
      st.turn_rad = 0;
    }
    st.last = t.pixel;
    st.corners_px = t.corners_px;
    st.missed = 0;
    if (t.decoded) st.edge_px = TagEdgePx(d);  // a look keeps the decoded size
  }
  return out;
}

std::vector<TrackedTag> TagMarkerTracker::Track(const cv::Mat& bgr) {
  Check(!bgr.empty() && (bgr.type() == CV_8UC3 || bgr.type() == CV_8UC1),
        "tag tracker: expected a non-empty 8-bit BGR or grey frame");
  SearchPlan plan = PlanSearch(bgr.size());
  const std::vector<std::vector<AprilTagDetection>> candidates = Detect(bgr, &plan);
  std::vector<std::optional<AprilTagDetection>> chosen = Choose(plan, candidates);
  DropLinkViolations(&chosen);
  std::vector<std::optional<double>> look_lead;
  FindByLook(bgr, plan, &chosen, &look_lead);
  if (std::any_of(look_lead.begin(), look_lead.end(), [](const auto& l) { return l.has_value(); })) {
    DropLinkViolations(&chosen);
    for (std::size_t i = 0; i < chosen.size(); ++i)
      if (!chosen[i]) look_lead[i].reset();
  }
  std::vector<TrackedTag> out = Update(chosen, look_lead);
  ++frame_;
  ++stats_.frames;
  return out;
}

}  // namespace gaitkit
