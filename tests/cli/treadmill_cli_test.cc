// Issue 13 on the command line: `gaitkit run --trial` with a bad trial file is bad input
// (exit 1) naming the file, the key and the value expected, and writes nothing;
// `gaitkit calibrate plane --scale` writes a scale-only plane.yaml and, without a camera, an
// undistorted camera.yaml of the given size; a malformed --scale is bad usage (exit 2).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "camera/temp_dir.h"
#include "cli/run_gaitkit.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Gaitkit;

TEST(TreadmillCliTest, BadTrialFileIsBadInputAndWritesNothing) {
  const fs::path dir = testing::TempDir("treadmill_cli_trial");
  std::ofstream(dir / "trial.yaml") << "markers: m.csv\ntreadmill: {belt_speed_mm_s: -3}\n";
  std::ofstream(dir / "m.csv") << "frame\n";
  const auto r = Gaitkit("run --trial " + (dir / "trial.yaml").string() + " -o " +
                         (dir / "out").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr((dir / "trial.yaml").string()));
  EXPECT_THAT(r.out, HasSubstr("treadmill.belt_speed_mm_s"));
  EXPECT_THAT(r.out, HasSubstr("> 0"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto missing = Gaitkit("run --trial " + (dir / "nope.yaml").string() + " -o " +
                               (dir / "out").string());
  EXPECT_EQ(missing.code, 1) << missing.out;
  EXPECT_THAT(missing.out, HasSubstr("nope.yaml"));
}

TEST(TreadmillCliTest, CalibratePlaneFromAScaleBar) {
  const fs::path dir = testing::TempDir("treadmill_cli_scale");
  const auto r = Gaitkit("calibrate plane --scale 100,400,500,400:200 --origin 100,400 --size "
                         "1280x720 -o " + (dir / "plane.yaml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("scale 2.0000 px/mm"));  // 400 px over 200 mm
  std::ifstream plane(dir / "plane.yaml"), camera(dir / "camera.yaml");
  const std::string p((std::istreambuf_iterator<char>(plane)), {}),
      c((std::istreambuf_iterator<char>(camera)), {});
  EXPECT_THAT(p, HasSubstr("scale-only"));
  EXPECT_THAT(c, HasSubstr("image_width: 1280"));
  EXPECT_THAT(c, HasSubstr("scale_only"));
  const auto bad = Gaitkit("calibrate plane --scale 100,400,500:200 --size 1280x720 -o " +
                           (dir / "p2.yaml").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("U1,V1,U2,V2:DIST_MM"));
  EXPECT_FALSE(fs::exists(dir / "p2.yaml"));
}

// The bundled treadmill sample's truth markers through a trial file with a frame range:
// frames 60-299 (4 s, 9.6 strides), the treadmill left to the detector. The truth: 200 mm at
// 2.4 Hz relative to the 480 mm/s belt; the tolerances are the (1 %, 0.5 %).
TEST(TreadmillCliTest, TrialFileWithAFrameRangeOnTheTreadmillSample) {
  const fs::path dir = testing::TempDir("treadmill_cli_range");
  const fs::path root(GAITKIT_SOURCE_DIR);
  std::ofstream(dir / "trial.yaml")
      << "subject: " << (root / "pipelines/dove.yaml").string() << "\nmarkers: "
      << (root / "sample_videos/dove_treadmill/truth_markers.csv").string()
      << "\ntreadmill: auto\nframes: [60, 299]\nnotes: a range\n";
  const auto r = Gaitkit("run --trial " + (dir / "trial.yaml").string() + " -o " +
                         (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["frames"], 240);
  EXPECT_TRUE(s["treadmill"]["treadmill"].get<bool>()) << s["treadmill"]["decision"];
  EXPECT_NEAR(s["treadmill"]["belt_speed_mm_s"].get<double>(), 480, 0.005 * 480);
  EXPECT_NEAR(s["gait"]["stride_length_mm"].get<double>(), 200, 2.0);
  EXPECT_NEAR(s["gait"]["stride_frequency_hz"].get<double>(), 2.4, 0.024);
  EXPECT_NEAR(s["gait"]["velocity_mm_s"].get<double>(), 480, 4.8);
  EXPECT_EQ(s["trial"]["notes"], "a range");
  EXPECT_EQ(s["trial"]["resolved"]["frames"], nlohmann::json({60, 299}));
}

}  // namespace
}  // namespace gaitkit
