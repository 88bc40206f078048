// libFuzzer target: the point mapping file (ParsePointMapping), against the dove subject.
#include "fuzz_input.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/point_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gaitkit::Subject subject = gaitkit::LoadSubject(gaitkit::DefaultDoveSubjectPath());
  const std::string text(reinterpret_cast<const char*>(data), size);
  gaitkit::fuzz::ExpectErrorOrSuccess(
      [&] { (void)gaitkit::ParsePointMapping(text, "<fuzz>", subject); });
  return 0;
}
