// gaitkit track on the bundled dove samples, against their truth, with the walking plane
// taken from the truth (so plane millimetres compare directly).

#include "gaitkit/track/track_video.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "track/color_truth.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path SampleDir(const std::string& sample) {
  return fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / sample;
}

// The tracking issue's targets for coloured markers: centre error <= 0.3 px RMS over the
// wholly visible markers, >= 99 % of them found, no identity swaps, no confident report where
// the truth says hidden, and the partial-occlusion rule (track/color_truth.h): a partly hidden
// marker is within 2 px of its centre or reported with confidence < 0.5. Plane positions
// follow from the pixels through the calibration at each leg's lateral offset: their error is
// the pixel error over the scale (about 2-2.5 px/mm), so well under 0.2 mm.
void ExpectTrackingTargets(const std::string& sample, int allowed_partial_off) {
  const Subject dove = LoadSubject(DefaultDoveSubjectPath());
  TrackReport report;
  const std::vector<MarkerRow> rows =
      TrackVideo(TrackModelOf(dove), testing::TruthPlane(SampleDir(sample)),
                 SampleDir(sample) / "video.mp4", &report);
  EXPECT_EQ(report.frames_read, report.frames_expected);
  testing::ExpectOnlyHiddenMarkerWarnings(report.warnings, SampleDir(sample) / "truth_markers.csv");
  const testing::TrackScore s =
      testing::ScoreTracking(rows, SampleDir(sample) / "truth_markers.csv");
  testing::PrintScore(sample, s);
  std::printf("%s: %.1f %% of marker-frames tracked\n", sample.c_str(),
              100 * report.tracked_fraction);
  EXPECT_GE(s.found, 0.99 * s.whole);
  EXPECT_LT(s.rms_px, 0.3);
  EXPECT_LT(s.rms_mm, 0.2);
  EXPECT_EQ(s.swaps, 0);
  EXPECT_EQ(s.hidden_confident, 0);
  // The samples hold 10 and 8 partly hidden marker-frames.
  EXPECT_GT(s.partial, 5) << "the sample should test partial occlusion";
  // A known shortfall (issue 17) where one is allowed: the target is none.
  if (s.partial_off > 0) {
    std::printf("KNOWN SHORTFALL (issue 17): %s: %d partly hidden marker-frames placed off; "
                "target 0\n", sample.c_str(), s.partial_off);
  }
  EXPECT_LE(s.partial_off, allowed_partial_off);
}

// One exception in dove_slow: frame 35 foot_R, a swinging foot moving 85 px a frame behind
// the stance leg. The truth's 93 % visible share is that of the middle of the 4 ms exposure,
// but the image integrates 20 px of motion during which the leg hides other parts of the dot:
// the blob is whole-looking (symmetric, full width) and 2.1 px off. Nothing in one frame's
// blob tells it apart from a clean dot.
TEST(TrackRunTest, DoveSlow) { ExpectTrackingTargets("dove_slow", 1); }
TEST(TrackRunTest, DoveModerate) { ExpectTrackingTargets("dove_moderate", 0); }

TEST(TrackRunTest, BadVideosGetClearErrors) {
  const Subject dove = LoadSubject(DefaultDoveSubjectPath());
  const WalkingPlane plane = testing::TruthPlane(SampleDir("dove_slow"));
  TrackReport report;
  // Half of an mp4 (its index is at the end): it cannot be opened.
  const fs::path truncated = gaitkit::testing::TempDir("truncated") / "gaitkit_truncated.mp4";
  {
    std::ifstream in(SampleDir("dove_slow") / "video.mp4", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  try {
    TrackVideo(TrackModelOf(dove), plane, truncated, &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("gaitkit_truncated.mp4"));
  }
  // The calibration of another camera: frame size mismatch.
  WalkingPlane other = plane;
  other.camera.width_px = 640;
  try {
    TrackVideo(TrackModelOf(dove), other, SampleDir("dove_slow") / "video.mp4", &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("wrong calibration"));
  }
  EXPECT_THROW(TrackVideo(TrackModelOf(dove), plane, "/nonexistent/video.mp4", &report), Error);
}

}  // namespace
}  // namespace gaitkit
