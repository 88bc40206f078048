// libFuzzer target: the subject file reader (LoadSubject).
#include "fuzz_input.h"
#include "gaitkit/config/subject.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".yaml");
  const std::string& path = file.Write(data, size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::LoadSubject(path); });
  return 0;
}
