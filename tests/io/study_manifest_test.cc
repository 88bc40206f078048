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

TEST_F(StudyManifestTest, AHeaderWithoutTheNeededColumnsIsRefused) {
  EXPECT_THROW(ReadStudyManifest(Write("trial,video\nt,data/video.mp4\n")), Error);
  EXPECT_THROW(ReadStudyManifest(Write("trial,subject,camera\nt,data/dove.yaml,x\n")), Error);
  EXPECT_THROW(ReadStudyManifest(dir_ / "nothing.csv"), Error);
}

}  // namespace
}  // namespace gaitkit
