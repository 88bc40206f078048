// The decoder (FFmpeg's libraries), the threaded frame reader, the ffmpeg-piped writer and the
// frame cache: frames come back in order, close to what was written and with the pixels OpenCV's
// VideoCapture gives, failures are errors that name the file, and the cache keeps its memory
// bound.

#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <utility>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "camera/temp_dir.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "gaitkit/video/frame_cache.h"
#include "gaitkit/video/frame_reader.h"
#include "gaitkit/video/huge_page_allocator.h"
#include "gaitkit/video/piped_video_writer.h"
#include "gaitkit/video/video_decoder.h"

namespace {

namespace fs = std::filesystem;

// The shared helper: a unique folder per call, removed at exit.
fs::path TempDir() { return gaitkit::testing::TempDir("video_test"); }

constexpr int kWidth = 320, kHeight = 240, kFrames = 40;

// Frame k: a smooth background with a white bar whose left edge is at 6k px, so the order of
// the frames read back can be checked from the pixels.
cv::Mat Pattern(int k) {
  cv::Mat image(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x)
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(40 + x / 4),
                                            static_cast<uchar>(60 + y / 4), 90);
  }
  cv::rectangle(image, cv::Rect(6 * k, 60, 12, 120), cv::Scalar(255, 255, 255), cv::FILLED);
  return image;
}

// The left edge of the white bar in the middle row.
int BarLeft(const cv::Mat& image) {
  for (int x = 0; x < image.cols; ++x) {
    const cv::Vec3b p = image.at<cv::Vec3b>(image.rows / 2, x);
    if (p[0] > 200 && p[1] > 200 && p[2] > 200) return x;
  }
  return -1;
}

// kFrames pattern frames at 30 fps through the ffmpeg-piped writer (BGR down the pipe, or
// I420 converted in-process, as the overlay does).
void WritePatternClip(const fs::path& file, bool i420 = false) {
  gaitkit::VideoEncoderOptions options;
  options.convert_to_i420 = i420;
  gaitkit::PipedVideoWriter writer(file, {kWidth, kHeight}, 30.0, options);
  for (int k = 0; k < kFrames; ++k) writer.Write(Pattern(k));
  writer.Close();
}

class VideoIoPipe : public ::testing::TestWithParam<bool> {};

TEST_P(VideoIoPipe, WrittenFramesReadBackInOrderAndClose) {
  const fs::path dir = TempDir(), file = dir / "clip.mp4";
  WritePatternClip(file, GetParam());
  gaitkit::FrameReader reader(file, 3);  // a short queue: the decoder waits for the reader
  EXPECT_EQ(reader.width(), kWidth);
  EXPECT_EQ(reader.height(), kHeight);
  EXPECT_NEAR(reader.fps(), 30.0, 1e-6);
  cv::Mat frame;
  int k = 0;
  for (; reader.Read(&frame); ++k) {
    ASSERT_LT(k, kFrames);
    // Order: the bar is where frame k put it (x264 moves an edge by at most a pixel).
    EXPECT_NEAR(BarLeft(frame), 6 * k, 1) << "frame " << k;
    // Fidelity: H.264 at CRF 23 on this smooth picture stays within a few grey levels on
    // average (a frame from elsewhere in the clip differs by ~50 over the bar's 1440 px).
    cv::Mat diff;
    cv::absdiff(frame, Pattern(k), diff);
    EXPECT_LT(cv::mean(diff)[0], 3.0) << "frame " << k;
  }
  EXPECT_EQ(k, kFrames);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(BgrAndI420, VideoIoPipe, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? "I420" : "Bgr";
                         });

// Runs `command` in a shell and says whether it exited 0 (ffmpeg re-muxing a test clip).
bool Shell(const std::string& command) { return std::system(command.c_str()) == 0; }

// `clip`'s stream copied into `turned` with a display matrix of +90 deg (a phone held turned).
bool TurnedCopy(const fs::path& clip, const fs::path& turned) {
  return Shell("ffmpeg -v error -y -i '" + clip.string() + "' -c copy -metadata:s:v:0 rotate=90 '" +
               turned.string() + "'");
}

