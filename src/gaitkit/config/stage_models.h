#pragma once

// What each stage needs of the subject file, as the stage's own plain model struct, so the
// stage layers (track/, fit/, gait/) need not know the Subject and config/ may sit above them.

#include <string>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/dynamics/trial_energy.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/track/track_video.h"

namespace gaitkit {

// The names of the three fitted links: the subject's leg segments in chain order (a subject
// without a segment entry for a link gets the link's row name).
std::vector<std::string> LinkNames(const Subject& subject);

TrialFitModel TrialFitModelOf(const Subject& subject);

// The markers, their lateral offsets (MarkerLateralOffsetM), the chain and the tag detector
// settings the frame loop needs.
TrackModel TrackModelOf(const Subject& subject);

// One leg model per fitted leg with that leg's fitted link lengths (the inertia model
// rescales the segments' mass properties with them), the smoother, eq. 9's coefficient and
// weight, and the segment names.
TrialEnergyModel TrialEnergyModelOf(const Subject& subject, const TrialFit& fit);

}  // namespace gaitkit
