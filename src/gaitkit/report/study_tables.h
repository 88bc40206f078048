#pragma once

// The study step's tables: every trial of a study.csv gathered from its output folder
// (OUT/trials/<id>/summary.json and the workflow's status.json) into study/trials.csv, and
// the means, SD and 95 % intervals per subject and per free column (bird, condition, ...)
// into study/summary.csv. Values are copied from summary.json unchanged, in its units.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/io/study_manifest.h"

namespace gaitkit {

struct StudyTrialResult {
  StudyTrial trial;
  std::filesystem::path dir;       // OUT/trials/<id>
  std::string status;              // ok | failed | not run
  std::string error;               // why it failed (gaitkit run's message)
  nlohmann::json summary;          // summary.json, when ok
  std::vector<std::string> flags;  // summary.json's quality.warnings plus the study's notes

  bool Flagged() const { return status != "ok" || !flags.empty(); }
};

// One column of trials.csv: its name and where it sits in summary.json.
struct StudyColumn {
  std::string name;
  nlohmann::json::json_pointer pointer;
};

// Reads each trial's status.json and summary.json under `out_dir`/trials/<id>. A trial whose
// folder holds neither is "not run". Never throws for one trial's bad files: they become its
// error.
std::vector<StudyTrialResult> GatherStudyResults(const StudyManifest& manifest,
                                                 const std::filesystem::path& out_dir);

// The numeric columns, in order: Table 1, the gait means, per-leg link lengths and angle
// ranges (from the trials' summaries, so a robot's and a dove's segments both appear),
// energy, quality.
std::vector<StudyColumn> StudyNumericColumns(const std::vector<StudyTrialResult>& results);

// trial,line,status,flagged,<free columns>,subject,source,treadmill,<numeric columns>,flags,error
std::string StudyTrialsCsv(const StudyManifest& manifest,
                           const std::vector<StudyTrialResult>& results);

// group_by,group,quantity,n,mean,sd,ci95_half_width,ci95_low,ci95_high: over the trials
// whose status is ok, grouped by `all`, by `subject` (the subject file's name) and by each
// free column. SD is the sample SD (n − 1); the interval is the mean ± Student's t (n − 1
// dof) × SD/√n. Both are empty for n < 2.
std::string StudySummaryCsv(const StudyManifest& manifest,
                            const std::vector<StudyTrialResult>& results);

// line,column,column_name,trial,message: the manifest rows that could not run, then the
// trials that failed.
std::string StudyErrorsCsv(const StudyManifest& manifest,
                           const std::vector<StudyTrialResult>& results);

// The value of `column` in a summary (NaN when missing or not a number).
double StudyValue(const nlohmann::json& summary, const StudyColumn& column);

// "dove" for ".../pipelines/dove.yaml".
std::string StudySubjectName(const StudyTrial& trial);

}  // namespace gaitkit
