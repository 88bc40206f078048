#pragma once

// study/report.html: one self-contained page (opens offline from the file) for a whole study:
// the manifest rows that could not run and the failed or flagged trials first, then every
// trial side by side (Table 1, duty factor, link lengths, energy, quality), and the mean
// angle cycles (hip, knee, ankle vs % of stride, from each trial's cycles.csv) overlaid per
// condition (the `condition` column when the manifest has one, else the subject).

#include <string>
#include <vector>

#include "gaitkit/report/study_tables.h"

namespace gaitkit {

std::string StudyReportHtml(const StudyManifest& manifest,
                            const std::vector<StudyTrialResult>& results);

}  // namespace gaitkit
