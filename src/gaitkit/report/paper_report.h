#pragma once

// Writers for the recomputed source-paper rows: a JSON array for scripts, and an aligned text
// table for people.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/report/source_paper.h"

namespace gaitkit {

// [{"quantity","paper","computed","unit","source","note","relative_difference",
//   "inconsistent"}, ...]; missing values are null.
nlohmann::json PaperRowsToJson(const std::vector<PaperRow>& rows);

// One line per row: quantity, paper, computed, difference, unit, then the note; followed by
// the list of the paper's numbers that do not follow from its inputs.
std::string FormatPaperTable(const std::vector<PaperRow>& rows);

}  // namespace gaitkit
