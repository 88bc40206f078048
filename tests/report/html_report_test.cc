// The trial report built from real `gaitkit run` output folders: every figure drawn from a
// whole trial, figures left out with the reason when their input is absent, the numbers in
// the page tagged with and equal to summary.json's, and the report's files. The browser-side
// checks (console, rendering, screenshot) are in browser_check.py (ctest report_browser_*).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "camera/temp_dir.h"
#include "cli/run_gaitkit.h"
#include "gaitkit/report/gnuplot_svg.h"
#include "gaitkit/report/html_report.h"
#include "gaitkit/report/leg_series.h"
#include "gaitkit/report/overlay_stills.h"
#include "gaitkit/report/trial_folder.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::gaitkit::testing::Gaitkit;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const ReportFigure* Find(const TrialReport& r, const std::string& id) {
  for (const ReportFigure& f : r.figures) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

// One whole trial, from the dove_slow sample's true marker positions (plane mm: no video, so
// no overlay and no calibration), run once for the suite.
class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(testing::TempDir("report"));
    const fs::path src = GAITKIT_SOURCE_DIR;
    const auto run = Gaitkit("run --subject " + (src / "pipelines/dove.yaml").string() +
                             " --markers " +
                             (src / "sample_videos/dove_slow/truth_markers.csv").string() +
                             " -o " + (*root_ / "trial").string() + " --no-report");
    ASSERT_EQ(run.code, 0) << run.out;
  }
  static void TearDownTestSuite() { delete root_; }
  static fs::path Trial() { return *root_ / "trial"; }
  // A copy of the trial to change.
  static fs::path CopyTrial(const std::string& name) {
    const fs::path to = *root_ / name;
    fs::copy(Trial(), to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return to;
  }
  static fs::path* root_;
};
fs::path* ReportTest::root_ = nullptr;

TEST_F(ReportTest, EveryFigureIsDrawnFromAWholeTrial) {
  ASSERT_TRUE(GnuplotAvailable()) << "gnuplot is needed (scripts/install_deps.sh)";
  const TrialReport report = BuildTrialReport(Trial());
  std::vector<std::string> files = {"report.html"};
  for (const ReportFigure& f : report.figures) {
    EXPECT_TRUE(f.Drawn()) << f.id << ": " << f.left_out;
    // gnuplot puts each plotted series in a gnuplot_plot_N group: data, not only axes.
    EXPECT_THAT(f.svg, HasSubstr("gnuplot_plot_1")) << f.id;
    EXPECT_THAT(f.svg, HasSubstr("width=\"")) << f.id;
    files.push_back("figures/" + f.id + ".svg");
  }
  EXPECT_EQ(files, ReportFileNames());
  // Imported points have no overlay video: the frames are left out, and the page says why.
  EXPECT_THAT(report.html, HasSubstr("Left out: overlay.mp4 is absent"));
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_THAT(report.notes[0], HasSubstr("overlay frames left out"));
  // No script, no external resource: the page opens offline from the file.
  EXPECT_THAT(report.html, Not(HasSubstr("<script")));
  // (The SVG namespace URIs are names, not resources.)
  for (const char* fetch : {"src=\"http", "href=\"http", "href='http", "url(http", "@import"})
    EXPECT_FALSE(report.html.find(fetch) != std::string::npos) << fetch;
}

TEST_F(ReportTest, NumbersInThePageAreSummaryJsons) {
  const TrialReport report = BuildTrialReport(Trial());
  const nlohmann::json s = nlohmann::json::parse(ReadText(Trial() / "summary.json"));
  char expected[64];
  std::snprintf(expected, sizeof expected, "data-key=\"table1.step_length_mm\" data-decimals=\"1\">%.1f<",
                s["table1"]["step_length_mm"].get<double>());
  EXPECT_THAT(report.html, HasSubstr(expected));
  std::snprintf(expected, sizeof expected, "data-key=\"gait.duty_factor\" data-decimals=\"3\">%.3f<",
                s["gait"]["duty_factor"].get<double>());
  EXPECT_THAT(report.html, HasSubstr(expected));
  std::snprintf(expected, sizeof expected,
                "data-key=\"energy.mechanical_power_mw\" data-decimals=\"0\">%.0f<",
                s["energy"]["mechanical_power_mw"].get<double>());
  EXPECT_THAT(report.html, HasSubstr(expected));
  // The paper's rows as printed (Table 1 test 2, Fujita's velocity; §4.4's slow efficiency).
  EXPECT_THAT(report.html, HasSubstr("<td>182.0</td><td>2.270</td><td>414.0</td>"));
  EXPECT_THAT(report.html, HasSubstr("628.5"));
  EXPECT_THAT(report.html, HasSubstr("<td>9.9</td>"));
}

