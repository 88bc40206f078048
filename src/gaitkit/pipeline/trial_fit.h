#pragma once

// `gaitkit fit`: markers.csv (ours, from `gaitkit track` or synth's truth) to joints.csv and
// fit.json. The direction of travel is read off the markers' mean forward motion; plane
// coordinates turn into the sagittal frame (mirrored for a subject walking right to left,
// DESIGN.md §2); each leg is fitted over the whole trial (fit/leg_fit.h); where a leg's own
// hip marker is hidden, the other leg's hip marker stands in for it (one pelvis: the hips
// coincide in the sagittal plane), with a looser sigma; contacts come from the fitted foot.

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
  // Per leg: a first estimate on the fitted (unlevelled) foot path; the gait stage
  // (AnalyseTrialGait in gait_tables.h) replaces it with its levelled, refined events, which
  // RunFit and `gaitkit run` write.
  std::vector<ContactEvents> contacts;
  std::vector<std::string> warnings;
};

// Throws Error naming the marker for a row whose marker the subject does not have, and for
// too few frames.
TrialFit FitTrial(const Subject& subject, const std::vector<MarkerRow>& rows,
                  const LegFitOptions& options);

std::vector<JointRow> TrialJointRows(const TrialFit& fit);
nlohmann::json TrialFitJson(const Subject& subject, const TrialFit& fit);

// Reads markers, fits, writes joints.csv and fit.json into out_dir (atomically, never over
// existing files unless `force`).
TrialFit RunFit(const Subject& subject, const std::filesystem::path& markers_csv,
                const std::filesystem::path& out_dir, bool force);
// The same from rows read elsewhere (an importer: DeepLabCut, DLTdv).
TrialFit RunFit(const Subject& subject, const std::vector<MarkerRow>& rows,
                const std::filesystem::path& out_dir, bool force);

}  // namespace gaitkit
