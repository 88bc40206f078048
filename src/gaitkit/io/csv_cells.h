#pragma once

// The plain CSV reading the point importers share: a file as numbered lines split into
// cells (RFC 4180 quoting, as pandas and MATLAB write it), and a number parser that names
// the file, line and column of a cell it cannot read.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gaitkit {

struct CsvLine {
  int number = 0;  // 1-based line number in the file
  std::vector<std::string> cells;
};

// Every non-blank line of the file (trailing '\r' and a leading UTF-8 BOM stripped), split
// into cells: the one CSV reader of every CSV input. Throws Error naming the file when it
// cannot be read or is larger than kMaxCsvFileBytes (util/input_limits.h), and the line for
// an unterminated quote.
std::vector<CsvLine> ReadCsvLines(const std::filesystem::path& path);

// One line split at commas outside double quotes; "" inside quotes is a literal quote.
// Returns nullopt for an unterminated quote.
std::optional<std::vector<std::string>> SplitCsvLine(const std::string& line);

// A cell as a number. NaN for an empty cell or NaN/nan/NAN (pandas writes missing values as
// empty cells, MATLAB as NaN). Throws Error "<file>:<line>: column <c> (<what>): expected a
// number or NaN, got '<cell>'" for anything else, and for ±inf.
double CsvNumber(const std::string& cell, const std::filesystem::path& file, int line, int column,
                 const std::string& what);

// "'text'" with long text cut to keep messages short.
std::string QuoteForMessage(const std::string& text);

}  // namespace gaitkit
