// gaitkit paper [--json] [--subject S.yaml]: the source paper's numbers recomputed.

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/report/paper_report.h"
#include "gaitkit/report/source_paper.h"
#include "gaitkit/config/subject.h"

namespace gaitkit::cli {

Command PaperCommand() {
  return {"paper", "Recompute the source paper's tables from its own inputs",
          [](CLI::App* sub) -> Action {
            auto json = std::make_shared<bool>(false);
            auto subject = std::make_shared<std::string>(DefaultDoveSubjectPath().string());
            sub->add_flag("--json", *json,
                          "Print a JSON array of {quantity, paper, computed, unit, source, note}");
            sub->add_option("--subject", *subject, "Dove subject file with Tables 7-9")
                ->capture_default_str();
            return [=] {
              const std::vector<PaperRow> rows = RecomputeSourcePaper(LoadSubject(*subject));
              if (*json) {
                std::cout << PaperRowsToJson(rows).dump(2) << "\n";
              } else {
                std::cout << FormatPaperTable(rows);
              }
              return kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
