// libFuzzer target: the scene file reader (LoadScene). "@PIPELINES@" in the input stands for
// this source tree's pipelines/ folder, so seeds can name the real subject files wherever the
// fuzzer runs.
#include "fuzz_input.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/source_paths.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gaitkit::fuzz::TempFile file(".yaml");
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::string token = "@PIPELINES@", pipelines = GAITKIT_SOURCE_DIR "/pipelines";
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at)) {
    text.replace(at, token.size(), pipelines);
    at += pipelines.size();
  }
  const std::string& path =
      file.Write(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::LoadScene(path); });
  return 0;
}
