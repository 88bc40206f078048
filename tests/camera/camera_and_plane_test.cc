// camera.yaml and plane.yaml read together (issue 11): a camera.yaml whose camera matrix or
// distortion disagrees with the camera stored in plane.yaml is an error naming both files,
// the coefficient and both values; the bundled sample's own pair reads.

#include "camera/temp_dir.h"
#include "gaitkit/camera/camera_and_plane.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const fs::path kSample = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / "dove_slow";

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// camera.yaml with one value replaced, in a fresh folder.
class EditedCamera {
 public:
  EditedCamera(const std::string& from, const std::string& to) {
    dir_ = testing::TempDir("camplane");
    std::string text = Read(kSample / "camera.yaml");
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(dir_ / "camera.yaml") << text;
  }
  ~EditedCamera() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path() const { return (dir_ / "camera.yaml").string(); }

 private:
  fs::path dir_;
};

std::string MessageOf(const std::string& camera) {
  try {
    ReadCameraAndPlane(camera, (kSample / "plane.yaml").string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CameraAndPlaneTest, TheSamplesOwnPairReads) {
  const WalkingPlane plane =
      ReadCameraAndPlane((kSample / "camera.yaml").string(), (kSample / "plane.yaml").string());
  EXPECT_EQ(plane.camera.width_px, 1280);
}

TEST(CameraAndPlaneTest, DifferentDistortionIsAnError) {
  // k1 of the sample is -0.11747...; a camera.yaml from another calibration says -0.1.
  const EditedCamera camera("-1.1747281743314951e-01", "-1.0000000000000000e-01");
  EXPECT_THAT(MessageOf(camera.path()),
              AllOf(HasSubstr(camera.path()), HasSubstr((kSample / "plane.yaml").string()),
                    HasSubstr("distortion_coefficients k1 -0.1 in"),
                    HasSubstr("-0.1174728174")));
}

TEST(CameraAndPlaneTest, DifferentCameraMatrixIsAnError) {
  const EditedCamera camera("1.1498297012494534e+03", "1.1600000000000000e+03");  // fx
  EXPECT_THAT(MessageOf(camera.path()),
              AllOf(HasSubstr("camera_matrix fx 1160 in"), HasSubstr("1149.829701")));
}

TEST(CameraAndPlaneTest, ADifferenceBelowTheToleranceReads) {
  // The 16th digit of k1 (a re-save's rounding) is the same camera.
  const EditedCamera camera("-1.1747281743314951e-01", "-1.1747281743314952e-01");
  EXPECT_EQ(MessageOf(camera.path()), "");
}

}  // namespace
}  // namespace gaitkit
