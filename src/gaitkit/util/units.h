#pragma once

// Unit conversions. The library works in SI (m, s, kg, rad); files use mm, g, deg, mJ, mW.
// Converting happens once, at the edge (DESIGN.md §2), with these factors.

#include <limits>
#include <numbers>

namespace gaitkit {

// "Not measured": the one NaN every layer uses for a value it could not determine.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline constexpr double kMmToM = 1e-3;
inline constexpr double kMToMm = 1e3;
inline constexpr double kGToKg = 1e-3;
inline constexpr double kKgToG = 1e3;
// 1 g·cm² = 1e-3 kg · 1e-4 m².
inline constexpr double kGCm2ToKgM2 = 1e-7;
inline constexpr double kKgM2ToGCm2 = 1e7;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kJToMj = 1e3;
inline constexpr double kWToMw = 1e3;
// Standard gravity, used unless a subject file states another value.
inline constexpr double kStandardGravityMS2 = 9.80665;

}  // namespace gaitkit
