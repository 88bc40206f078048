// libFuzzer target: the plane calibration pixel list (ReadPixelsCsv).
#include "fuzz_input.h"
#include "gaitkit/camera/walking_plane.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".csv");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadPixelsCsv(path); });
  return 0;
}
