// Whole-folder atomicity of the output folder (issue 17, items 3 and 4; DESIGN.md §3), tested
// on the gaitkit binary as a user runs it:
// - a full disk (a small tmpfs mounted by the test) gives exit 1 with the system's reason, and
//   leaves the old folder exactly as it was and no staging folder behind;
// - kill -9 at any moment leaves the old folder or the complete new one, never a mix; the
//   staging folder a killed run leaves is removed by the next run;
// - --force replaces gaitkit's files whole (no track.json or overlay.mp4 of an earlier video
//   run survives a markers run) but keeps files gaitkit does not know;
// - `track` then `fit` into one folder still works, and `fit --force` keeps track's files.
// The tmpfs needs root (mount(2)); without it the full-disk cases are skipped with a message.

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/run_gaitkit.h"
#include "camera/temp_dir.h"
#include "gaitkit/source_paths.h"

namespace {

namespace fs = std::filesystem;
using ::testing::AnyOf;
using ::testing::HasSubstr;
using ::testing::Not;
using gaitkit::testing::Gaitkit;

const fs::path kRoot = GAITKIT_SOURCE_DIR;
const fs::path kSample = kRoot / "sample_videos" / "dove_slow";
const std::string kDove = (kRoot / "pipelines" / "dove.yaml").string();

// A unique folder per test (mkdtemp), removed at the end.
class TempFolder {
 public:
  TempFolder() {
    path_ = gaitkit::testing::TempDir("atomic");
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A tmpfs of `kib` KiB mounted on a fresh folder; unmounted at the end.
class SmallDisk {
 public:
  explicit SmallDisk(int kib) {
    const std::string options = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", folder_.path().c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(folder_.path().c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const fs::path& path() const { return folder_.path(); }

 private:
  TempFolder folder_;
  bool mounted_ = false;
};

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& content) {
  std::ofstream(p, std::ios::binary) << content;
}

// Every file under `dir` (relative path → content); empty when `dir` does not exist.
using Snapshot = std::map<std::string, std::string>;
Snapshot Take(const fs::path& dir) {
  Snapshot s;
  if (!fs::exists(dir)) return s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) s[fs::relative(e.path(), dir).string()] = Read(e.path());
  }
  return s;
}
std::vector<std::string> Names(const Snapshot& s) {
  std::vector<std::string> names;
  for (const auto& [name, content] : s) names.push_back(name);
  return names;
}
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string VideoRun(const fs::path& out, const std::string& extra = "") {
  return "run --subject " + kDove + " --camera " + (kSample / "camera.yaml").string() +
         " --plane " + (kSample / "plane.yaml").string() + " --video " +
         (kSample / "video.mp4").string() + " -o " + out.string() + " --no-report " + extra;
}
std::string MarkersRun(const fs::path& out, const std::string& extra = "") {
  return "run --subject " + kDove + " --markers " + (kSample / "truth_markers.csv").string() +
         " -o " + out.string() + " " + extra;
}

// Without the report (its figures/ vary with the data); sorted.
const std::vector<std::string> kVideoRunFiles = {
    "angles.mot", "cycles.csv",  "dlc.csv",   "energy.csv",  "events.csv",   "fit.json",
    "joints.csv", "markers.csv", "overlay.mp4", "steps.csv", "strides.csv", "summary.json",
    "track.json", "trial.trc"};

// Starts gaitkit with `args` (split on spaces), output discarded; returns its pid.
pid_t Start(const std::string& args) {
  std::vector<std::string> words = {GAITKIT_BINARY};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1), dup2(null, 2);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// An old state a user would not want to lose: a complete earlier run and a file of their own.
Snapshot MakeOldState(const fs::path& out) {
  const auto old = Gaitkit(MarkersRun(out));
  EXPECT_EQ(old.code, 0) << old.out;
  Write(out / "notes.txt", "the user's own notes\n");
  return Take(out);
}

void FullDiskCase(int kib, bool video) {
  SmallDisk disk(kib);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): not tested";
  const fs::path out = disk.path() / "out";
  fs::create_directories(out);
  // A small old state (the disk has no room for a whole earlier run).
  Write(out / "summary.json", "{\"old\": true}\n");
  Write(out / "notes.txt", "the user's own notes\n");
  const Snapshot before = Take(out);
  const auto run = Gaitkit(video ? VideoRun(out, "--force") : MarkersRun(out, "--force"));
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_THAT(run.out, AnyOf(HasSubstr("No space left on device"), HasSubstr("disk full")))
      << run.out;
  EXPECT_THAT(run.out, Not(HasSubstr("wrote ")));
  EXPECT_EQ(Take(out), before) << "the old folder changed";
  EXPECT_EQ(Entries(disk.path()), std::vector<std::string>{"out"}) << "a staging folder is left";
}

// The sizes: 200 KB (the CSVs fit, the overlay does not: only reading the overlay back
// catches it) and 120 KB (a CSV write fails).
TEST(OutputAtomicityTest, FullDiskVideoRunKeepsTheOldFolder) { FullDiskCase(200, true); }
TEST(OutputAtomicityTest, FullDiskMarkersRunKeepsTheOldFolder) { FullDiskCase(120, false); }

