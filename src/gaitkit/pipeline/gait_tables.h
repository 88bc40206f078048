#pragma once

// The gait stage of a Subject: gait/trial_gait.h with the subject file's markers and
// gait_events options, and its tables (io/gait_tables.h).

#include <vector>

#include "gaitkit/gait/treadmill.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/gait/trial_gait.h"
#include "gaitkit/io/gait_tables.h"
#include "gaitkit/pipeline/trial_fit.h"

namespace gaitkit {

inline GaitInput GaitInputFromFit(const Subject& subject, const TrialFit& fit,
                                  const std::vector<MarkerRow>* rows = nullptr) {
  return GaitInputFromFit(subject.markers, fit, rows);
}

// On a treadmill (gait/treadmill.h: detected, or stated in `treadmill`) the paths go to the
// belt frame first; `treadmill_out` receives the estimate.
inline GaitAnalysis AnalyseTrialGait(const Subject& subject, const std::vector<MarkerRow>& rows,
                                     const TrialFit& fit, GaitInput* input = nullptr,
                                     const TreadmillOptions& treadmill = {},
                                     TreadmillEstimate* treadmill_out = nullptr) {
  return AnalyseTrialGait(subject.markers, subject.contact, subject.floor_line,
                          subject.plausibility, rows, fit, input, treadmill, treadmill_out);
}

}  // namespace gaitkit
