// `gaitkit fit --markers` from other tools' points, run as a user would: the dove_slow truth
// pixels as a DeepLabCut CSV and a DLTdv8 xypts CSV with the sample calibration, and the
// errors a user meets (no calibration, no frame rate, a wrong header).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/run_gaitkit.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"
#include "pipeline/truth_point_files.h"
#include "camera/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using gaitkit::testing::CommandResult;
using gaitkit::testing::Gaitkit;
using ::testing::HasSubstr;

const std::string kSource = GAITKIT_SOURCE_DIR;
const std::string kSubject = " --subject " + kSource + "/pipelines/dove.yaml";
const std::string kCalibration = " --camera " + kSource + "/calib/sample_camera.yaml --plane " +
                                 kSource + "/calib/sample_plane.yaml";

fs::path Dir(const std::string& name) {
  const fs::path dir = gaitkit::testing::TempDir("fit_import_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<gaitkit::MarkerRow> Truth() {
  return gaitkit::ReadMarkersCsv(kSource + "/sample_videos/dove_slow/truth_markers.csv");
}

// fit.json's link lengths within 0.05 % of truth.json's. The pixels are noise-free (the
// truth's markers through the sample calibration, at the files' 4 decimals), so what is left
// is the fit's own convergence and the legs' assumed lateral offsets: measured worst -0.027 %
// (tarsometatarsus 32.891 mm vs 32.9, the same numbers as point_import_test's); a wrong
// calibration scale, mapping or frame rate moves the lengths by whole percent.
void ExpectTruthLengths(const fs::path& dir) {
  std::ifstream truth_in(kSource + "/sample_videos/dove_slow/truth.json");
  const nlohmann::json truth = nlohmann::json::parse(truth_in)["summary"]["link_lengths_mm"];
  std::ifstream fit_in(dir / "fit.json");
  const nlohmann::json fit = nlohmann::json::parse(fit_in)["legs"];
  double worst = 0;
  for (const char* leg : {"left", "right"}) {
    for (const char* segment : {"femur", "tibiotarsus", "tarsometatarsus"}) {
      const double expected = truth[leg][segment].get<double>();
      const double got = fit[leg]["link_lengths_mm"][segment].get<double>();
      EXPECT_NEAR(got, expected, 0.0005 * expected) << leg << " " << segment;
      if (std::abs(got / expected - 1) > std::abs(worst)) worst = got / expected - 1;
    }
  }
  std::printf("%s: worst link length %+.4f %% of truth\n", dir.filename().c_str(), 100 * worst);
}

TEST(FitImportCliTest, DeepLabCutCsvWithTheSampleCalibration) {
  const fs::path dir = Dir("dlc");
  const fs::path dlc = dir / "dove_slowDLC_resnet50_doveDec13shuffle1_100000.csv";
  gaitkit::testing::WriteDeepLabCutCsv(gaitkit::LoadSubject(kSource + "/pipelines/dove.yaml"),
                                       Truth(), dlc);
  const std::string args = "fit" + kSubject + " --markers " + dlc.string() + kCalibration +
                           " --fps 60 -o " + (dir / "out").string();
  const CommandResult fit = Gaitkit(args);
  ASSERT_EQ(fit.code, 0) << fit.out;
  EXPECT_THAT(fit.out, HasSubstr("markers: DeepLabCut CSV, 79 frames at 60 fps, 8 markers"));
  EXPECT_THAT(fit.out, HasSubstr("(likelihood >= 0.6)"));
  EXPECT_THAT(fit.out, HasSubstr("fit left: femur 43."));
  ExpectTruthLengths(dir / "out");
  // The imported plane positions are written beside joints.csv, in our own format.
  const std::vector<gaitkit::MarkerRow> written =
      gaitkit::ReadMarkersCsv(dir / "out" / "markers.csv");
  EXPECT_EQ(written.size(), 632u);
  // Never over existing outputs without --force.
  const CommandResult again = Gaitkit(args);
  EXPECT_EQ(again.code, 1);
  EXPECT_THAT(again.out, HasSubstr("already exists; pass --force"));
  EXPECT_EQ(Gaitkit(args + " --force").code, 0);
}

TEST(FitImportCliTest, DltdvXyptsWithAMappingFile) {
  const fs::path dir = Dir("dltdv");
  const fs::path xypts = dir / "DLTdv8_data_xypts.csv", mapping = dir / "mapping.yaml";
  gaitkit::testing::WriteDltdvXypts(gaitkit::LoadSubject(kSource + "/pipelines/dove.yaml"), Truth(),
                                    xypts, mapping);
  const CommandResult fit =
      Gaitkit("fit" + kSubject + " --markers " + xypts.string() + kCalibration + " --mapping " +
              mapping.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(fit.code, 0) << fit.out;
  EXPECT_THAT(fit.out, HasSubstr("markers: DLTdv xypts CSV, 79 frames at 60 fps, 8 markers"));
  ExpectTruthLengths(dir / "out");
}

TEST(FitImportCliTest, OurOwnMarkersCsvNeedsNoCalibration) {
  const fs::path dir = Dir("ours");
  const CommandResult fit =
      Gaitkit("fit" + kSubject + " --markers " + kSource +
              "/sample_videos/dove_slow/truth_markers.csv -o " + dir.string());
  ASSERT_EQ(fit.code, 0) << fit.out;
  EXPECT_THAT(fit.out, HasSubstr("markers: gaitkit markers.csv, 79 frames, 8 markers"));
  EXPECT_FALSE(fs::exists(dir / "markers.csv"));  // the input is not copied
}

TEST(FitImportCliTest, ErrorsSayWhatIsMissing) {
  const fs::path dir = Dir("errors");
  const std::string dlc = kSource + "/tests/data/import/dlc_single.csv";
  const std::string out = " -o " + (dir / "out").string();
  // Pixels without the calibration.
  CommandResult r = Gaitkit("fit" + kSubject + " --markers " + dlc + " --fps 60" + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("dlc_single.csv: a DeepLabCut CSV is in pixels"));
  EXPECT_THAT(r.out, HasSubstr("--camera camera.yaml --plane plane.yaml"));
  // --camera without --plane is bad usage.
  r = Gaitkit("fit" + kSubject + " --markers " + dlc + " --camera " + kSource +
              "/calib/sample_camera.yaml --fps 60" + out);
  EXPECT_EQ(r.code, 2) << r.out;
  // No frame rate.
  r = Gaitkit("fit" + kSubject + " --markers " + dlc + kCalibration + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("carries no frame rate; give it with --fps"));
  // A wrong header.
  r = Gaitkit("fit" + kSubject + " --markers " + kSource +
              "/tests/data/import/dlc_wrong_header.csv" + kCalibration + " --fps 60" + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("dlc_wrong_header.csv:2: expected the header row 'bodyparts,...'"));
  // A camera file that does not go with the plane.
  std::ifstream camera_in(kSource + "/calib/sample_camera.yaml");
  std::stringstream camera;
  camera << camera_in.rdbuf();
  std::string text = camera.str();
  text.replace(text.find("image_width: 1280"), 17, "image_width: 1920");
  std::ofstream(dir / "camera_1920.yaml") << text;
  r = Gaitkit("fit" + kSubject + " --markers " + dlc + " --camera " +
              (dir / "camera_1920.yaml").string() + " --plane " + kSource +
              "/calib/sample_plane.yaml --fps 60" + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("sample_plane.yaml: made for 1280x720 px images"));
  EXPECT_FALSE(fs::exists(dir / "out" / "joints.csv"));
}

}  // namespace
