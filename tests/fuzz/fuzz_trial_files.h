#pragma once

// Shared by the trial.yaml and study.csv fuzz targets (and fuzz_replay_test): both readers
// resolve paths relative to their own file and refuse a path that names no file, so an input
// is written into a folder that holds one empty file of each name the seeds use. The readers
// only check that the files exist (their contents are read later by other readers, fuzzed by
// their own targets), so empty files reach every branch. The folder is unique per process
// (mkdtemp) and removed at exit.

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace gaitkit::fuzz {

class TrialFilesDir {
 public:
  TrialFilesDir() {
    std::string pattern = (getenv("TMPDIR") ? std::string(getenv("TMPDIR")) : "/tmp") +
                          "/gaitkit_fuzz_trial_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      abort();
    }
    dir_ = pattern;
    for (const char* name : {"subject.yaml", "camera.yaml", "plane.yaml", "clip.mp4",
                             "points.csv", "mapping.yaml"}) {
      std::ofstream(dir_ / name).flush();
    }
  }
  ~TrialFilesDir() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  // Writes the input as `name` inside the folder and returns its path.
  std::filesystem::path Write(const std::string& name, const char* data, size_t size) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    return p;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace gaitkit::fuzz
