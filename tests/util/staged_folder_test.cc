// The staging folder's background writes (issue 14: `run` encodes overlay.mp4 on its own thread
// beside the other files): the file is there after Publish, an error in the background job
// fails the run and leaves DIR as it was, and a run that fails on the main thread while a job
// still writes waits for it before removing the staging folder.

#include "gaitkit/util/staged_folder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "camera/temp_dir.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

const StagedFolder::Keep kKeepNothing = [](const std::string&) { return false; };

TEST(StagedFolderTest, BackgroundFileIsPublishedWithTheOthers) {
  const fs::path dir = gaitkit::testing::TempDir("staged_bg") / "trial";
  {
    StagedFolder folder(dir, kKeepNothing);
    folder.WriteInBackground("slow.txt", [&folder] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      WriteText(folder.StagingPath("slow.txt"), "slow");
    });
    folder.WriteFile("fast.txt", "fast");
    EXPECT_EQ(folder.Await("fast.txt"), 0.0);  // not a background file
    folder.Publish();
    // The job's own time (it slept 50 ms), also when asked again after Publish awaited it.
    EXPECT_GE(folder.Await("slow.txt"), 0.045);
  }
  EXPECT_EQ(Read(dir / "slow.txt"), "slow");
  EXPECT_EQ(Read(dir / "fast.txt"), "fast");
}

TEST(StagedFolderTest, BackgroundErrorFailsThePublishAndKeepsTheOldFolder) {
  const fs::path dir = gaitkit::testing::TempDir("staged_bg_error") / "trial";
  fs::create_directories(dir);
  WriteText(dir / "old.txt", "old");
  {
    StagedFolder folder(dir, kKeepNothing);
    folder.WriteInBackground("video.mp4", [] { throw Error("video.mp4: disk full"); });
    folder.WriteFile("new.txt", "new");
    try {
      folder.Publish();
      ADD_FAILURE() << "Publish should rethrow the background job's error";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "video.mp4: disk full");
    }
  }
  EXPECT_EQ(Read(dir / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(dir / "new.txt"));
  // No staging folder left beside DIR.
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename(), "trial") << e.path();
}

TEST(StagedFolderTest, FailureOnTheMainThreadWaitsForTheBackgroundJob) {
  const fs::path dir = gaitkit::testing::TempDir("staged_bg_abandon") / "trial";
  std::atomic<bool> finished = false;
  try {
    StagedFolder folder(dir, kKeepNothing);
    folder.WriteInBackground("slow.txt", [&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      WriteText(folder.StagingPath("slow.txt"), "slow");
      finished = true;
    });
    throw Error("a table failed");
  } catch (const Error&) {
  }
  // The destructor waited for the job, then removed what it wrote: nothing is published.
  EXPECT_TRUE(finished);
  EXPECT_FALSE(fs::exists(dir));
  for (const auto& e : fs::directory_iterator(dir.parent_path())) ADD_FAILURE() << e.path();
}

TEST(StagedFolderTest, OneNameIsWrittenInTheBackgroundOnce) {
  const fs::path dir = gaitkit::testing::TempDir("staged_bg_twice") / "trial";
  StagedFolder folder(dir, kKeepNothing);
  folder.WriteInBackground("a", [] {});
  EXPECT_THROW(folder.WriteInBackground("a", [] {}), Error);
}

}  // namespace
}  // namespace gaitkit
