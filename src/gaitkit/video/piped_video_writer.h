#pragma once

// An H.264 file written by an `ffmpeg` process that reads raw frames (BGR, or I420 converted
// here: VideoEncoderOptions::convert_to_i420) from a pipe, fed by a
// thread of our own through a bounded queue: drawing the next frame, decoding and x264's own
// threads all overlap. x264's fast presets encode 720p several times faster than the
// default (`medium`, what OpenCV's writer uses) at a quality that does not matter for a
// drawing over the video; `ultrafast` halves veryfast's time again (measured on the bench's
// 720p clip: 3.3 against 8 ms a frame of CPU) for a larger file (~3 Mbit/s). The `ffmpeg`
// program is required (no fallback to OpenCV's in-process writer: linking OpenCV's videoio
// cost every gaitkit process ~0.06 s of start-up, issue 14). x264 gives the same bytes for the
// same frames whatever its thread timing.

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

namespace gaitkit {

struct VideoEncoderOptions {
  std::string preset = "ultrafast";  // x264's speed/size trade-off
  int crf = 23;                     // x264's constant quality (lower: better, bigger)
  int queue_frames = 4;             // frames waiting for the encoder
  // Frames go down the pipe as I420 (4:2:0 YUV, BT.601 studio range), converted here by
  // OpenCV's vectorised conversion, rather than as BGR for ffmpeg's swscale to convert: half
  // the bytes, and swscale's BGR input path was a third of the overlay encoder's time (600
  // frames at 640x360: 0.62 s with BGR in, 0.44 s with I420 in). Off for the synthetic
  // renderer, whose videos (and so the stress suite's measured sizes) stay the same encoding.
  bool convert_to_i420 = false;
};

class PipedVideoWriter {
 public:
  // Starts the encoder writing `out` (overwritten). Frames must be `size` (even width and
  // height, as H.264 4:2:0 needs) and CV_8UC3 BGR. Throws Error naming `out` when no encoder
  // can be started (no ffmpeg on PATH, say).
  PipedVideoWriter(const std::filesystem::path& out, cv::Size size, double fps,
                   const VideoEncoderOptions& options = {});
  ~PipedVideoWriter();  // without Close(): stops the encoder; the file is incomplete
  PipedVideoWriter(const PipedVideoWriter&) = delete;
  PipedVideoWriter& operator=(const PipedVideoWriter&) = delete;

  // Queues a frame (the writer keeps a reference: do not draw into it afterwards). Throws
  // Error when the encoder has failed.
  void Write(const cv::Mat& bgr);
  // Waits until every frame is encoded and the file is complete; throws Error (with the
  // encoder's message) when it is not.
  void Close();
  // "ffmpeg libx264 ultrafast": what wrote the file.
  const std::string& encoder() const { return encoder_; }

 private:
  void Feed();
  bool WriteAll(const unsigned char* data, std::size_t bytes);
  std::string FailureMessage();

  std::filesystem::path out_, log_;
  cv::Size size_;
  bool i420_ = false;
  std::string encoder_;
  int pid_ = -1, pipe_fd_ = -1;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> queue_;
  bool closing_ = false, failed_ = false, closed_ = false;
  std::thread thread_;
};

}  // namespace gaitkit
