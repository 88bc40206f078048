// libFuzzer target: board YAML files (LoadBoardFile).
#include "fuzz_input.h"
#include "gaitkit/camera/board.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".yaml");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::LoadBoardFile(path); });
  return 0;
}
