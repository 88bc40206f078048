#pragma once

// The fit stage of a Subject: fit/trial_fit.h with the subject file's model
// (config/stage_models.h), and its tables (io/fit_tables.h).

#include <vector>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/gait/treadmill.h"
#include "gaitkit/io/fit_tables.h"

namespace gaitkit {

inline TrialFit FitTrial(const Subject& subject, const std::vector<MarkerRow>& rows,
                         const LegFitOptions& options) {
  TrialFitModel model = TrialFitModelOf(subject);
  model.belt_velocity_m_s = MarkerBeltVelocity(subject.chain, subject.markers, rows);
  return FitTrial(model, rows, options);
}

}  // namespace gaitkit
