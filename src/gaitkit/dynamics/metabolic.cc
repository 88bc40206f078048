#include "gaitkit/dynamics/metabolic.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "gaitkit/util/error.h"

namespace gaitkit {

double MetabolicPowerW(double cost_coefficient_j_per_n, double body_weight_n,
                       double contact_time_s) {
  Check(cost_coefficient_j_per_n > 0, "metabolic power: the cost coefficient must be > 0 J/N");
  Check(body_weight_n > 0, "metabolic power: the body weight must be > 0 N");
  Check(contact_time_s > 0,
        "metabolic power: the contact time must be > 0 s, got " + std::to_string(contact_time_s));
  return cost_coefficient_j_per_n * body_weight_n / contact_time_s;
}

std::optional<std::string> ImplausibleMetabolicPower(double metabolic_power_w,
                                                     double body_mass_kg) {
  if (!std::isfinite(metabolic_power_w) || !(body_mass_kg > 0)) return std::nullopt;
  const double per_kg = metabolic_power_w / body_mass_kg;
  if (per_kg <= kMaxPlausibleMetabolicWPerKg && per_kg >= kMinPlausibleMetabolicWPerKg)
    return std::nullopt;
  char text[320];
  std::snprintf(text, sizeof text,
                "metabolic power %.4g W is %.3g W/kg for this %.3g kg animal, %s any walking "
                "animal's (%.3g-%.3g W/kg): eq. 9's contact time (or the subject's mass or "
                "cost_coefficient) is probably wrong, and the efficiency with it",
                metabolic_power_w, per_kg, body_mass_kg,
                per_kg > kMaxPlausibleMetabolicWPerKg ? "far above" : "far below",
                kMinPlausibleMetabolicWPerKg, kMaxPlausibleMetabolicWPerKg);
  return std::string(text);
}

double Efficiency(double mechanical_power_w, double metabolic_power_w) {
  Check(metabolic_power_w > 0, "efficiency: the metabolic power must be > 0 W");
  return mechanical_power_w / metabolic_power_w;
}

}  // namespace gaitkit
