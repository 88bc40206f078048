#include "gaitkit/io/gait_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "gaitkit/util/csv_writer.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// `key` and `key_sd` (the unit suffix before `_sd`: stride_length_mm, stride_length_sd_mm).
void Put(nlohmann::json& j, const std::string& name, const std::string& unit, const MeanSd& m,
         double scale) {
  const std::string suffix = unit.empty() ? "" : "_" + unit;
  j[name + suffix] = NumberOrNull(m.mean * scale);
  j[name + "_sd" + suffix] = NumberOrNull(m.sd * scale);
  j[name + "_se" + suffix] = NumberOrNull(m.se * scale);
  j[name + "_ci95" + suffix] = NumberOrNull(m.ci95 * scale);
}

nlohmann::json SummaryJson(const GaitSummary& s) {
  nlohmann::json j;
  Put(j, "stride_length", "mm", s.stride_length_m, kMToMm);
  Put(j, "step_length", "mm", s.step_length_m, kMToMm);
  Put(j, "stride_frequency", "hz", s.stride_frequency_hz, 1);
  Put(j, "stride_duration", "s", s.stride_duration_s, 1);
  Put(j, "stance", "s", s.stance_s, 1);
  Put(j, "swing", "s", s.swing_s, 1);
  Put(j, "step_duration", "s", s.step_duration_s, 1);
  Put(j, "velocity", "mm_s", s.velocity_m_s, kMToMm);
  Put(j, "duty_factor", "", s.duty_factor, 1);
  Put(j, "double_support_fraction", "", s.double_support_fraction, 1);
  j["strides"] = s.strides;
  j["steps"] = s.step_length_m.n;
  return j;
}

}  // namespace

const char* const kGaitDefinitions =
    "contact: the foot within a height of the levelled floor line and slower than a speed "
    "(hysteresis, minimum phase); touchdown and lift-off where its height rejoins or leaves "
    "the stance level, from the square root of the height extrapolated to zero between "
    "frames; the floor line is fitted through the still footprints of all feet and its tilt "
    "reported; stride: touchdown to the next touchdown of the same foot; stride length: forward "
    "distance "
    "between the footprints (median stance positions) of those two stances, along the levelled "
    "floor; stride frequency: 1 / mean stride duration; step: touchdown of one foot to the next "
    "touchdown of the other foot, step length the forward distance between their footprints; "
    "duty factor: stance time / stride time; double support: the part of a stride with this "
    "foot and another foot down; velocity: the hip's forward displacement over each whole "
    "stride / its duration, from hips the markers placed at both touchdowns (a stride whose "
    "hip was bridged there has none); means and SDs (n - 1) over whole strides of all legs, partial or "
    "unobserved strides dropped; table1 follows the source paper: step length = stride length, "
    "step frequency = stride frequency, step velocity = their product";

std::string StridesCsv(const GaitAnalysis& a) {
  CsvWriter csv(kStridesCsvHeader);
  std::vector<Stride> all = a.strides;
  all.insert(all.end(), a.kept_out.begin(), a.kept_out.end());
  std::stable_sort(all.begin(), all.end(), [](const Stride& x, const Stride& y) {
    return x.leg != y.leg ? x.leg < y.leg : x.index < y.index;
  });
  for (const Stride& s : all) {
    csv.Text(a.legs[s.leg].name).Int(s.index);
    csv.FixedOrEmpty(s.touchdown_s, 5).FixedOrEmpty(s.liftoff_s, 5);
    csv.FixedOrEmpty(s.next_touchdown_s, 5).FixedOrEmpty(s.length_m * kMToMm, 3);
    csv.FixedOrEmpty(s.duration_s, 5).FixedOrEmpty(s.frequency_hz, 4);
    csv.FixedOrEmpty(s.stance_s, 5).FixedOrEmpty(s.swing_s, 5).FixedOrEmpty(s.duty_factor, 4);
    csv.FixedOrEmpty(s.double_support_fraction, 4).FixedOrEmpty(s.velocity_m_s * kMToMm, 2);
    csv.FixedOrEmpty(s.footprint_x_m * kMToMm, 3).FixedOrEmpty(s.next_footprint_x_m * kMToMm, 3);
    csv.Quoted(s.status).EndRow();  // a reason may hold commas
  }
  return csv.Take();
}

std::string CyclesCsv(const std::vector<CycleCurves>& curves) {
  CsvWriter csv(kCyclesCsvHeader);
  for (const CycleCurves& c : curves) {
    if (c.strides == 0) continue;
    for (int i = 0; i < kCycleSamples; ++i) {
      csv.Int(i).Text(c.leg);
      for (int j = 0; j < 3; ++j) {
        csv.FixedOrEmpty(c.mean_rad[j][i] * kRadToDeg, 3);
        csv.FixedOrEmpty(c.sd_rad[j][i] * kRadToDeg, 3);
      }
      csv.Int(c.strides).EndRow();
    }
  }
  return csv.Take();
}

nlohmann::json GaitSummaryJson(const GaitAnalysis& a, const Table1Row& t) {
  return {{"gait", GaitJson(a)}, {"table1", Table1Json(t)}};
}

nlohmann::json GaitJson(const GaitAnalysis& a) {
  nlohmann::json gait = SummaryJson(a.summary);
  gait["direction"] = a.summary.direction;
  gait["velocity_over_whole_strides"] = a.summary.velocity_over_whole_strides;
  gait["dropped_strides"] = a.dropped_strides;
  gait["kept_out_strides"] = a.kept_out.size();
  gait["floor"] = {{"tilt_deg", a.floor.TiltRad() * kRadToDeg},
                   {"tilt_sd_deg", NumberOrNull(a.floor.tilt_sd_rad * kRadToDeg)},
                   {"determined", a.floor.determined},
                   {"footprints", a.floor.footprints},
                   {"dropped_footprints", a.floor.dropped},
                   {"rms_mm", a.floor.rms_m * kMToMm},
                   {"note", a.floor.note}};
  for (const LegGait& leg : a.legs) {
    nlohmann::json l = SummaryJson(leg.summary);
    l.erase("step_length_mm");
    l.erase("step_length_sd_mm");
    l.erase("step_duration_s");
    l.erase("step_duration_sd_s");
    l.erase("steps");
    l["touchdowns"] = leg.contacts.touchdown_s.size();
    l["liftoffs"] = leg.contacts.liftoff_s.size();
    l["status"] = leg.status;
    gait["legs"][leg.name] = l;
  }
  gait["warnings"] = a.warnings;
  gait["definitions"] = kGaitDefinitions;
  return gait;
}

nlohmann::json Table1Json(const Table1Row& t) {
  return {
      {"step_length_mm", NumberOrNull(t.step_length_m * kMToMm)},
      {"step_length_sd_mm", NumberOrNull(t.step_length_sd_m * kMToMm)},
      {"step_frequency_hz", NumberOrNull(t.step_frequency_hz)},
      {"step_frequency_sd_hz", NumberOrNull(t.step_frequency_sd_hz)},
      {"step_velocity_mm_s", NumberOrNull(t.step_velocity_m_s * kMToMm)},
      {"step_velocity_sd_mm_s", NumberOrNull(t.step_velocity_sd_m_s * kMToMm)},
      {"mass_g", NumberOrNull(t.mass_kg * kKgToG)},
      {"strides", t.strides},
      {"definitions",
       "the source paper's Table 1: step length = stride length (its complete step), step "
       "frequency = stride frequency, step velocity = step length x step frequency; mass from "
       "the subject file"}};
}

}  // namespace gaitkit
