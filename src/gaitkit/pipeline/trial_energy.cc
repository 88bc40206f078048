#include "gaitkit/pipeline/trial_energy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gaitkit/dynamics/measured_motion.h"
#include "gaitkit/dynamics/metabolic.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// The subject with one leg's fitted link lengths (mass properties follow the inertia model).
Subject FittedSubject(const Subject& subject, const LegFitResult& leg) {
  Subject fitted = subject;
  const std::vector<const SegmentSpec*> segments = LegSegments(subject);
  for (std::size_t s = 0; s < segments.size() && s < 3; ++s) {
    if (std::isfinite(leg.link_lengths_m[s]) && leg.link_lengths_m[s] > 0) {
      fitted = WithLinkLength(fitted, segments[s]->name, leg.link_lengths_m[s]);
    }
  }
  return fitted;
}

}  // namespace

TrialEnergy ComputeTrialEnergy(const Subject& subject, const TrialFit& fit,
                               const std::vector<Eigen::Vector2d>& hip_m,
                               const std::vector<StrideWindow>& strides, double contact_time_s) {
  const int n = static_cast<int>(fit.time_s.size());
  Check(n >= 2 && !fit.legs.empty(), "energy: the fit has no frames");
  Check(static_cast<int>(hip_m.size()) == n, "energy: one hip position per frame is needed");
  const double fps = (n - 1) / (fit.time_s.back() - fit.time_s.front());
  TrialEnergy out;
  // The window follows the subject's cutoff; a clip shorter than that window gets the widest
  // window it holds, and the actual cutoff is reported.
  const int max_half_width = (n - 1) / 2;
  Check(2 * max_half_width + 1 > subject.smoothing.polynomial_order,
        "energy: " + std::to_string(n) + " frames are too few for the " +
            std::to_string(subject.smoothing.polynomial_order) + "-order smoother");
  const int m = SavitzkyGolay::HalfWidthForCutoff(
      subject.smoothing.cutoff_hz, subject.smoothing.polynomial_order, fps, max_half_width);
  const SavitzkyGolay smoother({m, subject.smoothing.polynomial_order, fps});
  out.smoother_cutoff_hz = smoother.CutoffHz();
  out.smoother_window = smoother.WindowLength();
  if (out.smoother_cutoff_hz > 1.2 * subject.smoothing.cutoff_hz) {
    char w[200];
    std::snprintf(w, sizeof w,
                  "the clip is too short for the %.1f Hz smoother: its cutoff is %.1f Hz",
                  subject.smoothing.cutoff_hz, out.smoother_cutoff_hz);
    out.warnings.push_back(w);
  }

  MeasuredKinematics kinematics;
  kinematics.time_s = fit.time_s;
  kinematics.hip_m = hip_m;
  std::vector<LegModel> models;
  for (const LegFitResult& leg : fit.legs) {
    kinematics.q_rad.push_back(leg.q);
    const Subject fitted = FittedSubject(subject, leg);
    models.push_back(BuildLegModel(fitted, fitted.chain));
  }
  for (const SegmentSpec* s : LegSegments(subject)) out.segment_names.push_back(s->name);

  out.energetics = ComputeTrialEnergetics(models, SmoothMeasuredMotion(kinematics, smoother));
  out.mean_kinetic_j = out.energetics.mean_kinetic_j;

  for (const StrideWindow& w : strides) {
    const double work = PositiveWorkJ(out.energetics, fit.time_s, w.begin_s, w.end_s);
    out.stride_work_j.push_back(work);
    out.stride_power_w.push_back(work / (w.end_s - w.begin_s));
  }
  if (out.stride_power_w.empty()) {
    out.mechanical_power_w = out.energetics.MechanicalPowerW();
    out.mechanical_power_sd_w = kNaN;
    out.warnings.push_back(
        "no whole stride: the mechanical power is the positive work over the whole clip ÷ its "
        "duration");
  } else {
    double sum = 0, sq = 0;
    for (double p : out.stride_power_w) sum += p;
    out.mechanical_power_w = sum / out.stride_power_w.size();
    for (double p : out.stride_power_w)
      sq += (p - out.mechanical_power_w) * (p - out.mechanical_power_w);
    out.mechanical_power_sd_w =
        out.stride_power_w.size() > 1 ? std::sqrt(sq / (out.stride_power_w.size() - 1)) : kNaN;
  }
  out.contact_time_s = contact_time_s;
  if (contact_time_s > 0) {
    out.metabolic_power_w =
        MetabolicPowerW(subject.cost_coefficient_j_per_n, subject.WeightN(), contact_time_s);
    out.efficiency_percent = 100 * Efficiency(out.mechanical_power_w, out.metabolic_power_w);
    if (const auto warning = ImplausibleMetabolicPower(out.metabolic_power_w, subject.mass_kg))
      out.warnings.push_back(*warning);
  } else {
    out.metabolic_power_w = out.efficiency_percent = kNaN;
    out.warnings.push_back(
        "no measured contact time (no foot landed and lifted off in the clip): eq. 9's "
        "metabolic power and the efficiency are not given");
  }
  return out;
}

