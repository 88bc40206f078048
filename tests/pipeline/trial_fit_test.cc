// gaitkit fit's library path on the bundled samples' truth markers: direction, link lengths,
// joints.csv's columns, contacts, and the errors.

#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/pipeline/stage_runs.h"
#include "gaitkit/pipeline/gait_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "fit_truth.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

fs::path Sample(const std::string& name) {
  return fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / name;
}
fs::path Pipelines(const std::string& name) {
  return fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / name;
}

TEST(TrialFitTest, DoveSlowTruthMarkers) {
  const fs::path out = gaitkit::testing::TempDir("trial_fit") / "out";
  fs::remove_all(out);
  const FitRun run = RunFit(LoadSubject(Pipelines("dove.yaml")),
                            Sample("dove_slow") / "truth_markers.csv", out, false);
  const TrialFit& fit = run.fit;
  EXPECT_FALSE(fit.right_to_left);
  ASSERT_EQ(fit.legs.size(), 2u);
  // truth.json's link lengths (the scene's, exact). The truth markers are the exact plane
  // positions at the file's 4 decimals (0.1 µm), so the fit should recover them to its own
  // convergence: held to 0.05 %, as the import tests (measured worst +0.0005 %, femur).
  const double truth[3] = {0.0438, 0.0617, 0.0329};
  for (const LegFitResult& leg : fit.legs) {
    std::printf("%s: %.4f %.4f %.4f mm (truth 43.8 61.7 32.9)\n", leg.leg.c_str(),
                leg.link_lengths_m[0] * 1e3, leg.link_lengths_m[1] * 1e3,
                leg.link_lengths_m[2] * 1e3);
    for (int s = 0; s < 3; ++s)
      EXPECT_NEAR(leg.link_lengths_m[s], truth[s], 0.0005 * truth[s]) << leg.leg;
    int down = 0;
    for (bool c : run.gait.legs[&leg - &fit.legs[0]].contacts.contact) down += c;
    EXPECT_GT(down, 20) << leg.leg;  // the feet do stand on the floor for part of the clip
  }
  std::ifstream joints(out / "joints.csv");
  std::string header;
  std::getline(joints, header);
  EXPECT_EQ(header, std::string(kJointsCsvHeader) + "," + kJointsSdColumns);
  EXPECT_TRUE(fs::exists(out / "fit.json"));
  EXPECT_THROW(RunFit(LoadSubject(Pipelines("dove.yaml")),
                      Sample("dove_slow") / "truth_markers.csv", out, false),
               Error);
}

