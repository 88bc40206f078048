#include "gaitkit/report/overlay_stills.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gaitkit/report/leg_series.h"
#include "gaitkit/util/error.h"
#include "gaitkit/video/video_decoder.h"

namespace gaitkit {
namespace {

// Stills wide enough to see the markers, small enough that three keep the page light.
constexpr int kStillWidthPx = 720;
constexpr int kJpegQuality = 82;

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::vector<OverlayStill> OverlayStills(const TrialFolder& t) {
  Check(!t.overlay.empty(), t.Reason("overlay.mp4"));
  Check(t.strides.has_value(), t.Reason("strides.csv"));
  Check(t.joints.has_value(), t.Reason("joints.csv"));
  const std::vector<StrideRow> strides = KeptStrideRows(*t.strides);
  Check(!strides.empty(), "strides.csv has no whole stride kept in the means to take the moments from");
  const StrideRow& s = strides.front();
  std::vector<OverlayStill> stills = {
      {"touchdown", s.leg, s.touchdown_s, 0, ""},
      {"mid-stance", s.leg, 0.5 * (s.touchdown_s + s.liftoff_s), 0, ""},
      {"mid-swing", s.leg, 0.5 * (s.liftoff_s + s.next_touchdown_s), 0, ""}};
  // The frame nearest each moment, by joints.csv's own frame numbers and times.
  const std::vector<LegSeries> legs = ReadLegSeries(*t.joints);
  Check(!legs.empty(), "joints.csv has no rows");
  const LegSeries& leg = legs.front();
  for (OverlayStill& still : stills) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < leg.time_s.size(); ++i) {
      if (std::abs(leg.time_s[i] - still.time_s) < std::abs(leg.time_s[best] - still.time_s))
        best = i;
    }
    still.frame = leg.frame[best];
    still.time_s = leg.time_s[best];
  }
  VideoDecoder video(t.overlay);
  const int last = std::max({stills[0].frame, stills[1].frame, stills[2].frame});
  cv::Mat image;
  // Read through rather than seek: H.264 seeking lands on key frames in some builds.
  for (int f = 0; f <= last; ++f) {
    Check(video.Read(&image), t.overlay.string() + ": ends before frame " + std::to_string(f) +
                                 " (the report needs frame " + std::to_string(last) + ")");
    for (OverlayStill& still : stills) {
      if (still.frame != f) continue;
      cv::Mat small = image;
      if (image.cols > kStillWidthPx) {
        cv::resize(image, small,
                   cv::Size(kStillWidthPx, image.rows * kStillWidthPx / image.cols), 0, 0,
                   cv::INTER_AREA);
      }
      std::vector<unsigned char> jpeg;
      cv::imencode(".jpg", small, jpeg, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality});
      still.jpeg_base64 = Base64(std::string(jpeg.begin(), jpeg.end()));
    }
  }
  return stills;
}

}  // namespace gaitkit
