// libFuzzer target: DLTdv xypts CSV (ReadDltdvXypts).
#include "fuzz_input.h"
#include "gaitkit/io/dltdv_xypts.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".csv");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadDltdvXypts(path, {}); });
  return 0;
}
