#pragma once

// A fresh folder for one test's files, removed when the process ends. mkdtemp makes the
// name unique, so parallel runs (ctest -j, two checkouts, two machines sharing /tmp) never
// clear each other's files; nothing is deleted before use.

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitkit::testing {

inline std::filesystem::path TempDir(const std::string& name) {
  struct Cleanup {
    std::vector<std::filesystem::path> dirs;
    ~Cleanup() {
      std::error_code ignored;
      for (const auto& dir : dirs) std::filesystem::remove_all(dir, ignored);
    }
  };
  static Cleanup cleanup;
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("gaitkit_" + name + "_XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp " + pattern + " failed");
  }
  const std::filesystem::path dir = pattern;
  cleanup.dirs.push_back(dir);
  return dir;
}

}  // namespace gaitkit::testing
