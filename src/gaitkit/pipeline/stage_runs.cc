#include "gaitkit/pipeline/stage_runs.h"

#include "gaitkit/config/stage_models.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/output_registry.h"

namespace gaitkit {

TrackReport RunTrack(const Subject& subject, const WalkingPlane& plane,
                     const std::filesystem::path& video, const std::filesystem::path& out_dir,
                     bool force) {
  TrialResults results;
  results.subject = &subject;
  results.video = video;
  results.write_markers = true;
  results.track.emplace();
  const std::vector<const OutputFile*> outputs =
      OutputsFor(results, OutputStage::kTrack, OutputStage::kTrack);
  CheckOutputsFree(outputs, out_dir, force);
  results.markers = TrackVideo(TrackModelOf(subject), plane, video, &*results.track);
  WriteOutputs(results, outputs, out_dir, force);
  return *results.track;
}

FitRun RunFit(const Subject& subject, const std::filesystem::path& markers_csv,
              const std::filesystem::path& out_dir, bool force) {
  return RunFit(subject, ReadMarkersCsv(markers_csv), out_dir, force);
}

FitRun RunFit(const Subject& subject, const std::vector<MarkerRow>& rows,
              const std::filesystem::path& out_dir, bool force, bool write_markers) {
  TrialResults results;
  results.subject = &subject;
  results.write_markers = write_markers;
  results.joints_with_sd = true;
  const std::vector<const OutputFile*> outputs =
      OutputsFor(results, OutputStage::kTrack, OutputStage::kFit);
  CheckOutputsFree(outputs, out_dir, force);
  results.markers = rows;
  const TrialFit& fit = results.fit.emplace(FitTrial(subject, rows, subject.fit));
  results.gait.emplace(AnalyseTrialGait(subject, rows, fit));
  FitRun run{fit, *results.gait, {}};
  run.files = WriteOutputs(results, outputs, out_dir, force).files;
  return run;
}

FitRun RunFitFromSource(const Subject& subject, const MarkerSourceOptions& options,
                        const std::filesystem::path& out_dir, bool force,
                        MarkerSourceReport* report) {
  MarkerSourceReport local;
  MarkerSourceReport* out = report ? report : &local;
  const std::vector<MarkerRow> rows = LoadMarkerSource(subject, options, out);
  return RunFit(subject, rows, out_dir, force, out->format != PointFormat::kGaitkit);
}

}  // namespace gaitkit
