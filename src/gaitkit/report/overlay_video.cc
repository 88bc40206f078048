#include "gaitkit/report/overlay_video.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/progress.h"
#include "gaitkit/video/frame_reader.h"
#include "gaitkit/video/piped_video_writer.h"
#include "gaitkit/video/video_decoder.h"

namespace gaitkit {
namespace {

const cv::Scalar kStanceBgr(60, 200, 60), kSwingBgr(0, 150, 255), kMarkerBgr(255, 255, 255);

cv::Point2f ToCv(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

}  // namespace

int WriteOverlayVideo(const Subject& subject, const WalkingPlane& plane, const TrialFit& fit,
                      const std::vector<ContactEvents>& contacts,
                      const std::vector<MarkerRow>& markers, const std::filesystem::path& video,
                      const std::filesystem::path& out, bool force,
                      const OverlayOptions& options) {
  namespace fs = std::filesystem;
  Check(force || !fs::exists(out), out.string() + ": already exists; pass --force to overwrite it");
  Check(options.scale > 0 && options.scale <= 1,
        "overlay scale must be in (0, 1], got " + std::to_string(options.scale));
  // Frames kept from tracking when they all fit in memory; otherwise the video again.
  const FrameCache* cache =
      options.frames && !options.frames->overflowed() && !options.frames->frames().empty()
          ? options.frames
          : nullptr;
  Check(!cache || cache->scale() == options.scale,
        "overlay: the kept frames are at another scale than the overlay");
  std::optional<FrameReader> capture;
  if (!cache) capture.emplace(video);
  const double fps = capture ? capture->fps() : fit.time_s.size() > 1
                                                    ? (fit.time_s.size() - 1) /
                                                          (fit.time_s.back() - fit.time_s.front())
                                                    : 30.0;
  const cv::Size size = cache ? cache->frames().front().size()
                              : OverlayFrameSize({capture->width(), capture->height()},
                                                 options.scale);
  const double scale = options.scale;
  const fs::path tmp = out.parent_path() / (out.stem().string() + ".tmp-gaitkit.mp4");
  // A failure part-way leaves no half-written file behind.
  struct RemoveUnlessDone {
    fs::path path;
    bool done = false;
    ~RemoveUnlessDone() {
      std::error_code ec;
      if (!done) fs::remove(path, ec);
    }
  } tmp_guard{tmp};
  VideoEncoderOptions encoder;
  encoder.convert_to_i420 = true;
  PipedVideoWriter writer(tmp, size, fps > 0 ? fps : 30.0, encoder);

  const PlanarLeg leg_geometry = PlanarLeg::FromChain(subject.chain);
  const PlanarLegFrames frames = PlanarLegFrames::FromChain(subject.chain);
  const double sign = fit.right_to_left ? -1.0 : 1.0;
  // The nearest leg (largest lateral offset) is drawn last and thickest.
  std::vector<std::size_t> order(fit.legs.size());
  for (std::size_t l = 0; l < order.size(); ++l) order[l] = l;
  auto offset_of = [&](std::size_t l) {
    for (const LegSpec& leg : subject.legs) {
      if (leg.name == fit.legs[l].leg) return leg.lateral_offset_m;
    }
    return 0.0;
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return offset_of(a) < offset_of(b); });
  // Markers per frame, for drawing without a search.
  std::vector<std::vector<const MarkerRow*>> markers_of(fit.time_s.size());
  for (const MarkerRow& r : markers) {
    if (r.visible && r.frame >= 0 && r.frame < static_cast<int>(markers_of.size()))
      markers_of[r.frame].push_back(&r);
  }

