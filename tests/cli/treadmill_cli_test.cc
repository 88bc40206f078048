// Issue 13 on the command line: `gaitkit run --trial` with a bad trial file is bad input
// (exit 1) naming the file, the key and the value expected, and writes nothing;
// `gaitkit calibrate plane --scale` writes a scale-only plane.yaml and, without a camera, an
// undistorted camera.yaml of the given size; a malformed --scale is bad usage (exit 2).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "camera/temp_dir.h"
#include "cli/run_gaitkit.h"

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

}  // namespace
}  // namespace gaitkit