// The robot walks right to left and carries tags mid-segment, not on the joints; each tag
// also gives its segment's orientation (here the renderer's exact tag axis plus 0.2° noise,
// about what a 40 mm tag at 2 px/mm gives). Angles are frame-independent, so they compare
// directly with truth_joints.csv.
TEST(TrialFitTest, RobotTagsWalkingLeft) {
  const Subject robot = LoadSubject(Pipelines("robot.yaml"));
  const LoadedScene scene = LoadScene(Sample("robot_walk") / "scene.yaml");
  const auto truth = testing::ReadTruthJoints(Sample("robot_walk") / "truth_joints.csv");
  std::vector<MarkerRow> rows = ReadMarkersCsv(Sample("robot_walk") / "truth_markers.csv");
  // The truth carries the exact tag angles; the positions-only fit goes without them.
  for (MarkerRow& r : rows) r.angle_deg = std::numeric_limits<double>::quiet_NaN();
  testing::AddPositionNoise(0.3, 11, &rows);
  const TrialFit positions_only = FitTrial(robot, rows, robot.fit);
  testing::AddTagAngles(scene, 0.2, 12, &rows);
  const TrialFit fit = FitTrial(robot, rows, robot.fit);
  EXPECT_TRUE(fit.right_to_left);
  for (std::size_t l = 0; l < fit.legs.size(); ++l) {
    const LegFitResult& leg = fit.legs[l];
    EXPECT_NEAR(leg.link_lengths_m[0], 0.1095, 0.01 * 0.1095) << leg.leg;
    EXPECT_NEAR(leg.link_lengths_m[1], 0.15425, 0.01 * 0.15425) << leg.leg;
    // No marker beyond the ankle: the tarsometatarsus stays at the subject's value, and says so.
    EXPECT_FALSE(leg.length_fitted[2]);
    EXPECT_EQ(leg.link_lengths_m[2], robot.chain.LinkLength(4));
    EXPECT_TRUE(std::isnan(leg.link_lengths_sd_m[2]));
    EXPECT_THAT(leg.length_notes[2], ::testing::HasSubstr("unobservable: no marker on or beyond"));
    EXPECT_TRUE(leg.length_fitted[0] && leg.length_fitted[1]);
    // 2 % tag-angle sigma is 1.1°; with 0.2° noise on every tag the angles are far better.
    // Bridged frames here are the body's and the other leg's occlusions, often longer than
    // 0.1 s, so only the frames with every tag seen are held to the 1° target.
    const testing::AngleErrors with = testing::CompareAngles(fit, l, truth, 6);
    const testing::AngleErrors without = testing::CompareAngles(positions_only, l, truth, 6);
    EXPECT_GT(with.seen, 20) << leg.leg;
    EXPECT_LT(with.knee_seen_deg, 1.0) << leg.leg;
    EXPECT_LT(with.ankle_seen_deg, 1.0) << leg.leg;
    // The orientations help: the angles come closer to the truth than from positions alone.
    EXPECT_LT(with.knee_seen_deg + with.ankle_seen_deg,
              without.knee_seen_deg + without.ankle_seen_deg)
        << leg.leg;
    std::printf(
        "robot_walk %s: knee %.3f°, ankle %.3f° RMS over %d seen frames with tag angles "
        "(positions only: %.3f°, %.3f°); short-gap frames %d (knee %.3f°, ankle %.3f°), "
        "long-gap frames %d\n",
        leg.leg.c_str(), with.knee_seen_deg, with.ankle_seen_deg, with.seen, without.knee_seen_deg,
        without.ankle_seen_deg, with.gap, with.knee_gap_deg, with.ankle_gap_deg, with.long_gap);
  }
  // fit.json says it in words and gives no number for the unseen length's sd.
  const nlohmann::json j = TrialFitJson(robot, fit);
  for (const char* leg : {"left", "right"}) {
    EXPECT_THAT(j["legs"][leg]["link_lengths_status"]["tarsometatarsus"].get<std::string>(),
                ::testing::HasSubstr("unobservable"));
    EXPECT_EQ(j["legs"][leg]["link_lengths_status"]["femur"], "fitted");
    EXPECT_TRUE(j["legs"][leg]["link_lengths_sd_mm"]["tarsometatarsus"].is_null());
  }
  // Without orientations, the trunk tag still places the hip, assuming a level trunk.
  EXPECT_THAT(::testing::PrintToString(positions_only.warnings),
              ::testing::HasSubstr("assuming a level trunk"));
  EXPECT_THAT(j["warnings"].dump(), ::testing::Not(::testing::HasSubstr("level trunk")));
}

