// Runs the gaitkit binary as a user would and checks exit codes and output (DESIGN.md §3).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli/run_gaitkit.h"
#include "gaitkit/source_paths.h"
#include "camera/temp_dir.h"

namespace {

using ::testing::HasSubstr;

using gaitkit::testing::CommandResult;
using gaitkit::testing::Gaitkit;

TEST(CliTest, HelpAndVersion) {
  const CommandResult help = Gaitkit("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.out, HasSubstr("paper"));
  const CommandResult version = Gaitkit("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_THAT(version.out, HasSubstr("gaitkit 0."));
  EXPECT_EQ(Gaitkit("paper --help").code, 0);
}

TEST(CliTest, BadUsageExitsTwo) {
  EXPECT_EQ(Gaitkit("").code, 2);
  EXPECT_EQ(Gaitkit("no-such-command").code, 2);
  EXPECT_EQ(Gaitkit("paper --no-such-flag").code, 2);
}

TEST(CliTest, BadInputExitsOneAndNamesTheFile) {
  const CommandResult missing = Gaitkit("paper --subject /nonexistent/dove.yaml");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.out, HasSubstr("/nonexistent/dove.yaml: file not found"));

  const std::string bad = ::testing::TempDir() + "/gaitkit_cli_bad_subject.yaml";
  std::ofstream(bad) << "species: x\nmass_g: -3\n";
  const CommandResult negative = Gaitkit("paper --subject " + bad);
  EXPECT_EQ(negative.code, 1);
  EXPECT_THAT(negative.out, HasSubstr("gaitkit_cli_bad_subject.yaml:2: mass_g"));
}

TEST(CliTest, SynthReportsBadScenes) {
  EXPECT_EQ(Gaitkit("synth --help").code, 0);
  EXPECT_EQ(Gaitkit("synth --scene x.yaml").code, 2);  // -o is required
  const CommandResult missing = Gaitkit("synth --scene /nonexistent/scene.yaml -o " +
                                               (gaitkit::testing::TempDir("cli_none") / "out").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.out, HasSubstr("/nonexistent/scene.yaml: file not found"));
}

// The user's path from a fresh sample to joints.csv: calibrate the camera on the sample's
// board views, the walking plane on its plane image, track the video, fit the legs.
TEST(CliTest, CalibrateThenTrackTheDoveSample) {
  const std::string sample = std::string(GAITKIT_SOURCE_DIR) + "/sample_videos/dove_slow";
  const std::string dir = gaitkit::testing::TempDir("cli_track").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string views;
  for (int v = 0; v < 12; ++v) {
    char name[64];
    std::snprintf(name, sizeof name, "/calibration/view_%02d.jpg", v);
    views += " " + sample + name;
  }
  ASSERT_EQ(Gaitkit("calibrate intrinsics --board checkerboard:9x6:20 --images" + views + " -o " +
                    dir + "/camera.yaml")
                .code,
            0);
  ASSERT_EQ(Gaitkit("calibrate plane --camera " + dir +
                    "/camera.yaml --board checkerboard:9x6:20"
                    " --image " +
                    sample + "/plane_board.jpg -o " + dir + "/plane.yaml")
                .code,
            0);
  const std::string track = "track --subject " + std::string(GAITKIT_SOURCE_DIR) +
                            "/pipelines/dove.yaml --camera " + dir + "/camera.yaml --plane " + dir +
                            "/plane.yaml --video " + sample + "/video.mp4 -o " + dir;
  const CommandResult run = Gaitkit(track);
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_THAT(run.out, HasSubstr("79 frames"));
  std::ifstream in(dir + "/markers.csv");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + 79 * 8);
  // Again without --force: refused, exit 1.
  EXPECT_EQ(Gaitkit(track).code, 1);
  // Then the leg fit on what was tracked.
  const CommandResult fit =
      Gaitkit("fit --subject " + std::string(GAITKIT_SOURCE_DIR) +
              "/pipelines/dove.yaml --markers " + dir + "/markers.csv -o " + dir);
  ASSERT_EQ(fit.code, 0) << fit.out;
  EXPECT_THAT(fit.out, HasSubstr("fit left: femur 43."));
  std::ifstream joints(dir + "/joints.csv");
  int joint_lines = 0;
  for (std::string line; std::getline(joints, line);) ++joint_lines;
  EXPECT_EQ(joint_lines, 1 + 79 * 2);
}

TEST(CliTest, PaperJsonIsAnArrayOfRows) {
  const CommandResult run = Gaitkit("paper --json");
  ASSERT_EQ(run.code, 0) << run.out;
  const nlohmann::json rows = nlohmann::json::parse(run.out);
  std::set<std::string> quantities;
  for (const auto& row : rows) quantities.insert(row.at("quantity").get<std::string>());
  EXPECT_TRUE(quantities.count("slow.metabolic_power_w"));
  EXPECT_TRUE(quantities.count("table4.mean_density_kg_m3"));
  const CommandResult table = Gaitkit("paper");
  EXPECT_EQ(table.code, 0);
  EXPECT_THAT(table.out, HasSubstr("do not follow"));
}

}  // namespace
