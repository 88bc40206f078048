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

#include "gaitkit/video/compact_frame.h"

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
  // The next frame passed over unconverted (kept when it is one of the kept frames); false as
  // for Read.
  bool Skip();

  // A second pass over the video's first frames without decoding them again: called before
  // the first Read, it keeps the first `frames` frames as they are read (as decoded, half the
  // bytes of BGR for 4:2:0 video: compact_frame.h); after Rewind, Read and Skip give the kept
  // frames again, from the first, and then carry on where the reading had got to. Once only.
  void KeepForReplay(int frames);
  void Rewind();

 private:
  // A decoded frame in the queue: converted on the decoding thread, or (a frame to keep)
  // compact, converted by Read on the reading thread.
  struct Decoded {
    cv::Mat bgr;
    CompactFrame compact;
  };
  void Decode();
  bool Next(Decoded* decoded);  // the next frame: replayed, or from the decoding thread
  bool ToBgr(const Decoded& decoded, cv::Mat* frame);

  std::unique_ptr<VideoDecoder> decoder_;
  int width_ = 0, height_ = 0, frame_count_ = 0;
  double fps_ = 0;
  std::size_t capacity_;
  // The reading thread's: the kept frames, and the converter for compact ones.
  int keep_frames_ = 0, read_frames_ = 0;
  bool rewound_ = false;
  std::deque<CompactFrame> kept_, replay_;
  BgrConverter converter_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Decoded> queue_;
  bool finished_ = false, stop_ = false;
  std::thread thread_;  // started by the first Read or Skip
};

}  // namespace gaitkit
