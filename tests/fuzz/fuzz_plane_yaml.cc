// libFuzzer target: plane.yaml (ReadPlaneFile, OpenCV FileStorage).
#include "fuzz_input.h"
#include "gaitkit/camera/walking_plane.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".yaml");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadPlaneFile(path); });
  return 0;
}
