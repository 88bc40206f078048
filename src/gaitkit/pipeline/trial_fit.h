#pragma once

// `gaitkit fit`: markers.csv (ours, from `gaitkit track` or synth's truth) to joints.csv and
// fit.json. The direction of travel is read off the markers' mean forward motion; plane
// coordinates turn into the sagittal frame (mirrored for a subject walking right to left,
// DESIGN.md §2); each leg is fitted over the whole trial (fit/leg_fit.h); where a leg's own
// hip marker is hidden, the other leg's hip marker stands in for it (one pelvis: the hips
// coincide in the sagittal plane), with a looser sigma. Contacts are the gait stage's
// (pipeline/gait_tables.h), found once on the levelled foot paths.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/fit/leg_fit.h"
#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

struct TrialFit {
  bool right_to_left = false;
  std::vector<double> time_s;
  std::vector<LegFitResult> legs;  // in the subject's leg order
  std::vector<std::string> warnings;
};

// Throws Error naming the marker for a row whose marker the subject does not have, and for
// too few frames.
TrialFit FitTrial(const Subject& subject, const std::vector<MarkerRow>& rows,
                  const LegFitOptions& options);

// joints.csv's rows; `contacts` (one per leg, the gait stage's) give the `contact` column.
std::vector<JointRow> TrialJointRows(const TrialFit& fit,
                                     const std::vector<ContactEvents>& contacts);
nlohmann::json TrialFitJson(const Subject& subject, const TrialFit& fit);

// Frames per second from the trial's time stamps (0 for fewer than 2 frames).
double TrialFrameRate(const TrialFit& fit);
// The RMS over every marker residual of all legs, mm (0 without residuals).
double TrialFitRmsMm(const TrialFit& fit);
// {"link_lengths_mm": {segment: mm}, "link_lengths_sd_mm": {segment: mm or null}} of one leg.
nlohmann::json LinkLengthsJson(const Subject& subject, const LegFitResult& leg);

// The range of the fitted knee (θ3) and ankle (θ4) angles over the trial's frames, per leg.
struct JointAngleRange {
  std::string leg;
  double knee_min_deg = 0, knee_max_deg = 0, ankle_min_deg = 0, ankle_max_deg = 0;
};
std::vector<JointAngleRange> JointAngleRanges(const TrialFit& fit);

}  // namespace gaitkit
