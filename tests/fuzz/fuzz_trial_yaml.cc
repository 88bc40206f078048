// libFuzzer target: the trial file reader (LoadTrialConfig), with the files a trial names
// present beside it (fuzz_trial_files.h).
#include "fuzz_input.h"
#include "fuzz_trial_files.h"
#include "gaitkit/config/trial_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gaitkit::fuzz::TrialFilesDir dir;
  const auto path = dir.Write("trial.yaml", reinterpret_cast<const char*>(data), size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::LoadTrialConfig(path); });
  return 0;
}
