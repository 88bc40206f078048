#include "gaitkit/video/frame_reader.h"

#include <algorithm>

#include "gaitkit/util/error.h"
#include "gaitkit/video/huge_page_allocator.h"
#include "gaitkit/video/video_decoder.h"

namespace gaitkit {

FrameReader::FrameReader(const std::filesystem::path& video, int queue_frames)
    : decoder_(std::make_unique<VideoDecoder>(video)),
      width_(decoder_->width()),
      height_(decoder_->height()),
      frame_count_(decoder_->frame_count()),
      fps_(decoder_->fps()),
      capacity_(static_cast<std::size_t>(std::max(1, queue_frames))) {
  // From here on only the decoding thread touches decoder_.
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
      ok = decoder_->Read(&frame);  // false at the end, or at a corrupt packet
    } catch (const std::exception&) {
      ok = false;  // no memory for the frame: the video ends here, as for a truncated file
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
