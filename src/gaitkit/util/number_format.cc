#include "gaitkit/util/number_format.h"

#include <cstdio>

namespace gaitkit {

std::string FormatFixed(double value, int decimals) {
  // 320 digits before the point (DBL_MAX) plus the decimals, sign and point: measure first.
  const int n = std::snprintf(nullptr, 0, "%.*f", decimals, value);
  std::string text(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(text.data(), text.size() + 1, "%.*f", decimals, value);
  return text;
}

std::string FormatSignificant(double value, int digits) {
  const int n = std::snprintf(nullptr, 0, "%.*g", digits, value);
  std::string text(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(text.data(), text.size() + 1, "%.*g", digits, value);
  return text;
}

}  // namespace gaitkit
