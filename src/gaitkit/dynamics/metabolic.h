#pragma once

// Metabolic cost of walking after Roberts et al. 1998 (source paper eq. 9): the rate of
// metabolic energy use is the body weight times a cost coefficient, divided by the time the
// foot is on the ground: E = c W_b / t_c.

#include <optional>
#include <string>

namespace gaitkit {

// The quail's cost coefficient, which the paper uses for the dove (J/N).
inline constexpr double kQuailCostCoefficientJPerN = 0.225;

// W = (J/N) · N / s. Throws Error for a non-positive weight, coefficient or contact time.
double MetabolicPowerW(double cost_coefficient_j_per_n, double body_weight_n,
                       double contact_time_s);

// Eq. 9 is only as good as its contact time: a stance of one glitchy frame makes a power no
// animal could spend. Mass-specific bounds far outside any walking or running animal's:
// above 100 W/kg (the highest aerobic rates measured, in dogs and horses, are ~50-70 W/kg;
// the paper's dove spends 7.5 W/kg) or below 0.1 W/kg (under the resting rate of any bird,
// ostriches' ~0.4 W/kg included). Returns the warning naming the number and the bound, or
// nothing when the power is plausible or not measured (NaN).
inline constexpr double kMaxPlausibleMetabolicWPerKg = 100, kMinPlausibleMetabolicWPerKg = 0.1;
std::optional<std::string> ImplausibleMetabolicPower(double metabolic_power_w,
                                                     double body_mass_kg);

// Mechanical ÷ metabolic power (a fraction, not a percentage).
double Efficiency(double mechanical_power_w, double metabolic_power_w);

}  // namespace gaitkit
