#pragma once

// A decoded frame kept in the stream's own pixel format, and its conversion to BGR.
// Why: a 4:2:0 YUV frame (H.264, as nearly every camera writes) is half the bytes of its BGR
// image, and the frames `track` holds while it learns the colour gates (track_video.cc) are
// memory touched for the first time: on this kind of (ballooned) machine that costs up to
// ~1.7 ms per MiB (perf on bench/speed.sh's 720p clip: 0.63 CPU-s of `track`'s 6.1 for 134
// frames held as BGR).
// The conversion is libswscale's, bicubic weights, as OpenCV's videoio does it (the pixels are
// those OpenCV's VideoCapture gives), from planes laid out with the decoder's own row strides:
// a kept frame converts to the same bytes as the frame converted straight from the decoder.

#include <array>
#include <opencv2/core.hpp>

struct SwsContext;

namespace gaitkit {

struct CompactFrame {
  cv::Mat bytes;     // the planes back to back (1 row of bytes; HugePageAllocator's buffer)
  int format = -1;   // FFmpeg's AVPixelFormat
  int width = 0, height = 0;
  std::array<int, 4> stride{};                  // each plane's row stride (0: no rows, a palette)
  std::array<int, 4> offset{-1, -1, -1, -1};    // each plane's start in `bytes`; -1: no plane
  bool empty() const { return bytes.empty(); }
};

class BgrConverter {
 public:
  // `quarter_turns`: clockwise turns that make a frame upright (the stream's display matrix).
  explicit BgrConverter(int quarter_turns) : quarter_turns_(quarter_turns) {}
  ~BgrConverter();
  BgrConverter(const BgrConverter&) = delete;
  BgrConverter& operator=(const BgrConverter&) = delete;

  // The frame whose planes are `data` (FFmpeg's layout: up to 4 planes and their strides),
  // upright, into `bgr` (8UC3; created with its own allocator when empty or of another size).
  // False when libswscale cannot convert the format.
  bool Convert(const uint8_t* const data[4], const int stride[4], int format, int width,
               int height, cv::Mat* bgr);
  bool Convert(const CompactFrame& frame, cv::Mat* bgr);

 private:
  int quarter_turns_;
  SwsContext* sws_ = nullptr;  // rebuilt only when the frame's size or format changes
  cv::Mat upright_;            // the converted frame before its turn, when it is turned
};

}  // namespace gaitkit