// Our decoder against OpenCV's videoio, the product's reader before issue 14 (and the one
// everyone's OpenCV scripts use): the same frame count, rate and size, and every pixel of every
// frame the same (both convert with libswscale's bicubic weights), on the bundled sample and
// on the pattern clip.
TEST(VideoDecoder, PixelsAreThoseOfOpenCvsVideoCapture) {
  const fs::path dir = TempDir(), clip = dir / "clip.mp4";
  WritePatternClip(clip);
  const fs::path sample = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos/dove_slow/video.mp4";
  for (const fs::path& file : {clip, sample}) {
    gaitkit::VideoDecoder decoder(file);
    cv::VideoCapture capture(file.string(), cv::CAP_FFMPEG);
    ASSERT_TRUE(capture.isOpened()) << file;
    EXPECT_EQ(decoder.width(), capture.get(cv::CAP_PROP_FRAME_WIDTH)) << file;
    EXPECT_EQ(decoder.height(), capture.get(cv::CAP_PROP_FRAME_HEIGHT)) << file;
    EXPECT_EQ(decoder.fps(), capture.get(cv::CAP_PROP_FPS)) << file;
    EXPECT_EQ(decoder.frame_count(), capture.get(cv::CAP_PROP_FRAME_COUNT)) << file;
    cv::Mat ours, theirs;
    int frames = 0;
    for (; decoder.Read(&ours); ++frames) {
      ASSERT_TRUE(capture.read(theirs)) << file << " frame " << frames;
      ASSERT_EQ(ours.size(), theirs.size());
      EXPECT_EQ(cv::norm(ours, theirs, cv::NORM_INF), 0) << file << " frame " << frames;
    }
    EXPECT_FALSE(capture.read(theirs)) << file << ": OpenCV reads more frames than we do";
    EXPECT_EQ(frames, decoder.frame_count()) << file;
  }
  fs::remove_all(dir);
}

// A frame read with no image is decoded (the next ones depend on it) but not converted; the
// frames after it are still the right ones.
TEST(VideoDecoder, FramesReadWithoutAnImageKeepTheOrder) {
  const fs::path dir = TempDir(), clip = dir / "clip.mp4";
  WritePatternClip(clip);
  gaitkit::VideoDecoder decoder(clip);
  cv::Mat frame;
  int k = 0;
  for (; decoder.Read(k % 3 == 0 ? &frame : nullptr); ++k) {
    if (k % 3 == 0) {
      EXPECT_NEAR(BarLeft(frame), 6 * k, 1) << "frame " << k;
    }
  }
  EXPECT_EQ(k, kFrames);
  fs::remove_all(dir);
}

// A phone held sideways writes upright pixels turned a quarter and a display matrix that says
// so: the frames come out as a player shows them, with width and height swapped. The reference
// is the ffmpeg program's own output (it applies the matrix by default). (OpenCV 4.6's
// VideoCapture turns this file the other way: its frames differ from ffmpeg's.)
TEST(VideoDecoder, TurnedVideoComesOutAsFfmpegShowsIt) {
  const fs::path dir = TempDir(), clip = dir / "clip.mp4", turned = dir / "turned.mp4",
                 shown = dir / "shown.ppm";
  WritePatternClip(clip);
  ASSERT_TRUE(TurnedCopy(clip, turned));
  ASSERT_TRUE(Shell("ffmpeg -v error -y -i '" + turned.string() + "' -frames:v 1 '" +
                    shown.string() + "'"));
  gaitkit::VideoDecoder plain(clip), decoder(turned);
  EXPECT_EQ(decoder.width(), kHeight);
  EXPECT_EQ(decoder.height(), kWidth);
  cv::Mat upright, ours;
  int k = 0;
  for (; plain.Read(&upright); ++k) {
    ASSERT_TRUE(decoder.Read(&ours)) << "frame " << k;
    cv::Mat expected;
    cv::rotate(upright, expected, cv::ROTATE_90_COUNTERCLOCKWISE);  // display matrix: +90 deg
    ASSERT_EQ(ours.size(), expected.size());
    EXPECT_EQ(cv::norm(ours, expected, cv::NORM_INF), 0) << "frame " << k;
    if (k == 0) {
      const cv::Mat ffmpeg_frame = cv::imread(shown.string());
      ASSERT_EQ(ffmpeg_frame.size(), ours.size());
      // ffmpeg's own conversion and turn: the same frame, within its rounding.
      EXPECT_LE(cv::norm(ours, ffmpeg_frame, cv::NORM_INF), 2);
    }
  }
  EXPECT_EQ(k, kFrames);
  EXPECT_FALSE(decoder.Read(&ours));
  fs::remove_all(dir);
}