TEST_F(ReportTest, AbsentInputsLeaveTheirFiguresOutWithTheReason) {
  const fs::path dir = CopyTrial("absent");
  fs::remove(dir / "energy.csv");
  fs::remove(dir / "cycles.csv");
  const TrialReport report = BuildTrialReport(dir);
  ASSERT_NE(Find(report, "energy_over_time"), nullptr);
  EXPECT_FALSE(Find(report, "energy_over_time")->Drawn());
  EXPECT_EQ(Find(report, "energy_over_time")->left_out, "energy.csv is absent");
  EXPECT_EQ(Find(report, "joint_angles")->left_out, "cycles.csv is absent");
  EXPECT_TRUE(Find(report, "footfall")->Drawn());
  EXPECT_TRUE(Find(report, "work_per_stride")->Drawn());  // from summary.json
  EXPECT_THAT(report.html, HasSubstr("Left out: energy.csv is absent"));
  // Listed at the top too, with the pipeline's warnings.
  EXPECT_THAT(report.html, HasSubstr("figure 'Kinetic and potential energy' left out"));
}

TEST_F(ReportTest, AStickFigureThatDoesNotReproduceTheFootIsLeftOut) {
  // Link lengths that are not the ones the angles were fitted with put the chain's foot away
  // from joints.csv's (a femur 30 % long: ~10 mm): the strip is refused rather than drawn wrong.
  const fs::path dir = CopyTrial("wrong_lengths");
  nlohmann::json s = nlohmann::json::parse(ReadText(dir / "summary.json"));
  ASSERT_TRUE(Find(BuildTrialReport(dir), "stick_figures")->Drawn());
  for (auto& [leg, lengths] : s["link_lengths_mm"].items()) lengths["femur"] = 1.3 * lengths["femur"].get<double>();
  std::ofstream(dir / "summary.json") << s.dump(2);
  EXPECT_THAT(Find(BuildTrialReport(dir), "stick_figures")->left_out,
              HasSubstr("does not reproduce joints.csv's foot"));
  s["subject"] = "/nonexistent/subject.yaml";
  std::ofstream(dir / "summary.json") << s.dump(2);
  EXPECT_THAT(Find(BuildTrialReport(dir), "stick_figures")->left_out,
              HasSubstr("subject file named in summary.json could not be read"));
}

TEST_F(ReportTest, AForeignColumnAndStatusAreRead) {
  // Other stages add columns (a stride status): tables are read by name.
  const fs::path dir = CopyTrial("status");
  std::istringstream in(ReadText(dir / "strides.csv"));
  std::string out, line;
  for (bool header = true; std::getline(in, line); header = false)
    out += line + (header ? ",status" : ",ok") + "\n";
  std::ofstream(dir / "strides.csv") << out;
  const TrialReport report = BuildTrialReport(dir);
  EXPECT_THAT(report.html, HasSubstr("<th>status</th>"));
  EXPECT_THAT(report.html, HasSubstr("<td>ok</td>"));
  EXPECT_TRUE(Find(report, "stick_figures")->Drawn());
}

TEST_F(ReportTest, AStrideKeptOutOfTheMeansIsNotTheOneDrawn) {
  // A refused stride may be two read as one (seed-21 stress_01: the strip drew such a stride,
  // 0.81 s long, as the right leg's): the strip and the stills take each leg's first kept one.
  // dove_slow has one whole stride per leg; the left one refused leaves the right one drawn.
  const fs::path dir = CopyTrial("kept_out");
  const TrialReport before = BuildTrialReport(dir);
  ASSERT_THAT(Find(before, "stick_figures")->svg, HasSubstr("left, stride 0"));
  // The hip-height figure bounds the refused stride in grey (gnuplot's svg: rgb(153, 153, 153))
  // and says so; with every stride kept, no grey line and no such title.
  const std::string grey = "rgb(153, 153, 153)", said = "grey: strides kept out of the means";
  EXPECT_THAT(Find(before, "hip_height_speed")->svg, Not(HasSubstr(grey)));
  EXPECT_THAT(Find(before, "hip_height_speed")->svg, Not(HasSubstr(said)));
  std::istringstream in(ReadText(dir / "strides.csv"));
  std::string out, line;
  for (bool header = true; std::getline(in, line); header = false) {
    if (!header && line.rfind("left,0,", 0) == 0) {
      ASSERT_EQ(line.substr(line.size() - 3), ",ok") << line;
      line = line.substr(0, line.size() - 2) + "\"refused: two strides read as one, for the test\"";
    }
    out += line + "\n";
  }
  std::ofstream(dir / "strides.csv") << out;
  const TrialReport report = BuildTrialReport(dir);
  const ReportFigure* sticks = Find(report, "stick_figures");
  ASSERT_TRUE(sticks->Drawn()) << sticks->left_out;
  EXPECT_THAT(sticks->svg, HasSubstr("right, stride 0"));
  EXPECT_THAT(sticks->svg, Not(HasSubstr("left, stride 0")));
  EXPECT_THAT(sticks->svg, HasSubstr("none kept: left"));
  const ReportFigure* hip = Find(report, "hip_height_speed");
  ASSERT_TRUE(hip->Drawn()) << hip->left_out;
  EXPECT_THAT(hip->svg, HasSubstr(grey));
  EXPECT_THAT(hip->svg, HasSubstr(said));
  // The overlay stills take their moments from the same first kept stride.
  const TrialFolder t = ReadTrialFolder(dir);
  ASSERT_TRUE(t.strides.has_value());
  EXPECT_EQ(KeptStrideRows(*t.strides).front().leg, "right");
}

