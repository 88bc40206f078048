// libFuzzer target: camera.yaml (ReadCameraFile, OpenCV FileStorage).
#include "fuzz_input.h"
#include "gaitkit/camera/camera_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".yaml");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadCameraFile(path); });
  return 0;
}
