#pragma once

// The fit stage of a Subject: fit/trial_fit.h with the subject file's model
// (config/stage_models.h), and its tables (io/fit_tables.h).

#include <vector>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/io/fit_tables.h"

namespace gaitkit {

inline TrialFit FitTrial(const Subject& subject, const std::vector<MarkerRow>& rows,
                         const LegFitOptions& options) {
  return FitTrial(TrialFitModelOf(subject), rows, options);
}

}  // namespace gaitkit