  Progress progress("overlay " + out.filename().string(), static_cast<int>(fit.time_s.size()));
  cv::Mat image;
  int written = 0;
  // Buffers to draw into, reused once the encoder has let go of them (a fresh 2.7 MB buffer
  // per frame costs page faults comparable to the drawing itself).
  std::vector<cv::Mat> buffers(8);
  auto next = [&](int f) {
    if (cache) {
      if (f >= static_cast<int>(cache->frames().size())) return false;
      cv::Mat& buffer = buffers[f % buffers.size()];
      if (buffer.empty() || buffer.u == nullptr || buffer.u->refcount > 1) buffer = cv::Mat();
      cache->frames()[f].copyTo(buffer);  // drawn into: the kept frame stays clean
      image = buffer;
      return true;
    }
    if (!capture->Read(&image)) return false;
    image = ResizeForOverlay(image, size);
    return true;
  };
  // Pixel positions and line sizes shrink with the overlay; nothing thinner than a pixel.
  auto px = [&](const cv::Point2f& p) { return cv::Point2f(p.x * scale, p.y * scale); };
  auto thick = [&](int t) { return std::max(1, static_cast<int>(std::lround(t * scale))); };
  for (int f = 0; next(f); ++f) {
    if (f < static_cast<int>(fit.time_s.size())) {
      std::string phases;
      for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const std::size_t l = order[rank];
        const LegFitResult& leg = fit.legs[l];
        const bool stance = contacts[l].contact[f];
        const double lateral = offset_of(l);
        std::vector<cv::Point2f> joints;
        for (int frame : {frames.hip, frames.knee, frames.ankle, frames.foot}) {
          double x, y, angle;
          PlanarFrame(leg_geometry, frames, frame, leg.link_lengths_m.data(), leg.q[f].data(), &x,
                      &y, &angle);
          const Eigen::Vector2d sagittal = leg.hip_m[f] + Eigen::Vector2d(x, y);
          try {
            joints.push_back(
                px(ToCv(plane.PlaneToPixel({sign * sagittal.x(), sagittal.y()}, lateral))));
          } catch (const Error&) {
            joints.clear();  // behind the camera: nothing sensible to draw
            break;
          }
        }
        const int thickness = rank + 1 == order.size() ? 3 : 2;
        const cv::Scalar colour = stance ? kStanceBgr : kSwingBgr;
        for (std::size_t j = 1; j < joints.size(); ++j)
          cv::line(image, joints[j - 1], joints[j], colour, thick(thickness), cv::LINE_AA);
        for (const cv::Point2f& p : joints)
          cv::circle(image, p, thick(thickness + 1), colour, -1, cv::LINE_AA);
        const bool belt = options.treadmill && options.treadmill->treadmill;
        phases += "  " + leg.leg + (stance ? (belt ? ": stance (on belt)" : ": stance") : ": swing");
      }
      for (const MarkerRow* r : markers_of[f]) {
        cv::circle(image,
                   px(cv::Point2f(static_cast<float>(r->u_px), static_cast<float>(r->v_px))),
                   thick(6), kMarkerBgr, 1, cv::LINE_AA);
      }
      char text[160];
      std::snprintf(text, sizeof text, "frame %d  t = %.3f s", f, fit.time_s[f]);
      const TreadmillEstimate* belt = options.treadmill;
      if (belt && belt->treadmill && f < static_cast<int>(belt->speed_m_s.size())) {
        const std::size_t used = std::strlen(text);
        std::snprintf(text + used, sizeof text - used, "  belt %.0f mm/s",
                      belt->speed_m_s[f] * 1000);
      }
      for (int pass = 0; pass < 2; ++pass) {  // dark outline, then white text: legible anywhere
        const cv::Scalar c = pass ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0);
        const int t = pass ? 1 : 4;
        // Text shrinks less than the drawing: below 0.6 it is no longer legible.
        const double ts = std::max(scale, 0.6);
        const cv::Point at1(static_cast<int>(12 * ts), static_cast<int>(28 * ts)),
            at2(static_cast<int>(12 * ts), static_cast<int>(56 * ts));
        const int tt = std::max(1, static_cast<int>(std::lround(t * ts)));
        cv::putText(image, text, at1, cv::FONT_HERSHEY_SIMPLEX, 0.7 * ts, c, tt, cv::LINE_AA);
        cv::putText(image, phases, at2, cv::FONT_HERSHEY_SIMPLEX, 0.6 * ts, c, tt, cv::LINE_AA);
      }
    }
    writer.Write(image);
    written = f + 1;
    progress.Update(f + 1);
  }
  writer.Close();
  std::error_code ec;
  fs::rename(tmp, out, ec);
  tmp_guard.done = !ec;
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(out.string() + ": cannot move the finished overlay into place");
  }
  return written;
}

void CheckVideoFrames(const std::filesystem::path& file, int frames_expected,
                      const std::string& shown_name) {
  // The container's own frame index (the mp4's sample table, written only when the encoder
  // finished) and a decodable first frame: a full disk or a killed encoder leaves a file that
  // does not open, or indexes fewer frames. Decoding every frame again would cost as much as
  // the tracking's decode (issue 14), for no more certainty.
  int frames = 0;
  try {
    VideoDecoder decoder(file);
    if (decoder.Read(nullptr)) frames = decoder.frame_count();
  } catch (const Error&) {
    frames = 0;  // does not open: reported below as no frames
  }
  Check(frames == frames_expected,
        shown_name + ": reading it back gives " + std::to_string(frames) + " frames, not the " +
            std::to_string(frames_expected) + " written (disk full, or the encoder failed)");
}

}  // namespace gaitkit
