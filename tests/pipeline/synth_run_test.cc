#include "gaitkit/pipeline/synth_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "gaitkit/util/error.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A small scene (320×180, one stride at 60 fps) that renders in about a second.
std::string SceneText(const std::string& gait_line = "preset: slow") {
  return "name: tiny\n"
         "subject: {file: " +
         DefaultDoveSubjectPath().string() +
         "}\n"
         "gait:\n  " +
         gait_line +
         "\n  strides: 1\n  direction: left\n  start_x_mm: 60\n"
         "  posture: {hip_height_mm: 100}\n"
         "camera: {width_px: 320, height_px: 180, fps: 60, fx: 300, fy: 300, cx: 161, cy: 89,\n"
         "         distortion: [-0.1, 0.02, 0, 0, 0], position_mm: [0, 80, 450],\n"
         "         look_at_mm: [0, 70, 0]}\n"
         "imaging: {seed: 5, noise_sd: 1, blur_subframes: 2, supersample: 3}\n"
         "calibration: {board: checkerboard:7x5:20, views: 3, plane_board_corner0_mm: [-60, "
         "130]}\n";
}

fs::path WriteScene(const std::string& name, const std::string& text) {
  const fs::path dir = gaitkit::testing::TempDir("synth_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << text;
  return dir / "scene.yaml";
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SynthRunTest, WritesVideoViewsAndTruthThatAgree) {
  const fs::path scene_file = WriteScene("run", SceneText());
  const fs::path out = scene_file.parent_path() / "out";
  const SynthReport report = RunSynth(LoadScene(scene_file), {out, false});
  // 1 stride at 2.27 Hz, 60 fps: floor(26.43) = 26 frames.
  EXPECT_EQ(report.frames, 26);
  cv::VideoCapture video((out / "video.mp4").string());
  ASSERT_TRUE(video.isOpened());
  int decoded = 0;
  for (cv::Mat frame; video.read(frame); ++decoded) EXPECT_EQ(frame.size(), cv::Size(320, 180));
  EXPECT_EQ(decoded, 26);
  for (const char* f : {"plane_board.jpg", "calibration/view_00.jpg", "calibration/view_02.jpg"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }

  // The tables have exactly the contract's columns, a row per marker (or leg) and frame.
  const auto markers = Lines(out / "truth_markers.csv");
  EXPECT_EQ(markers[0], "frame,time_s,marker,leg,joint,u_px,v_px,x_mm,y_mm,visible,confidence");
  EXPECT_EQ(markers.size(), 1u + 26 * 8);
  const auto joints = Lines(out / "truth_joints.csv");
  EXPECT_EQ(joints[0],
            "frame,time_s,leg,hip_deg,knee_deg,ankle_deg,hip_x_mm,hip_y_mm,foot_x_mm,foot_y_mm,"
            "contact,fit_residual_mm,bridged");
  EXPECT_EQ(joints.size(), 1u + 26 * 2);

  std::ifstream json_in(out / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(json_in);
  EXPECT_EQ(truth["summary"]["direction"], "left");
  EXPECT_EQ(truth["summary"]["frames"], 26);
  EXPECT_DOUBLE_EQ(truth["camera"]["camera_matrix"][0][0].get<double>(), 300.0);
  EXPECT_EQ(truth["calibration_views"].size(), 3u);
  // The summary's gait is measured from the truth footfalls and must give back the request.
  const auto& gait = truth["summary"]["gait"];
  EXPECT_NEAR(gait["stride_length_mm"].get<double>(), 182.0, 1e-9);
  EXPECT_NEAR(gait["stride_frequency_hz"].get<double>(), 2.27, 1e-9);
  EXPECT_NEAR(gait["duty_factor"].get<double>(), 0.65, 1e-9);
  EXPECT_NEAR(gait["velocity_mm_s"].get<double>(), 182 * 2.27, 1e-6);
  // Walking left, the sagittal X of the hip increases over time.
  std::istringstream first(joints[1]), last(joints[joints.size() - 2]);
  auto field = [](std::istringstream& row, int k) {
    std::string cell;
    for (int i = 0; i <= k; ++i) std::getline(row, cell, ',');
    return std::stod(cell);
  };
  EXPECT_GT(field(last, 6), field(first, 6));

  // A second run without --force refuses and leaves the files alone.
  const auto before = fs::last_write_time(out / "truth.json");
  try {
    RunSynth(LoadScene(scene_file), {out, false});
    FAIL() << "overwrote without --force";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("already exists; pass --force"));
  }
  EXPECT_EQ(fs::last_write_time(out / "truth.json"), before);
}

// The same scene renders to the same video, frame for frame and byte for byte: the tests
// that render their scenes must see one video, not a new encoding each run (OpenCV's avc1
// writer gave three different encodings of one scene's identical frames in three runs, pixels
// up to 44 levels apart, and a test's duty factor moved by 0.012 between them).
TEST(SynthRunTest, SameSceneRendersTheSameVideo) {
  const fs::path scene_file = WriteScene("again", SceneText());
  std::vector<std::vector<cv::Mat>> videos;
  for (const char* name : {"first", "second"}) {
    const fs::path out = scene_file.parent_path() / name;
    RunSynth(LoadScene(scene_file), {out, false});
    cv::VideoCapture video((out / "video.mp4").string());
    ASSERT_TRUE(video.isOpened());
    videos.emplace_back();
    for (cv::Mat frame; video.read(frame);) videos.back().push_back(frame.clone());
  }
  ASSERT_EQ(videos[0].size(), 26u);
  ASSERT_EQ(videos[1].size(), videos[0].size());
  for (std::size_t k = 0; k < videos[0].size(); ++k)
    EXPECT_EQ(cv::norm(videos[0][k], videos[1][k], cv::NORM_INF), 0.0) << "frame " << k;
}

TEST(SynthRunTest, ImpossibleSceneFailsBeforeWritingAnything) {
  const fs::path scene_file =
      WriteScene("impossible",
                 SceneText("stride_length_mm: 420\n  stride_frequency_hz: 2\n  duty_factor: 0.6"));
  const fs::path out = scene_file.parent_path() / "out";
  try {
    RunSynth(LoadScene(scene_file), {out, false});
    FAIL() << "a 420 mm stride was rendered";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("stride_length_mm 420"));
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(SynthRunTest, SceneErrorsNameTheKey) {
  std::string text = SceneText();
  text.replace(text.find("fx: 300"), 7, "fx: -300");
  try {
    LoadScene(WriteScene("bad_fx", text));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("camera.fx"));
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml"));
  }
  text = SceneText() + "lens: wide\n";
  try {
    LoadScene(WriteScene("bad_key", text));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'lens'"));
  }
  text = SceneText("preset: sprint");
  try {
    LoadScene(WriteScene("bad_preset", text));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no gait 'sprint'"));
  }
}

}  // namespace
}  // namespace gaitkit
