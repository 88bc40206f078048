#include "gaitkit/pipeline/overlay_video.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/progress.h"

namespace gaitkit {
namespace {

const cv::Scalar kStanceBgr(60, 200, 60), kSwingBgr(0, 150, 255), kMarkerBgr(255, 255, 255);

cv::Point2f ToCv(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

}  // namespace

void WriteOverlayVideo(const Subject& subject, const WalkingPlane& plane, const TrialFit& fit,
                       const std::vector<MarkerRow>& markers, const std::filesystem::path& video,
                       const std::filesystem::path& out, bool force,
                       const TreadmillEstimate* treadmill) {
  namespace fs = std::filesystem;
  Check(force || !fs::exists(out), out.string() + ": already exists; pass --force to overwrite it");
  cv::VideoCapture capture(video.string());
  Check(capture.isOpened(), video.string() + ": cannot be opened as a video");
  const double fps = capture.get(cv::CAP_PROP_FPS);
  const cv::Size size(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)),
                      static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)));
  const fs::path tmp = out.parent_path() / (out.stem().string() + ".tmp-gaitkit.mp4");
  cv::VideoWriter writer(tmp.string(), cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                         fps > 0 ? fps : 30.0, size);
  Check(writer.isOpened(), out.string() + ": cannot open an H.264 (avc1) writer");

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
  for (int f = 0; capture.read(image); ++f) {
    if (f < static_cast<int>(fit.time_s.size())) {
      std::string phases;
      for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const std::size_t l = order[rank];
        const LegFitResult& leg = fit.legs[l];
        const bool stance = fit.contacts[l].contact[f];
        const double lateral = offset_of(l);
        std::vector<cv::Point2f> joints;
        for (int frame : {frames.hip, frames.knee, frames.ankle, frames.foot}) {
          double x, y, angle;
          PlanarFrame(leg_geometry, frames, frame, leg.link_lengths_m.data(), leg.q[f].data(), &x,
                      &y, &angle);
          const Eigen::Vector2d sagittal = leg.hip_m[f] + Eigen::Vector2d(x, y);
          try {
            joints.push_back(
                ToCv(plane.PlaneToPixel({sign * sagittal.x(), sagittal.y()}, lateral)));
          } catch (const Error&) {
            joints.clear();  // behind the camera: nothing sensible to draw
            break;
          }
        }
        const int thickness = rank + 1 == order.size() ? 3 : 2;
        const cv::Scalar colour = stance ? kStanceBgr : kSwingBgr;
        for (std::size_t j = 1; j < joints.size(); ++j)
          cv::line(image, joints[j - 1], joints[j], colour, thickness, cv::LINE_AA);
        for (const cv::Point2f& p : joints)
          cv::circle(image, p, thickness + 1, colour, -1, cv::LINE_AA);
        const bool belt = treadmill && treadmill->treadmill;
        phases += "  " + leg.leg + (stance ? (belt ? ": stance (on belt)" : ": stance") : ": swing");
      }
      for (const MarkerRow* r : markers_of[f]) {
        cv::circle(image, cv::Point2f(static_cast<float>(r->u_px), static_cast<float>(r->v_px)), 6,
                   kMarkerBgr, 1, cv::LINE_AA);
      }
      char text[160];
      std::snprintf(text, sizeof text, "frame %d  t = %.3f s", f, fit.time_s[f]);
      if (treadmill && treadmill->treadmill && f < static_cast<int>(treadmill->speed_m_s.size())) {
        const std::size_t used = std::strlen(text);
        std::snprintf(text + used, sizeof text - used, "  belt %.0f mm/s",
                      treadmill->speed_m_s[f] * 1000);
      }
      for (int pass = 0; pass < 2; ++pass) {  // dark outline, then white text: legible anywhere
        const cv::Scalar c = pass ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0);
        const int t = pass ? 1 : 4;
        cv::putText(image, text, {12, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.7, c, t, cv::LINE_AA);
        cv::putText(image, phases, {12, 56}, cv::FONT_HERSHEY_SIMPLEX, 0.6, c, t, cv::LINE_AA);
      }
    }
    writer.write(image);
    progress.Update(f + 1);
  }
  writer.release();
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(out.string() + ": cannot move the finished overlay into place");
  }
}

}  // namespace gaitkit
