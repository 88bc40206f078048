// The randomised stress suite (issue 12, "Evidence"): one scene drawn by
// tests/stress/generate_scenes.py (bird size, marker size and hues, frame rate, exposure,
// noise, H.264 CRF, camera pose and lens, flicker, direction, entering or leaving the view, an
// occluder, the swing profile), rendered with `gaitkit synth` and measured with `gaitkit run`
// as a user runs it. The camera and walking plane are the truth's (written from truth.json):
// calibration is tested elsewhere, and a calibration error here would be blamed on the
// tracker. Run as `stress_scene_test --scene NAME --results DIR`; ctest runs one per scene
// (label `stress`) and then `stress_summary`, which prints the per-scene table and the
// confidence calibration over all scenes from the files each scene leaves in DIR.
// GAITKIT_STRESS_WORK=DIR keeps a scene's video, truth and run in DIR/<scene>; --scenes-dir
// DIR reads scenes from elsewhere (the confidence calibration's own: generate_scenes.py --seed).
// GAITKIT_STRESS_REUSE=1 as well reuses the scene's video and truth already in DIR/<scene>.
//
// Targets asserted on every scene (the issue's):
//   - no point with confidence >= 0.5 more than 3 px from the truth;
//   - >= 98 % of the wholly visible near-leg markers found (visible, confidence >= 0.5);
//   - stride length, frequency and velocity within 1 % of the truth;
//   - duty factor within 0.02;
//   - knee and ankle within 2° RMS over observed (not bridged) frames;
//   - at most 5 % of a wholly visible leg's frames bridged;
//   - no stride more than 5 % off the truth without a warning.
// A target a scene misses today is listed in kShortfalls with the looser bound that is
// guarded instead; the test prints "KNOWN SHORTFALL (issue 12): <scene> <metric> = <value>
// (target <t>)" so the miss stays visible, and fails when even the looser bound is broken.

#include "stress/stress_metrics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "camera/temp_dir.h"
#include "cli/run_gaitkit.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;
using ::gaitkit::testing::Gaitkit;

std::string g_scene, g_results, g_scenes_dir;

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(StressScene, MeetsTheIssueTargets) {
  ASSERT_FALSE(g_scene.empty()) << "pass --scene NAME";
  const fs::path root = GAITKIT_SOURCE_DIR;
  const fs::path scene_dir =
      (g_scenes_dir.empty() ? root / "tests/stress/scenes" : fs::path(g_scenes_dir)) / g_scene;
  // GAITKIT_STRESS_WORK=DIR keeps the scene's files in DIR/<scene> to look at.
  const char* keep = std::getenv("GAITKIT_STRESS_WORK");
  const fs::path work =
      keep ? fs::path(keep) / g_scene : gaitkit::testing::TempDir("stress_" + g_scene);
  // GAITKIT_STRESS_REUSE=1 (with GAITKIT_STRESS_WORK) keeps a scene already rendered there:
  // the render does not depend on the tracker or fit, so a change to those is measured
  // without rendering again.
  const char* reuse_env = std::getenv("GAITKIT_STRESS_REUSE");
  const bool reuse = keep && reuse_env && std::string(reuse_env) == "1" &&
                     fs::exists(work / "scene" / "video.mp4");
  if (keep && !reuse) fs::remove_all(work);
  if (reuse) fs::remove_all(work / "run");
  fs::create_directories(work);
  const fs::path result_file = fs::path(g_results) / (g_scene + ".json");
  if (!g_results.empty()) {
    fs::create_directories(g_results);
    fs::remove(result_file);
  }

  const fs::path data = work / "scene";
  if (!reuse) {
    const auto synth =
        Gaitkit("synth --scene " + (scene_dir / "scene.yaml").string() + " -o " + data.string());
    ASSERT_EQ(synth.code, 0) << synth.out;
  }

  // The true camera and plane, as the calibration files a user would have.
  const nlohmann::json truth = ReadJson(data / "truth.json");
  IntrinsicCalibration intrinsics;
  intrinsics.camera = TruthCamera(truth);
  intrinsics.board_spec = "truth";
  const fs::path camera = work / "camera.yaml", plane = work / "plane.yaml";
  WriteCameraFile(camera.string(), intrinsics, true);
  WalkingPlane walking_plane = TruthWalkingPlane(truth);
  walking_plane.board_spec = "truth";
  WritePlaneFile(plane.string(), walking_plane, true);

  const fs::path out = work / "run";
  const auto run = Gaitkit("run --subject " + (scene_dir / "subject.yaml").string() +
                           " --camera " + camera.string() + " --plane " + plane.string() +
                           " --video " + (data / "video.mp4").string() + " -o " + out.string() +
                           " --no-overlay --no-report");
  ASSERT_EQ(run.code, 0) << run.out;

  const testing::StressMetrics m = testing::MeasureStressRun(data, out, "left");
  if (!g_results.empty()) testing::WriteStressResult(g_scene, m, result_file);
  testing::PrintStressRow(g_scene, m);

  for (const testing::TargetCheck& c : testing::CheckTargets(g_scene, m)) {
    if (c.shortfall) {
      std::printf("KNOWN SHORTFALL (issue 12): %s %s = %.4g (target %s)\n", g_scene.c_str(),
                  c.metric.c_str(), c.value, c.target.c_str());
    }
    EXPECT_TRUE(c.passed) << g_scene << " " << c.metric << " = " << c.value << " (target "
                          << c.target << (c.shortfall ? ", guarded bound " + c.guard : "")
                          << ")";
  }
}

}  // namespace
}  // namespace gaitkit

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene") gaitkit::g_scene = argv[i + 1];
    if (a == "--results") gaitkit::g_results = argv[i + 1];
    if (a == "--scenes-dir") gaitkit::g_scenes_dir = argv[i + 1];
  }
  return RUN_ALL_TESTS();
}
