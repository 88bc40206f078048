#include "gaitkit/track/track_video.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "gaitkit/track/color_marker_tracker.h"
#include "gaitkit/track/colour_gate_learner.h"
#include "gaitkit/track/tag_marker_tracker.h"
#include "gaitkit/track/tag_plane_pose.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/progress.h"
#include "gaitkit/util/units.h"
#include "gaitkit/video/frame_reader.h"

namespace gaitkit {
namespace {

// Pixels per metre of the walking plane near the image centre.
double PlaneScale(const WalkingPlane& plane) {
  const Eigen::Vector2d centre(plane.camera.width_px / 2.0, plane.camera.height_px / 2.0);
  const Eigen::Vector2d p = plane.PixelToPlane(centre);
  return (plane.PlaneToPixel(p + Eigen::Vector2d(0.01, 0)) - plane.PlaneToPixel(p)).norm() / 0.01;
}

// The colour learner looks at one frame in every fps / kLearnSampleFps, over the first
// kLearnSeconds, at most kMaxLearnFrames of them (it stops early once every colour has been
// seen enough). At most 20 frames, spread evenly over the stretch (or over the whole clip when
// it is shorter): 60 frames at 30/s made the learning pass a third of `track` on a 10 s 720p
// clip (bench/speed.sh), while a short clip still gets as many frames to learn from as a long
// one. The stretch is decoded once: its frames are kept as decoded (FrameReader::KeepForReplay,
// 4:2:0 YUV, half the bytes of BGR) until the gates are known and then tracked, so it is capped
// at kLearnHeldBytes of such frames (1280x720: 145 frames, 2.4 s at 60 fps; 1920x1080: 64
// frames; 640x480: 436 frames, all 3 s up to 145 fps). A second decode of the stretch instead
// cost 1-1.4 s of 4.8-5.4 s on the 10 s 720p clip; holding it as BGR, 0.63 CPU-s of 6.1 in
// first-touch page faults (perf).
constexpr double kLearnSampleFps = 30;
constexpr double kLearnSeconds = 3;
constexpr int kMaxLearnFrames = 20;
constexpr double kLearnHeldBytes = 192.0 * 1024 * 1024;

std::string ColourText(const SeenColour& c) {
  return "hue " + FormatSignificant(std::round(c.hue * 10) / 10, 6) + ", saturation " +
         FormatSignificant(std::round(c.saturation), 6) + ", value " +
         FormatSignificant(std::round(c.value), 6);
}

const LearnedColourGate* GateOf(const std::string& marker,
                                const std::vector<LearnedColourGate>& gates) {
  for (const LearnedColourGate& g : gates) {
    if (g.marker == marker) return &g;
  }
  return nullptr;
}

// When the tracker looked with another gate than the subject file's (learned, or shifted by
// the video's common hue offset), the message says so.
std::string UsedGateNote(const std::string& marker, const std::vector<LearnedColourGate>& gates) {
  const LearnedColourGate* g = GateOf(marker, gates);
  if (!g || (g->used.hue == g->nominal.hue && g->used.hue_tol == g->nominal.hue_tol &&
             g->used.sat_min == g->nominal.sat_min && g->used.val_min == g->nominal.val_min))
    return "";
  return "; and, adjusted to this video, hue " + FormatSignificant(std::round(g->used.hue * 10) / 10, 6) +
         " ± " + FormatSignificant(std::round(g->used.hue_tol * 10) / 10, 6) + ", saturation >= " +
         FormatSignificant(std::round(g->used.sat_min), 6) + ", value >= " +
         FormatSignificant(std::round(g->used.val_min), 6);
}

// Names the colour that came closest in the frames the learner examined.
std::string ClosestColourNote(const std::string& marker,
                              const std::vector<LearnedColourGate>& gates) {
  const LearnedColourGate* g = GateOf(marker, gates);
  if (!g) return "";
  if (!g->closest)
    return "; no marker-sized coloured blob was seen in the " +
           std::to_string(g->frames_examined) + " frames examined";
  const SeenColour& c = *g->closest;
  return "; the closest colour found was " + ColourText(c) + " (a marker-sized blob at pixel (" +
         FormatSignificant(std::round(c.pixel_px.x()), 6) + ", " +
         FormatSignificant(std::round(c.pixel_px.y()), 6) + ") in frame " +
         std::to_string(c.frame) + ")";
}

// A colour rule that covers the background: it cannot tell the marker from it.
std::string BackgroundMessage(const std::filesystem::path& video, const MarkerSpec& m,
                              const LearnedColourGate& g) {
  const ColorRule& c = g.nominal;
  std::string text = video.string() + ": marker '" + m.name + "': its colour rule (hue " +
                     FormatSignificant(c.hue, 6) + " ± " + FormatSignificant(c.hue_tol, 6) +
                     ", saturation >= " + FormatSignificant(c.sat_min, 6) + ", value >= " +
                     FormatSignificant(c.val_min, 6) +
                     " in OpenCV HSV, hue 0-180) matches the background: " +
                     FormatSignificant(std::round(1000 * g.background_share) / 10, 6) +
                     " % of a frame (median of " + std::to_string(g.frames_examined) +
                     " frames), so the marker cannot be told from it and is not tracked";
  if (g.background_colour) text += "; the colour found there is " + ColourText(*g.background_colour);
  return text + ClosestColourNote(m.name, {g});
}

}  // namespace

std::vector<MarkerRow> TrackVideo(const TrackModel& model, const WalkingPlane& plane,
                                  const std::filesystem::path& video, TrackReport* report,
                                  const FrameCallback& on_frame) {
  Check(std::filesystem::exists(video), video.string() + ": file not found");
  FrameReader capture(video);
  const int width = capture.width();
  const int height = capture.height();
  Check(width == plane.camera.width_px && height == plane.camera.height_px,
        video.string() + ": frames are " + std::to_string(width) + "x" + std::to_string(height) +
            " px but the calibration is for " + std::to_string(plane.camera.width_px) + "x" +
            std::to_string(plane.camera.height_px) + " px: the wrong calibration for this video?");
  report->fps = capture.fps();
  Check(report->fps > 0 && std::isfinite(report->fps),
        video.string() + ": the container states no frame rate");
  report->frames_expected = capture.frame_count();

  // Coloured dots and AprilTags go to their own trackers; `colour_index` and `tag_index`
  // map each tracker's markers back to the subject's order.
  std::vector<MarkerSpec> colour_markers, tag_markers;
  std::vector<int> colour_index, tag_index;
  Check(model.lateral_offset_m.size() == model.markers.size(),
        model.source + ": one lateral offset per marker is needed");
  for (int i = 0; i < static_cast<int>(model.markers.size()); ++i) {
    const MarkerSpec& m = model.markers[i];
    if (m.tag) {
      tag_markers.push_back(m), tag_index.push_back(i);
    } else {
      Check(m.color.has_value(),
            model.source + ": marker '" + m.name + "' has neither a colour rule nor a tag");
      colour_markers.push_back(m), colour_index.push_back(i);
    }
  }
  const std::vector<MarkerSpec>& markers = model.markers;
  // Colour gates learned from the video before tracking (colour_gate_learner.h): frames spread
  // over its start, held as they are read, so tracking then starts at frame 0 with the learned
  // gates. A marker whose nominal gate covers the background is not tracked at all.
  std::vector<bool> background_colour(markers.size(), false);
  if (!colour_markers.empty()) {
    double diameter_px = 0;
    for (const MarkerSpec& m : colour_markers)
      diameter_px = std::max(diameter_px, m.size_m * PlaneScale(plane));
    ColourGateLearner learner(colour_markers, std::max(diameter_px, 2.0));
    if (model.learn_colour_gates) {
      const double frame_bytes = 1.5 * width * height;  // 4:2:0 YUV, as kept
      const int last = std::max(1, std::min(static_cast<int>(std::lround(kLearnSeconds * report->fps)),
                                            static_cast<int>(kLearnHeldBytes / frame_bytes)));
      const int span = report->frames_expected > 0 ? std::min(last, report->frames_expected) : last;
      const int every = std::max({1, static_cast<int>(std::lround(report->fps / kLearnSampleFps)),
                                  span / kMaxLearnFrames});
      capture.KeepForReplay(last);
      cv::Mat f;
      for (int i = 0; i < last && learner.frames_examined() < kMaxLearnFrames; ++i) {
        if (i % every != 0) {
          if (!capture.Skip()) break;
          continue;
        }
        if (!capture.Read(&f)) break;
        learner.AddFrame(i, f);
        if (learner.frames_examined() % 5 == 0 && learner.Done()) break;
      }
      capture.Rewind();
    }
    report->colour_learning_frames = learner.frames_examined();
    report->colour_hue_shift = learner.HueShift();
    report->colour_gates = learner.Gates();
    std::vector<MarkerSpec> kept_markers;
    std::vector<int> kept_index;
    for (std::size_t k = 0; k < colour_markers.size(); ++k) {
      const LearnedColourGate& g = report->colour_gates[k];
      if (g.matches_background) {
        const int i = colour_index[k];
        background_colour[i] = true;
        const std::string message = BackgroundMessage(video, colour_markers[k], g);
        Check(model.lateral_offset_m[i] < 0, message + ": check its color rule in " + model.source);
        report->warnings.push_back(message + "; it is on the far leg, so it is not tracked");
        continue;
      }
      kept_markers.push_back(colour_markers[k]);
      kept_markers.back().color = g.used;
      kept_index.push_back(colour_index[k]);
    }
    colour_markers = std::move(kept_markers);
    colour_index = std::move(kept_index);
  }
  std::optional<ColorMarkerTracker> colour_tracker;
  if (!colour_markers.empty()) {
    // Neighbouring joint centres on one leg are a link length apart.
    const std::size_t n = colour_markers.size();
    std::vector<std::vector<double>> links(n, std::vector<double>(n, 0));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const MarkerSpec &a = colour_markers[i], &b = colour_markers[j];
        if (a.leg != b.leg || !a.offset_m.isZero() || !b.offset_m.isZero()) continue;
        const int lo = std::min(a.frame, b.frame), hi = std::max(a.frame, b.frame);
        if (hi == lo + 1 && lo > 0) links[i][j] = model.chain.LinkLength(lo);
      }
    }
    ColorTrackerOptions options;
    options.px_per_m = PlaneScale(plane);
    options.fps = report->fps;
    std::vector<double> colour_offset_m;
    for (int i : colour_index) colour_offset_m.push_back(model.lateral_offset_m[i]);
    options.height_m = [&plane, colour_offset_m](std::size_t k, const Eigen::Vector2d& pixel)
        -> std::optional<double> {
      try {
        return plane.PixelToPlane(pixel, colour_offset_m[k]).y();
      } catch (const Error&) {
        return std::nullopt;  // the ray misses the plane
      }
    };
    std::vector<double> nominal_hue;
    for (int i : colour_index) nominal_hue.push_back(markers[i].color->hue);
    colour_tracker.emplace(colour_markers, links, options, nominal_hue);
  }
  std::unique_ptr<TagMarkerTracker> tag_tracker;
  if (!tag_markers.empty()) {
    TagTrackerOptions options;
    options.detector = model.apriltag;
    options.px_per_m = PlaneScale(plane);
    options.fps = report->fps;
    try {
      tag_tracker = std::make_unique<TagMarkerTracker>(tag_markers, model.chain, options);
      report->apriltag_quad_decimate = tag_tracker->quad_decimate();
    } catch (const Error& e) {
      throw Error(model.source + ": " + e.what());
    }
  }
  const std::vector<double>& offset = model.lateral_offset_m;

  std::vector<MarkerRow> rows;
  Progress progress("track " + video.filename().string(), report->frames_expected);
  int visible = 0;
  std::vector<int> visible_frames(markers.size(), 0);
  cv::Mat frame;
  for (int f = 0;; ++f) {
    if (!capture.Read(&frame)) break;  // the end, or a frame that failed to decode
    std::vector<MarkerRow> frame_rows;
    for (const MarkerSpec& m : markers) {
      frame_rows.push_back(
          {f, f / report->fps, m.name, m.leg, m.joint, kNaN, kNaN, kNaN, kNaN, false, 0.0});
    }
    if (colour_tracker) {
      const std::vector<TrackedMarker> tracked = colour_tracker->Track(frame);
      for (std::size_t k = 0; k < tracked.size(); ++k) {
        if (!tracked[k].visible) continue;
        if (tracked[k].previous_confidence >= 0 && f > 0) {
          // The previous frame's first detection of this marker, now confirmed.
          MarkerRow& previous = rows[rows.size() - markers.size() + colour_index[k]];
          if (previous.visible) previous.confidence = tracked[k].previous_confidence;
        }
        MarkerRow& r = frame_rows[colour_index[k]];
        try {
          const Eigen::Vector2d p = plane.PixelToPlane(tracked[k].pixel, offset[colour_index[k]]);
          r.u_px = tracked[k].pixel.x(), r.v_px = tracked[k].pixel.y();
          r.x_mm = p.x() * kMToMm, r.y_mm = p.y() * kMToMm;
          r.visible = true;
          r.confidence = tracked[k].confidence;
        } catch (const Error&) {
          // The pixel's ray misses the plane (above the horizon): not a marker position.
        }
      }
    }
    if (tag_tracker) {
      const std::vector<TrackedTag> tracked = tag_tracker->Track(frame);
      for (std::size_t k = 0; k < tracked.size(); ++k) {
        if (!tracked[k].visible) continue;
        MarkerRow& r = frame_rows[tag_index[k]];
        try {
          const TagPlanePose pose =
              TagPoseInPlane(plane, tracked[k].corners_px, tracked[k].pixel, offset[tag_index[k]]);
          r.u_px = tracked[k].pixel.x(), r.v_px = tracked[k].pixel.y();
          r.x_mm = pose.centre_m.x() * kMToMm, r.y_mm = pose.centre_m.y() * kMToMm;
          // A tag found by its look has a position only (tag_marker_tracker.h).
          r.angle_deg = tracked[k].decoded ? pose.angle_rad * kRadToDeg
                                           : std::numeric_limits<double>::quiet_NaN();
          r.visible = true;
          r.confidence = tracked[k].confidence;
        } catch (const Error&) {
          // A corner's ray misses the plane: not a marker position.
        }
      }
    }
    for (std::size_t i = 0; i < frame_rows.size(); ++i) {
      visible += frame_rows[i].visible;
      visible_frames[i] += frame_rows[i].visible;
      rows.push_back(std::move(frame_rows[i]));
    }
    report->frames_read = f + 1;
    if (on_frame) on_frame(f, frame);
    progress.Update(f + 1);
  }
  Check(report->frames_read > 0, video.string() + ": no frame could be decoded");
  // A marker seen in no frame at all: on the leg facing the camera (lateral offset >= 0)
  // nothing hides it for a whole clip, so its colour rule is wrong (or the subject file is);
  // on the far leg it may sit behind the body throughout (the dove's far hip does), so it is
  // a warning there and its rows stay not visible.
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (visible_frames[i] > 0 || background_colour[i]) continue;
    if (!markers[i].color) {
      report->warnings.push_back(
          video.string() + ": tag marker '" + markers[i].name + "' (" + markers[i].tag->family +
          " id " + std::to_string(markers[i].tag->id) + ") was not decoded in any frame");
      continue;
    }
    const ColorRule& c = *markers[i].color;
    const std::string message =
        video.string() + ": marker '" + markers[i].name + "' matched nothing in any of the " +
        std::to_string(report->frames_read) + " frames (looked for hue " +
        FormatSignificant(c.hue, 6) + " ± " + FormatSignificant(c.hue_tol, 6) +
        ", saturation >= " + FormatSignificant(c.sat_min, 6) +
        ", value >= " + FormatSignificant(c.val_min, 6) + " in OpenCV HSV, hue 0-180" +
        UsedGateNote(markers[i].name, report->colour_gates) + ")" +
        ClosestColourNote(markers[i].name, report->colour_gates);
    Check(offset[i] < 0, message + ": check its color rule in " + model.source);
    report->warnings.push_back(message + "; it is on the far leg, so perhaps hidden throughout");
  }
  // Frames a colour marker was left out as ambiguous (two candidates of its colour fitting
  // equally, color_marker_tracker.h): many say a similar colour sits near it (background, or
  // another marker of the same colour).
  if (colour_tracker) {
    for (std::size_t k = 0; k < colour_markers.size(); ++k) {
      for (LearnedColourGate& g : report->colour_gates)
        if (g.marker == colour_markers[k].name) g.size_share = colour_tracker->ExpectedAreaShare(k);
    }
    const std::vector<int>& ambiguous = colour_tracker->AmbiguousFrames();
    for (std::size_t k = 0; k < ambiguous.size(); ++k) {
      const double share = static_cast<double>(ambiguous[k]) / report->frames_read;
      if (share <= 0.05) continue;
      report->warnings.push_back(
          video.string() + ": marker '" + colour_markers[k].name + "' was left not visible in " +
          std::to_string(ambiguous[k]) + " frames (" + FormatSignificant(100 * share, 6) +
          " %) where two blobs of its colour fitted its motion and links equally: a similar "
          "colour is near it (background or another marker); its colour rule in " +
          model.source + " may be too wide");
    }
  }
  if (report->frames_expected > 0 && report->frames_read < report->frames_expected) {
    report->warnings.push_back(
        video.string() + ": the video ended after " + std::to_string(report->frames_read) + " of " +
        std::to_string(report->frames_expected) + " frames (truncated or corrupt); frames " +
        std::to_string(report->frames_read) + " to " + std::to_string(report->frames_expected - 1) +
        " are missing, and frame " + std::to_string(report->frames_read - 1) +
        ", the last one read, may be only partly decoded");
  }
  report->tracked_fraction = rows.empty() ? 0.0 : double(visible) / rows.size();
  // Nothing found at all is a wrong subject file (or video), not a trial with gaps.
  Check(visible > 0, video.string() + ": no marker of " + model.source +
                         " was found in any of the " + std::to_string(report->frames_read) +
                         " frames; expected the subject file that matches this video's markers");
  return rows;
}

}  // namespace gaitkit
