#include "gaitkit/report/paper_report.h"
#include "gaitkit/util/number_format.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gaitkit {
namespace {

std::string Number(const std::optional<double>& value) {
  if (!value) return "—";
  return FormatSignificant(*value, 4);
}

std::string Percent(const std::optional<double>& rel) {
  if (!rel) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.2f %%", 100 * *rel);
  return buffer;
}

std::string Pad(const std::string& text, std::size_t width) {
  // Width counts code points, so "—" and "³" take one column.
  std::size_t columns = 0;
  for (unsigned char c : text) columns += (c & 0xC0) != 0x80;
  return text + std::string(columns < width ? width - columns : 1, ' ');
}

}  // namespace

nlohmann::json PaperRowsToJson(const std::vector<PaperRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const PaperRow& row : rows) {
    nlohmann::json j;
    j["quantity"] = row.quantity;
    j["paper"] = row.paper ? nlohmann::json(*row.paper) : nlohmann::json(nullptr);
    j["computed"] = row.computed ? nlohmann::json(*row.computed) : nlohmann::json(nullptr);
    j["unit"] = row.unit;
    j["source"] = row.source;
    j["note"] = row.note;
    const std::optional<double> rel = row.RelativeDifference();
    j["relative_difference"] = rel ? nlohmann::json(*rel) : nlohmann::json(nullptr);
    j["inconsistent"] = row.inconsistent;
    out.push_back(std::move(j));
  }
  return out;
}

std::string FormatPaperTable(const std::vector<PaperRow>& rows) {
  std::ostringstream out;
  out << Pad("quantity", 48) << Pad("paper", 10) << Pad("computed", 10) << Pad("diff", 10)
      << Pad("unit", 8) << "note\n";
  for (const PaperRow& row : rows) {
    out << Pad(row.quantity, 48) << Pad(Number(row.paper), 10) << Pad(Number(row.computed), 10)
        << Pad(Percent(row.RelativeDifference()), 10) << Pad(row.unit, 8) << row.note << "\n";
  }
  out << "\nNumbers that do not follow from the paper's own inputs (beyond rounding):\n";
  for (const PaperRow& row : rows) {
    if (!row.inconsistent) continue;
    out << "  " << row.quantity << " (" << row.source << "): paper " << Number(row.paper)
        << ", computed " << Number(row.computed) << " " << row.unit << "\n";
  }
  return out.str();
}

}  // namespace gaitkit
