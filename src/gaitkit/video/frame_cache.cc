#include "gaitkit/video/frame_cache.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "gaitkit/util/error.h"
#include "gaitkit/video/huge_page_allocator.h"

namespace gaitkit {

namespace {
// Frames handed over but not yet shrunk (2.7 MB each at 720p, shared with the decoder's).
constexpr std::size_t kQueueFrames = 8;
// Shrunk frames are kept in strips, one buffer each from HugePageAllocator, of as many as fit
// in a kept 4:2:0 frame's bytes (1.5 a pixel; two BGR frames at half size): a 640x360 frame
// alone (0.7 MB) is below a huge page, and 600 of them in fresh ordinary memory page-faulted
// 170 000 times (perf, the 10 s 720p bench clip); and a strip that size takes the buffer of a
// frame the colour-learning stretch kept (FrameReader::KeepForReplay, track_video.cc) once it
// is tracked, rather than fresh memory, which on this kind of VM costs ~1.7 ms per MiB at the
// first touch: 0.6 CPU-s of `run` on that clip.
int StripFrames(cv::Size decoded, cv::Size shrunk) {
  return std::max(1, decoded.area() / std::max(1, 2 * shrunk.area()));
}
}  // namespace

FrameCache::FrameCache(double scale, std::size_t budget_bytes)
    : scale_(scale), budget_bytes_(budget_bytes) {
  Check(scale == kAutoScale || (scale > 0 && scale <= 1),
        "overlay scale must be in (0, 1], got " + std::to_string(scale));
  thread_ = std::thread(&FrameCache::Shrink, this);
}

FrameCache::~FrameCache() { Finish(); }

double AutoOverlayScale(cv::Size video) {
  double scale = 1;
  while (video.width * scale > 960) scale /= 2;
  return scale;
}

void FrameCache::Add(int index, const cv::Mat& bgr) {
  Check(index == next_index_++, "frame cache: frames must come in order");
  std::unique_lock<std::mutex> lock(mutex_);
  Check(!finishing_, "frame cache: a frame added after Finish()");
  // The scale is decided here, before the frame is queued, so scale() is known at once.
  if (index == 0 && scale_ == kAutoScale) {
    scale_ = AutoOverlayScale(bgr.size());
    keeping_ = scale_ < 1;
  }
  if (!keeping_) return;
  changed_.wait(lock, [&] { return queue_.size() < kQueueFrames; });
  queue_.push_back(bgr);
  changed_.notify_all();
}

void FrameCache::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finishing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameCache::Shrink() {
  for (;;) {
    cv::Mat frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || finishing_; });
      if (queue_.empty()) return;  // finishing, and all done
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    Keep(frame);
  }
}

void FrameCache::Keep(const cv::Mat& bgr) {
  if (overflowed_) return;
  const cv::Size size = OverlayFrameSize(bgr.size(), scale_);
  const std::size_t bytes = static_cast<std::size_t>(size.area()) * bgr.elemSize();
  if (used_bytes_ + bytes > budget_bytes_) {
    overflowed_ = true;
    frames_.clear();
    frames_.shrink_to_fit();
    strip_ = cv::Mat();
    used_bytes_ = 0;
    return;
  }
  used_bytes_ += bytes;
  if (size == bgr.size()) {
    frames_.push_back(bgr);  // kept as decoded (scale 1): shared, not copied
    return;
  }
  const int strip_frames = StripFrames(bgr.size(), size);
  if (strip_.empty() || strip_used_ == strip_frames) {
    strip_ = cv::Mat();
    strip_.allocator = HugePageAllocator();
    strip_.create(size.height * strip_frames, size.width, bgr.type());
    strip_used_ = 0;
  }
  // resize writes into the strip's rows in place (they have the size and type it asks for).
  cv::Mat kept = strip_.rowRange(strip_used_ * size.height, (strip_used_ + 1) * size.height);
  ++strip_used_;
  cv::resize(bgr, kept, size, 0, 0, cv::INTER_AREA);
  frames_.push_back(kept);
}

cv::Size OverlayFrameSize(cv::Size size, double scale) {
  auto even = [](double v) { return std::max(2, 2 * static_cast<int>(std::lround(v / 2))); };
  return {even(size.width * scale), even(size.height * scale)};
}

cv::Mat ResizeForOverlay(const cv::Mat& bgr, cv::Size size) {
  if (bgr.size() == size) return bgr;
  cv::Mat out;
  cv::resize(bgr, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace gaitkit
