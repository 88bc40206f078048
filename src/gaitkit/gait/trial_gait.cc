#include "gaitkit/gait/trial_gait.h"

namespace gaitkit {

GaitInput GaitInputFromFit(const std::vector<MarkerSpec>& markers, const TrialFit& fit,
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
    if (leg.hip_bridged.size() == static_cast<std::size_t>(n)) {
      t.hip_observed.resize(n);
      for (int k = 0; k < n; ++k) t.hip_observed[k] = !leg.hip_bridged[k];
    }
    // Angles the fit's prior bridged (the frame's markers did not determine them) are not
    // observations; per angle where the fit says which, else the whole frame.
    if (leg.angle_bridged.size() == static_cast<std::size_t>(n)) {
      t.angles_observed.resize(n);
      for (int k = 0; k < n; ++k) {
        for (int j = 0; j < 3; ++j) t.angles_observed[k][j] = !leg.angle_bridged[k][j];
      }
    } else if (leg.bridged.size() == static_cast<std::size_t>(n)) {
      t.angles_observed.resize(n);
      for (int k = 0; k < n; ++k) t.angles_observed[k].fill(!leg.bridged[k]);
    }
    if (rows) {
      std::string distal;
      int distal_frame = -1;
      for (const MarkerSpec& m : markers) {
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

GaitAnalysis AnalyseTrialGait(const std::vector<MarkerSpec>& markers,
                              const ContactOptions& contact, const FloorLineOptions& floor,
                              const PlausibilityOptions& plausibility,
                              const std::vector<MarkerRow>& rows, const TrialFit& fit,
                              GaitInput* input, const TreadmillOptions& treadmill,
                              TreadmillEstimate* treadmill_out) {
  GaitOptions options;
  options.contact = contact;
  options.floor = floor;
  options.plausibility = plausibility;
  GaitInput built = GaitInputFromFit(markers, fit, &rows);
  TreadmillEstimate belt = EstimateTreadmill(built, treadmill);
  built = ToBeltFrame(built, belt);
  GaitAnalysis gait = AnalyseGait(built, options);
  gait.warnings.insert(gait.warnings.begin(), belt.warnings.begin(), belt.warnings.end());
  if (input) *input = std::move(built);
  if (treadmill_out) *treadmill_out = std::move(belt);
  return gait;
}

std::vector<ContactEvents> GaitContacts(const GaitAnalysis& analysis) {
  std::vector<ContactEvents> contacts;
  for (const LegGait& leg : analysis.legs) contacts.push_back(leg.contacts);
  return contacts;
}

}  // namespace gaitkit
