#include "gaitkit/video/frame_reader.h"

#include <algorithm>

#include "gaitkit/util/error.h"

namespace gaitkit {

FrameReader::FrameReader(const std::filesystem::path& video, int queue_frames)
    : capacity_(static_cast<std::size_t>(std::max(1, queue_frames))) {
  // FFmpeg only: with CAP_ANY a file FFmpeg refuses falls through to the camera backends,
  // and gPhoto2's USB autodetection leaks (LeakSanitizer, video_test: 45 KB from
  // libusb_get_device_list per refused file); no camera backend reads a video file anyway.
  capture_.open(video.string(), cv::CAP_FFMPEG);
  Check(capture_.isOpened(), video.string() +
                                 ": cannot be opened as a video (corrupt, or a codec FFmpeg does "
                                 "not know?)");
  width_ = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  height_ = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  frame_count_ = std::max(0, static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_COUNT)));
  // From here on only the decoding thread touches capture_.
  thread_ = std::thread(&FrameReader::Decode, this);
}

FrameReader::~FrameReader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

// handed_out_ is bounded (the queue and a few more: the frame being used, and one or two
// released ones to reuse), so the reader keeps few buffers alive beyond the queue's own
// (a 4K frame is 25 MB). A consumer that keeps many frames (the learning stretch, the
// overlay's cache) holds buffers the reader then forgets about and replaces with new ones.
constexpr std::size_t kSpareBuffers = 4;

cv::Mat FrameReader::Recycled() {
  for (auto it = handed_out_.begin(); it != handed_out_.end(); ++it) {
    // A reference count of 1 is this list's own: every other copy is gone, and none can come
    // back, since only this thread copies from the list. The acquire load orders the
    // consumer's last reads of the buffer before our writes into it.
    if (it->u != nullptr && __atomic_load_n(&it->u->refcount, __ATOMIC_ACQUIRE) == 1) {
      cv::Mat frame = std::move(*it);
      handed_out_.erase(it);
      return frame;
    }
  }
  return cv::Mat();
}

void FrameReader::Decode() {
  for (;;) {
    // capture_.read writes into `frame` in place when its size and type fit (cv::Mat::create),
    // so `frame` must be a buffer nobody else holds.
    cv::Mat frame = Recycled();
    bool ok = false;
    try {
      ok = capture_.read(frame) && !frame.empty();
    } catch (const cv::Exception&) {
      ok = false;  // a corrupt packet: the video ends here, as for a truncated file
    }
    std::unique_lock<std::mutex> lock(mutex_);
    if (!ok) {
      finished_ = true;
      changed_.notify_all();
      return;
    }
    changed_.wait(lock, [&] { return stop_ || queue_.size() < capacity_; });
    if (stop_) return;
    if (handed_out_.size() >= capacity_ + kSpareBuffers) handed_out_.pop_front();
    handed_out_.push_back(frame);
    queue_.push_back(std::move(frame));
    changed_.notify_all();
  }
}

bool FrameReader::Read(cv::Mat* frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !queue_.empty() || finished_; });
  if (queue_.empty()) return false;
  *frame = std::move(queue_.front());
  queue_.pop_front();
  changed_.notify_all();
  return true;
}

}  // namespace gaitkit
