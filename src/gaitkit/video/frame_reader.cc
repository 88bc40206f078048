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
      capacity_(static_cast<std::size_t>(std::max(1, queue_frames))),
      converter_(decoder_->quarter_turns()) {}

FrameReader::~FrameReader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameReader::KeepForReplay(int frames) {
  Check(!thread_.joinable() && !rewound_,
        "FrameReader::KeepForReplay: called after the first frame was read");
  keep_frames_ = std::max(0, frames);
}

void FrameReader::Rewind() {
  Check(!rewound_, "FrameReader::Rewind: called twice");
  rewound_ = true;
  replay_ = std::move(kept_);
  kept_.clear();
}

void FrameReader::Decode() {
  // Only this thread touches decoder_ once it runs.
  for (int index = 0;; ++index) {
    Decoded frame;
    bool ok = false;
    try {
      // A frame to keep stays compact; any other is converted here, beside the reading thread
      // (its buffer one the allocator's pool had, released by whoever held it last, or new).
      if (index < keep_frames_) {
        ok = decoder_->ReadCompact(&frame.compact);
      } else {
        frame.bgr.allocator = HugePageAllocator();
        ok = decoder_->Read(&frame.bgr);  // false at the end, or at a corrupt packet
      }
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

bool FrameReader::Next(Decoded* decoded) {
  if (!replay_.empty()) {
    decoded->bgr.release();
    decoded->compact = std::move(replay_.front());
    replay_.pop_front();
    return true;
  }
  if (!thread_.joinable()) thread_ = std::thread(&FrameReader::Decode, this);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || finished_; });
    if (queue_.empty()) return false;
    *decoded = std::move(queue_.front());
    queue_.pop_front();
  }
  changed_.notify_all();
  if (!rewound_ && read_frames_ < keep_frames_ && !decoded->compact.empty())
    kept_.push_back(decoded->compact);  // shares the bytes
  ++read_frames_;
  return true;
}

bool FrameReader::ToBgr(const Decoded& decoded, cv::Mat* frame) {
  if (decoded.compact.empty()) {
    *frame = decoded.bgr;
    return true;
  }
  cv::Mat bgr;
  bgr.allocator = HugePageAllocator();
  if (!converter_.Convert(decoded.compact, &bgr)) return false;
  *frame = std::move(bgr);
  return true;
}

bool FrameReader::Read(cv::Mat* frame) {
  Decoded decoded;
  return Next(&decoded) && ToBgr(decoded, frame);
}

bool FrameReader::Skip() {
  Decoded decoded;
  return Next(&decoded);
}

}  // namespace gaitkit