// A file cut short whose index is at its start (as a camera that streams its file writes it):
// it opens, and the frames before the cut come out in order, none skipped, then the end.
TEST(VideoDecoder, CutFileEndsAtTheCutWithNoFrameSkipped) {
  const fs::path dir = TempDir(), clip = dir / "clip.mp4", streamed = dir / "streamed.mp4";
  WritePatternClip(clip);
  ASSERT_TRUE(Shell("ffmpeg -v error -y -i '" + clip.string() + "' -c copy -movflags +faststart '" +
                    streamed.string() + "'"));
  fs::resize_file(streamed, fs::file_size(streamed) * 6 / 10);
  gaitkit::VideoDecoder decoder(streamed);
  EXPECT_EQ(decoder.frame_count(), kFrames);  // what the index promised
  cv::Mat frame;
  int k = 0;
  for (; decoder.Read(&frame); ++k) EXPECT_NEAR(BarLeft(frame), 6 * k, 1) << "frame " << k;
  EXPECT_GT(k, 0);
  EXPECT_LT(k, kFrames);
  fs::remove_all(dir);
}

// The frame allocator (huge_page_allocator.h): a released frame-sized buffer is handed out
// again (no fresh pages), one still held never is, and small buffers and the pool's bound
// work as stated.
TEST(HugePageAllocator, ReusesReleasedBuffersAndNeverHeldOnes) {
  auto make = [](int rows, int cols) {
    cv::Mat m;
    m.allocator = gaitkit::HugePageAllocator();
    m.create(rows, cols, CV_8UC3);
    return m;
  };
  cv::Mat a = make(720, 1280);  // 2.7 MB: from a slab of huge pages
  ASSERT_TRUE(a.isContinuous());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data) % 64, 0u);
  a.setTo(cv::Scalar(1, 2, 3));
  uchar* const first = a.data;
  cv::Mat copy = a;  // a second reference: the buffer is still held
  a.release();
  cv::Mat b = make(720, 1280);
  EXPECT_NE(b.data, first);
  // Packed: the next buffer of the slab begins where the last one ends (no huge-page rounding).
  EXPECT_EQ(b.data, first + 720 * 1280 * 3);
  EXPECT_EQ(copy.at<cv::Vec3b>(719, 1279), cv::Vec3b(1, 2, 3));  // untouched by b
  copy.release();  // now released: the next one of that size is this buffer again
  cv::Mat c = make(720, 1280);
  EXPECT_EQ(c.data, first);
  // A ROI of a pooled Mat keeps the whole buffer held.
  cv::Mat strip = make(720 * 2, 1280);
  cv::Mat half = strip.rowRange(720, 1440);
  uchar* const strip_data = strip.data;
  strip.release();
  cv::Mat d = make(720 * 2, 1280);
  EXPECT_NE(d.data, strip_data);
  half.release();
  // A request somewhat smaller than a released buffer takes it (the frame cache's strips).
  uchar* const c_data = c.data;
  c.release();
  cv::Mat e = make(700, 1280);
  EXPECT_EQ(e.data, c_data);
  e.release();
  // Small buffers are plain memory, and work like any Mat.
  cv::Mat small = make(10, 10);
  small.setTo(cv::Scalar(7, 7, 7));
  EXPECT_EQ(cv::sum(small)[0], 700);
  // More than the pool's bound released: every buffer is handed out again (the resident ones
  // first; the pages of those beyond the bound were given back, and a reused one reads as
  // written afresh). Under the sanitizer build a buffer freed twice is a reported failure here.
  const std::size_t pooled = gaitkit::kPooledBytes / (720 * 1280 * 3);
  std::vector<cv::Mat> many;
  for (std::size_t k = 0; k < pooled + 16; ++k) {
    many.push_back(make(720, 1280));
    many.back().setTo(cv::Scalar(1, 1, 1));  // resident
  }
  std::set<const uchar*> released;
  for (const cv::Mat& m : many) released.insert(m.data);
  const uchar* const first_released = many.front().data;
  const uchar* const last_released = many.back().data;
  many.clear();  // released front to back: the last ones exceed the bound
  // Resident 4 KiB pages inside a buffer (mincore): the first one released is kept, the last
  // one's pages were given back.
  auto resident_pages = [](const uchar* data) {
    const std::size_t page = 4096;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
    const std::size_t bytes = (720 * 1280 * 3 - page) / page * page;
    std::vector<unsigned char> in_core(bytes / page);
    EXPECT_EQ(mincore(reinterpret_cast<void*>(begin), bytes, in_core.data()), 0);
    std::size_t n = 0;
    for (unsigned char page_flags : in_core) n += page_flags & 1;
    return n;
  };
  EXPECT_EQ(resident_pages(first_released), (720 * 1280 * 3 - 4096) / 4096);
  EXPECT_EQ(resident_pages(last_released), 0u);
  std::size_t reused = 0;
  for (std::size_t k = 0; k < pooled + 16; ++k) {
    many.push_back(make(720, 1280));
    many.back().setTo(cv::Scalar(4, 5, 6));
    reused += released.count(many.back().data);
  }
  for (const cv::Mat& m : many) ASSERT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(4, 5, 6));
  EXPECT_EQ(reused, pooled + 16);
}