TEST(OutputAtomicityTest, FullDiskIntoANewFolderLeavesNothing) {
  SmallDisk disk(120);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): not tested";
  const auto run = Gaitkit(MarkersRun(disk.path() / "new"));
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_TRUE(fs::is_empty(disk.path())) << "outputs or a staging folder were left";
}

// kill -9 at moments spread over a video run (tracking, fit, writing, the overlay): each time
// the folder is the old one or the complete new one.
TEST(OutputAtomicityTest, KilledRunLeavesTheOldFolderOrTheNewOne) {
  TempFolder work;
  const fs::path out = work.path() / "out";
  const Snapshot old_state = MakeOldState(out);
  std::vector<std::string> new_names = kVideoRunFiles;
  new_names.push_back("notes.txt");
  std::sort(new_names.begin(), new_names.end());
  int killed_mid_run = 0;
  for (const double delay_s : {0.3, 1.0, 2.0, 3.0, 4.5, 6.0}) {
    const pid_t pid = Start(VideoRun(out, "--force"));
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    ::kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const bool was_killed = WIFSIGNALED(status);
    killed_mid_run += was_killed;
    const Snapshot now = Take(out);
    if (now == old_state) continue;  // the old folder, untouched
    // Otherwise the whole new folder: every file, summary.json complete, the user's file kept.
    ASSERT_EQ(Names(now), new_names) << "killed after " << delay_s << " s: a mix of files";
    EXPECT_NO_THROW(nlohmann::json::parse(now.at("summary.json"))) << delay_s;
    EXPECT_EQ(now.at("notes.txt"), old_state.at("notes.txt"));
    EXPECT_NE(now.at("markers.csv"), old_state.at("markers.csv"));
    if (!was_killed) break;  // finished before the kill: later delays test nothing new
  }
  // At least two kills must have landed while the run was working, or nothing was tested.
  EXPECT_GE(killed_mid_run, 2);
  // The next run completes and removes whatever staging folder the killed ones left.
  const auto rerun = Gaitkit(VideoRun(out, "--force"));
  ASSERT_EQ(rerun.code, 0) << rerun.out;
  EXPECT_EQ(Entries(work.path()), std::vector<std::string>{"out"});
  EXPECT_EQ(Names(Take(out)), new_names);

  // A --force markers run over the video run's folder: no track.json or overlay.mp4 of the
  // video run survives; the user's file does; --no-overlay leaves no temporary file.
  const auto markers = Gaitkit(MarkersRun(out, "--force --no-overlay"));
  ASSERT_EQ(markers.code, 0) << markers.out;
  Snapshot after = Take(out);
  EXPECT_EQ(Names(after), Names(old_state));
  EXPECT_EQ(after["notes.txt"], old_state.at("notes.txt"));
}

TEST(OutputAtomicityTest, LeftoverStagingOfADeadRunIsRemoved) {
  TempFolder work;
  const fs::path out = work.path() / "out";
  // A pid that certainly ended: a child that exited and was reaped.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path leftover = work.path() / ("out.gaitkit-staging-" + std::to_string(dead));
  fs::create_directories(leftover);
  Write(leftover / "summary.json", "{\"half\": true}\n");
  const auto run = Gaitkit(MarkersRun(out));
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_EQ(Entries(work.path()), std::vector<std::string>{"out"});
}

TEST(OutputAtomicityTest, TrackThenFitIntoOneFolder) {
  TempFolder work;
  const fs::path out = work.path() / "trial";
  const std::string track = "track --subject " + kDove + " --camera " +
                            (kSample / "camera.yaml").string() + " --plane " +
                            (kSample / "plane.yaml").string() + " --video " +
                            (kSample / "video.mp4").string() + " -o " + out.string();
  const std::string fit =
      "fit --subject " + kDove + " --markers " + (out / "markers.csv").string() + " -o " +
      out.string();
  ASSERT_EQ(Gaitkit(track).code, 0);
  const Snapshot tracked = Take(out);
  EXPECT_EQ(Names(tracked), (std::vector<std::string>{"markers.csv", "track.json"}));
  const auto fitted = Gaitkit(fit);
  ASSERT_EQ(fitted.code, 0) << fitted.out;
  Snapshot after = Take(out);
  EXPECT_EQ(Names(after),
            (std::vector<std::string>{"fit.json", "joints.csv", "markers.csv", "track.json"}));
  EXPECT_EQ(after["markers.csv"], tracked.at("markers.csv"));
  EXPECT_EQ(after["track.json"], tracked.at("track.json"));
  // Without --force the fit refuses to overwrite; with it, track's files stay as they were.
  const auto again = Gaitkit(fit);
  EXPECT_EQ(again.code, 1);
  EXPECT_THAT(again.out, HasSubstr("joints.csv: already exists; pass --force"));
  ASSERT_EQ(Gaitkit(fit + " --force").code, 0);
  EXPECT_EQ(Take(out), after);
  // `track --force` starts the trial over: the fit of the old markers is dropped with them.
  ASSERT_EQ(Gaitkit(track + " --force").code, 0);
  EXPECT_EQ(Names(Take(out)), (std::vector<std::string>{"markers.csv", "track.json"}));
}

}  // namespace
