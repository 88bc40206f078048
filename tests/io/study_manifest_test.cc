// study.csv rows (io/study_manifest): relative paths resolve against the manifest's folder,
// free columns are carried, and each wrong row is kept out with its line and column while
// the other rows stay.

#include "camera/temp_dir.h"
#include "gaitkit/io/study_manifest.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {
namespace fs = std::filesystem;

class StudyManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("manifest");
    fs::create_directories(dir_ / "data");
    for (const char* f : {"dove.yaml", "video.mp4", "camera.yaml", "plane.yaml", "m.csv"}) {
      std::ofstream(dir_ / "data" / f) << "x\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& text) {
    std::ofstream(dir_ / "study.csv") << text;
    return dir_ / "study.csv";
  }
  fs::path dir_;
};

TEST_F(StudyManifestTest, GoodRowsResolveRelativeToTheManifest) {
  const StudyManifest m = ReadStudyManifest(
      Write("trial,subject,video,markers,camera,plane,treadmill,bird,condition\n"
            "t1,data/dove.yaml,data/video.mp4,,data/camera.yaml,data/plane.yaml,,b1,slow\n"
            "t2,data/dove.yaml,,data/m.csv,,,none,b2,fast\n"));
  ASSERT_TRUE(m.errors.empty()) << m.errors[0].message;
  ASSERT_EQ(m.trials.size(), 2u);
  EXPECT_EQ(m.free_columns, (std::vector<std::string>{"bird", "condition"}));
  EXPECT_EQ(m.trials[0].line, 2);
  EXPECT_EQ(m.trials[0].video, (fs::absolute(dir_) / "data" / "video.mp4").lexically_normal());
  EXPECT_EQ(m.trials[1].free[1], (std::pair<std::string, std::string>{"condition", "fast"}));
  const std::vector<std::string> args = m.trials[1].RunArguments();
  EXPECT_EQ(args, (std::vector<std::string>{"--subject", m.trials[1].subject.string(), "--markers",
                                            m.trials[1].markers.string(), "--treadmill",
                                            m.trials[1].treadmill}));
}

TEST_F(StudyManifestTest, BadRowsNameTheirLineAndColumnAndTheOthersStay) {
  const StudyManifest m = ReadStudyManifest(
      Write("trial,subject,video,markers,camera,plane,treadmill\n"
            "ok1,data/dove.yaml,data/video.mp4,,data/camera.yaml,data/plane.yaml,\n"
            "nocam,data/dove.yaml,data/video.mp4,,,data/plane.yaml,\n"
            "gone,data/dove.yaml,data/missing.mp4,,data/camera.yaml,data/plane.yaml,\n"
            "ok1,data/dove.yaml,,data/m.csv,,,\n"
            "belt,data/dove.yaml,,data/m.csv,,,fast\n"
            "ok2,data/dove.yaml,,data/m.csv,,,250\n"));
  ASSERT_EQ(m.trials.size(), 2u);
  EXPECT_EQ(m.trials[0].id, "ok1");
  EXPECT_EQ(m.trials[1].id, "ok2");
  EXPECT_EQ(m.trials[1].treadmill, "250");
  ASSERT_GE(m.errors.size(), 4u);
  auto find = [&](int line) -> const StudyRowError& {
    for (const StudyRowError& e : m.errors) {
      if (e.line == line) return e;
    }
    ADD_FAILURE() << "no error on line " << line;
    return m.errors[0];
  };
  EXPECT_EQ(find(3).column, 5);  // camera empty with a video
  EXPECT_EQ(find(3).column_name, "camera");
  EXPECT_NE(find(3).message.find("study.csv:3: column 5 (camera)"), std::string::npos)
      << find(3).message;
  EXPECT_EQ(find(4).column, 3);  // the video is not there
  EXPECT_NE(find(4).message.find("missing.mp4"), std::string::npos);
  EXPECT_EQ(find(5).column_name, "trial");  // repeated id
  EXPECT_EQ(find(6).column, 7);             // treadmill 'fast'
}

