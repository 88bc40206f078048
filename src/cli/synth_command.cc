// gaitkit synth --scene SCENE.yaml -o DIR [--force]: a synthetic video with its ground truth.

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/config/scene_config.h"
#include "gaitkit/pipeline/synth_run.h"

namespace gaitkit::cli {

Command SynthCommand() {
  return {"synth", "Render a synthetic gait video with calibration views and ground truth",
          [](CLI::App* sub) -> Action {
            auto scene = std::make_shared<std::string>();
            auto out = std::make_shared<std::string>();
            auto force = std::make_shared<bool>(false);
            sub->add_option("--scene", *scene, "Scene file (YAML)")->required();
            sub->add_option("-o,--out", *out, "Output folder")->required();
            sub->add_flag("--force", *force, "Overwrite existing outputs");
            return [=] {
              const SynthReport report = RunSynth(LoadScene(*scene), {*out, *force});
              std::cout << "synth: " << report.frames << " frames and " << report.files.size()
                        << " files in " << *out << " (" << report.render_seconds << " s)\n";
              return kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
