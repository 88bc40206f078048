#include "gaitkit/io/csv_cells.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {

std::optional<std::vector<std::string>> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return cells;
}

std::vector<CsvLine> ReadCsvLines(const std::filesystem::path& path) {
  Check(std::filesystem::exists(path), path.string() + ": file not found");
  std::ifstream in(path, std::ios::binary);
  Check(static_cast<bool>(in), path.string() + ": cannot be read");
  CheckFileSize(path, kMaxCsvFileBytes, "CSV file");
  std::vector<CsvLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    Check(number < std::numeric_limits<int>::max(), path.string() + ": too many lines");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    std::optional<std::vector<std::string>> cells = SplitCsvLine(text);
    Check(cells.has_value(), path.string() + ":" + std::to_string(number) +
                                 ": a double quote opens a cell that never closes");
    lines.push_back({number, std::move(*cells)});
  }
  return lines;
}

double CsvNumber(const std::string& cell, const std::filesystem::path& file, int line, int column,
                 const std::string& what) {
  std::size_t begin = cell.find_first_not_of(' ');
  std::size_t end = cell.find_last_not_of(' ');
  const std::string text = begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1);
  if (text.empty() || text == "NaN" || text == "nan" || text == "NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || !std::isfinite(value)) {
    throw Error(file.string() + ":" + std::to_string(line) + ": column " + std::to_string(column) +
                " (" + what + "): expected a number or NaN, got " + QuoteForMessage(cell));
  }
  return value;
}

std::string QuoteForMessage(const std::string& text) {
  constexpr std::size_t kMax = 60;
  return "'" + (text.size() > kMax ? text.substr(0, kMax) + "..." : text) + "'";
}

}  // namespace gaitkit
