#include "gaitkit/video/compact_frame.h"

#include <opencv2/core.hpp>

extern "C" {
#include <libswscale/swscale.h>
}

namespace gaitkit {

BgrConverter::~BgrConverter() { sws_freeContext(sws_); }

bool BgrConverter::Convert(const uint8_t* const data[4], const int stride[4], int format,
                           int width, int height, cv::Mat* bgr) {
  sws_ = sws_getCachedContext(sws_, width, height, static_cast<AVPixelFormat>(format), width,
                              height, AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (!sws_) return false;
  cv::Mat& target = quarter_turns_ == 0 ? *bgr : upright_;
  if (target.rows != height || target.cols != width || target.type() != CV_8UC3)
    target.create(height, width, CV_8UC3);
  uint8_t* planes[4] = {target.data, nullptr, nullptr, nullptr};
  int strides[4] = {static_cast<int>(target.step[0]), 0, 0, 0};
  if (sws_scale(sws_, data, stride, 0, height, planes, strides) != height) return false;
  if (quarter_turns_ != 0) {
    static constexpr cv::RotateFlags kTurn[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180,
                                                cv::ROTATE_90_COUNTERCLOCKWISE};
    cv::rotate(upright_, *bgr, kTurn[quarter_turns_ - 1]);
  }
  return true;
}

bool BgrConverter::Convert(const CompactFrame& frame, cv::Mat* bgr) {
  if (frame.empty()) return false;
  const uint8_t* data[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int p = 0; p < 4; ++p) {
    if (frame.offset[p] >= 0) data[p] = frame.bytes.data + frame.offset[p];
  }
  return Convert(data, frame.stride.data(), frame.format, frame.width, frame.height, bgr);
}

}  // namespace gaitkit
