#pragma once

// Shared by the libFuzzer targets (tests/fuzz/): the readers take file paths, so each input
// is written to one temporary file of this process (mkstemps, unique per process, removed at
// exit). A reader may throw gaitkit::Error for bad input, which is the contract; any other
// exception escapes and libFuzzer reports it as a crash, as it does for a signal or a
// sanitizer report.

#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "gaitkit/util/error.h"

namespace gaitkit::fuzz {

class TempFile {
 public:
  explicit TempFile(const std::string& suffix) {
    std::string pattern = (getenv("TMPDIR") ? std::string(getenv("TMPDIR")) : "/tmp") +
                          "/gaitkit_fuzz_XXXXXX" + suffix;
    const int fd = mkstemps(pattern.data(), static_cast<int>(suffix.size()));
    if (fd < 0) {
      std::perror("mkstemps");
      abort();
    }
    close(fd);
    path_ = pattern;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& Write(const uint8_t* data, size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::string path_;
};

// Runs `read`, accepting gaitkit::Error (the readers' way of refusing input).
template <typename F>
void ExpectErrorOrSuccess(F&& read) {
  try {
    read();
  } catch (const gaitkit::Error&) {
  }
}

}  // namespace gaitkit::fuzz
