// Replays every fuzz seed (tests/fuzz/corpus/<target>/) and every input a fuzzer found
// (tests/fuzz/regressions/<target>/) through the same reader as its libFuzzer target, in the
// ordinary build and under the sanitizer build: each must be read or refused with
// gaitkit::Error, never crash or throw anything else. Regression inputs are also required to
// be refused (they are all bad input), so a fix that silently accepts one fails here.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "camera/temp_dir.h"
#include "fuzz_trial_files.h"
#include "gaitkit/camera/board.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/config/trial_config.h"
#include "gaitkit/io/deeplabcut_csv.h"
#include "gaitkit/io/dltdv_xypts.h"
#include "gaitkit/io/opensim_motion.h"
#include "gaitkit/io/point_mapping.h"
#include "gaitkit/io/study_manifest.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A unique folder for this test process's temporary copies.
fs::path TempDir() {
  static const fs::path dir = testing::TempDir("fuzz_replay");
  return dir;
}

// The input as a file with the target's suffix (the readers sniff by content, some by name).
fs::path AsFile(const std::string& text, const std::string& suffix) {
  static int count = 0;
  const fs::path p = TempDir() / ("input" + std::to_string(count++) + suffix);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const fuzz::TrialFilesDir& TrialFiles() {
  static const fuzz::TrialFilesDir dir;
  return dir;
}

using Reader = std::function<void(const std::string& text)>;

const std::map<std::string, Reader>& Readers() {
  static const std::map<std::string, Reader> readers = {
      {"subject", [](const std::string& t) { LoadSubject(AsFile(t, ".yaml")); }},
      {"scene",
       [](const std::string& text) {
         std::string t = text;
         const std::string token = "@PIPELINES@", dir = GAITKIT_SOURCE_DIR "/pipelines";
         for (std::size_t at = t.find(token); at != std::string::npos; at = t.find(token, at)) {
           t.replace(at, token.size(), dir);
           at += dir.size();
         }
         LoadScene(AsFile(t, ".yaml"));
       }},
      {"camera_yaml", [](const std::string& t) { ReadCameraFile(AsFile(t, ".yaml").string()); }},
      {"plane_yaml", [](const std::string& t) { ReadPlaneFile(AsFile(t, ".yaml").string()); }},
      {"markers_csv", [](const std::string& t) { ReadMarkersCsv(AsFile(t, ".csv")); }},
      {"deeplabcut", [](const std::string& t) { ReadDeepLabCutCsv(AsFile(t, ".csv"), {}); }},
      {"dltdv", [](const std::string& t) { ReadDltdvXypts(AsFile(t, ".csv"), {}); }},
      {"opensim_mot", [](const std::string& t) { ReadOpenSimMotion(AsFile(t, ".mot")); }},
      {"board_file", [](const std::string& t) { LoadBoardFile(AsFile(t, ".yaml").string()); }},
      {"board_spec",
       [](const std::string& t) {
         if (t.find('/') == std::string::npos && t.find('.') != 0) ParseBoard(t);
       }},
      {"point_mapping",
       [](const std::string& t) {
         static const Subject subject = LoadSubject(DefaultDoveSubjectPath());
         ParsePointMapping(t, "<fuzz>", subject);
       }},
      {"pixels_csv", [](const std::string& t) { ReadPixelsCsv(AsFile(t, ".csv").string()); }},
      // Beside the files their seeds name (fuzz_trial_files.h), as in the fuzz targets.
      {"trial_yaml",
       [](const std::string& t) {
         LoadTrialConfig(TrialFiles().Write("trial.yaml", t.data(), t.size()));
       }},
      {"study_csv",
       [](const std::string& t) {
         const StudyManifest m =
             ReadStudyManifest(TrialFiles().Write("study.csv", t.data(), t.size()));
         for (const StudyTrial& trial : m.trials) (void)trial.RunArguments();
         // A manifest refuses a bad row by listing it in `errors` (the other rows still run),
         // so that is what "refused" means for this reader.
         if (!m.errors.empty()) throw Error(m.errors.front().message);
       }},
  };
  return readers;
}

// Runs the reader: "ok", "error: <message>", or "other: <what>" for any other exception.
std::string Outcome(const Reader& read, const std::string& text) {
  try {
    read(text);
    return "ok";
  } catch (const Error& e) {
    return std::string("error: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
}

void Replay(const std::string& folder, bool must_refuse) {
  const fs::path root = fs::path(GAITKIT_SOURCE_DIR) / "tests/fuzz" / folder;
  int inputs = 0;
  for (const auto& [target, read] : Readers()) {
    const fs::path dir = root / target;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      ++inputs;
      const std::string outcome = Outcome(read, Slurp(entry.path()));
      SCOPED_TRACE(target + " " + entry.path().filename().string() + ": " + outcome);
      EXPECT_NE(outcome.rfind("other: ", 0), 0u) << "a reader threw something other than Error";
      if (must_refuse) {
        EXPECT_EQ(outcome.rfind("error: ", 0), 0u) << "bad input was accepted";
      }
    }
  }
  std::cout << folder << ": " << inputs << " inputs replayed\n";
  if (folder == "corpus") {
    EXPECT_GE(inputs, 14);  // at least one seed per target
  }
}

TEST(FuzzReplay, SeedsAreReadOrRefusedWithError) { Replay("corpus", false); }
TEST(FuzzReplay, FoundCrashesAreRefusedWithError) { Replay("regressions", true); }

TEST(FuzzReplay, EveryTargetHasSeeds) {
  for (const auto& [target, read] : Readers()) {
    const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "tests/fuzz/corpus" / target;
    EXPECT_TRUE(fs::exists(dir) && !fs::is_empty(dir)) << target;
  }
}

}  // namespace
}  // namespace gaitkit
