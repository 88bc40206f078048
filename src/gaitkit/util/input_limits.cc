#include "gaitkit/util/input_limits.h"

#include <cmath>
#include <cstdio>
#include <system_error>

#include "gaitkit/util/error.h"

namespace gaitkit {

void CheckFileSize(const std::filesystem::path& path, std::uintmax_t max_bytes,
                   const std::string& what) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return;
  Check(bytes <= max_bytes, path.string() + ": " + std::to_string(bytes) +
                                " bytes is more than the " + std::to_string(max_bytes >> 20) +
                                " MiB a " + what + " may have (a bound on the memory reading it takes)");
}

void CheckMagnitude(double value, double limit, const std::string& where, const std::string& what) {
  if (std::isnan(value) || std::abs(value) <= limit) return;
  char text[64];
  std::snprintf(text, sizeof text, "%g, got %.6g", limit, value);
  throw Error(where + ": expected " + what + " within ±" + text);
}

}  // namespace gaitkit
