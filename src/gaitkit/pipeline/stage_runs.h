#pragma once

// The stages run as their own commands, each writing through the output registry
// (pipeline/output_registry.h: whole-folder atomic; never over existing files unless `force`).
// `gaitkit track`: the track stage → markers.csv and track.json.
// `gaitkit fit`: markers → the fit stage → the gait stage (for joints.csv's `contact` column,
// found once on the levelled foot paths) → joints.csv and fit.json.

#include <filesystem>
#include <string>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/gait/stride_analysis.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/io/marker_source.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/track/track_video.h"

namespace gaitkit {

// TrackVideo, then markers.csv and track.json into out_dir.
TrackReport RunTrack(const Subject& subject, const WalkingPlane& plane,
                     const std::filesystem::path& video, const std::filesystem::path& out_dir,
                     bool force);

struct FitRun {
  TrialFit fit;
  GaitAnalysis gait;               // its legs[l].contacts are joints.csv's
  std::vector<std::string> files;  // written, in order
};

// Reads our markers.csv, fits, writes joints.csv and fit.json into out_dir.
FitRun RunFit(const Subject& subject, const std::filesystem::path& markers_csv,
              const std::filesystem::path& out_dir, bool force);
// The same from rows read elsewhere; with `write_markers` they are also written as
// out_dir/markers.csv (rows imported from pixels: the plane coordinates the fit used).
FitRun RunFit(const Subject& subject, const std::vector<MarkerRow>& rows,
              const std::filesystem::path& out_dir, bool force, bool write_markers = false);

// `gaitkit fit --markers FILE`: LoadMarkerSource, then RunFit into out_dir; rows imported from
// pixels are written as markers.csv too.
FitRun RunFitFromSource(const Subject& subject, const MarkerSourceOptions& options,
                        const std::filesystem::path& out_dir, bool force,
                        MarkerSourceReport* report = nullptr);

}  // namespace gaitkit
