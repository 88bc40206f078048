#include "gaitkit/io/fit_tables.h"

#include <algorithm>
#include <cmath>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {

std::vector<JointRow> TrialJointRows(const TrialFit& fit,
                                     const std::vector<ContactEvents>& contacts) {
  Check(contacts.size() == fit.legs.size(), "joints.csv: one contact series per leg is needed");
  std::vector<JointRow> rows;
  for (std::size_t f = 0; f < fit.time_s.size(); ++f) {
    for (std::size_t l = 0; l < fit.legs.size(); ++l) {
      const LegFitResult& leg = fit.legs[l];
      const double residual = leg.residual_m[f];
      JointRow r{static_cast<int>(f),
                 fit.time_s[f],
                 leg.leg,
                 leg.q[f][0] * kRadToDeg,
                 leg.q[f][1] * kRadToDeg,
                 leg.q[f][2] * kRadToDeg,
                 leg.hip_m[f].x() * kMToMm,
                 leg.hip_m[f].y() * kMToMm,
                 leg.foot_m[f].x() * kMToMm,
                 leg.foot_m[f].y() * kMToMm,
                 static_cast<bool>(contacts[l].contact[f]),
                 std::isnan(residual) ? std::nan("") : residual * kMToMm,
                 static_cast<bool>(leg.bridged[f])};
      r.hip_sd_deg = leg.q_sd[f][0] * kRadToDeg;
      r.knee_sd_deg = leg.q_sd[f][1] * kRadToDeg;
      r.ankle_sd_deg = leg.q_sd[f][2] * kRadToDeg;
      rows.push_back(r);
    }
  }
  return rows;
}

nlohmann::json LinkLengthsJson(const Subject& subject, const LegFitResult& leg) {
  const std::vector<std::string> names = LinkNames(subject);
  nlohmann::json l;
  for (int s = 0; s < 3; ++s) {
    l["link_lengths_mm"][names[s]] = leg.link_lengths_m[s] * kMToMm;
    l["link_lengths_sd_mm"][names[s]] = NumberOrNull(leg.link_lengths_sd_m[s] * kMToMm);
  }
  return l;
}

nlohmann::json TrialFitJson(const Subject& subject, const TrialFit& fit) {
  nlohmann::json j;
  j["direction"] = fit.right_to_left ? "left" : "right";
  j["frames"] = fit.time_s.size();
  const char* joints[3] = {"hip", "knee", "ankle"};
  const std::vector<std::string> names = LinkNames(subject);
  for (const LegFitResult& leg : fit.legs) {
    nlohmann::json l = LinkLengthsJson(subject, leg);
    for (int s = 0; s < 3; ++s) {
      l["link_lengths_status"][names[s]] =
          leg.length_notes[s].empty() ? std::string("fitted") : leg.length_notes[s];
    }
    l["fit_rms_mm"] = leg.rms_m * kMToMm;
    l["marker_residuals"] = leg.num_markers;
    l["frame_residual_median_mm"] = NumberOrNull(leg.residual_median_m * kMToMm);
    l["frames_with_high_residual"] = leg.high_residual_frames;
    l["gross_errors_rejected"] = leg.rejected_markers.size();
    int bridged = 0;
    for (bool b : leg.bridged) bridged += b;
    l["bridged_frames"] = bridged;
    // The angles' typical sd on frames where every marker was seen, and inside gaps.
    for (int q = 0; q < 3; ++q) {
      std::vector<double> seen, gap;
      for (std::size_t f = 0; f < leg.q_sd.size(); ++f) {
        const double sd = leg.q_sd[f][q] * kRadToDeg;
        if (std::isfinite(sd)) (leg.bridged[f] ? gap : seen).push_back(sd);
      }
      l["angle_sd_median_deg"][joints[q]] = {{"seen", NumberOrNull(UpperMedian(seen))},
                                             {"bridged", NumberOrNull(UpperMedian(gap))}};
    }
    if (!leg.covariance_note.empty()) l["covariance"] = leg.covariance_note;
    l["solver"] = {{"iterations", leg.iterations},
                   {"converged", leg.converged},
                   {"summary", leg.solver_summary}};
    j["legs"][leg.leg] = l;
  }
  j["fit_rms_mm"] = TrialFitRmsMm(fit);
  j["subject"] = subject.file;
  j["warnings"] = fit.warnings;
  j["units"] =
      "lengths mm; joints.csv angles are the DH joint variables θ2-θ4 in degrees, *_sd_deg their "
      "standard deviations; positions in the sagittal frame; fit_residual_mm is the frame's RMS "
      "marker residual; fit_rms_mm is over every marker residual (per leg, and of both legs); "
      "frames_with_high_residual: frames with a marker rejected as a gross error, or a frame "
      "residual above 3× the leg's median frame residual (and above the marker sigma)";
  return j;
}

}  // namespace gaitkit
