#include "gaitkit/dynamics/trial_energy.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "gaitkit/dynamics/measured_motion.h"
#include "gaitkit/dynamics/metabolic.h"
#include "gaitkit/dynamics/power.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

TrialEnergy ComputeTrialEnergy(const TrialEnergyModel& model, const std::vector<double>& time_s,
                               const std::vector<std::vector<Eigen::Vector3d>>& q_rad,
                               const std::vector<Eigen::Vector2d>& hip_m,
                               const std::vector<StrideWindow>& strides, double contact_time_s) {
  const int n = static_cast<int>(time_s.size());
  Check(n >= 2 && !q_rad.empty(), "energy: the fit has no frames");
  Check(model.legs.size() == q_rad.size(), "energy: one leg model per fitted leg is needed");
  Check(static_cast<int>(hip_m.size()) == n, "energy: one hip position per frame is needed");
  const double fps = (n - 1) / (time_s.back() - time_s.front());
  TrialEnergy out;
  // The window follows the subject's cutoff; a clip shorter than that window gets the widest
  // window it holds, and the actual cutoff is reported.
  const int max_half_width = (n - 1) / 2;
  Check(2 * max_half_width + 1 > model.polynomial_order,
        "energy: " + std::to_string(n) + " frames are too few for the " +
            std::to_string(model.polynomial_order) + "-order smoother");
  const int m = SavitzkyGolay::HalfWidthForCutoff(model.cutoff_hz, model.polynomial_order, fps,
                                                  max_half_width);
  const SavitzkyGolay smoother({m, model.polynomial_order, fps});
  out.smoother_cutoff_hz = smoother.CutoffHz();
  out.smoother_window = smoother.WindowLength();
  if (out.smoother_cutoff_hz > 1.2 * model.cutoff_hz) {
    char w[200];
    std::snprintf(w, sizeof w,
                  "the clip is too short for the %.1f Hz smoother: its cutoff is %.1f Hz",
                  model.cutoff_hz, out.smoother_cutoff_hz);
    out.warnings.push_back(w);
  }

  MeasuredKinematics kinematics;
  kinematics.time_s = time_s;
  kinematics.hip_m = hip_m;
  kinematics.q_rad = q_rad;
  out.segment_names = model.segment_names;

  out.energetics = ComputeTrialEnergetics(model.legs, SmoothMeasuredMotion(kinematics, smoother));
  out.mean_kinetic_j = out.energetics.mean_kinetic_j;

  for (const StrideWindow& w : strides) {
    const double work = PositiveWorkJ(out.energetics, time_s, w.begin_s, w.end_s);
    out.stride_work_j.push_back(work);
    out.stride_power_w.push_back(MechanicalPowerW(work, w.end_s - w.begin_s));
  }
  // The mean over strides of one energetics (over the clip without a whole stride).
  auto mean_power = [&](const TrialEnergetics& e) {
    if (strides.empty()) return e.MechanicalPowerW();
    std::vector<double> p;
    for (const StrideWindow& w : strides)
      p.push_back(MechanicalPowerW(PositiveWorkJ(e, time_s, w.begin_s, w.end_s),
                                   w.end_s - w.begin_s));
    return Mean(p);
  };
  if (out.stride_power_w.empty()) {
    out.mechanical_power_w = out.energetics.MechanicalPowerW();
    out.mechanical_power_sd_w = kNaN;
    out.warnings.push_back(
        "no whole stride: the mechanical power is the positive work over the whole clip ÷ its "
        "duration");
  } else {
    out.mechanical_power_w = Mean(out.stride_power_w);
    out.mechanical_power_sd_w = SampleSD(out.stride_power_w);  // NaN for one stride
  }

  // The power's sensitivity to the smoother: the neighbouring window's value.
  const int smallest = model.polynomial_order / 2 + 1;
  const int alt_m = m > smallest ? m - 1 : m + 1;
  out.alternative_power_w = out.alternative_cutoff_hz = kNaN;
  if (alt_m <= max_half_width && 2 * alt_m + 1 > model.polynomial_order) {
    const SavitzkyGolay alt({alt_m, model.polynomial_order, fps});
    out.alternative_cutoff_hz = alt.CutoffHz();
    out.alternative_power_w =
        mean_power(ComputeTrialEnergetics(model.legs, SmoothMeasuredMotion(kinematics, alt)));
    const double change = out.alternative_power_w / out.mechanical_power_w - 1;
    if (std::abs(change) > kPowerSmootherSensitivity) {
      char w[400];
      std::snprintf(w, sizeof w,
                    "the mechanical power depends on the smoother: %.1f mW with its %d-frame "
                    "window (%.1f Hz), %.1f mW (%+.1f %%) with the %d-frame window (%.1f Hz); "
                    "the positive work counts every rise of the body's energy, so take it as "
                    "uncertain by about that much (a higher frame rate narrows it)",
                    out.mechanical_power_w * 1e3, out.smoother_window, out.smoother_cutoff_hz,
                    out.alternative_power_w * 1e3, 100 * change, 2 * alt_m + 1,
                    out.alternative_cutoff_hz);
      out.warnings.push_back(w);
    }
  }
  out.contact_time_s = contact_time_s;
  if (contact_time_s > 0) {
    out.metabolic_power_w =
        MetabolicPowerW(model.cost_coefficient_j_per_n, model.weight_n, contact_time_s);
    out.efficiency_percent = 100 * Efficiency(out.mechanical_power_w, out.metabolic_power_w);
    if (const auto warning = ImplausibleMetabolicPower(out.metabolic_power_w, model.mass_kg))
      out.warnings.push_back(*warning);
  } else {
    out.metabolic_power_w = out.efficiency_percent = kNaN;
    out.warnings.push_back(
        "no measured contact time (no foot landed and lifted off in the clip): eq. 9's "
        "metabolic power and the efficiency are not given");
  }
  return out;
}

}  // namespace gaitkit
