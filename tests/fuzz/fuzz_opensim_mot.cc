// libFuzzer target: OpenSim .mot/.sto (ReadOpenSimMotion).
#include "fuzz_input.h"
#include "gaitkit/io/opensim_motion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".mot");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadOpenSimMotion(path); });
  return 0;
}