std::string EnergyCsv(const Subject& subject, const TrialFit& fit, const TrialEnergy& energy) {
  std::string out =
      "frame,time_s,leg,segment,kinetic_translational_mj,kinetic_rotational_mj,kinetic_mj,"
      "potential_mj,joint,torque_n_mm,power_mw\n";
  const std::vector<const SegmentSpec*> segments = LegSegments(subject);
  std::string trunk_name = "trunk";
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0) trunk_name = s.name;
  }
  char line[400];
  auto row = [&](int f, const std::string& leg, const std::string& segment, const BodyEnergy& e,
                 const std::string& joint, double torque_n_mm, double power_mw) {
    std::snprintf(line, sizeof line, "%d,%.6f,%s,%s,%.5f,%.5f,%.5f,%.5f,%s,%.4f,%.4f\n", f,
                  fit.time_s[f], leg.c_str(), segment.c_str(), e.kinetic_translational_j * kJToMj,
                  e.kinetic_rotational_j * kJToMj, e.Kinetic() * kJToMj, e.potential_j * kJToMj,
                  joint.c_str(), torque_n_mm, power_mw);
    out += line;
  };
  const DhChain& chain = subject.chain;
  for (std::size_t f = 0; f < energy.energetics.frames.size(); ++f) {
    const FrameEnergetics& fe = energy.energetics.frames[f];
    row(static_cast<int>(f), "", trunk_name, fe.trunk, "", kNaN, kNaN);
    for (std::size_t l = 0; l < fit.legs.size(); ++l) {
      for (const SegmentSpec* s : segments) {
        // The segment hangs on its proximal joint's frame; that joint's torque and power.
        const int joint = chain.JointOfFrame(s->frame);
        const double torque = joint >= 0 ? fe.tau_n_m[l][joint] * 1e3 : kNaN;
        const double power = joint >= 0 ? fe.power_w[l][joint] * kWToMw : kNaN;
        row(static_cast<int>(f), fit.legs[l].leg, s->name, fe.legs[l][s->frame],
            joint >= 0 ? chain.Rows()[s->frame - 1].name : "", torque, power);
      }
    }
  }
  return out;
}

nlohmann::json EnergyJson(const TrialEnergy& e) {
  nlohmann::json j = {
      {"mean_kinetic_energy_mj", e.mean_kinetic_j * kJToMj},
      {"mechanical_power_mw", NumberOrNull(e.mechanical_power_w * kWToMw)},
      {"mechanical_power_sd_mw", NumberOrNull(e.mechanical_power_sd_w * kWToMw)},
      {"positive_work_per_stride_mj", nlohmann::json::array()},
      {"contact_time_s", NumberOrNull(e.contact_time_s > 0 ? e.contact_time_s : kNaN)},
      {"metabolic_power_w", NumberOrNull(e.metabolic_power_w)},
      {"efficiency", NumberOrNull(e.efficiency_percent)},
      {"efficiency_unit", "%"},
      {"smoother",
       {{"method", "savitzky_golay"},
        {"window_frames", e.smoother_window},
        {"cutoff_hz", e.smoother_cutoff_hz}}},
      {"definitions",
       "kinetic energy: trunk and both legs (translational + rotational), mean over the frames; "
       "positive work: the sum of positive increments of whole-body KE + PE between frames from "
       "a touchdown to the next touchdown of the same foot; mechanical power: that work ÷ the "
       "stride's duration, mean over strides; metabolic power: Roberts et al. 1998 (eq. 9) with "
       "the measured contact time; efficiency: mechanical ÷ metabolic, %"}};
  for (double w : e.stride_work_j) j["positive_work_per_stride_mj"].push_back(w * kJToMj);
  return j;
}

}  // namespace gaitkit