TEST(TrialFitTest, MarkersOfAnotherSubjectAreRefused) {
  try {
    FitTrial(LoadSubject(Pipelines("dove.yaml")),
             ReadMarkersCsv(Sample("robot_walk") / "truth_markers.csv"), LegFitOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("marker 'trunk_tag'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("dove.yaml"));
  }
}

// Inside a gap only the jerk prior holds the angles: their sd (from ceres::Covariance) must
// grow there, and joints.csv must carry it after `bridged`.
TEST(TrialFitTest, AngleUncertaintyGrowsInsideAGap) {
  const Subject dove = LoadSubject(Pipelines("dove.yaml"));
  std::vector<MarkerRow> rows = ReadMarkersCsv(Sample("dove_slow") / "truth_markers.csv");
  testing::AddPositionNoise(0.15, 3, &rows);
  // 0.1 s (6 frames) without the left knee and ankle, in frames the truth sees fully.
  testing::HideMarker("knee_L", 30, 6, &rows);
  testing::HideMarker("ankle_L", 30, 6, &rows);
  const TrialFit fit = FitTrial(dove, rows, dove.fit);
  const LegFitResult& left = fit.legs[0];
  ASSERT_EQ(left.leg, "left");
  std::vector<double> seen_knee, gap_knee, seen_ankle, gap_ankle;
  for (std::size_t k = 0; k < left.q_sd.size(); ++k) {
    ASSERT_TRUE(left.q_sd[k].allFinite()) << k;
    if (k >= 30 && k < 36) {
      EXPECT_TRUE(left.bridged[k]) << k;
      gap_knee.push_back(left.q_sd[k][1]), gap_ankle.push_back(left.q_sd[k][2]);
    } else if (!left.bridged[k]) {
      seen_knee.push_back(left.q_sd[k][1]), seen_ankle.push_back(left.q_sd[k][2]);
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // Seen frames: 0.15 mm on a 62 mm segment is ~0.15°; a gap's middle is several times that.
  // The factor 2 is asserted on the gap's median so the edges, held by their neighbours, pass.
  EXPECT_LT(median(seen_knee) * 180 / M_PI, 0.5);
  EXPECT_GT(median(gap_knee), 2 * median(seen_knee));
  EXPECT_GT(median(gap_ankle), 2 * median(seen_ankle));
  std::printf("angle sd: knee %.3f° seen, %.3f° in the gap; ankle %.3f° seen, %.3f° in the gap\n",
              median(seen_knee) * 180 / M_PI, median(gap_knee) * 180 / M_PI,
              median(seen_ankle) * 180 / M_PI, median(gap_ankle) * 180 / M_PI);

  // joints.csv: the sd columns follow bridged, in degrees.
  std::vector<ContactEvents> no_contacts(fit.legs.size());  // the contact column is not tested
  for (ContactEvents& c : no_contacts) c.contact.assign(fit.time_s.size(), false);
  const std::string csv = JointsCsv(TrialJointRows(fit, no_contacts), true);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  for (int i = 0; i < 33 * 2 + 1; ++i) std::getline(in, line);  // frame 33, left leg
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 16u) << line;
  EXPECT_EQ(cells[0], "33");
  EXPECT_EQ(cells[2], "left");
  EXPECT_EQ(cells[12], "1");  // bridged
  EXPECT_NEAR(std::stod(cells[14]), left.q_sd[33][1] * 180 / M_PI, 1e-4);

  // fit.json: RMS per leg and overall, the median frame residual, the high-residual frames.
  const nlohmann::json j = TrialFitJson(dove, fit);
  const double left_rms = j["legs"]["left"]["fit_rms_mm"],
               right_rms = j["legs"]["right"]["fit_rms_mm"];
  const double all_rms = j["fit_rms_mm"];
  EXPECT_GE(all_rms, std::min(left_rms, right_rms));
  EXPECT_LE(all_rms, std::max(left_rms, right_rms));
  // 0.15 mm per axis is 0.21 mm in 2D, but the fit absorbs 5 of a frame's 8 coordinates (3
  // angles, the hip's 2): sqrt(3/8) × 0.21 = 0.13 mm; ±0.03 for the hidden hip_R frames.
  EXPECT_NEAR(left_rms, 0.13, 0.03);
  EXPECT_TRUE(j["legs"]["left"]["frames_with_high_residual"].is_array());
  EXPECT_GT(j["legs"]["left"]["angle_sd_median_deg"]["knee"]["bridged"].get<double>(),
            j["legs"]["left"]["angle_sd_median_deg"]["knee"]["seen"].get<double>());
}

// A frame with a gross error on one marker stands out of the per-frame residuals.
TEST(TrialFitTest, FramesWithAGrossErrorAreListed) {
  const Subject dove = LoadSubject(Pipelines("dove.yaml"));
  std::vector<MarkerRow> rows = ReadMarkersCsv(Sample("dove_slow") / "truth_markers.csv");
  testing::AddPositionNoise(0.15, 4, &rows);
  for (MarkerRow& r : rows) {
    if (r.marker == "ankle_L" && (r.frame == 20 || r.frame == 50) && r.visible) r.y_mm += 15;
  }
  const TrialFit fit = FitTrial(dove, rows, dove.fit);
  const std::vector<int>& high = fit.legs[0].high_residual_frames;
  EXPECT_THAT(high, ::testing::Contains(20));
  EXPECT_THAT(high, ::testing::Contains(50));
  // Only those two: the others are at the noise level (at most a neighbour or two by chance).
  EXPECT_LE(high.size(), 4u);
}

std::string DoveText() {
  std::ifstream in(Pipelines("dove.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void ExpectError(const std::function<void()>& run, const std::vector<std::string>& parts) {
  try {
    run();
    ADD_FAILURE() << "no error; expected one with '" << parts[0] << "'";
  } catch (const Error& e) {
    for (const std::string& p : parts) EXPECT_THAT(e.what(), ::testing::HasSubstr(p));
  }
}

TEST(TrialFitTest, BadInputIsNamed) {
  const Subject dove = LoadSubject(Pipelines("dove.yaml"));
  const std::vector<MarkerRow> rows = ReadMarkersCsv(Sample("dove_slow") / "truth_markers.csv");
  // A leg whose markers are missing for the whole trial: an error naming the leg and its
  // markers (the other leg's hip alone would give a fit of nothing).
  std::vector<MarkerRow> no_right = rows;
  for (MarkerRow& r : no_right) {
    if (r.leg == "right") r.visible = false;
  }
  ExpectError([&] { FitTrial(dove, no_right, dove.fit); },
              {"leg 'right' has no visible marker in the whole trial", "hip_R, knee_R"});
  // Too few frames.
  std::vector<MarkerRow> two_frames;
  for (const MarkerRow& r : rows) {
    if (r.frame < 2) two_frames.push_back(r);
  }
  ExpectError([&] { FitTrial(dove, two_frames, dove.fit); },
              {"2 frames; the fit needs at least 3"});
  // A markers.csv row that puts a marker on a joint the subject's chain does not have.
  std::vector<MarkerRow> toe = rows;
  toe[5].joint = "toe";
  ExpectError([&] { FitTrial(dove, toe, dove.fit); },
              {"marker '" + toe[5].marker + "'", "joint 'toe'", "dove.yaml", "joint '"});
  // A subject file that assigns a marker to a joint its chain lacks.
  ExpectError([&] { ParseSubject(Replace(DoveText(), "joint: ankle", "joint: toe"), "s.yaml"); },
              {"s.yaml", "markers[2].joint", "no joint 'toe'"});
  // A subject file whose DH rows do not match the marker set: the chain ends at the ankle, but
  // the markers sit on the foot.
  const std::string no_foot = Replace(
      DoveText(),
      "  - {name: foot,       alpha_deg: 0, a_mm: 32.9, theta_rad: 0,      d_mm: 0, type: fixed}\n",
      "");
  ExpectError([&] { ParseSubject(no_foot, "no_foot.yaml"); }, {"no_foot.yaml"});
  // A marker row whose leg column disagrees with the subject's.
  std::vector<MarkerRow> swapped = rows;
  swapped[1].leg = "right";
  ExpectError([&] { FitTrial(dove, swapped, dove.fit); }, {"leg 'right'", "puts it on leg 'left'"});
}

}  // namespace
}  // namespace gaitkit
