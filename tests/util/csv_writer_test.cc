#include "gaitkit/util/csv_writer.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "gaitkit/util/number_format.h"

namespace gaitkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Hand-written expected text, as C's printf gives it: %.*f rounds the exact binary value
// (0.125 is exact, and its tie goes to even: "0.12"), %.*g drops trailing zeros.
TEST(NumberFormatTest, FixedAndSignificantAsPrintf) {
  EXPECT_EQ(FormatFixed(1.23456, 3), "1.235");
  EXPECT_EQ(FormatFixed(-0.5, 1), "-0.5");
  EXPECT_EQ(FormatFixed(12, 0), "12");
  EXPECT_EQ(FormatFixed(kNaN, 2), "nan");
  EXPECT_EQ(FormatSignificant(1234567.0, 6), "1.23457e+06");
  EXPECT_EQ(FormatSignificant(0.1, 10), "0.1");
  EXPECT_EQ(FormatSignificant(59.94, 6), "59.94");
  // 320 digits before the point: no fixed buffer cuts it.
  EXPECT_EQ(FormatFixed(1e300, 1).size(), 303u);
  // With 6 digits it is what std::ostream prints for a double (the old FormatNumber).
  for (double v : {0.0, 1.0 / 3, 179.5, 1e-7, 123456789.0, -42.125}) {
    std::ostringstream out;
    out << v;
    EXPECT_EQ(FormatSignificant(v, 6), out.str()) << v;
  }
}

TEST(CsvWriterTest, RowsCellsAndMissingValues) {
  CsvWriter csv("a,b,c,d");
  csv.Int(3).Fixed(0.125, 2).FixedOrEmpty(kNaN, 3).Text("left").EndRow();
  csv.Empty().SignificantOrEmpty(2.5e-5, 10).SignificantOrEmpty(kNaN, 10).Int(-1).EndRow();
  EXPECT_EQ(csv.str(), "a,b,c,d\n3,0.12,,left\n,2.5e-05,,-1\n");
}

TEST(CsvWriterTest, QuotedCellsFollowRfc4180) {
  CsvWriter csv;
  csv.Quoted("plain").Quoted("a,b").Quoted("say \"hi\"").Quoted("two\nlines").EndRow();
  EXPECT_EQ(csv.Take(), "plain,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\"\n");
}

}  // namespace
}  // namespace gaitkit