// Board views instead of camera.yaml / plane.yaml: one camera job per distinct set of views,
// however the rows name them (a glob, another glob, the folder), and a plane job per board
// image on the plane; the rows' `gaitkit run` arguments name the jobs' outputs.
TEST_F(StudyManifestTest, RowsWithTheSameBoardViewsShareOneCalibration) {
  fs::create_directories(dir_ / "calib" / "day1");
  fs::create_directories(dir_ / "calib" / "day2");
  for (int i = 0; i < 5; ++i) {
    std::ofstream(dir_ / "calib" / "day1" / ("view_" + std::to_string(i) + ".jpg")) << "x\n";
    std::ofstream(dir_ / "calib" / "day2" / ("view_" + std::to_string(i) + ".png")) << "x\n";
  }
  std::ofstream(dir_ / "calib" / "day1" / "notes.txt") << "not an image\n";
  std::ofstream(dir_ / "calib" / "plane1.jpg") << "x\n";
  const StudyManifest m = ReadStudyManifest(
      Write("trial,subject,video,markers,camera,plane,board,calibration_images,plane_image\n"
            "a,data/dove.yaml,data/video.mp4,,,,checkerboard:9x6:20,calib/day1/*.jpg,"
            "calib/plane1.jpg\n"
            "b,data/dove.yaml,,data/m.csv,,,checkerboard:9x6:20,calib/day1,calib/plane1.jpg\n"
            "c,data/dove.yaml,data/video.mp4,,,,checkerboard:9x6:20,calib/day1/view_?.jpg,"
            "calib/plane1.jpg\n"
            "d,data/dove.yaml,data/video.mp4,,,,checkerboard:9x6:20,calib/day2/*.png,"
            "calib/plane1.jpg\n"
            "e,data/dove.yaml,data/video.mp4,,data/camera.yaml,,checkerboard:9x6:20,,"
            "calib/plane1.jpg\n"
            "f,data/dove.yaml,data/video.mp4,,data/camera.yaml,data/plane.yaml,,,\n"));
  ASSERT_TRUE(m.errors.empty()) << m.errors[0].message;
  ASSERT_EQ(m.trials.size(), 6u);
  ASSERT_EQ(m.camera_jobs.size(), 2u);  // day1 (rows 2-4), day2 (row 5)
  const StudyCameraJob& day1 = m.camera_jobs[0];
  EXPECT_EQ(day1.lines, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(m.camera_jobs[1].lines, (std::vector<int>{5}));
  ASSERT_EQ(day1.images.size(), 5u);  // the .jpg files only, sorted
  EXPECT_EQ(day1.images[0], (fs::absolute(dir_) / "calib/day1/view_0.jpg").lexically_normal());
  EXPECT_EQ(day1.images[4].filename(), "view_4.jpg");
  EXPECT_EQ(day1.id, StudyCameraJobId("checkerboard:9x6:20", day1.images));
  for (int i : {0, 1, 2}) EXPECT_EQ(m.trials[i].camera_job, day1.id);
  // Plane jobs: one against day1's camera, one against day2's, one against a given camera.yaml.
  ASSERT_EQ(m.plane_jobs.size(), 3u);
  EXPECT_EQ(m.plane_jobs[0].lines, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(m.plane_jobs[0].camera_job, day1.id);
  EXPECT_EQ(m.plane_jobs[2].camera_job, "");
  EXPECT_EQ(m.plane_jobs[2].camera, m.trials[4].camera);
  EXPECT_EQ(m.trials[4].camera_job, "");
  EXPECT_EQ(m.trials[5].camera_job, "");
  EXPECT_EQ(m.trials[5].plane_job, "");
  const std::vector<std::string> args = m.trials[0].RunArguments();
  const std::vector<std::string> expected = {
      "--subject", m.trials[0].subject.string(), "--video", m.trials[0].video.string(),
      "--camera", "calibration/camera-" + day1.id + "/camera.yaml",
      "--plane", "calibration/plane-" + m.plane_jobs[0].id + "/plane.yaml",
      "--treadmill", "none"};
  EXPECT_EQ(args, expected);
  // The images are the camera job's inputs, not the trial's.
  EXPECT_EQ(m.trials[0].Inputs(), (std::vector<fs::path>{m.trials[0].subject, m.trials[0].video}));
  EXPECT_EQ(m.plane_jobs[2].Inputs(),
            (std::vector<fs::path>{m.plane_jobs[2].image, m.trials[4].camera}));
}

// The ids are FNV-1a 64 of the key (hand-computed in Python: the same algorithm over the same
// bytes), so they do not depend on the build, the row order or which rows share them.
TEST(StudyCalibrationId, IsTheFnvHashOfBoardAndSortedImages) {
  EXPECT_EQ(StudyCameraJobId("checkerboard:9x6:20", {"/a/1.jpg", "/a/2.jpg"}), "ce2691167e544");
  EXPECT_EQ(StudyPlaneJobId("checkerboard:9x6:20", "/a/plane.jpg", "c0123456789ab"),
            "p85248f647769");
  EXPECT_NE(StudyCameraJobId("checkerboard:9x6:25", {"/a/1.jpg", "/a/2.jpg"}), "ce2691167e544");
}

TEST_F(StudyManifestTest, BadCalibrationCellsNameTheirLineAndColumn) {
  fs::create_directories(dir_ / "calib");
  for (int i = 0; i < 4; ++i) {
    std::ofstream(dir_ / "calib" / ("v" + std::to_string(i) + ".jpg")) << "x\n";
  }
  std::ofstream(dir_ / "calib" / "plane.jpg") << "x\n";
  const StudyManifest m = ReadStudyManifest(Write(
      "trial,subject,video,camera,plane,board,calibration_images,plane_image\n"
      "ok,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/v*.jpg,calib/plane.jpg\n"
      "noglob,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/x*.jpg,calib/plane.jpg\n"
      "both,data/dove.yaml,data/video.mp4,data/camera.yaml,,checkerboard:9x6:20,calib/v*.jpg,"
      "calib/plane.jpg\n"
      "noboard,data/dove.yaml,data/video.mp4,,,,calib/v*.jpg,calib/plane.jpg\n"
      "badboard,data/dove.yaml,data/video.mp4,,,checkerboard:9,calib/v*.jpg,calib/plane.jpg\n"
      "few,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/v[01].jpg,calib/plane.jpg\n"
      "oldplane,data/dove.yaml,data/video.mp4,,data/plane.yaml,checkerboard:9x6:20,calib/v*.jpg,\n"
      "noplane,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/v*.jpg,\n"
      "gone,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/v*.jpg,calib/none.jpg\n"
      "nofolder,data/dove.yaml,data/video.mp4,,,checkerboard:9x6:20,calib/nowhere,"
      "calib/plane.jpg\n"));
  ASSERT_EQ(m.trials.size(), 1u);
  EXPECT_EQ(m.trials[0].id, "ok");
  EXPECT_EQ(m.camera_jobs.size(), 1u);  // bad rows make no jobs
  EXPECT_EQ(m.plane_jobs.size(), 1u);
  auto errors_on = [&](int line) {
    std::vector<std::string> columns;
    for (const StudyRowError& e : m.errors) {
      if (e.line == line) columns.push_back(std::to_string(e.column) + " " + e.column_name);
    }
    return columns;
  };
  using Columns = std::vector<std::string>;
  EXPECT_EQ(errors_on(3), Columns{"7 calibration_images"});
  EXPECT_EQ(errors_on(4), Columns{"7 calibration_images"});  // camera.yaml and views
  EXPECT_EQ(errors_on(5), Columns{"6 board"});
  EXPECT_EQ(errors_on(6), Columns{"6 board"});
  EXPECT_EQ(errors_on(7), Columns{"7 calibration_images"});  // 2 views
  EXPECT_EQ(errors_on(8), Columns{"5 plane"});               // plane.yaml with views
  EXPECT_EQ(errors_on(9), Columns{"5 plane"});               // a video without a plane
  EXPECT_EQ(errors_on(10), Columns{"8 plane_image"});
  EXPECT_EQ(errors_on(11), Columns{"7 calibration_images"});
  for (const StudyRowError& e : m.errors) {
    if (e.line == 3) {
      EXPECT_NE(e.message.find("study.csv:3: column 7 (calibration_images): the glob "
                               "'calib/x*.jpg' matches no files"),
                std::string::npos)
          << e.message;
    }
    if (e.line == 7) {
      EXPECT_NE(e.message.find("2 image(s)"), std::string::npos) << e.message;
    }
  }
}

TEST_F(StudyManifestTest, AHeaderWithoutTheNeededColumnsIsRefused) {
  EXPECT_THROW(ReadStudyManifest(Write("trial,video\nt,data/video.mp4\n")), Error);
  EXPECT_THROW(ReadStudyManifest(Write("trial,subject,camera\nt,data/dove.yaml,x\n")), Error);
  EXPECT_THROW(ReadStudyManifest(dir_ / "nothing.csv"), Error);
}

}  // namespace
}  // namespace gaitkit
