#pragma once

// The bounds every reader holds its input to, in one place so that messages and the README
// quote the same numbers. A value beyond them is refused with the file, line and field: past
// these sizes the input is a typo or a corrupt file, not a trial, and accepting it would cost
// gigabytes of memory or give numbers nobody can trust.

#include <cstdint>
#include <filesystem>
#include <string>

namespace gaitkit {

// The highest frame index a trial may use: 10^7 frames is 46 h at 60 fps. Readers that
// fill every frame up to the last would otherwise allocate per frame for a typo.
inline constexpr int kMaxFrameIndex = 10'000'000;

// Pixel coordinates beyond ±10^5 px lie outside any camera's image (the largest sensors are
// ~2·10^4 px wide); a value there is not a detection.
inline constexpr double kMaxAbsPixel = 1e5;

// Plane coordinates beyond ±10^6 mm (1 km) are not a walkway filmed by one camera.
inline constexpr double kMaxAbsPlaneMm = 1e6;

// A text input (CSV, YAML, .mot) larger than this is refused before it is parsed. Parsing
// holds the cells as strings (about 5x the file size): 256 MiB of CSV is ~3 million marker
// rows (a 60 fps trial of more than two hours) and stays near 1.5 GB of memory.
inline constexpr std::uintmax_t kMaxCsvFileBytes = 256ull << 20;
// Configuration files (subject, scene, mapping, camera, plane, board, trial, manifest) are a
// few kilobytes; yaml-cpp needs about 100 bytes of memory per byte of a long list, so 8 MiB
// bounds a reader at ~1 GB.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 8ull << 20;

// Throws Error "<path>: <bytes> bytes is more than the <N> MiB a <what> may have" when the
// file is larger than `max_bytes` (a missing file passes: the caller names that itself).
void CheckFileSize(const std::filesystem::path& path, std::uintmax_t max_bytes,
                   const std::string& what);

// Throws Error "<where>: expected <what> within ±<limit>, got <value>" unless |value| <= limit
// (NaN passes: the callers decide where a missing value is allowed).
void CheckMagnitude(double value, double limit, const std::string& where, const std::string& what);

}  // namespace gaitkit