TEST_F(ReportTest, WriteReportWritesItsFilesAndRemovesStaleFigures) {
  const fs::path dir = CopyTrial("write");
  std::vector<fs::path> files = WriteReport(dir, dir);
  ASSERT_EQ(files.size(), ReportFileNames().size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(files[i], dir / ReportFileNames()[i]);
    EXPECT_TRUE(fs::is_regular_file(files[i])) << files[i];
  }
  EXPECT_THAT(ReadText(dir / "figures/footfall.svg"), HasSubstr("<svg width=\"174mm\""));
  fs::remove(dir / "energy.csv");
  files = WriteReport(dir, dir);
  EXPECT_EQ(files.size(), ReportFileNames().size() - 1);
  EXPECT_FALSE(fs::exists(dir / "figures/energy_over_time.svg"));
}

TEST_F(ReportTest, ReportCommandRebuildsAndRefusesAFolderWithoutSummary) {
  const fs::path dir = CopyTrial("cli");
  const auto ok = Gaitkit("report " + dir.string());
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_THAT(ok.out, HasSubstr((dir / "report.html").string()));
  EXPECT_TRUE(fs::is_regular_file(dir / "report.html"));
  const fs::path empty = testing::TempDir("report_empty");
  const auto bad = Gaitkit("report " + empty.string());
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("summary.json: not found"));
  EXPECT_TRUE(fs::is_empty(empty));
  EXPECT_EQ(Gaitkit("report").code, 2);
}

TEST(ReportParts, Base64MatchesRfc4648) {
  // RFC 4648 §10 test vectors.
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
}

TEST(ReportParts, InlinedSvgsKeepTheirIdsApart) {
  GnuplotFigure f;
  f.data.push_back({"d", {{0, 1}, {1, 2}, {}, {2, 0}}});
  f.script = "plot $d using 1:2 with linespoints";
  const std::string svg = RenderGnuplotSvg(f);
  const std::string a = InlineSvg(svg, "a_"), b = InlineSvg(svg, "b_");
  EXPECT_THAT(a, Not(HasSubstr("<?xml")));
  EXPECT_THAT(a, HasSubstr("id=\"a_gnuplot_plot_1\""));
  EXPECT_THAT(b, HasSubstr("id=\"b_gnuplot_plot_1\""));
  EXPECT_THAT(a, Not(HasSubstr("'#gp")));
  EXPECT_THAT(a.substr(0, a.find('>')), HasSubstr("style=\"max-width:1044px\""));
  f.script = "plot $nosuchblock using 1:2";
  EXPECT_THROW(RenderGnuplotSvg(f), Error);
}

// One gnuplot process draws many figures exactly as it draws each alone: settings a figure
// makes (here a log scale and a user variable) do not leak into the next, and a figure that
// fails is named while the others are still drawn.
TEST(ReportParts, FiguresDrawnTogetherEqualFiguresDrawnAlone) {
  GnuplotFigure lines, logscale, broken, bars;
  lines.data.push_back({"d", {{0, 1}, {1, 2}, {2, 0}}});
  lines.script = "plot $d using 1:2 with lines title 'a'";
  logscale.data.push_back({"d", {{1, 10}, {2, 100}}});
  logscale.script = "set logscale y\nk = 3\nplot $d using 1:($2*k) with points";
  broken.script = "plot $nosuchblock using 1:2";
  bars.height_mm = 50;
  bars.data.push_back({"d", {{0, 4}, {1, 5}}});
  bars.script = "print exists('k')\nplot $d using 1:2 with boxes";
  const std::vector<RenderedSvg> together = RenderGnuplotSvgs({&lines, &logscale, &broken, &bars});
  ASSERT_EQ(together.size(), 4u);
  EXPECT_EQ(together[0].svg, RenderGnuplotSvg(lines));
  EXPECT_EQ(together[1].svg, RenderGnuplotSvg(logscale));
  EXPECT_TRUE(together[2].svg.empty());
  EXPECT_THAT(together[2].error, HasSubstr("nosuchblock"));
  EXPECT_EQ(together[3].svg, RenderGnuplotSvg(bars));
  EXPECT_THAT(together[3].svg, HasSubstr("height=\"50mm\""));
  EXPECT_TRUE(together[0].error.empty() && together[3].error.empty());
}

}  // namespace
}  // namespace gaitkit