// A frame's buffer is reused only once every copy of it is gone: frames the consumer keeps
// (every 5th here, as the learning stretch and the overlay cache keep frames) still show their
// own bar after 40 more decodes. (That released buffers come back is the allocator's test
// above; these 320x240 frames are below its pooled size.)
TEST(VideoIo, KeptFramesAreNeverOverwrittenAndReleasedOnesAreReused) {
  const fs::path dir = TempDir(), file = dir / "clip.mp4";
  WritePatternClip(file);
  gaitkit::FrameReader reader(file, 3);
  std::vector<std::pair<int, cv::Mat>> kept;
  cv::Mat frame;
  for (int k = 0; reader.Read(&frame); ++k) {
    if (k % 5 == 0) kept.emplace_back(k, frame);
  }
  ASSERT_EQ(kept.size(), static_cast<std::size_t>(kFrames / 5));
  for (const auto& [k, image] : kept) EXPECT_NEAR(BarLeft(image), 6 * k, 1) << "kept frame " << k;
  fs::remove_all(dir);
}

// The colour-learning pass (track_video.cc): the first frames read or skipped, kept as
// decoded, then read again from the first after Rewind and on to the end. Every frame must be
// the same bytes as a plain read gives (the kept ones are converted later, on the reading
// thread, from a copy of the decoder's planes), for an upright and a turned stream, whether
// the learning stopped inside the kept stretch or read all of it; and for a paletted stream
// (PNG frames in 8-bit palette: a plane with no rows, only the palette).
TEST(VideoIo, ReplayedFramesAreThoseOfAPlainRead) {
  const fs::path dir = TempDir(), clip = dir / "clip.mp4", turned = dir / "turned.mp4",
                 paletted = dir / "paletted.mkv";
  WritePatternClip(clip);
  ASSERT_TRUE(TurnedCopy(clip, turned));
  ASSERT_TRUE(Shell("ffmpeg -v error -y -i '" + clip.string() +
                    "' -c:v png -pix_fmt pal8 '" + paletted.string() + "'"));
  for (const fs::path& file : {clip, turned, paletted}) {
    std::vector<cv::Mat> plain;
    {
      gaitkit::FrameReader reader(file);
      cv::Mat frame;
      while (reader.Read(&frame)) plain.push_back(frame.clone());
    }
    ASSERT_EQ(plain.size(), static_cast<std::size_t>(kFrames)) << file;
    for (const int learned : {7, 25}) {  // frames read before Rewind (all 25 kept: the second)
      gaitkit::FrameReader reader(file, 3);
      reader.KeepForReplay(25);
      cv::Mat frame;
      for (int k = 0; k < learned; ++k) {
        if (k % 3 != 0) {
          ASSERT_TRUE(reader.Skip()) << file << " frame " << k;
          continue;
        }
        ASSERT_TRUE(reader.Read(&frame)) << file << " frame " << k;
        EXPECT_EQ(cv::norm(frame, plain[k], cv::NORM_INF), 0) << file << " learning frame " << k;
      }
      reader.Rewind();
      int k = 0;
      for (; reader.Read(&frame); ++k) {
        ASSERT_LT(k, kFrames) << file;
        ASSERT_EQ(frame.size(), plain[k].size()) << file << " frame " << k;
        EXPECT_EQ(cv::norm(frame, plain[k], cv::NORM_INF), 0) << file << " frame " << k;
      }
      EXPECT_EQ(k, kFrames) << file << " after " << learned << " frames learned";
    }
  }
  fs::remove_all(dir);
}

