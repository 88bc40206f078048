// libFuzzer target: our markers.csv (ReadMarkersCsv).
#include "fuzz_input.h"
#include "gaitkit/io/trial_tables.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".csv");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadMarkersCsv(path); });
  return 0;
}
