#pragma once

// One video stream of a file decoded frame by frame into BGR images, by FFmpeg's libraries
// (libavformat, libavcodec, libswscale). Single-threaded use: FrameReader calls it from its
// decoding thread; the codec itself decodes on FFmpeg's own frame threads (cores + 1, as the
// ffmpeg program chooses), which is what keeps `track` near decode-only speed (issue 14).
// The BGR conversion is libswscale's with bicubic weights, as OpenCV's videoio does it, so the
// pixels are those OpenCV's VideoCapture gives.

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

#include "gaitkit/video/compact_frame.h"

namespace gaitkit {

// FFmpeg's own messages (process-wide): warnings and errors when verbose, none otherwise (our
// errors name the file; FFmpeg's name a packet).
void SetDecoderLogging(bool verbose);

class VideoDecoder {
 public:
  // Throws Error naming `video` when it cannot be opened or holds no decodable video stream.
  explicit VideoDecoder(const std::filesystem::path& video);
  ~VideoDecoder();
  VideoDecoder(const VideoDecoder&) = delete;
  VideoDecoder& operator=(const VideoDecoder&) = delete;

  // The frames as Read gives them: turned upright when the stream says the camera was held
  // turned by a quarter or half turn (a phone's display matrix), as players show them.
  int width() const { return width_; }
  int height() const { return height_; }
  double fps() const { return fps_; }         // the stream's average rate; 0 when unstated
  int frame_count() const { return count_; }  // the container's count; 0 when unknown

  // Decodes the next frame into `bgr` (8UC3; created there with its own allocator when
  // empty or of another size); with `bgr` null the frame is decoded and dropped, unconverted.
  // False at the end of the stream, and at the first packet the decoder refuses (a corrupt or
  // truncated file ends there, frames are never skipped: a skipped frame would shift every
  // later frame's time).
  bool Read(cv::Mat* bgr);
  // The next frame as decoded, not converted (compact_frame.h); false as for Read. A
  // BgrConverter of quarter_turns() turns it into what Read would have given.
  bool ReadCompact(CompactFrame* frame);
  int quarter_turns() const { return quarter_turns_; }

 private:
  struct Libav;
  bool Receive();  // the next decoded frame into av_->frame

  std::unique_ptr<Libav> av_;
  std::unique_ptr<BgrConverter> converter_;
  int width_ = 0, height_ = 0, count_ = 0;
  double fps_ = 0;
  int quarter_turns_ = 0;  // clockwise turns that make a frame upright (0-3)
};

}  // namespace gaitkit
