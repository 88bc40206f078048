#include "gaitkit/video/frame_reader.h"

#include <algorithm>

#include "gaitkit/util/error.h"
#include "gaitkit/video/huge_page_allocator.h"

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

void FrameReader::Decode() {
  for (;;) {
    // A buffer the allocator's pool had (released by whoever held it last) or a new one.
    cv::Mat frame;
    frame.allocator = HugePageAllocator();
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
