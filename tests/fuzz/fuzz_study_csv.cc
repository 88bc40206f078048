// libFuzzer target: the study manifest reader (ReadStudyManifest), with the files a row names
// present beside it (fuzz_trial_files.h). Each accepted row's run arguments and input list
// are built too, since `gaitkit study` passes them on as they are.
#include "fuzz_input.h"
#include "fuzz_trial_files.h"
#include "gaitkit/io/study_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gaitkit::fuzz::TrialFilesDir dir;
  const auto path = dir.Write("study.csv", reinterpret_cast<const char*>(data), size);
  gaitkit::fuzz::ExpectErrorOrSuccess([&] {
    const gaitkit::StudyManifest m = gaitkit::ReadStudyManifest(path);
    for (const gaitkit::StudyTrial& t : m.trials) {
      (void)t.RunArguments();
      (void)t.Inputs();
    }
  });
  return 0;
}
