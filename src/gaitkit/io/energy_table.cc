#include "gaitkit/io/energy_table.h"

#include <limits>

#include "gaitkit/util/csv_writer.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

std::string EnergyCsv(const Subject& subject, const TrialFit& fit, const TrialEnergy& energy) {
  CsvWriter csv(
      "frame,time_s,leg,segment,kinetic_translational_mj,kinetic_rotational_mj,kinetic_mj,"
      "potential_mj,joint,torque_n_mm,power_mw");
  const std::vector<const SegmentSpec*> segments = LegSegments(subject);
  std::string trunk_name = "trunk";
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0) trunk_name = s.name;
  }
  auto row = [&](int f, const std::string& leg, const std::string& segment, const BodyEnergy& e,
                 const std::string& joint, double torque_n_mm, double power_mw) {
    csv.Int(f).Fixed(fit.time_s[f], 6).Text(leg).Text(segment);
    csv.Fixed(e.kinetic_translational_j * kJToMj, 5).Fixed(e.kinetic_rotational_j * kJToMj, 5);
    csv.Fixed(e.Kinetic() * kJToMj, 5).Fixed(e.potential_j * kJToMj, 5);
    csv.Text(joint).Fixed(torque_n_mm, 4).Fixed(power_mw, 4).EndRow();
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
  return csv.Take();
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
