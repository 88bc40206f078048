// The export writers (io/trc_writer, io/mot_writer, io/dlc_writer) on dove_slow's ground-truth
// tables: each file has its format's published header layout and reads back to the same
// numbers. TRC is read back by a small parser written here from the format's description
// (gaitkit has no TRC reader of its own); MOT by io/opensim_motion; DLC by io/deeplabcut_csv.
// The tolerance, 1e-6 relative (the issue's), is what 10 significant digits keep with room.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "camera/temp_dir.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/deeplabcut_csv.h"
#include "gaitkit/io/dlc_writer.h"
#include "gaitkit/io/joints_csv_reader.h"
#include "gaitkit/io/mot_writer.h"
#include "gaitkit/io/opensim_motion.h"
#include "gaitkit/io/trc_writer.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {
namespace fs = std::filesystem;

const fs::path kSample = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / "dove_slow";
const fs::path kDove = fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml";

void ExpectClose(double expected, double actual, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-6 * std::max(1.0, std::abs(expected))) << what;
}

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, '\t')) cells.push_back(cell);
  if (!line.empty() && line.back() == '\t') cells.push_back("");
  return cells;
}

fs::path TempDir() { return testing::TempDir("export"); }

TEST(TrcWriter, HeaderLayoutAndRoundTripOnDoveSlow) {
  const std::vector<MarkerRow> rows = ReadMarkersCsv(kSample / "truth_markers.csv");
  const Subject dove = LoadSubject(kDove);
  const std::string text = TrcText(rows, dove, "trial.trc");
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_GT(lines.size(), 6u);

  // The layout OpenSim's TRCFileAdapter reads: five header lines, a blank line, data.
  EXPECT_EQ(lines[0], "PathFileType\t4\t(X/Y/Z)\ttrial.trc");
  EXPECT_EQ(lines[1],
            "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
            "OrigDataStartFrame\tOrigNumFrames");
  const std::vector<std::string> values = SplitTabs(lines[2]);
  ASSERT_EQ(values.size(), 8u);
  std::map<std::string, std::map<int, const MarkerRow*>> truth;  // marker -> frame -> row
  for (const MarkerRow& r : rows) truth[r.marker][r.frame] = &r;
  const int frames = static_cast<int>(truth.begin()->second.size());
  EXPECT_NEAR(std::stod(values[0]), 60.0, 1e-6);  // the sample's frame rate
  EXPECT_EQ(std::stoi(values[2]), frames);
  EXPECT_EQ(std::stoi(values[3]), static_cast<int>(dove.markers.size()));
  EXPECT_EQ(values[4], "mm");
  EXPECT_EQ(values[6], "1");  // frame 0 is TRC frame 1

  const std::vector<std::string> names = SplitTabs(lines[3]);
  ASSERT_EQ(names.size(), 2 + 3 * dove.markers.size());
  EXPECT_EQ(names[0], "Frame#");
  EXPECT_EQ(names[1], "Time");
  const std::vector<std::string> axes = SplitTabs(lines[4]);
  ASSERT_EQ(axes.size(), names.size());
  for (std::size_t m = 0; m < dove.markers.size(); ++m) {
    EXPECT_EQ(names[2 + 3 * m], dove.markers[m].name);
    EXPECT_EQ(names[3 + 3 * m], "");
    EXPECT_EQ(axes[2 + 3 * m], "X" + std::to_string(m + 1));
    EXPECT_EQ(axes[4 + 3 * m], "Z" + std::to_string(m + 1));
  }
  EXPECT_EQ(lines[5], "");

  // Read back: every visible marker at its plane x, y and its lateral offset as Z.
  int checked = 0, empty = 0;
  for (std::size_t l = 6; l < lines.size(); ++l) {
    const std::vector<std::string> cells = SplitTabs(lines[l]);
    ASSERT_EQ(cells.size(), names.size()) << "line " << l + 1;
    const int frame = std::stoi(cells[0]) - 1;
    for (std::size_t m = 0; m < dove.markers.size(); ++m) {
      const MarkerRow& r = *truth.at(dove.markers[m].name).at(frame);
      ExpectClose(r.time_s, std::stod(cells[1]), "time");
      if (!r.visible) {
        EXPECT_EQ(cells[2 + 3 * m] + cells[3 + 3 * m] + cells[4 + 3 * m], "");
        ++empty;
        continue;
      }
      ExpectClose(r.x_mm, std::stod(cells[2 + 3 * m]), r.marker + " X");
      ExpectClose(r.y_mm, std::stod(cells[3 + 3 * m]), r.marker + " Y");
      ExpectClose(1e3 * MarkerLateralOffsetM(dove, dove.markers[m]), std::stod(cells[4 + 3 * m]),
                  r.marker + " Z");
      ++checked;
    }
  }
  EXPECT_EQ(static_cast<int>(lines.size()) - 6, frames);
  EXPECT_GT(checked, 200);
  EXPECT_GT(empty, 0);  // the sample hides markers: they must come out empty, not 0
}

