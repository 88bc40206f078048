#pragma once

// The one number formatter of the file writers and messages (issue 11): every table, JSON
// sidecar text and message prints a number through these, so that "3 decimals" or "10
// significant digits" means the same bytes everywhere. Both follow C's printf exactly
// (snprintf), including "nan", "-nan" and "inf"; a caller that writes something else for a
// missing value (an empty cell, a dash) checks for it first.

#include <string>

namespace gaitkit {

// `decimals` digits after the point: printf's "%.*f".
std::string FormatFixed(double value, int decimals);

// `digits` significant digits, trailing zeros dropped, exponent form for very large or small
// values: printf's "%.*g". With 6 digits this is also what `std::ostream << double` prints.
std::string FormatSignificant(double value, int digits);

}  // namespace gaitkit
