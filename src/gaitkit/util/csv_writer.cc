#include "gaitkit/util/csv_writer.h"

#include <cmath>

#include "gaitkit/util/number_format.h"

namespace gaitkit {

CsvWriter::CsvWriter(std::string_view header) { Text(header).EndRow(); }

void CsvWriter::Separate() {
  if (row_open_) text_ += ',';
  row_open_ = true;
}

CsvWriter& CsvWriter::Text(std::string_view cell) {
  Separate();
  text_ += cell;
  return *this;
}

CsvWriter& CsvWriter::Quoted(std::string_view cell) {
  if (cell.find_first_of(",\"\r\n") == std::string_view::npos) return Text(cell);
  Separate();
  text_ += '"';
  for (char c : cell) {
    if (c == '"') text_ += '"';
    text_ += c;
  }
  text_ += '"';
  return *this;
}

CsvWriter& CsvWriter::Int(long long value) { return Text(std::to_string(value)); }

CsvWriter& CsvWriter::Empty() { return Text({}); }

CsvWriter& CsvWriter::Fixed(double value, int decimals) {
  return Text(FormatFixed(value, decimals));
}

CsvWriter& CsvWriter::FixedOrEmpty(double value, int decimals) {
  return std::isnan(value) ? Empty() : Fixed(value, decimals);
}

CsvWriter& CsvWriter::SignificantOrEmpty(double value, int digits) {
  return std::isnan(value) ? Empty() : Text(FormatSignificant(value, digits));
}

CsvWriter& CsvWriter::EndRow() {
  text_ += '\n';
  row_open_ = false;
  return *this;
}

}  // namespace gaitkit
