#include "gaitkit/pipeline/gait_tables.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

std::string Num(double v, int decimals) {
  if (std::isnan(v)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

// `key` and `key_sd` (the unit suffix before `_sd`: stride_length_mm, stride_length_sd_mm).
void Put(nlohmann::json& j, const std::string& name, const std::string& unit, const MeanSd& m,
         double scale) {
  const std::string suffix = unit.empty() ? "" : "_" + unit;
  j[name + suffix] = NumberOrNull(m.mean * scale);
  j[name + "_sd" + suffix] = NumberOrNull(m.sd * scale);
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
    "stride / its duration; means and SDs (n - 1) over whole strides of all legs, partial or "
    "unobserved strides dropped; table1 follows the source paper: step length = stride length, "
    "step frequency = stride frequency, step velocity = their product";

GaitInput GaitInputFromFit(const Subject& subject, const TrialFit& fit,
                           const std::vector<MarkerRow>* rows) {
  GaitInput in;
  in.time_s = fit.time_s;
  in.right_to_left = fit.right_to_left;
  const int n = static_cast<int>(fit.time_s.size());
  for (const LegFitResult& leg : fit.legs) {
    LegTrack t;
    t.name = leg.leg;
    t.foot_m = leg.foot_m;
    t.hip_m = leg.hip_m;
    t.q_rad = leg.q;
    if (rows) {
      std::string distal;
      int distal_frame = -1;
      for (const MarkerSpec& m : subject.markers) {
        if (m.leg == leg.leg && m.frame > distal_frame) distal_frame = m.frame, distal = m.name;
      }
      t.observed.assign(n, false);
      for (const MarkerRow& r : *rows) {
        if (r.marker == distal && r.visible && r.frame >= 0 && r.frame < n)
          t.observed[r.frame] = true;
      }
    }
    in.legs.push_back(std::move(t));
  }
  return in;
}

GaitAnalysis AnalyseTrialGait(const Subject& subject, const std::vector<MarkerRow>& rows,
                              TrialFit* fit, GaitInput* input,
                              const TreadmillOptions& treadmill,
                              TreadmillEstimate* treadmill_out) {
  GaitOptions options;
  options.contact = subject.contact;
  GaitInput built = GaitInputFromFit(subject, *fit, &rows);
  TreadmillEstimate belt = EstimateTreadmill(built, treadmill);
  built = ToBeltFrame(built, belt);
  GaitAnalysis gait = AnalyseGait(built, options);
  gait.warnings.insert(gait.warnings.begin(), belt.warnings.begin(), belt.warnings.end());
  if (input) *input = std::move(built);
  if (treadmill_out) *treadmill_out = std::move(belt);
  for (std::size_t l = 0; l < fit->legs.size(); ++l) fit->contacts[l] = gait.legs[l].contacts;
  return gait;
}

std::string StridesCsv(const GaitAnalysis& a) {
  std::string out = std::string(kStridesCsvHeader) + "\n";
  for (const Stride& s : a.strides) {
    out += a.legs[s.leg].name + "," + std::to_string(s.index) + "," + Num(s.touchdown_s, 5) + "," +
           Num(s.liftoff_s, 5) + "," + Num(s.next_touchdown_s, 5) + "," +
           Num(s.length_m * kMToMm, 3) + "," + Num(s.duration_s, 5) + "," + Num(s.frequency_hz, 4) +
           "," + Num(s.stance_s, 5) + "," + Num(s.swing_s, 5) + "," + Num(s.duty_factor, 4) + "," +
           Num(s.double_support_fraction, 4) + "," + Num(s.velocity_m_s * kMToMm, 2) + "," +
           Num(s.footprint_x_m * kMToMm, 3) + "," + Num(s.next_footprint_x_m * kMToMm, 3) + "\n";
  }
  return out;
}

std::string CyclesCsv(const std::vector<CycleCurves>& curves) {
  std::string out = std::string(kCyclesCsvHeader) + "\n";
  for (const CycleCurves& c : curves) {
    if (c.strides == 0) continue;
    for (int i = 0; i < kCycleSamples; ++i) {
      out += std::to_string(i) + "," + c.leg;
      for (int j = 0; j < 3; ++j) {
        out +=
            "," + Num(c.mean_rad[j][i] * kRadToDeg, 3) + "," + Num(c.sd_rad[j][i] * kRadToDeg, 3);
      }
      out += "," + std::to_string(c.strides) + "\n";
    }
  }
  return out;
}

nlohmann::json GaitSummaryJson(const GaitAnalysis& a, const Table1Row& t) {
  nlohmann::json gait = SummaryJson(a.summary);
  gait["direction"] = a.summary.direction;
  gait["velocity_over_whole_strides"] = a.summary.velocity_over_whole_strides;
  gait["dropped_strides"] = a.dropped_strides;
  gait["floor"] = {{"tilt_deg", a.floor.TiltRad() * kRadToDeg},
                   {"tilt_sd_deg", a.floor.tilt_sd_rad * kRadToDeg},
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
  nlohmann::json table1 = {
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
  return {{"gait", gait}, {"table1", table1}};
}

}  // namespace gaitkit