TEST(MotWriter, ReadsBackThroughOpenSimMotionOnDoveSlow) {
  const std::vector<JointRow> rows = ReadJointsCsv(kSample / "truth_joints.csv");
  const fs::path dir = TempDir();
  const fs::path file = dir / "angles.mot";
  std::ofstream(file) << MotText(rows, "angles");
  const OpenSimMotion m = ReadOpenSimMotion(file);
  EXPECT_EQ(m.title, "angles");
  EXPECT_TRUE(m.in_degrees);
  EXPECT_EQ(m.header.at("version"), "1");
  ASSERT_EQ(m.labels.size(), 7u);
  EXPECT_EQ(m.labels[0], "time");
  EXPECT_EQ(m.labels[1], "hip_flexion_l");
  EXPECT_EQ(m.labels[2], "knee_angle_l");
  EXPECT_EQ(m.labels[3], "ankle_angle_l");
  EXPECT_EQ(m.labels[6], "ankle_angle_r");
  EXPECT_EQ(m.NumRows() * 2, static_cast<int>(rows.size()));
  int checked = 0;
  for (const JointRow& r : rows) {
    const std::string s = MotLegSuffix(r.leg);
    const int i = r.frame;  // the truth has every frame from 0
    ExpectClose(r.time_s, m.TimeS()[i], "time");
    ExpectClose(r.hip_deg, m.Column("hip_flexion_" + s)[i], "hip");
    ExpectClose(r.knee_deg, m.Column("knee_angle_" + s)[i], "knee");
    ExpectClose(r.ankle_deg, m.Column("ankle_angle_" + s)[i], "ankle");
    ++checked;
  }
  EXPECT_EQ(checked, 2 * 79);
  fs::remove_all(dir);
}

TEST(DlcWriter, ReadsBackThroughDeepLabCutReaderOnDoveSlow) {
  const std::vector<MarkerRow> rows = ReadMarkersCsv(kSample / "truth_markers.csv");
  const fs::path dir = TempDir();
  const fs::path file = dir / "dlc.csv";
  const std::string text = DeepLabCutCsvText(rows);
  std::ofstream(file) << text;
  // DeepLabCut's header rows: scorer, bodyparts, coords (x, y, likelihood per bodypart).
  std::stringstream ss(text);
  std::string scorer, bodyparts, coords;
  std::getline(ss, scorer), std::getline(ss, bodyparts), std::getline(ss, coords);
  EXPECT_EQ(scorer.rfind("scorer,gaitkit,gaitkit,gaitkit,", 0), 0u);
  EXPECT_EQ(bodyparts.rfind("bodyparts,hip_L,hip_L,hip_L,", 0), 0u);
  EXPECT_EQ(coords.rfind("coords,x,y,likelihood,x,y,likelihood", 0), 0u);

  const PixelPoints p = ReadDeepLabCutCsv(file);
  EXPECT_TRUE(p.has_likelihood);
  int checked = 0, missing = 0;
  for (const MarkerRow& r : rows) {
    const int point = p.Find(r.marker);
    ASSERT_GE(point, 0) << r.marker;
    const auto it = std::find(p.frames.begin(), p.frames.end(), r.frame);
    ASSERT_NE(it, p.frames.end());
    const PixelSample& s = p.samples[point][it - p.frames.begin()];
    if (!r.visible) {
      EXPECT_FALSE(s.Present()) << r.marker << " frame " << r.frame;
      ++missing;
      continue;
    }
    ExpectClose(r.u_px, s.u_px, "u");
    ExpectClose(r.v_px, s.v_px, "v");
    ExpectClose(r.confidence, s.likelihood, "likelihood");
    ++checked;
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(missing, 0);
  fs::remove_all(dir);
}

TEST(ExportWriters, EmptyTablesAreRefused) {
  EXPECT_THROW(MotText({}, "angles"), Error);
  EXPECT_THROW(DeepLabCutCsvText({}), Error);
}

}  // namespace
}  // namespace gaitkit
