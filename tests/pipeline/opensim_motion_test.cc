// The OpenSim .mot/.sto reader on hand-written files and on the real ostrich files, and the
// CustomJoint forward kinematics on hand-worked poses.

#include "gaitkit/io/opensim_motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "support/opensim_model.h"
#include "support/ostrich_rankin2016.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using ::testing::HasSubstr;

OpenSimMotion Parse(const std::string& text) {
  std::istringstream in(text);
  return ParseOpenSimMotion(in, "walk.mot");
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHeader = "Walk\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n";

TEST(OpenSimMotionTest, ReadsHeaderLabelsAndRows) {
  const OpenSimMotion m =
      Parse(kHeader + "time\tknee angle\tpelvis_tx\t\n0\t10.5\t0.1\n0.01\t-3\t1e-1\t\n");
  EXPECT_EQ(m.title, "Walk");
  EXPECT_TRUE(m.in_degrees);
  EXPECT_EQ(m.header.at("version"), "1");
  ASSERT_EQ(m.labels.size(), 3u);
  EXPECT_EQ(m.labels[1], "knee angle");  // tab-separated labels may hold spaces
  ASSERT_EQ(m.NumRows(), 2);
  EXPECT_DOUBLE_EQ(m.Column("knee angle")(1), -3);
  EXPECT_DOUBLE_EQ(m.TimeS()(1), 0.01);
  EXPECT_DOUBLE_EQ(m.values(1, 2), 0.1);
  EXPECT_THAT(
      [&] {
        try {
          m.ColumnIndex("hip");
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("walk.mot: no column is labelled 'hip'"));
}

TEST(OpenSimMotionTest, SpaceSeparatedStorageWithoutCountsOrDegrees) {
  const OpenSimMotion m = Parse("endheader\ntime a b\n0 1 2\n1 3 4\n");
  EXPECT_FALSE(m.in_degrees);  // OpenSim reads a missing inDegrees as "no"
  EXPECT_TRUE(m.title.empty());
  EXPECT_EQ(m.labels, (std::vector<std::string>{"time", "a", "b"}));
  EXPECT_DOUBLE_EQ(m.values(1, 2), 4);
}

TEST(OpenSimMotionTest, ErrorsNameTheFileAndLine) {
  EXPECT_THAT(ErrorOf("version=1\ntime a\n0 1\n"), HasSubstr("walk.mot: no 'endheader' line"));
  EXPECT_THAT(ErrorOf("inDegrees=maybe\nendheader\ntime\n0\n"),
              HasSubstr("walk.mot:1: inDegrees=maybe: expected yes or no"));
  EXPECT_THAT(ErrorOf("endheader\nframe a\n0 1\n"),
              HasSubstr("walk.mot:2: the first column is 'frame'; expected 'time'"));
  EXPECT_THAT(ErrorOf("endheader\ntime a a\n0 1 2\n"),
              HasSubstr("walk.mot:2: the column 'a' appears twice"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\tb\n0\t1\t2\n0.01\t1\n"),
              HasSubstr("walk.mot:9: 2 values; expected 3"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\tb\n0\t1\t2\n0.01\t1\t2\t3\n"),
              HasSubstr("walk.mot:9: more than 3 values"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\tb\n0\t1\tx2\n0.01\t1\t2\n"),
              HasSubstr("walk.mot:8: column 'b': 'x2' is not a number"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\tb\n0\t1\t2\n0\t1\t2\n"),
              HasSubstr("walk.mot:9: time 0.000000 s does not increase"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\tb\n0\t1\t2\n"),
              HasSubstr("walk.mot:3: nRows=2 but the file has 1 data rows"));
  EXPECT_THAT(ErrorOf(kHeader + "time\ta\n0\t1\n1\t2\n"),
              HasSubstr("walk.mot:4: nColumns=3 but line 7 has 2 column labels"));
  EXPECT_THAT(ErrorOf("nRows=two\nendheader\ntime\n0\n"),
              HasSubstr("walk.mot:1: nRows=two: expected a whole number"));
  EXPECT_THAT(ErrorOf("endheader\ntime a\n"), HasSubstr("walk.mot: no data rows"));
  EXPECT_THROW(ReadOpenSimMotion("/nonexistent/walk.mot"), Error);
}

TEST(OpenSimMotionTest, ReadsTheRealOstrichFiles) {
  const std::string dir = std::string(GAITKIT_SHARED_DATA_DIR) + "/ostrich_rankin2016/";
  const OpenSimMotion run = ReadOpenSimMotion(dir + "Ostrich_Run.mot");
  EXPECT_EQ(run.title, "Ostrich_Running_Kinematics");
  EXPECT_TRUE(run.in_degrees);
  EXPECT_EQ(run.NumRows(), 153);
  EXPECT_EQ(run.labels.size(), 28u);
  EXPECT_EQ(run.labels.back(), "L_mtp_angle");
  EXPECT_DOUBLE_EQ(run.TimeS()(0), -0.035);
  EXPECT_DOUBLE_EQ(run.TimeS()(152), 0.725);
  EXPECT_DOUBLE_EQ(run.Column("R_knee_angle")(0), -129.202);  // the file's first row
  const OpenSimMotion grf = ReadOpenSimMotion(dir + "Ostrich_Run_GRF.mot");
  EXPECT_EQ(grf.NumRows(), 153);
  EXPECT_DOUBLE_EQ(grf.Column("1_ground_force_vy")(0), 1705.4306);
}

OpenSimTransformAxis Axis(const Eigen::Vector3d& axis, const std::string& coordinate) {
  OpenSimTransformAxis a;
  a.axis = axis;
  a.coordinate = coordinate;
  return a;
}

// A two-body model: a slider-and-hinge root and a hinge with an offset and a rotated frame.
OpenSimModel TwoLinkModel() {
  OpenSimModel m;
  m.source = "two-link test model";
  OpenSimJoint root;
  root.name = "root";
  root.parent.body = "ground";
  root.child.body = "a";
  root.axes[0] = Axis(Eigen::Vector3d::UnitZ(), "rz");
  root.axes[1] = Axis(Eigen::Vector3d::UnitX(), "");
  root.axes[2] = Axis(Eigen::Vector3d::UnitY(), "");
  root.axes[3] = Axis(Eigen::Vector3d::UnitX(), "tx");
  root.axes[4] = Axis(Eigen::Vector3d::UnitY(), "");
  root.axes[5] = Axis(Eigen::Vector3d::UnitZ(), "");
  root.default_values = {{"rz", 0}, {"tx", 0.5}};
  OpenSimJoint hinge;
  hinge.name = "hinge";
  hinge.parent.body = "a";
  hinge.parent.translation_m = Eigen::Vector3d(0, -1, 0);
  hinge.parent.orientation_rad = Eigen::Vector3d(0, std::numbers::pi / 2, 0);  // Z_F = X_a
  hinge.child.body = "b";
  hinge.child.translation_m = Eigen::Vector3d(0, 2, 0);  // b's origin 2 m below the hinge
  hinge.axes[0] = Axis(Eigen::Vector3d::UnitZ(), "bend");
  hinge.axes[1] = Axis(Eigen::Vector3d::UnitX(), "");
  hinge.axes[2] = Axis(Eigen::Vector3d::UnitY(), "");
  hinge.axes[3] = Axis(Eigen::Vector3d::UnitX(), "");
  hinge.axes[4] = Axis(Eigen::Vector3d::UnitY(), "");
  hinge.axes[5] = Axis(Eigen::Vector3d::UnitZ(), "");
  hinge.default_values = {{"bend", 0}};
  m.joints = {root, hinge};
  m.Check();
  return m;
}

TEST(OpenSimModelTest, HandWorkedPoses) {
  const OpenSimModel m = TwoLinkModel();
  // Defaults: a slid 0.5 m along X; the hinge 1 m below a's origin; b's origin 2 m below that.
  OpenSimPose p = ComputePose(m, {});
  EXPECT_TRUE(p.joint_centre_m.at("hinge").isApprox(Eigen::Vector3d(0.5, -1, 0)));
  EXPECT_TRUE(
      p.ground_from_body.at("b").translation().isApprox(Eigen::Vector3d(0.5, -3, 0), 1e-12));
  // rz = 90°: a's -Y (down) turns to +X, so the hinge sits at (0.5 + 1, 0, 0). bend = 90° about
  // the hinge frame's Z, which is a's X (the orientation (0, 90°, 0) turns Z onto X): b's -Y
  // (the hinge-to-b direction) turns about a's X from a's -Y to a's -Z, which is ground -Z.
  p = ComputePose(m, {{"rz", std::numbers::pi / 2}, {"bend", std::numbers::pi / 2}});
  EXPECT_TRUE(p.joint_centre_m.at("hinge").isApprox(Eigen::Vector3d(1.5, 0, 0), 1e-12));
  EXPECT_TRUE(
      p.ground_from_body.at("b").translation().isApprox(Eigen::Vector3d(1.5, 0, -2), 1e-12));
}

TEST(OpenSimModelTest, RotationsAreBodyFixedInOrder) {
  // pelvis_tilt 90° about Z, then pelvis_list 90° about the X axis the tilt turned (body-fixed):
  // R = Rz(90°)·Rx(90°) takes the right hip's (0, 0, 0.0355) to Rz·(0, -0.0355, 0) =
  // (0.0355, 0, 0). Space-fixed order, Rx·Rz, would give (0, -0.0355, 0).
  const OpenSimModel m = Rankin2016OstrichModel();
  const OpenSimPose p = ComputePose(
      m, {{"pelvis_tilt", std::numbers::pi / 2}, {"pelvis_list", std::numbers::pi / 2}});
  EXPECT_TRUE(p.joint_centre_m.at("R_hip").isApprox(Eigen::Vector3d(0.0355, 0, 0), 1e-12));
}

TEST(OpenSimModelTest, OstrichZeroPoseLegLengths) {
  const OpenSimModel m = Rankin2016OstrichModel();
  // At zero angles each leg hangs straight down: hip 0.0355 m lateral, knee 0.2338 m below and
  // 0.0543 m further out, ankle 0.442 m and mtp 0.426 m below that (the .osim offsets). The
  // right ankle's abduction and rotation default to 0.0872 and -0.28 rad, so they are zeroed
  // here; the left ankle's constant -0.1033 rad turns about the shank's own axis, which moves
  // no joint centre.
  OpenSimPose p = ComputePose(m, {{"R_ankle_abduction", 0}, {"R_ankle_rotation", 0}});
  EXPECT_TRUE(p.joint_centre_m.at("R_mtp").isApprox(Eigen::Vector3d(0, -1.1018, 0.0898), 1e-12));
  EXPECT_TRUE(p.joint_centre_m.at("L_mtp").isApprox(Eigen::Vector3d(0, -1.1018, -0.0898), 1e-12));
  EXPECT_NEAR((p.joint_centre_m.at("knee") - p.joint_centre_m.at("R_hip")).norm(), 0.2400, 1e-4);
  // With the defaults, Rz(0)·Rx(0.0872)·Ry(-0.28) turns the shank's (0, -0.426, 0): Ry leaves
  // it, Rx tilts it to (0, -0.426 cos 0.0872, -0.426 sin 0.0872).
  p = ComputePose(m, {});
  const Eigen::Vector3d expected(0, -0.6758 - 0.426 * std::cos(0.0872),
                                 0.0898 - 0.426 * std::sin(0.0872));
  EXPECT_TRUE(p.joint_centre_m.at("R_mtp").isApprox(expected, 1e-12));
}

TEST(OpenSimModelTest, MotionCoordinatesConvertDegreesOfRotationsOnly) {
  const OpenSimModel m = TwoLinkModel();
  const OpenSimMotion motion =
      Parse("inDegrees=yes\nendheader\ntime\trz\ttx\tunused\n0\t90\t2\t7\n");
  const std::vector<CoordinateValues> q = MotionCoordinates(m, motion);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_NEAR(q[0].at("rz"), std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(q[0].at("tx"), 2);  // a translation stays in metres
  EXPECT_FALSE(q[0].count("bend"));    // not in the file: the default applies
  EXPECT_THROW(MotionCoordinates(m, Parse("endheader\ntime\tz\n0\t1\n")), Error);
  // OpenSim 4 states files label a coordinate by its path; Windows line ends are fine.
  const std::vector<CoordinateValues> path = MotionCoordinates(
      m, Parse("inDegrees=no\r\nendheader\r\ntime\t/jointset/root/rz/value\r\n0\t0.5\r\n"));
  EXPECT_DOUBLE_EQ(path[0].at("rz"), 0.5);
}

TEST(OpenSimModelTest, CheckRejectsBadTrees) {
  OpenSimModel m = TwoLinkModel();
  std::swap(m.joints[0], m.joints[1]);
  EXPECT_THROW(m.Check(), Error);  // the hinge's parent is not placed yet
  m = TwoLinkModel();
  m.joints[1].axes[0].coordinate = "nope";
  EXPECT_THROW(m.Check(), Error);
  m = TwoLinkModel();
  m.joints[1].axes[1].axis = Eigen::Vector3d::UnitZ();  // two rotations about Z
  EXPECT_THROW(m.Check(), Error);
}

}  // namespace
}  // namespace gaitkit
