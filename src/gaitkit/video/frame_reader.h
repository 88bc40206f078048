#pragma once

// A video's frames decoded on their own thread, ahead of the loop that uses them, through a
// bounded queue: decoding one frame overlaps tracking (or drawing) the previous one on the
// second core. Frames come out in decode order whatever the thread timing, so results do not
// depend on it; the queue holds at most `queue_frames` frames (2.7 MB each at 720p).
// Frame buffers come from HugePageAllocator, which reuses released ones: a fresh 2.7 MB
// buffer per frame page-faults on every write, which was ~10 % of `track`'s CPU on a 720p
// clip (perf).
//
// Decoded by FFmpeg's libraries directly (video_decoder.h), not through OpenCV's videoio
// (a departure from DESIGN.md's "FFmpeg through OpenCV videoio", issue 14): OpenCV 4.6 gives
// the decoder two threads whatever the machine (FFmpeg's own choice is cores + 1), copies
// every converted frame once more, and videoio's libraries cost every process ~0.06 s to load.

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>

namespace gaitkit {

class VideoDecoder;

class FrameReader {
 public:
  // Throws Error naming `video` when it cannot be opened.
  explicit FrameReader(const std::filesystem::path& video, int queue_frames = 6);
  ~FrameReader();
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;

  // As the container states them (before any frame is read).
  int width() const { return width_; }
  int height() const { return height_; }
  double fps() const { return fps_; }
  int frame_count() const { return frame_count_; }  // 0 when unknown

  // The next frame (its buffer is reused only after every copy of it is released); false at
  // the end of the video or at the first frame that fails to decode (a truncated or corrupt
  // file).
  bool Read(cv::Mat* frame);

 private:
  void Decode();

  std::unique_ptr<VideoDecoder> decoder_;
  int width_ = 0, height_ = 0, frame_count_ = 0;
  double fps_ = 0;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> queue_;
  bool finished_ = false, stop_ = false;
  std::thread thread_;  // last: started once everything above is set
};

}  // namespace gaitkit
