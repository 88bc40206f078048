#pragma once

// The one CSV writer of every table gaitkit writes (markers.csv, joints.csv, strides.csv,
// cycles.csv, events.csv, steps.csv, energy.csv, the exports and the study tables; issue 11):
// cells joined by commas, each row ended by "\n", numbers through util/number_format.h. The
// reader is io/csv_cells.h.

#include <string>
#include <string_view>

namespace gaitkit {

class CsvWriter {
 public:
  CsvWriter() = default;
  // Starts the text with a header line.
  explicit CsvWriter(std::string_view header);

  // A cell as given: names from our own files, which the readers already keep free of commas
  // and quotes (Quoted is for free text).
  CsvWriter& Text(std::string_view cell);
  // A cell in double quotes when it holds a comma, a quote or a line break (RFC 4180, quotes
  // doubled); as given otherwise.
  CsvWriter& Quoted(std::string_view cell);
  CsvWriter& Int(long long value);
  CsvWriter& Empty();
  // printf's "%.*f" (nan prints as "nan").
  CsvWriter& Fixed(double value, int decimals);
  // An empty cell for NaN, else Fixed.
  CsvWriter& FixedOrEmpty(double value, int decimals);
  // An empty cell for NaN, else printf's "%.*g".
  CsvWriter& SignificantOrEmpty(double value, int digits);
  // Ends the row ("\n"); the next cell starts a new one.
  CsvWriter& EndRow();

  const std::string& str() const { return text_; }
  std::string Take() { return std::move(text_); }

 private:
  void Separate();
  std::string text_;
  bool row_open_ = false;
};

}  // namespace gaitkit
