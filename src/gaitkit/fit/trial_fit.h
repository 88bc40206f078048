#pragma once

// The fit stage over a whole trial: markers (plane mm, from `gaitkit track`, an importer or
// synth's truth) to each leg's link lengths and joint angles per frame. The direction of
// travel is read off the markers' mean forward motion; plane coordinates turn into the
// sagittal frame (mirrored for a subject walking right to left, DESIGN.md §2); each leg is
// fitted over the whole trial (fit/leg_fit.h); where a leg's own hip marker is hidden, the
// other leg's hip marker stands in for it (one pelvis: the hips coincide in the sagittal
// plane), with a looser sigma. Contacts are not the fit's: the gait stage finds them once, on
// the levelled foot paths. The stage takes what it needs of the subject file as a plain
// TrialFitModel (config/stage_models.h builds it from a Subject), so fit/ sits below config/.

#include <array>
#include <string>
#include <vector>

#include "gaitkit/fit/leg_fit.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"
#include "gaitkit/track/marker_row.h"

namespace gaitkit {

// What the trial fit needs of the subject file.
struct TrialFitModel {
  std::string source;  // the subject file, named in messages
  DhChain chain;
  std::vector<LegSpec> legs;
  std::vector<MarkerSpec> markers;
  std::array<std::string, 3> link_names;  // the three fitted links, proximal to distal
  // On a treadmill, the feet's common velocity along plane X (m/s; gait/treadmill.h's
  // MarkerBeltVelocity), else 0: it gives the direction of travel when the markers barely move.
  double belt_velocity_m_s = 0;
};

struct TrialFit {
  bool right_to_left = false;
  std::vector<double> time_s;
  std::vector<LegFitResult> legs;  // in the model's leg order
  std::vector<std::string> warnings;
};

// Throws Error naming the marker for a row whose marker the model does not have, and for
// too few frames.
TrialFit FitTrial(const TrialFitModel& model, const std::vector<MarkerRow>& rows,
                  const LegFitOptions& options);

// Frames per second from the trial's time stamps (0 for fewer than 2 frames).
double TrialFrameRate(const TrialFit& fit);
// The RMS over every marker residual of all legs, mm (0 without residuals).
double TrialFitRmsMm(const TrialFit& fit);

// The range of the fitted knee (θ3) and ankle (θ4) angles, each over the frames whose own
// markers determined that angle (LegFitResult::angle_bridged false), per leg, and the share of
// frames whose pose was bridged (LegFitResult::bridged).
struct JointAngleRange {
  std::string leg;
  double knee_min_deg = 0, knee_max_deg = 0, ankle_min_deg = 0, ankle_max_deg = 0;
  bool observed = false;  // both angles observed in some frame (else a range is meaningless)
  bool knee_observed = false, ankle_observed = false;  // each on its own
  double bridged_fraction = 0;
};
std::vector<JointAngleRange> JointAngleRanges(const TrialFit& fit);

}  // namespace gaitkit
