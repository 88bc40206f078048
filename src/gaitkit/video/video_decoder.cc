#include "gaitkit/video/video_decoder.h"

#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>

#include "gaitkit/util/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/imgutils.h>
}

#include "gaitkit/video/huge_page_allocator.h"

namespace gaitkit {
namespace {

double Rate(AVRational r) { return r.num > 0 && r.den > 0 ? av_q2d(r) : 0.0; }

// Clockwise quarter turns that make the stream's frames upright, from its display matrix
// (as the ffmpeg program reads it: the matrix gives the counter-clockwise turn to display).
int QuarterTurns(const AVStream* stream) {
  const auto* matrix = reinterpret_cast<const int32_t*>(
      av_stream_get_side_data(stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr));
  if (!matrix) return 0;
  const double clockwise_deg = -av_display_rotation_get(matrix);
  if (!std::isfinite(clockwise_deg)) return 0;
  const int turns = static_cast<int>(std::lround(clockwise_deg / 90.0)) % 4;
  return turns < 0 ? turns + 4 : turns;
}

}  // namespace

void SetDecoderLogging(bool verbose) { av_log_set_level(verbose ? AV_LOG_WARNING : AV_LOG_QUIET); }

// The libav objects of one open stream; freed in reverse order of creation.
struct VideoDecoder::Libav {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  int stream = -1;
  bool draining = false;  // the end of the file was reached: only buffered frames are left

  ~Libav() {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

VideoDecoder::VideoDecoder(const std::filesystem::path& video) : av_(std::make_unique<Libav>()) {
  const std::string name = video.string();
  const std::string refused =
      name + ": cannot be opened as a video (corrupt, or a codec FFmpeg does not know?)";
  Check(avformat_open_input(&av_->format, name.c_str(), nullptr, nullptr) == 0, refused);
  Check(avformat_find_stream_info(av_->format, nullptr) >= 0, refused);
  const AVCodec* codec = nullptr;
  av_->stream = av_find_best_stream(av_->format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  Check(av_->stream >= 0 && codec, name + ": holds no video stream FFmpeg can decode");
  const AVStream* stream = av_->format->streams[av_->stream];
  av_->codec = avcodec_alloc_context3(codec);
  Check(av_->codec && avcodec_parameters_to_context(av_->codec, stream->codecpar) >= 0, refused);
  // 0: FFmpeg's own choice, cores + 1 frame threads (OpenCV 4.6 fixed this at 2).
  av_->codec->thread_count = 0;
  av_->codec->thread_type = FF_THREAD_FRAME | FF_THREAD_SLICE;
  Check(avcodec_open2(av_->codec, codec, nullptr) == 0, refused);
  av_->packet = av_packet_alloc();
  av_->frame = av_frame_alloc();
  Check(av_->packet && av_->frame, name + ": out of memory opening the video");

  quarter_turns_ = QuarterTurns(stream);
  converter_ = std::make_unique<BgrConverter>(quarter_turns_);
  const bool sideways = quarter_turns_ % 2 == 1;
  width_ = sideways ? stream->codecpar->height : stream->codecpar->width;
  height_ = sideways ? stream->codecpar->width : stream->codecpar->height;
  Check(width_ > 0 && height_ > 0, name + ": the video stream states no frame size");
  fps_ = Rate(stream->avg_frame_rate);
  if (fps_ <= 0) fps_ = Rate(stream->r_frame_rate);
  // The container's count, or (some containers state none) its duration times the rate.
  int64_t frames = stream->nb_frames;
  if (frames <= 0 && fps_ > 0) {
    double duration_s =
        av_->format->duration > 0 ? static_cast<double>(av_->format->duration) / AV_TIME_BASE : 0.0;
    if (duration_s <= 0 && stream->duration > 0)
      duration_s = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
    frames = static_cast<int64_t>(std::floor(duration_s * fps_ + 0.5));
  }
  count_ = frames > 0 && frames < (int64_t{1} << 31) ? static_cast<int>(frames) : 0;
}

VideoDecoder::~VideoDecoder() = default;

bool VideoDecoder::Read(cv::Mat* bgr) {
  if (!Receive()) return false;
  AVFrame* f = av_->frame;
  const bool converted =
      !bgr || converter_->Convert(f->data, f->linesize, f->format, f->width, f->height, bgr);
  av_frame_unref(f);
  return converted;
}

bool VideoDecoder::ReadCompact(CompactFrame* out) {
  if (!Receive()) return false;
  AVFrame* f = av_->frame;
  CompactFrame c;
  c.format = f->format, c.width = f->width, c.height = f->height;
  // Each plane's size with the frame's own strides, so that the conversion reads the same
  // layout as from the decoder. A layout this cannot size (a hardware or bitstream format)
  // libswscale cannot convert either: Read would fail on it too.
  std::size_t sizes[4] = {0, 0, 0, 0};
  ptrdiff_t strides[4];
  for (int p = 0; p < 4; ++p) strides[p] = f->linesize[p];
  bool sized = av_image_fill_plane_sizes(sizes, static_cast<AVPixelFormat>(f->format), f->height,
                                         strides) >= 0;
  for (int p = 0; p < 4 && sized; ++p) sized = f->linesize[p] >= 0;
  if (!sized) {
    av_frame_unref(f);
    return false;
  }
  std::size_t total = 0;
  for (std::size_t s : sizes) total += (s + 63) / 64 * 64;  // each plane 64-byte aligned
  c.bytes.allocator = HugePageAllocator();
  c.bytes.create(1, static_cast<int>(total), CV_8UC1);
  std::size_t at = 0;
  for (int p = 0; p < 4; ++p) {
    if (sizes[p] == 0) continue;
    std::memcpy(c.bytes.data + at, f->data[p], sizes[p]);
    c.offset[p] = static_cast<int>(at), c.stride[p] = f->linesize[p];
    at += (sizes[p] + 63) / 64 * 64;
  }
  av_frame_unref(f);
  *out = std::move(c);
  return true;
}

bool VideoDecoder::Receive() {
  for (;;) {
    const int received = avcodec_receive_frame(av_->codec, av_->frame);
    if (received == 0) return true;
    if (received != AVERROR(EAGAIN) || av_->draining) return false;  // the end, or an error
    // The decoder wants input: the next packet of our stream, or the end of the file.
    const int read = av_read_frame(av_->format, av_->packet);
    if (read < 0) {
      // End of file (or a truncated one): the frames the decoder still holds come out next.
      av_->draining = true;
      if (avcodec_send_packet(av_->codec, nullptr) < 0) return false;
      continue;
    }
    if (av_->packet->stream_index != av_->stream) {
      av_packet_unref(av_->packet);
      continue;
    }
    const int sent = avcodec_send_packet(av_->codec, av_->packet);
    av_packet_unref(av_->packet);
    if (sent < 0) return false;  // a packet the decoder refuses: the video ends here
  }
}

}  // namespace gaitkit
