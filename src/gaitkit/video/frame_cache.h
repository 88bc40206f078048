#pragma once

// The frames decoded for tracking, kept (at the overlay's scale) for the overlay video, so
// `gaitkit run` decodes its video once instead of twice. `run` keeps them only for a reduced
// overlay (see trial_run.cc: at full size the fresh memory costs more than decoding again).
// Memory is bounded: once the frames
// would need more than `budget_bytes`, the cache lets them all go and says so (`overflowed`),
// and the overlay decodes the video again (slower, same output).
// The shrinking runs on the cache's own thread (a bounded queue of shared, uncopied frames), so
// the tracking loop that hands the frames over does not wait for it; the kept frames are the
// same whatever the timing (each is the shrunk copy of its own frame, in order).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>
#include <vector>

namespace gaitkit {

// The overlay's scale when the user names none (`run --overlay-scale auto`, the default): the
// video's own size halved until it is at most 960 px wide (1280x720 -> 640x360, 1920x1080 ->
// 960x540; the bundled 640x480 samples stay whole). Why: on 2 cores a full-size 720p overlay
// cannot keep up with the decoder (x264 alone then costs ~80 % of the decoding's CPU;
// bench/speed.sh), while 960 px is more than the report shows. Halving keeps the shrink an
// exact 2x2 (4x4, ...) average.
double AutoOverlayScale(cv::Size video);

class FrameCache {
 public:
  static constexpr double kAutoScale = 0;
  // `scale` in (0, 1]: the size frames are kept at (see OverlayFrameSize). kAutoScale: chosen
  // at the first frame by AutoOverlayScale; when that is 1 nothing is kept (at full size the
  // fresh memory costs more than decoding again, see trial_run.cc) and scale() says 1.
  FrameCache(double scale, std::size_t budget_bytes);
  ~FrameCache();
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  // Frame `index` (in order, from 0) as decoded. The buffer is shared, not copied (at scale 1
  // it is what is kept): the caller must not draw into it afterwards.
  void Add(int index, const cv::Mat& bgr);
  // Waits until every added frame is kept (or let go). Call it before the accessors below.
  void Finish();

  bool overflowed() const { return overflowed_; }
  // The scale the frames are kept at; kAutoScale until the first frame when it was asked for.
  double scale() const { return scale_; }
  const std::vector<cv::Mat>& frames() const { return frames_; }

 private:
  void Keep(const cv::Mat& bgr);  // on the cache's thread
  void Shrink();                  // the cache's thread

  double scale_;
  std::size_t budget_bytes_, used_bytes_ = 0;
  bool overflowed_ = false;
  bool keeping_ = true;  // false: an automatic scale of 1 (the overlay decodes again)
  int next_index_ = 0;
  std::vector<cv::Mat> frames_;  // shrunk ones: row ranges of strips (see Keep)
  cv::Mat strip_;                // the strip being filled
  int strip_used_ = 0;           // frames in it so far
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> queue_;  // handed over, not yet shrunk
  bool busy_ = false, finishing_ = false;
  std::thread thread_;  // last: started once everything above is set
};

// The overlay's frame size for a video of `size` at `scale`: rounded to even numbers (H.264
// 4:2:0 needs them) and at least 2×2.
cv::Size OverlayFrameSize(cv::Size size, double scale);

// `bgr` resized to `size` (area averaging, the right filter for shrinking), or `bgr` itself
// when it is that size already.
cv::Mat ResizeForOverlay(const cv::Mat& bgr, cv::Size size);

}  // namespace gaitkit
