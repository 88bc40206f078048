// libFuzzer target: DeepLabCut CSV (ReadDeepLabCutCsv).
#include "fuzz_input.h"
#include "gaitkit/io/deeplabcut_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".csv");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ReadDeepLabCutCsv(path, {}); });
  return 0;
}
