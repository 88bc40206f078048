// The importers of other tools' 2D points (DeepLabCut CSV, DLTdv xypts CSV) on small files
// written in the tools' real formats (tests/data/import/), their errors, and an end-to-end
// check: the dove_slow truth pixels written as DeepLabCut and DLTdv files, imported through
// the sample calibration and fitted.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/io/deeplabcut_csv.h"
#include "gaitkit/io/dltdv_xypts.h"
#include "gaitkit/io/marker_source.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "pipeline/truth_point_files.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

fs::path Source(const std::string& relative) { return fs::path(GAITKIT_SOURCE_DIR) / relative; }
fs::path Data(const std::string& name) { return Source("tests/data/import") / name; }

fs::path Temp(const std::string& name, const std::string& text) {
  const fs::path path = gaitkit::testing::TempDir("import") / ("gaitkit_import_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

const Subject& Dove() {
  static const Subject subject = LoadSubject(Source("pipelines/dove.yaml"));
  return subject;
}

// dove_slow's calibration (calib/), the plane every import below maps onto.
const WalkingPlane& SamplePlane() {
  static const WalkingPlane plane = ReadCameraAndPlane(Source("calib/sample_camera.yaml").string(),
                                                       Source("calib/sample_plane.yaml").string());
  return plane;
}

constexpr double kLeftOffsetM = 0.012;  // pipelines/dove.yaml: left leg 12 mm toward the camera

MarkerSourceOptions Options(const fs::path& file, std::optional<double> fps = 60.0,
                            const fs::path& mapping = {}) {
  MarkerSourceOptions o;
  o.file = file;
  o.plane = SamplePlane();
  o.fps = fps;
  o.mapping_file = mapping;
  return o;
}

const MarkerRow& Row(const std::vector<MarkerRow>& rows, int frame, const std::string& marker) {
  for (const MarkerRow& r : rows) {
    if (r.frame == frame && r.marker == marker) return r;
  }
  throw std::runtime_error("no row for " + marker + " at frame " + std::to_string(frame));
}

// The error message of `load`, which must throw gaitkit::Error, contains every part.
template <typename F>
void ExpectError(F load, std::initializer_list<std::string> parts) {
  try {
    load();
    ADD_FAILURE() << "no error; expected one containing '" << *parts.begin() << "'";
  } catch (const Error& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "message: " << e.what() << "\nmissing: " << part;
    }
  }
}

std::vector<MarkerRow> Load(const MarkerSourceOptions& options,
                            MarkerSourceReport* report = nullptr) {
  return LoadMarkerSource(Dove(), options, report);
}

// The plane point a pixel maps to at the left leg's offset, as `gaitkit track` computes it.
Eigen::Vector2d LeftPlaneMm(double u_px, double v_px) {
  return SamplePlane().PixelToPlane(Eigen::Vector2d(u_px, v_px), kLeftOffsetM) * 1e3;
}

TEST(PointImportTest, SniffsTheFormats) {
  EXPECT_EQ(SniffPointFormat(Data("dlc_single.csv")), PointFormat::kDeepLabCut);
  EXPECT_EQ(SniffPointFormat(Data("dlc_multi.csv")), PointFormat::kDeepLabCut);
  EXPECT_EQ(SniffPointFormat(Data("dlc_labeled.csv")), PointFormat::kDeepLabCut);
  EXPECT_EQ(SniffPointFormat(Data("dltdv_xypts.csv")), PointFormat::kDltdv);
  EXPECT_EQ(SniffPointFormat(Source("sample_videos/dove_slow/truth_markers.csv")),
            PointFormat::kGaitkit);
}

TEST(PointImportTest, DeepLabCutBodypartsMapByNameWithTheLikelihoodCutoff) {
  MarkerSourceReport report;
  const std::vector<MarkerRow> rows = Load(Options(Data("dlc_single.csv")), &report);
  EXPECT_EQ(report.format, PointFormat::kDeepLabCut);
  EXPECT_EQ(report.frames, 5);
  EXPECT_EQ(report.markers, 4);  // the left leg's four; the right leg's are not in the file
  EXPECT_DOUBLE_EQ(report.likelihood_min, kDefaultLikelihoodMin);
  ASSERT_EQ(rows.size(), 20u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("hip_R"), std::string::npos) << report.warnings[0];

  const MarkerRow& hip = Row(rows, 0, "hip_L");
  EXPECT_EQ(hip.leg, "left");
  EXPECT_EQ(hip.joint, "hip");
  EXPECT_DOUBLE_EQ(hip.u_px, 612.25);  // DeepLabCut is OpenCV's convention: no shift
  EXPECT_DOUBLE_EQ(hip.v_px, 301.5);
  EXPECT_TRUE(hip.visible);
  EXPECT_DOUBLE_EQ(hip.confidence, 0.998);
  // The same arithmetic as the tracker's: only rounding can differ.
  const Eigen::Vector2d expected = LeftPlaneMm(612.25, 301.5);
  EXPECT_NEAR(hip.x_mm, expected.x(), 1e-9);
  EXPECT_NEAR(hip.y_mm, expected.y(), 1e-9);
  EXPECT_DOUBLE_EQ(Row(rows, 3, "hip_L").time_s, 3.0 / 60);

  // Frame 1: likelihoods 0.59, 0.6 and 0.2 against the 0.6 cutoff (>= is visible).
  EXPECT_FALSE(Row(rows, 1, "knee_L").visible);
  EXPECT_DOUBLE_EQ(Row(rows, 1, "knee_L").confidence, 0.59);
  EXPECT_TRUE(Row(rows, 1, "ankle_L").visible);
  EXPECT_FALSE(Row(rows, 1, "foot_L").visible);
  // Frame 2: knee_L's cells are empty (pandas' NaN): a gap.
  const MarkerRow& gap = Row(rows, 2, "knee_L");
  EXPECT_FALSE(gap.visible);
  EXPECT_TRUE(std::isnan(gap.u_px));
  EXPECT_TRUE(std::isnan(gap.x_mm));
}

TEST(PointImportTest, MappingSetsTheCutoffTheNamesAndTheFrameRate) {
  // likelihood_min from a mapping without markers: names still map by name.
  const fs::path strict = Temp("strict.yaml", "likelihood_min: 0.95\nfps: 60\n");
  const std::vector<MarkerRow> rows = Load(Options(Data("dlc_single.csv"), {}, strict));
  EXPECT_TRUE(Row(rows, 0, "knee_L").visible);    // 0.97
  EXPECT_TRUE(Row(rows, 0, "ankle_L").visible);   // 0.95
  EXPECT_FALSE(Row(rows, 3, "knee_L").visible);   // 0.88
  EXPECT_FALSE(Row(rows, 4, "ankle_L").visible);  // 0.90

  // Bodyparts named otherwise: mapping_dlc.yaml (fps 50, cutoff 0.9, hip_L: hip, knee_L: knee).
  MarkerSourceReport report;
  std::vector<MarkerRow> renamed =
      Load(Options(Data("dlc_renamed.csv"), {}, Data("mapping_dlc.yaml")), &report);
  ASSERT_EQ(renamed.size(), 6u);
  EXPECT_DOUBLE_EQ(report.fps, 50);
  EXPECT_DOUBLE_EQ(Row(renamed, 1, "knee_L").time_s, 1.0 / 50);
  EXPECT_DOUBLE_EQ(Row(renamed, 0, "knee_L").u_px, 640.0);
  EXPECT_FALSE(Row(renamed, 1, "knee_L").visible);  // 0.89 < 0.9
  EXPECT_TRUE(Row(renamed, 1, "hip_L").visible);    // 0.95
  EXPECT_FALSE(Row(renamed, 2, "hip_L").visible);   // 0.3
  // --fps overrides the mapping's.
  renamed = Load(Options(Data("dlc_renamed.csv"), 100.0, Data("mapping_dlc.yaml")));
  EXPECT_DOUBLE_EQ(Row(renamed, 1, "knee_L").time_s, 0.01);
}

TEST(PointImportTest, DeepLabCutMultiAnimalNeedsTheIndividual) {
  ExpectError([] { Load(Options(Data("dlc_multi.csv"))); },
              {"dlc_multi.csv:2: a multi-animal file with the individuals bird1, bird2",
               "`individual:` in the mapping file"});
  const fs::path bird2 = Temp("bird2.yaml", "individual: bird2\n");
  const std::vector<MarkerRow> rows = Load(Options(Data("dlc_multi.csv"), 60.0, bird2));
  ASSERT_EQ(rows.size(), 6u);  // hip_L and knee_L over 3 frames; `perch` is no marker
  EXPECT_DOUBLE_EQ(Row(rows, 0, "hip_L").u_px, 700.25);
  EXPECT_DOUBLE_EQ(Row(rows, 1, "knee_L").confidence, 0.3);
  EXPECT_FALSE(Row(rows, 1, "knee_L").visible);
  EXPECT_FALSE(Row(rows, 2, "hip_L").visible);  // empty cells
  const fs::path bird3 = Temp("bird3.yaml", "individual: bird3\n");
  ExpectError([&] { Load(Options(Data("dlc_multi.csv"), 60.0, bird3)); },
              {"dlc_multi.csv:2: no individual 'bird3'", "the file has: bird1, bird2"});
  ExpectError([&] { Load(Options(Data("dlc_single.csv"), 60.0, bird3)); },
              {"names the individual 'bird3'", "single-animal file"});
}

TEST(PointImportTest, DeepLabCutLabelledDataTakesTheFrameFromTheImageName) {
  MarkerSourceReport report;
  const std::vector<MarkerRow> rows = Load(Options(Data("dlc_labeled.csv")), &report);
  EXPECT_EQ(report.frames, 8);  // img003, img005, img007: frames 0-7, most of them unlabelled
  EXPECT_DOUBLE_EQ(report.likelihood_min, 0);  // no likelihood column: nothing cut
  ASSERT_EQ(rows.size(), 16u);
  EXPECT_FALSE(Row(rows, 0, "hip_L").visible);
  EXPECT_TRUE(Row(rows, 3, "hip_L").visible);
  EXPECT_DOUBLE_EQ(Row(rows, 3, "hip_L").u_px, 612.25);
  EXPECT_DOUBLE_EQ(Row(rows, 3, "hip_L").confidence, 1.0);
  EXPECT_DOUBLE_EQ(Row(rows, 5, "knee_L").v_px, 333.5);
  EXPECT_FALSE(Row(rows, 7, "knee_L").visible);
  EXPECT_DOUBLE_EQ(Row(rows, 7, "hip_L").time_s, 7.0 / 60);
  // DeepLabCut 2.0-2.1 wrote the image path as one index cell.
  const fs::path old = Temp("old_labeled.csv",
                            "scorer,me,me\nbodyparts,hip_L,hip_L\ncoords,x,y\n"
                            "labeled-data/dove_slow/img0012.png,612.25,301.5\n");
  const std::vector<MarkerRow> one = Load(Options(old));
  ASSERT_EQ(one.size(), 13u);
  EXPECT_TRUE(Row(one, 12, "hip_L").visible);
  EXPECT_DOUBLE_EQ(Row(one, 12, "hip_L").v_px, 301.5);
}

TEST(PointImportTest, DltdvPixelConventionOnAKnownPixel) {
  // Line 2 (frame 0) has pt1_cam1 = (101, 201): DLTdv8 counts from 1 at the top-left pixel's
  // centre, so that is OpenCV's pixel (100, 200).
  MarkerSourceReport report;
  std::vector<MarkerRow> rows =
      Load(Options(Data("dltdv_xypts.csv"), {}, Data("mapping_dltdv.yaml")), &report);
  EXPECT_EQ(report.format, PointFormat::kDltdv);
  EXPECT_EQ(report.frames, 4);
  EXPECT_EQ(report.markers, 3);
  ASSERT_EQ(rows.size(), 12u);
  const MarkerRow& hip = Row(rows, 0, "hip_L");
  EXPECT_DOUBLE_EQ(hip.u_px, 100.0);
  EXPECT_DOUBLE_EQ(hip.v_px, 200.0);
  EXPECT_TRUE(hip.visible);
  EXPECT_DOUBLE_EQ(hip.confidence, 1.0);
  const Eigen::Vector2d expected = LeftPlaneMm(100, 200);
  EXPECT_NEAR(hip.x_mm, expected.x(), 1e-9);
  EXPECT_NEAR(hip.y_mm, expected.y(), 1e-9);
  // The same image point as dlc_single.csv's hip_L in frame 0 (612.25, 301.5): DLTdv writes
  // (613.25, 302.5) for it, and both land on the same plane point.
  const std::vector<MarkerRow> dlc = Load(Options(Data("dlc_single.csv")));
  EXPECT_DOUBLE_EQ(Row(rows, 1, "hip_L").x_mm, Row(dlc, 0, "hip_L").x_mm);
  EXPECT_DOUBLE_EQ(Row(rows, 1, "hip_L").y_mm, Row(dlc, 0, "hip_L").y_mm);
  // NaN gaps.
  EXPECT_FALSE(Row(rows, 1, "knee_L").visible);
  EXPECT_TRUE(std::isnan(Row(rows, 1, "knee_L").u_px));
  EXPECT_FALSE(Row(rows, 3, "ankle_L").visible);
  EXPECT_TRUE(Row(rows, 3, "knee_L").visible);

  // DLTdv 5-7 and Argus count Y up from the bottom: Y = 201 on a 720-row image is row 519.
  const fs::path bottom =
      Temp("bottom.yaml", "fps: 60\ny_origin: bottom\nmarkers: {hip_L: 1, knee_L: 2}\n");
  rows = Load(Options(Data("dltdv_xypts.csv"), {}, bottom));
  EXPECT_DOUBLE_EQ(Row(rows, 0, "hip_L").u_px, 100.0);
  EXPECT_DOUBLE_EQ(Row(rows, 0, "hip_L").v_px, 720.0 - 201.0);
  // The second camera's columns.
  const fs::path cam2 = Temp("cam2.yaml", "fps: 60\ncamera: 2\nmarkers: {hip_L: 1, knee_L: pt2}\n");
  rows = Load(Options(Data("dltdv_xypts.csv"), {}, cam2));
  EXPECT_DOUBLE_EQ(Row(rows, 0, "hip_L").u_px, 54.5);
  EXPECT_DOUBLE_EQ(Row(rows, 0, "hip_L").v_px, 65.5);
  EXPECT_FALSE(Row(rows, 0, "knee_L").visible);
  EXPECT_DOUBLE_EQ(Row(rows, 2, "knee_L").u_px, 11.0);
  const fs::path cam3 = Temp("cam3.yaml", "fps: 60\ncamera: 3\nmarkers: {hip_L: 1}\n");
  ExpectError([&] { Load(Options(Data("dltdv_xypts.csv"), {}, cam3)); },
              {"dltdv_xypts.csv:1: no columns for camera 3", "camera(s) 1, 2"});
}

TEST(PointImportTest, WrongHeadersNameTheFileLineAndWhatWasExpected) {
  ExpectError(
      [] { Load(Options(Data("dlc_wrong_header.csv"))); },
      {"dlc_wrong_header.csv:2: expected the header row 'bodyparts,...'", "got 'bodypart,hip_L"});
  ExpectError([] { Load(Options(Data("dltdv_wrong_header.csv"), {}, Data("mapping_dltdv.yaml"))); },
              {"dltdv_wrong_header.csv:1: column 4: expected a DLTdv xypts column like "
               "'pt1_cam1_X'",
               "got 'pt2_cam1_Z'"});
  ExpectError([] { Load(Options(Temp("empty.csv", ""))); },
              {"gaitkit_import_empty.csv: empty file"});
  const fs::path unknown = Temp("unknown.csv", "time,x,y\n0,1,2\n");
  ExpectError([&] { Load(Options(unknown)); },
              {"gaitkit_import_unknown.csv:1: not a markers file gaitkit knows", "'scorer,...'",
               "'pt1_cam1_X,pt1_cam1_Y,...'", "got 'time,x,y'"});
  const fs::path coords = Temp("coords.csv",
                               "scorer,S,S,S,S\nbodyparts,hip_L,hip_L,hip_L,knee_L\n"
                               "coords,x,y,likelihood,x\n0,1,2,0.9,3\n");
  ExpectError([&] { Load(Options(coords)); },
              {"gaitkit_import_coords.csv:3: column 6: expected 'y' of bodypart 'knee_L'"});
  const fs::path h5 = Temp("dlc.h5", std::string("\x89HDF\r\n\x1a\n\0\0", 10));
  ExpectError([&] { Load(Options(h5)); }, {"HDF5", "analyze_videos_converth5_to_csv"});
  const fs::path sparse = Temp("sparse.tsv", "DLTdv8_data_xypts\n4\t12\t2\n1\t1\t101.000000\n");
  ExpectError([&] { Load(Options(sparse)); }, {"gaitkit_import_sparse.tsv:2: a DLTdv sparse"});
  // The mapping says one format, the file is another.
  ExpectError([] { Load(Options(Data("dlc_single.csv"), {}, Data("mapping_dltdv.yaml"))); },
              {"mapping_dltdv.yaml:2: format: says DLTdv xypts CSV, but",
               "dlc_single.csv is a DeepLabCut CSV"});
}

TEST(PointImportTest, MissingColumnsAndCellsThatAreNotNumbers) {
  ExpectError(
      [] {
        Load(Options(Data("dltdv_missing_column.csv"), {},
                     Temp("m1.yaml", "fps: 60\nmarkers: {hip_L: 1}\n")));
      },
      {"dltdv_missing_column.csv:3: expected 4 cells, as in the header, got 3"});
  ExpectError([] { Load(Options(Data("dlc_bad_cell.csv"))); },
              {"dlc_bad_cell.csv:5: column 6 (knee_L y): expected a number or NaN, got 'abc'"});
  // A mapped bodypart, or point, the file does not have.
  const fs::path hip_left = Temp("hip_left.yaml", "markers:\n  hip_L: hip_left\n");
  ExpectError([&] { Load(Options(Data("dlc_single.csv"), 60.0, hip_left)); },
              {"dlc_single.csv:2: no bodypart 'hip_left' (mapped to hip_L at",
               "gaitkit_import_hip_left.yaml:2: markers.hip_L",
               "the file's bodyparts are: hip_L, knee_L, ankle_L, foot_L"});
  const fs::path point9 = Temp("point9.yaml", "fps: 60\nmarkers: {hip_L: 1, ankle_L: 9}\n");
  ExpectError([&] { Load(Options(Data("dltdv_xypts.csv"), {}, point9)); },
              {"dltdv_xypts.csv:1: no point '9' (mapped to ankle_L", "pt1, pt2, pt3"});
  // A mapping naming a marker the subject does not have.
  const fs::path typo = Temp("typo.yaml", "fps: 60\nmarkers:\n  hip_L: 1\n  hipL: 2\n");
  ExpectError([&] { Load(Options(Data("dltdv_xypts.csv"), {}, typo)); },
              {"gaitkit_import_typo.yaml:4: markers.hipL: 'hipL' is not a marker of the subject",
               "its markers are: hip_L, knee_L"});
  // Bodyparts named like no marker, and no mapping.
  ExpectError([] { Load(Options(Data("dlc_renamed.csv"))); },
              {"dlc_renamed.csv:2: no bodypart is named like a marker", "hip, knee", "`markers:`"});
  ExpectError([] { Load(Options(Data("dltdv_xypts.csv"))); },
              {"dltdv_xypts.csv: DLTdv points have no names", "markers: {hip_L: 1"});
  // A visible point outside the calibrated image (points from a bigger video).
  const fs::path outside = Temp("outside.csv",
                                "scorer,S,S,S\nbodyparts,hip_L,hip_L,hip_L\ncoords,x,y,likelihood\n"
                                "0,612,301,0.9\n1,1500.5,301,0.9\n");
  ExpectError([&] { Load(Options(outside)); },
              {"gaitkit_import_outside.csv:5: bodypart 'hip_L' at (1500.5, 301.0) px lies "
               "outside the calibrated 1280x720 px image"});
  const fs::path twice = Temp("twice.csv",
                              "scorer,S,S,S\nbodyparts,hip_L,hip_L,hip_L\ncoords,x,y,likelihood\n"
                              "0,612,301,0.9\n1,613,301,0.9\n1,614,301,0.9\n");
  ExpectError([&] { Load(Options(twice)); },
              {"gaitkit_import_twice.csv:6: frame 1 again (first on line 5)"});
  const fs::path likelihood = Temp("likelihood.csv",
                                   "scorer,S,S,S\nbodyparts,hip_L,hip_L,hip_L\n"
                                   "coords,x,y,likelihood\n0,612,301,1.7\n");
  ExpectError([&] { Load(Options(likelihood)); },
              {"gaitkit_import_likelihood.csv:4: column 4 (hip_L likelihood): expected a number "
               "in [0, 1], got '1.7'"});
}

TEST(PointImportTest, PixelInputNeedsAPlaneAndAFrameRate) {
  MarkerSourceOptions no_plane = Options(Data("dlc_single.csv"));
  no_plane.plane.reset();
  ExpectError([&] { Load(no_plane); },
              {"dlc_single.csv: a DeepLabCut CSV is in pixels", "--camera camera.yaml --plane"});
  ExpectError([] { Load(Options(Data("dlc_single.csv"), {})); },
              {"dlc_single.csv: a DeepLabCut CSV carries no frame rate", "--fps", "`fps:`"});
  ExpectError([] { Load(Options(Data("dlc_single.csv"), -5.0)); },
              {"frame rate must be a number > 0"});
  // Our own markers.csv needs neither.
  MarkerSourceOptions ours;
  ours.file = Source("sample_videos/dove_slow/truth_markers.csv");
  MarkerSourceReport report;
  EXPECT_EQ(Load(ours, &report).size(), 632u);
  EXPECT_EQ(report.format, PointFormat::kGaitkit);
  EXPECT_EQ(report.frames, 79);
}

TEST(PointImportTest, MappingFileIsStrict) {
  ExpectError([] { ReadPointMapping(Temp("k.yaml", "fps: 60\nlikelihood: 0.5\n"), Dove()); },
              {"gaitkit_import_k.yaml:2: likelihood: unknown key 'likelihood'", "likelihood_min"});
  ExpectError([] { ReadPointMapping(Temp("l.yaml", "likelihood_min: 1.5\n"), Dove()); },
              {"gaitkit_import_l.yaml:1: likelihood_min: expected a likelihood cutoff in [0, 1]"});
  ExpectError([] { ReadPointMapping(Temp("f.yaml", "format: sleap\n"), Dove()); },
              {"gaitkit_import_f.yaml:1: format: expected deeplabcut, dltdv or gaitkit"});
  ExpectError([] { ReadPointMapping(Temp("y.yaml", "y_origin: up\n"), Dove()); },
              {"gaitkit_import_y.yaml:1: y_origin: expected top (DLTdv8) or bottom"});
  ExpectError([] { ReadPointMapping(Temp("d.yaml", "markers: {hip_L: 1, knee_L: 1}\n"), Dove()); },
              {"'1' is already mapped to hip_L"});
  ExpectError([] { ReadPointMapping(Temp("fps.yaml", "fps: fast\n"), Dove()); },
              {"gaitkit_import_fps.yaml:1: fps: expected a frame rate"});
  // A key that does not apply to the file's format.
  const fs::path cut = Temp("cut.yaml", "fps: 60\nlikelihood_min: 0.8\nmarkers: {hip_L: 1}\n");
  ExpectError([&] { Load(Options(Data("dltdv_xypts.csv"), {}, cut)); },
              {"gaitkit_import_cut.yaml:2: likelihood_min: applies to DeepLabCut files",
               "dltdv_xypts.csv is a DLTdv xypts CSV"});
}

// ---- End to end: the dove_slow truth pixels through both formats, then the fit. ----

struct TruthPixels {
  std::vector<MarkerRow> rows;  // truth_markers.csv
  int frames = 0;
};

const TruthPixels& DoveSlowTruth() {
  static const TruthPixels truth = [] {
    TruthPixels t;
    t.rows = ReadMarkersCsv(Source("sample_videos/dove_slow/truth_markers.csv"));
    for (const MarkerRow& r : t.rows) t.frames = std::max(t.frames, r.frame + 1);
    return t;
  }();
  return truth;
}

// Our own path: the truth pixels mapped as `gaitkit track` maps what it tracks.
std::map<std::pair<int, std::string>, Eigen::Vector2d> TrackedPlaneMm(const TruthPixels& truth) {
  std::map<std::string, double> offset;
  for (const LegSpec& leg : Dove().legs) offset[leg.name] = leg.lateral_offset_m;
  std::map<std::pair<int, std::string>, Eigen::Vector2d> out;
  for (const MarkerRow& r : truth.rows) {
    if (!r.visible) continue;
    out[{r.frame, r.marker}] =
        SamplePlane().PixelToPlane(Eigen::Vector2d(r.u_px, r.v_px), offset.at(r.leg)) * 1e3;
  }
  return out;
}

void ExpectSameAsTracked(const std::vector<MarkerRow>& rows, const TruthPixels& truth,
                         const std::string& what) {
  const auto tracked = TrackedPlaneMm(truth);
  ASSERT_EQ(rows.size(), truth.rows.size()) << what;
  double worst_mm = 0;
  int visible = 0;
  for (const MarkerRow& r : rows) {
    const MarkerRow& t = Row(truth.rows, r.frame, r.marker);
    EXPECT_EQ(r.visible, t.visible) << what << " " << r.marker << " frame " << r.frame;
    EXPECT_NEAR(r.time_s, t.time_s, 5e-7) << what;  // truth_markers.csv keeps 6 decimals
    if (!r.visible || !t.visible) continue;
    const Eigen::Vector2d p = tracked.at({r.frame, r.marker});
    worst_mm = std::max({worst_mm, std::abs(r.x_mm - p.x()), std::abs(r.y_mm - p.y())});
    ++visible;
  }
  EXPECT_EQ(visible, 466) << what;  // the truth's visible marker-frames
  // The pixels go through the file at 4 decimals, exactly as the truth has them, and DLTdv's
  // +1 shift is exact in binary for these values up to 1e-13 px: 1e-6 mm leaves 7 orders.
  EXPECT_LT(worst_mm, 1e-6) << what;
  std::printf("%s: %d visible marker-frames, worst plane difference %.2e mm\n", what.c_str(),
              visible, worst_mm);
}

void ExpectTruthLinkLengths(const std::vector<MarkerRow>& rows, const std::string& what) {
  std::ifstream in(Source("sample_videos/dove_slow/truth.json"));
  const nlohmann::json truth = nlohmann::json::parse(in)["summary"]["link_lengths_mm"];
  const TrialFit fit = FitTrial(Dove(), rows, Dove().fit);
  const char* names[3] = {"femur", "tibiotarsus", "tarsometatarsus"};
  for (const LegFitResult& leg : fit.legs) {
    for (int s = 0; s < 3; ++s) {
      const double expected_mm = truth[leg.leg][names[s]].get<double>();
      // 0.05 %: on noise-free pixels the sample calibration's scale error and the legs'
      // assumed lateral offsets leave at most -0.027 % (measured: tarsometatarsus 32.891 mm
      // vs 32.9, both importers); a wrong pixel convention or mapping moves whole percent.
      EXPECT_NEAR(leg.link_lengths_m[s] * 1e3, expected_mm, 0.0005 * expected_mm)
          << what << " " << leg.leg << " " << names[s];
    }
    std::printf("%s %s: %.3f %.3f %.3f mm (truth 43.8 61.7 32.9), RMS %.3f mm\n", what.c_str(),
                leg.leg.c_str(), leg.link_lengths_m[0] * 1e3, leg.link_lengths_m[1] * 1e3,
                leg.link_lengths_m[2] * 1e3, leg.rms_m * 1e3);
  }
}

TEST(PointImportTest, DoveSlowThroughDeepLabCutMatchesTrackingAndFitsTheTruth) {
  const TruthPixels& truth = DoveSlowTruth();
  const fs::path dlc = Temp("dove_slow_dlc.csv", "");
  testing::WriteDeepLabCutCsv(Dove(), truth.rows, dlc);
  MarkerSourceReport report;
  const std::vector<MarkerRow> rows = Load(Options(dlc), &report);
  EXPECT_EQ(report.frames, 79);
  EXPECT_EQ(report.markers, 8);
  EXPECT_TRUE(report.warnings.empty());
  ExpectSameAsTracked(rows, truth, "DeepLabCut");
  ExpectTruthLinkLengths(rows, "DeepLabCut");

  // And our own markers.csv of the tracked plane positions, through the same entry point:
  // markers.csv keeps 4 decimals, so the files agree to its rounding (5e-5 mm).
  std::vector<MarkerRow> ours = rows;
  const fs::path ours_csv = Temp("dove_slow_markers.csv", MarkersCsv(ours));
  MarkerSourceOptions options;
  options.file = ours_csv;
  const std::vector<MarkerRow> read_back = Load(options);
  ASSERT_EQ(read_back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].visible) continue;
    EXPECT_NEAR(read_back[i].x_mm, rows[i].x_mm, 5e-5);
    EXPECT_NEAR(read_back[i].y_mm, rows[i].y_mm, 5e-5);
  }
}

TEST(PointImportTest, DoveSlowThroughDltdvMatchesTrackingAndFitsTheTruth) {
  const TruthPixels& truth = DoveSlowTruth();
  const fs::path xypts = Temp("dove_slow_xypts.csv", ""), mapping = Temp("dove_slow.yaml", "");
  testing::WriteDltdvXypts(Dove(), truth.rows, xypts, mapping);
  const std::vector<MarkerRow> rows = Load(Options(xypts, {}, mapping));
  ExpectSameAsTracked(rows, truth, "DLTdv");
  ExpectTruthLinkLengths(rows, "DLTdv");
}

}  // namespace
}  // namespace gaitkit