TEST(VideoIo, ReaderStopsCleanlyWhenDestroyedEarly) {
  const fs::path dir = TempDir(), file = dir / "clip.mp4";
  WritePatternClip(file);
  {
    gaitkit::FrameReader reader(file, 2);
    cv::Mat frame;
    ASSERT_TRUE(reader.Read(&frame));
    EXPECT_NEAR(BarLeft(frame), 0, 1);
  }  // the decoding thread, blocked on a full queue, must end here
  fs::remove_all(dir);
}

TEST(VideoIo, TruncatedVideoEndsEarlyWithoutError) {
  const fs::path dir = TempDir(), file = dir / "clip.mp4";
  WritePatternClip(file);
  // Cut the file: the frames after the cut are gone (ffmpeg writes the index at the end,
  // so a cut file may not open at all: then it is an error naming the file, not a crash).
  fs::resize_file(file, fs::file_size(file) / 2);
  try {
    gaitkit::FrameReader reader(file);
    cv::Mat frame;
    int k = 0;
    while (reader.Read(&frame)) ++k;
    EXPECT_LT(k, kFrames);
  } catch (const gaitkit::Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(VideoIo, ErrorsNameTheFile) {
  const fs::path dir = TempDir();
  const fs::path missing = dir / "no_such.mp4";
  try {
    gaitkit::FrameReader reader(missing);
    FAIL() << "opened a missing file";
  } catch (const gaitkit::Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  // An output folder that does not exist: the encoder cannot write, and says where.
  const fs::path unwritable = dir / "no_such_folder" / "out.mp4";
  try {
    gaitkit::PipedVideoWriter writer(unwritable, {kWidth, kHeight}, 30.0);
    for (int k = 0; k < kFrames; ++k) writer.Write(Pattern(k));
    writer.Close();
    FAIL() << "wrote into a missing folder";
  } catch (const gaitkit::Error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(gaitkit::PipedVideoWriter(dir / "odd.mp4", {321, 240}, 30.0), gaitkit::Error);
  EXPECT_FALSE(fs::exists(unwritable));
  fs::remove_all(dir);
}

TEST(FrameCache, KeepsFramesAtScaleWithinItsBudget) {
  EXPECT_EQ(gaitkit::OverlayFrameSize({1280, 720}, 0.5), cv::Size(640, 360));
  EXPECT_EQ(gaitkit::OverlayFrameSize({1281, 719}, 1.0), cv::Size(1282, 720));  // even
  // Half scale: 160x120x3 = 57600 bytes a frame; the budget holds exactly 3.
  gaitkit::FrameCache cache(0.5, 3 * 57600);
  for (int k = 0; k < 3; ++k) cache.Add(k, Pattern(k));
  cache.Finish();
  EXPECT_FALSE(cache.overflowed());
  ASSERT_EQ(cache.frames().size(), 3u);
  EXPECT_EQ(cache.frames()[2].size(), cv::Size(160, 120));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(BarLeft(cache.frames()[k]), 3 * k, 1) << k;  // 6k at full size
  EXPECT_THROW(cache.Add(3, Pattern(3)), gaitkit::Error);  // after Finish
  gaitkit::FrameCache over(0.5, 3 * 57600);
  for (int k = 0; k < 4; ++k) over.Add(k, Pattern(k));
  over.Finish();
  EXPECT_TRUE(over.overflowed());
  EXPECT_TRUE(over.frames().empty());  // all let go: the overlay decodes again
  // Shrunk frames share strips of 8 (frame_cache.cc): 20 frames span three, and each keeps
  // its own picture.
  gaitkit::FrameCache strips(0.5, 20 * 57600);
  for (int k = 0; k < 20; ++k) strips.Add(k, Pattern(k));
  strips.Finish();
  ASSERT_EQ(strips.frames().size(), 20u);
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(strips.frames()[k].size(), cv::Size(160, 120)) << k;
    EXPECT_NEAR(BarLeft(strips.frames()[k]), 3 * k, 1) << k;
  }
  gaitkit::FrameCache order(0.5, 3 * 57600);
  EXPECT_THROW(order.Add(1, Pattern(1)), gaitkit::Error);  // frames must come in order
  EXPECT_THROW(gaitkit::FrameCache(-0.5, 1), gaitkit::Error);
  EXPECT_THROW(gaitkit::FrameCache(1.5, 1), gaitkit::Error);
}

// The default overlay size (issue 14): halved until at most 960 px wide, so 720p and 1080p
// overlays are encoded at a quarter of the pixels, 4K at a sixteenth, and the bundled 640x480
// samples whole.
TEST(FrameCache, AutomaticScaleHalvesUntil960PxWide) {
  EXPECT_EQ(gaitkit::AutoOverlayScale({640, 480}), 1.0);
  EXPECT_EQ(gaitkit::AutoOverlayScale({960, 540}), 1.0);
  EXPECT_EQ(gaitkit::AutoOverlayScale({1280, 720}), 0.5);
  EXPECT_EQ(gaitkit::AutoOverlayScale({1920, 1080}), 0.5);
  EXPECT_EQ(gaitkit::AutoOverlayScale({3840, 2160}), 0.25);
  // Chosen at the first frame; at 1 nothing is kept (the overlay decodes again).
  gaitkit::FrameCache small(gaitkit::FrameCache::kAutoScale, std::size_t{1} << 30);
  EXPECT_EQ(small.scale(), gaitkit::FrameCache::kAutoScale);
  for (int k = 0; k < 3; ++k) small.Add(k, Pattern(k));  // 320x240
  small.Finish();
  EXPECT_EQ(small.scale(), 1.0);
  EXPECT_TRUE(small.frames().empty());
  EXPECT_FALSE(small.overflowed());
  gaitkit::FrameCache wide(gaitkit::FrameCache::kAutoScale, std::size_t{1} << 30);
  for (int k = 0; k < 2; ++k) wide.Add(k, cv::Mat(720, 1280, CV_8UC3, cv::Scalar(k, k, k)));
  EXPECT_EQ(wide.scale(), 0.5);  // known as soon as the first frame is in
  wide.Finish();
  ASSERT_EQ(wide.frames().size(), 2u);
  EXPECT_EQ(wide.frames()[1].size(), cv::Size(640, 360));
  EXPECT_EQ(wide.frames()[1].at<cv::Vec3b>(100, 100), cv::Vec3b(1, 1, 1));
}

}  // namespace
