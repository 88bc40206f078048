#pragma once

// summary.json (DESIGN.md §4), built from the stages' structs: nothing is read back from
// another output's JSON. Also the quality warnings that only the whole trial can give.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitkit/pipeline/trial_results.h"

namespace gaitkit {

// What summary.json records about where the trial came from.
struct SummarySources {
  std::filesystem::path subject, video, markers;  // markers: the markers.csv the fit read
  std::filesystem::path camera, plane;  // the calibration files (the report shows their quality)
};

// Warnings for a tracked fraction under 60 %, a fit RMS over 3 × the markers' sigma and a leg
// bridged in over 20 % of its frames.
std::vector<std::string> TrialQualityWarnings(const Subject& subject, double tracked_fraction,
                                              const TrialFit& fit);

// The summary object; `results` must hold the fit, gait and energy stages (and the track
// stage for a video). `warnings` are all of the trial's, in stage order.
// track.json: the report of a tracking run.
nlohmann::json TrackJson(const std::filesystem::path& video, const TrackReport& report);

nlohmann::json TrialSummaryJson(const TrialResults& results, const SummarySources& sources,
                                double tracked_fraction,
                                const std::vector<std::string>& warnings);

}  // namespace gaitkit
