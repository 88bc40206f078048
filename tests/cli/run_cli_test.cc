// `gaitkit run` end to end, as a user runs it: video + camera.yaml + plane.yaml in, the
// trial's numbers out, compared with the synthetic truth. Cases: the three bundled samples
// (their camera.yaml/plane.yaml come from `gaitkit calibrate` on their own views) and three
// scenes rendered here with other cameras, subjects and speeds, each calibrated from its own
// rendered views with `gaitkit calibrate` before the run. Targets (the gait issue): stride
// length, stride frequency and velocity within 1 %, duty factor within 0.02, link lengths
// within 1.5 %, knee and ankle within 1.5° RMS, mean kinetic energy within 3 % of the value
// from the true kinematics with the same energy model.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run_gaitkit.h"
#include "gaitkit/source_paths.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::gaitkit::testing::Gaitkit;
using ::testing::HasSubstr;

struct Case {
  const char* name;
  const char* subject;  // pipelines/…
  bool rendered;        // tests/data/scenes/<name>.yaml, rendered and calibrated here
  const char* board;
};
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

using Table = std::vector<std::vector<std::string>>;
Table ReadCsv(const fs::path& p) {
  std::ifstream in(p);
  Table rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

class RunEndToEndTest : public ::testing::TestWithParam<Case> {};

TEST_P(RunEndToEndTest, MatchesTheTruth) {
  const Case& c = GetParam();
  const fs::path root = GAITKIT_SOURCE_DIR;
  const fs::path work = gaitkit::testing::TempDir("run_" + std::string(c.name));
  fs::remove_all(work);
  fs::create_directories(work);
  fs::path data = root / "sample_videos" / c.name, camera = data / "camera.yaml",
           plane = data / "plane.yaml";
  if (c.rendered) {
    data = work / "scene";
    const auto synth = Gaitkit("synth --scene " + (root / "tests/data/scenes" / c.name).string() +
                               ".yaml -o " + data.string());
    ASSERT_EQ(synth.code, 0) << synth.out;
    camera = work / "camera.yaml", plane = work / "plane.yaml";
    const auto intrinsics =
        Gaitkit("calibrate intrinsics --board " + std::string(c.board) + " --images " +
                (data / "calibration" / "view_*.jpg").string() + " -o " + camera.string());
    ASSERT_EQ(intrinsics.code, 0) << intrinsics.out;
    const auto plane_run =
        Gaitkit("calibrate plane --camera " + camera.string() + " --board " + c.board +
                " --image " + (data / "plane_board.jpg").string() + " -o " + plane.string());
    ASSERT_EQ(plane_run.code, 0) << plane_run.out;
  }
  const fs::path out = work / "run";
  const auto run = Gaitkit("run --subject " + (root / "pipelines" / c.subject).string() +
                           " --camera " + camera.string() + " --plane " + plane.string() +
                           " --video " + (data / "video.mp4").string() + " -o " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_THAT(run.out, HasSubstr("Table 1 row"));
  for (const char* f : {"markers.csv", "track.json", "joints.csv", "fit.json", "strides.csv",
                        "events.csv", "steps.csv", "cycles.csv", "energy.csv", "summary.json",
                        "overlay.mp4"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }

  const nlohmann::json s = ReadJson(out / "summary.json");
  const nlohmann::json truth = ReadJson(data / "truth.json")["summary"];
  // Every key the contract requires.
  for (const char* key : {"gaitkit_version", "video", "fps", "frames", "direction",
                          "link_lengths_mm", "gait", "angles_deg", "energy", "table1", "quality"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["direction"], truth["direction"]);

  const nlohmann::json &g = s["gait"], &tg = truth["gait"];
  auto relative = [](double a, double b) { return std::abs(a / b - 1); };
  const double stride = g["stride_length_mm"], frequency = g["stride_frequency_hz"],
               velocity = g["velocity_mm_s"], duty = g["duty_factor"];
  const double ke = s["energy"]["mean_kinetic_energy_mj"],
               ke_truth = truth["energy"]["mean_kinetic_energy_mj"];

  // Knee and ankle against the truth on the frames the fit did not bridge.
  const Table joints = ReadCsv(out / "joints.csv"),
              truth_joints = ReadCsv(data / "truth_joints.csv");
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> truth_of;
  for (std::size_t r = 1; r < truth_joints.size(); ++r)
    truth_of[{truth_joints[r][0], truth_joints[r][2]}] = truth_joints[r];
  double sq = 0;
  int n = 0, bridged = 0;
  for (std::size_t r = 1; r < joints.size(); ++r) {
    if (joints[r][12] == "1") {
      ++bridged;
      continue;
    }
    const auto& t = truth_of.at({joints[r][0], joints[r][2]});
    for (int col : {4, 5}) {
      const double d = std::stod(joints[r][col]) - std::stod(t[col]);
      sq += d * d, ++n;
    }
  }
  const double angle_rms = std::sqrt(sq / std::max(n, 1));

  std::printf(
      "%s: stride %.2f mm (truth %.2f, %+.2f %%), %.4f Hz (%.4f, %+.2f %%), velocity "
      "%.1f mm/s (%.1f, %+.2f %%), duty %.3f (%.3f), %d strides; knee+ankle %.2f° RMS on "
      "%d values (%d bridged leg-frames); KE %.2f mJ (%.2f, %+.2f %%)\n",
      c.name, stride, double(tg["stride_length_mm"]),
      100 * (stride / double(tg["stride_length_mm"]) - 1), frequency,
      double(tg["stride_frequency_hz"]), 100 * (frequency / double(tg["stride_frequency_hz"]) - 1),
      velocity, double(tg["velocity_mm_s"]), 100 * (velocity / double(tg["velocity_mm_s"]) - 1),
      duty, double(tg["duty_factor"]), int(g["strides"]), angle_rms, n, bridged, ke, ke_truth,
      100 * (ke / ke_truth - 1));
  EXPECT_LT(relative(stride, tg["stride_length_mm"]), 0.01);
  EXPECT_LT(relative(frequency, tg["stride_frequency_hz"]), 0.01);
  EXPECT_LT(relative(velocity, tg["velocity_mm_s"]), 0.01);
  EXPECT_NEAR(duty, double(tg["duty_factor"]), 0.02);
  EXPECT_LT(angle_rms, 1.5);
  EXPECT_LT(relative(ke, ke_truth), 0.03);

  // Issue 12, defect 5: summary.json's angle ranges come from observed frames only, so they
  // lie within the true range over the clip give or take the fit's error there (5°: over
  // twice the 1.5° RMS bound above, for the peaks). Bridged frames pinned at a joint limit
  // (dove_slow's far leg: ankle 170°, knee −10°) fall outside it.
  std::map<std::string, std::array<double, 4>> truth_range;  // knee min, max, ankle min, max
  for (std::size_t r = 1; r < truth_joints.size(); ++r) {
    auto [it, fresh] = truth_range.try_emplace(truth_joints[r][2],
                                               std::array<double, 4>{1e9, -1e9, 1e9, -1e9});
    const double knee = std::stod(truth_joints[r][4]), ankle = std::stod(truth_joints[r][5]);
    it->second = {std::min(it->second[0], knee), std::max(it->second[1], knee),
                  std::min(it->second[2], ankle), std::max(it->second[3], ankle)};
  }
  for (const auto& [leg, range] : truth_range) {
    const nlohmann::json& a = s["angles_deg"][leg];
    if (!a["knee"]["min"].is_number()) continue;  // a leg with no observed frame
    EXPECT_GE(double(a["knee"]["min"]), range[0] - 5) << leg;
    EXPECT_LE(double(a["knee"]["max"]), range[1] + 5) << leg;
    EXPECT_GE(double(a["ankle"]["min"]), range[2] - 5) << leg;
    EXPECT_LE(double(a["ankle"]["max"]), range[3] + 5) << leg;
  }
  EXPECT_TRUE(s["quality"].contains("bridged_fraction"));

  for (const auto& [leg, segments] : truth["link_lengths_mm"].items()) {
    for (const auto& [segment, length] : segments.items()) {
      const nlohmann::json sd = s["link_lengths_sd_mm"][leg][segment];
      if (!sd.is_number()) continue;  // unobservable (the robot's tarsus): kept, not fitted
      const double fitted = s["link_lengths_mm"][leg][segment];
      std::printf("  %s %s %.2f mm (truth %.2f, %+.2f %%)\n", leg.c_str(), segment.c_str(), fitted,
                  double(length), 100 * (fitted / double(length) - 1));
      EXPECT_LT(relative(fitted, length), 0.015) << leg << " " << segment;
      // The calibration's share: the bundled planes come from a board view, so it is stated
      // (issue 12), and each length carries it in proportion (0.005-0.01 % on these renders).
      const double scale_sd = s["plane_scale_relative_sd"];
      EXPECT_GT(scale_sd, 0);
      EXPECT_LT(scale_sd, 0.002);
      EXPECT_NEAR(double(s["link_lengths_calibration_sd_mm"][leg][segment]), fitted * scale_sd,
                  1e-12 * fitted);
    }
  }
}

// Issue 12, "a robot with no strides": a robot of another build (legs 105/150/80 mm, tags of
// 28-44 mm with other ids and mountings) seen from further away, its tags 17-27 px across.
// With quad_decimate auto the quads are found at full resolution for tags that small: each
// tarsus tag is decoded in 48 of its 71 / 47 of its 66 wholly visible frames, where half
// resolution (the robot file's fixed 2 until now) got 8 and 11, the legs were bridged in
// 85-89 % of their frames and no stride was measured; with the smeared ones found by their
// look as well, 64 and 60. Asserted: each tarsus tag in >= 60 % of the frames it is wholly
// visible in, and a whole stride within 1 % of the true length.
TEST(RunCliTest, RobotOfAnotherBuildKeepsItsSmallTags) {
  const fs::path root = GAITKIT_SOURCE_DIR;
  const fs::path work = gaitkit::testing::TempDir("run_robot_other_build");
  fs::remove_all(work);
  const fs::path data = work / "scene", camera = work / "camera.yaml", plane = work / "plane.yaml";
  const std::string board = "checkerboard:9x6:45";
  const auto synth = Gaitkit("synth --scene " +
                             (root / "tests/data/scenes/robot_other_build.yaml").string() +
                             " -o " + data.string());
  ASSERT_EQ(synth.code, 0) << synth.out;
  ASSERT_EQ(Gaitkit("calibrate intrinsics --board " + board + " --images " +
                    (data / "calibration" / "view_*.jpg").string() + " -o " + camera.string())
                .code,
            0);
  ASSERT_EQ(Gaitkit("calibrate plane --camera " + camera.string() + " --board " + board +
                    " --image " + (data / "plane_board.jpg").string() + " -o " + plane.string())
                .code,
            0);
  const fs::path out = work / "run";
  const auto run =
      Gaitkit("run --no-overlay --subject " +
              (root / "tests/data/subjects/robot_other_build.yaml").string() + " --camera " +
              camera.string() + " --plane " + plane.string() + " --video " +
              (data / "video.mp4").string() + " -o " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;

  // markers.csv and truth_markers.csv list the same frames and markers in the same order.
  const Table found = ReadCsv(out / "markers.csv"), truth = ReadCsv(data / "truth_markers.csv");
  ASSERT_EQ(found.size(), truth.size());
  std::map<std::string, std::pair<int, int>> tarsus;  // (found, wholly visible)
  for (std::size_t r = 1; r < truth.size(); ++r) {
    const std::string& marker = truth[r][2];
    if (marker.rfind("tarsus_", 0) != 0 || std::stod(truth[r][10]) < 0.999) continue;
    ASSERT_EQ(found[r][2], marker);
    ++tarsus[marker].second;
    tarsus[marker].first += found[r][9] == "1";
  }
  ASSERT_EQ(tarsus.size(), 2u);
  for (const auto& [marker, n] : tarsus) {
    std::printf("%s found (decoded, or by its look) in %d of %d wholly visible frames\n",
                marker.c_str(), n.first, n.second);
    EXPECT_GE(n.first, 0.6 * n.second) << marker;
  }
  const nlohmann::json s = ReadJson(out / "summary.json");
  const nlohmann::json truth_gait = ReadJson(data / "truth.json")["summary"]["gait"];
  ASSERT_GE(int(s["gait"]["strides"]), 1) << run.out;
  const double stride = s["gait"]["stride_length_mm"], stride_truth = truth_gait["stride_length_mm"];
  std::printf("stride %.1f mm (truth %.1f)\n", stride, stride_truth);
  EXPECT_LT(std::abs(stride / stride_truth - 1), 0.01);
}

// Wrong combinations of options are bad usage (2); a bad file is bad input (1), and nothing
// is written in either case.
TEST(RunCliTest, BadUsageAndBadInputWriteNothing) {
  const fs::path root = GAITKIT_SOURCE_DIR;
  const fs::path out = gaitkit::testing::TempDir("run_bad") / "out";
  fs::remove_all(out);
  const std::string subject = (root / "pipelines/dove.yaml").string();
  const fs::path sample = root / "sample_videos/dove_slow";
  const auto no_camera = Gaitkit("run --subject " + subject + " --video " +
                                 (sample / "video.mp4").string() + " -o " + out.string());
  EXPECT_EQ(no_camera.code, 2) << no_camera.out;
  EXPECT_THAT(no_camera.out, HasSubstr("--video needs --camera"));
  const auto both =
      Gaitkit("run --subject " + subject + " --video a.mp4 --markers b.csv -o " + out.string());
  EXPECT_EQ(both.code, 2) << both.out;
  // The other sample's plane with this sample's camera: made with a different camera.
  const auto wrong_plane =
      Gaitkit("run --subject " + subject + " --camera " + (sample / "camera.yaml").string() +
              " --plane " + (root / "sample_videos/dove_moderate/plane.yaml").string() +
              " --video " + (sample / "video.mp4").string() + " -o " + out.string());
  EXPECT_EQ(wrong_plane.code, 1) << wrong_plane.out;
  EXPECT_THAT(wrong_plane.out, HasSubstr("plane.yaml"));
  const auto missing = Gaitkit("run --subject " + subject +
                               " --markers /nonexistent/markers.csv -o " + out.string());
  EXPECT_EQ(missing.code, 1) << missing.out;
  EXPECT_THAT(missing.out, HasSubstr("/nonexistent/markers.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "joints.csv"));
}

INSTANTIATE_TEST_SUITE_P(
    Trials, RunEndToEndTest,
    ::testing::Values(Case{"dove_slow", "dove.yaml", false, ""},
                      Case{"dove_moderate", "dove.yaml", false, ""},
                      Case{"robot_walk", "robot.yaml", false, ""},
                      Case{"dove_long_legs_fast", "dove.yaml", true, "checkerboard:9x6:25"},
                      Case{"dove_slow_leftward", "dove.yaml", true, "checkerboard:9x6:20"},
                      Case{"robot_brisk", "robot.yaml", true, "checkerboard:9x6:45"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace gaitkit
