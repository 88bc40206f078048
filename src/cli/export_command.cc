// gaitkit export DIR --format trc|mot|dlc [--subject S.yaml] [--force]
//
// OpenSim markers (trial.trc), OpenSim motion (angles.mot) or a DeepLabCut CSV (dlc.csv)
// from a trial folder's markers.csv / joints.csv (io/trial_exports.h).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "gaitkit/io/trial_exports.h"

namespace gaitkit::cli {

Command ExportCommand() {
  return {"export",
          "Write a trial folder's markers and angles as OpenSim .trc / .mot or a DeepLabCut CSV",
          [](CLI::App* sub) -> Action {
            auto dir = std::make_shared<std::string>();
            auto formats = std::make_shared<std::vector<std::string>>();
            auto subject = std::make_shared<std::string>();
            auto force = std::make_shared<bool>(false);
            sub->add_option("DIR", *dir, "Trial folder (markers.csv, joints.csv, summary.json)")
                ->required();
            sub->add_option("--format", *formats,
                            "trc (OpenSim markers, mm), mot (OpenSim motion, deg), dlc "
                            "(DeepLabCut CSV, px); several with commas")
                ->required()
                ->delimiter(',')
                ->check(CLI::IsMember({"trc", "mot", "dlc"}));
            sub->add_option("--subject", *subject,
                            "Subject file for TRC's lateral offsets (default: summary.json's)");
            sub->add_flag("--force", *force, "Overwrite existing exports");
            return [=] {
              ExportOptions options;
              options.dir = *dir, options.subject = *subject, options.force = *force;
              for (const std::string& f : *formats) {
                const auto written = ExportTrial(options, ParseExportFormat(f));
                std::cout << "wrote " << written.string() << "\n";
              }
              return kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
