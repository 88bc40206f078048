// gaitkit report DIR [-o OUT]: rebuild report.html and figures/*.svg from a finished trial's
// output folder (summary.json and the other outputs of `gaitkit run`).

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/report/html_report.h"

namespace gaitkit::cli {

Command ReportCommand() {
  return {"report", "Rebuild report.html (and figures/*.svg) from a gaitkit run output folder",
          [](CLI::App* sub) -> Action {
            auto dir = std::make_shared<std::string>(), out = std::make_shared<std::string>();
            sub->add_option("DIR", *dir, "The trial's output folder (holds summary.json)")
                ->required();
            sub->add_option("-o,--out", *out, "Where to write the report (default: DIR)");
            return [=] {
              const std::string target = out->empty() ? *dir : *out;
              const auto files = WriteReport(*dir, target);
              std::cout << files.front().string() << "\n";
              std::cout << "wrote " << files.size() << " files (" << files.size() - 1
                        << " figures) into " << target << "\n";
              return kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
