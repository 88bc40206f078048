#include "gaitkit/config/subject.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <sstream>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string DoveText() {
  std::ifstream in(DefaultDoveSubjectPath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// dove.yaml with the first occurrence of `from` replaced by `to`.
std::string DoveWith(const std::string& from, const std::string& to) {
  std::string text = DoveText();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "dove.yaml has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseSubject(text, "bad_dove.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "the subject loaded without an error";
  return "";
}

TEST(SubjectTest, LoadsTheDoveWithTables7To9) {
  const Subject dove = LoadSubject(DefaultDoveSubjectPath());
  EXPECT_DOUBLE_EQ(dove.mass_kg, 0.310);
  ASSERT_EQ(dove.chain.NumRows(), 5);
  EXPECT_DOUBLE_EQ(dove.chain.Rows()[0].theta_offset_rad, 0.7505);
  EXPECT_EQ(dove.chain.NumJoints(), 3);
  EXPECT_DOUBLE_EQ(dove.chain.LinkLength(2), 0.0438);
  EXPECT_DOUBLE_EQ(dove.chain.LinkLength(3), 0.0617);
  EXPECT_DOUBLE_EQ(dove.chain.LinkLength(4), 0.0329);
  EXPECT_DOUBLE_EQ(dove.Segment("femur").mass_kg, 8.94e-3);
  EXPECT_DOUBLE_EQ(dove.Segment("tibiotarsus").com_m, 0.02525);
  EXPECT_NEAR(dove.Segment("tarsometatarsus").inertia_kg_m2.y(), 0.3124e-7, 1e-20);
  EXPECT_DOUBLE_EQ(*dove.density_kg_m3, 705.56);
  EXPECT_EQ(dove.legs.size(), 2u);
  EXPECT_EQ(dove.markers.size(), 8u);
  EXPECT_EQ(dove.markers[1].frame, dove.chain.FrameIndex("knee"));
  EXPECT_DOUBLE_EQ(dove.Gait("moderate").parameters.stride_length_m, 0.2376);
  EXPECT_DOUBLE_EQ(dove.Gait("slow").parameters.duty_factor, 0.65);
  EXPECT_DOUBLE_EQ(dove.cost_coefficient_j_per_n, 0.225);

  const LegModel model = BuildLegModel(dove, dove.chain);
  EXPECT_DOUBLE_EQ(model.bodies[0].mass_kg, 0.2955);   // trunk on the base
  EXPECT_DOUBLE_EQ(model.bodies[2].mass_kg, 8.94e-3);  // femur on the hip frame
  EXPECT_DOUBLE_EQ(model.bodies[4].com_in_frame_m.x(), 0.01524);
  EXPECT_DOUBLE_EQ(model.bodies[5].mass_kg, 0.0);  // the foot frame carries nothing
  EXPECT_DOUBLE_EQ(model.gravity_world_m_s2.y(), -9.81);
}

// The density model builds each segment from its (possibly fitted) link length.
TEST(SubjectTest, DensityModelScalesWithLinkLength) {
  std::string text = DoveWith("model: table", "model: density");
  for (const char* seg : {"femur, ", "tibiotarsus, ", "tarsometatarsus, "}) {
    const std::size_t at = text.find(seg);
    text.insert(at + std::string(seg).size(), "radius_mm: [6, 4], ");
  }
  text.replace(text.find("{name: trunk, "), 14, "{name: trunk, radius_mm: [30, 30], ");
  const Subject s = ParseSubject(text, "density.yaml");
  std::vector<DhRow> rows = s.chain.Rows();
  rows[2].a_prev_m *= 2;  // a femur twice as long
  const LegModel model = BuildLegModel(s, DhChain(rows));
  const LegModel reference = BuildLegModel(s, s.chain);
  EXPECT_NEAR(model.bodies[2].mass_kg, 2 * reference.bodies[2].mass_kg, 1e-15);
  EXPECT_NEAR(reference.bodies[2].mass_kg,
              705.56 * std::numbers::pi * 0.0438 * (36 + 24 + 16) * 1e-6 / 3, 1e-12);
}

struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  std::vector<const char*> message;  // each must appear in the error
};

// Names the parameterised cases after what they break, for readable ctest output.
std::string CaseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name;
  for (const char* c = info.param.what; *c; ++c) name += std::isalnum(*c) ? *c : '_';
  return name;
}
void PrintTo(const BadCase& c, std::ostream* out) { *out << c.what; }

class SubjectBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(SubjectBadInputTest, NamesFileKeyAndExpectedValue) {
  const BadCase& c = GetParam();
  const std::string message = ErrorOf(DoveWith(c.from, c.to));
  EXPECT_THAT(message, HasSubstr("bad_dove.yaml")) << c.what;
  for (const char* part : c.message) EXPECT_THAT(message, HasSubstr(part)) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SubjectBadInputTest,
    ::testing::Values(
        BadCase{"malformed DH row (a list, not a map)",
                "{name: knee,       alpha_deg: 0, a_mm: 43.8, theta_rad: 0,      d_mm: 0, "
                "type: revolute, min_deg: -160, max_deg: -10}",
                "[0, 43.8, 0, 0]",
                {"chain[2]", "expected a map"}},
        BadCase{
            "DH row without a_mm", "a_mm: 43.8, ", "", {"chain[2].a_mm", "missing required key"}},
        BadCase{"unknown joint type",
                "type: revolute",
                "type: prismatic",
                {"chain[1].type", "expected 'revolute' or 'fixed'", "prismatic"}},
        BadCase{"theta given twice",
                "theta_rad: 0.7505",
                "theta_rad: 0.7505, theta_deg: 43",
                {"chain[0]", "exactly one of theta_deg or theta_rad"}},
        BadCase{
            "NaN link length", "a_mm: 61.7", "a_mm: .nan", {"chain[3].a_mm", "non-finite", "mm"}},
        BadCase{"negative link length", "a_mm: 61.7", "a_mm: -61.7", {"chain[3].a_mm", ">= 0"}},
        BadCase{"negative mass",
                "mass_g: 8.94",
                "mass_g: -8.94",
                {"segments[1].mass_g", "a mass in g, > 0", "-8.94"}},
        BadCase{"NaN body mass", "mass_g: 310", "mass_g: nan", {"mass_g", "non-finite"}},
        BadCase{"missing key", "mass_g: 310", "", {"mass_g", "missing required key"}},
        BadCase{"unknown top-level key",
                "mass_g: 310",
                "mass_g: 310\nmas_g: 300",
                {"unknown key 'mas_g'", "expected one of"}},
        BadCase{"unknown key in a row",
                "alpha_deg: 0, a_mm: 43.8",
                "alpha: 0, a_mm: 43.8",
                {"chain[2]", "unknown key 'alpha'"}},
        BadCase{"segment length that contradicts the chain",
                "length_mm: 43.8",
                "length_mm: 45",
                {"segments[1].length_mm", "43.8"}},
        BadCase{"unphysical inertia",
                "[4.76, 16.86, 16.86]",
                "[40, 16.86, 16.86]",
                {"segments[1].inertia_g_cm2", "physical"}},
        BadCase{"marker on a joint the chain lacks",
                "joint: ankle",
                "joint: toe",
                {"markers[2].joint", "no joint 'toe'", "hip", "knee", "foot"}},
        BadCase{
            "marker on an unknown leg", "leg: left", "leg: middle", {"markers[0].leg", "middle"}},
        BadCase{"hue out of range", "hue: 165", "hue: 200", {"markers[7].color.hue", "0 to 180"}},
        BadCase{"duty factor above one",
                "duty_factor: 0.65",
                "duty_factor: 1.65",
                {"gaits.slow.duty_factor", "(0, 1)"}},
        BadCase{"unknown fit option",
                "huber_mm: 2",
                "cauchy_mm: 2",
                {"fit", "unknown key 'cauchy_mm'"}},
        BadCase{"contact hysteresis reversed",
                "height_off_mm: 8",
                "height_off_mm: 3",
                {"gait_events.height_off_mm", ">= height_on_mm"}},
        BadCase{"unknown smoother",
                "method: savitzky_golay",
                "method: butterworth",
                {"smoothing.method", "savitzky_golay", "butterworth"}},
        BadCase{"segment on a frame that does not exist",
                "frame: ankle",
                "frame: heel",
                {"segments[3].frame", "heel"}}),
    CaseName);

TEST(SubjectTest, StageOptionsAreRead) {
  const Subject dove = LoadSubject(DefaultDoveSubjectPath());
  EXPECT_DOUBLE_EQ(dove.contact.height_on_m, 0.004);
  EXPECT_DOUBLE_EQ(dove.smoothing.cutoff_hz, 12);
  const Subject robot =
      LoadSubject(DefaultDoveSubjectPath().parent_path() / "robot.yaml");
  EXPECT_DOUBLE_EQ(robot.contact.height_on_m, 0.010);
  EXPECT_DOUBLE_EQ(robot.fit.huber_m, 0.005);
  EXPECT_TRUE(robot.apriltag.refine_edges);
  // quad_decimate: auto (the tag tracker picks it from the tags' size), a factor, or an error
  // naming the key and what it takes.
  EXPECT_EQ(robot.apriltag.quad_decimate, AprilTagOptions::kAutoDecimate);
  EXPECT_DOUBLE_EQ(
      ParseSubject(DoveText() + "\ndetection:\n  apriltag: {quad_decimate: 3}\n", "d.yaml")
          .apriltag.quad_decimate,
      3);
  for (const char* bad : {"fast", "0.5", "[2]"}) {
    const std::string message =
        ErrorOf(DoveText() + "\ndetection:\n  apriltag: {quad_decimate: " + bad + "}\n");
    EXPECT_THAT(message, HasSubstr("quad_decimate")) << bad;
    EXPECT_THAT(message, HasSubstr("or auto")) << bad;
  }
}

TEST(SubjectTest, MissingFileIsNamed) {
  try {
    LoadSubject("/nonexistent/dove.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dove.yaml: file not found"));
  }
}

}  // namespace
}  // namespace gaitkit
