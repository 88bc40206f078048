#include "gaitkit/pipeline/output_registry.h"

#include <algorithm>
#include <chrono>

#include "gaitkit/gait/cycle_normalization.h"
#include "gaitkit/gait/event_table.h"
#include "gaitkit/io/dlc_writer.h"
#include "gaitkit/io/mot_writer.h"
#include "gaitkit/io/trc_writer.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/trial_summary.h"
#include "gaitkit/report/html_report.h"
#include "gaitkit/report/overlay_video.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

// The writers: each turns one stage result into one file.
void WriteMarkers(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, MarkersCsv(r.markers));
}
void WriteTrackJson(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, TrackJson(r.video, *r.track).dump(2) + "\n");
}
void WriteJoints(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name,
                   JointsCsv(TrialJointRows(*r.fit, GaitContacts(*r.gait)), r.joints_with_sd));
}
void WriteFitJson(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, TrialFitJson(*r.subject, *r.fit).dump(2) + "\n");
}
void WriteStrides(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, StridesCsv(*r.gait));
}
void WriteEvents(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, EventsCsv(*r.gait, r.fit->time_s));
}
void WriteSteps(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, StepsCsv(*r.gait));
}
void WriteCycles(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, CyclesCsv(NormaliseCycles(*r.gait_input, *r.gait)));
}
void WriteEnergy(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, EnergyCsv(*r.subject, *r.fit, *r.energy));
}
void WriteSummary(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, r.summary->dump(2) + "\n");
}
// On its own thread (it is the slowest file: decoding, drawing, x264), beside the tables and
// the report's figures; the report waits for it before it reads its stills, and the folder is
// published only once it is written and read back.
void WriteOverlay(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteInBackground(name, [&r, &folder, name] {
    const std::filesystem::path path = folder.StagingPath(name);
    const int frames = WriteOverlayVideo(*r.subject, *r.plane, *r.fit, GaitContacts(*r.gait),
                                         r.markers, r.video, path, /*force=*/true,
                                         r.overlay_options);
    CheckVideoFrames(path, frames, folder.FinalPath(name).string());
  });
}

// The exports for other tools (io/): OpenSim markers and motion, DeepLabCut pixels.
void WriteTrc(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, TrcText(r.markers, *r.subject, name));
}
void WriteMot(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, MotText(TrialJointRows(*r.fit, GaitContacts(*r.gait)), "angles"));
}
void WriteDlc(const TrialResults& r, StagedFolder& folder, const std::string& name) {
  folder.WriteFile(name, DeepLabCutCsvText(r.markers));
}

// The trial report, built from the files already in the staging folder (as `gaitkit report`
// builds it from a finished folder): the figures first, the page last.
void WriteReportPage(const TrialResults&, StagedFolder& folder, const std::string& name) {
  const TrialReport report =
      BuildTrialReport(folder.StagingDir(), [&folder] { folder.Await("overlay.mp4"); });
  std::error_code ec;
  std::filesystem::create_directories(folder.StagingPath("figures"), ec);
  Check(!ec, folder.FinalPath("figures").string() + ": cannot be created: " + ec.message());
  for (const ReportFigure& f : report.figures) {
    if (f.Drawn()) folder.WriteFile("figures/" + f.id + ".svg", f.svg);
  }
  folder.WriteFile(name, report.html);
}
// figures/ is written with report.html; its own entry registers the name (for --force and the
// carry-over rule) and checks that the folder is there.
void CheckFiguresWritten(const TrialResults&, StagedFolder& folder, const std::string& name) {
  Check(std::filesystem::is_directory(folder.StagingPath(name)),
        folder.FinalPath(name).string() + ": the report's figures were not written");
}

bool Always(const TrialResults&) { return true; }
bool MarkersMade(const TrialResults& r) { return r.write_markers; }
bool Tracked(const TrialResults& r) { return r.track.has_value(); }
bool OverlayWanted(const TrialResults& r) { return r.overlay && !r.video.empty(); }
bool ReportWanted(const TrialResults& r) { return r.report; }

// THE table: one entry per output file, in writing order.
const std::vector<OutputFile> kOutputs = {
    {"markers.csv", OutputStage::kTrack, "every marker in every frame: pixels and plane mm",
     MarkersMade, WriteMarkers},
    {"track.json", OutputStage::kTrack, "the tracking report: frames read, tracked fraction",
     Tracked, WriteTrackJson},
    {"joints.csv", OutputStage::kFit, "per frame and leg: joint angles, hip and foot, contact",
     Always, WriteJoints},
    {"fit.json", OutputStage::kFit, "the leg fit: link lengths with sd, residuals, solver",
     Always, WriteFitJson},
    {"strides.csv", OutputStage::kGait, "one row per whole stride and leg", Always,
     WriteStrides},
    {"events.csv", OutputStage::kGait, "every touchdown and lift-off of every observed foot",
     Always, WriteEvents},
    {"steps.csv", OutputStage::kGait, "one row per step (a touchdown to the other foot's next)",
     Always, WriteSteps},
    {"cycles.csv", OutputStage::kGait, "joint angles over 0-100 % of the stride", Always,
     WriteCycles},
    {"energy.csv", OutputStage::kEnergy, "per frame and segment: energies, torques, powers",
     Always, WriteEnergy},
    {"summary.json", OutputStage::kSummary, "the trial in one object (DESIGN.md §4)", Always,
     WriteSummary},
    {"trial.trc", OutputStage::kReport, "OpenSim markers: plane frame mm, lateral offset as Z",
     Always, WriteTrc},
    {"angles.mot", OutputStage::kReport, "OpenSim motion: joint angles per leg, degrees",
     Always, WriteMot},
    {"dlc.csv", OutputStage::kReport, "DeepLabCut-style CSV of the tracked pixels", Always,
     WriteDlc},
    {"overlay.mp4", OutputStage::kReport, "the video with the fitted legs drawn over it",
     OverlayWanted, WriteOverlay},
    {"report.html", OutputStage::kReport, "the trial report: warnings, Table 1, figures, stills",
     ReportWanted, WriteReportPage},
    {"figures", OutputStage::kReport, "the report's figures as SVG files", ReportWanted,
     CheckFiguresWritten},
};

const OutputFile* Find(const std::string& name) {
  for (const OutputFile& o : kOutputs) {
    if (name == o.name) return &o;
  }
  return nullptr;
}

}  // namespace

const std::vector<OutputFile>& OutputRegistry() { return kOutputs; }

std::vector<const OutputFile*> OutputsFor(const TrialResults& results, OutputStage first,
                                          OutputStage last) {
  std::vector<const OutputFile*> out;
  for (const OutputFile& o : kOutputs) {
    if (o.stage >= first && o.stage <= last && o.applies(results)) out.push_back(&o);
  }
  return out;
}

std::vector<std::string> OutputNames(const std::vector<const OutputFile*>& outputs) {
  std::vector<std::string> names;
  for (const OutputFile* o : outputs) names.push_back(o->name);
  return names;
}

void CheckOutputsFree(const std::vector<const OutputFile*>& outputs,
                      const std::filesystem::path& dir, bool force) {
  CheckOutputsAbsent(dir, OutputNames(outputs), force);
}

WrittenOutputs WriteOutputs(const TrialResults& results,
                            const std::vector<const OutputFile*>& outputs,
                            const std::filesystem::path& dir, bool force) {
  CheckOutputsFree(outputs, dir, force);
  const std::vector<std::string> names = OutputNames(outputs);
  OutputStage first = OutputStage::kReport;
  for (const OutputFile* o : outputs) first = std::min(first, o->stage);
  // What of DIR survives: files this command does not write; with --force, gaitkit's own
  // files only when they come from a stage before this command's first (its inputs).
  const StagedFolder::Keep keep = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) != names.end()) return false;
    const OutputFile* ours = Find(name);
    return !ours || !force || ours->stage < first;
  };
  StagedFolder folder(dir, keep);
  WrittenOutputs written;
  for (const OutputFile* o : outputs) {
    const auto start = std::chrono::steady_clock::now();
    o->write(results, folder, o->name);
    written.files.push_back(folder.FinalPath(o->name).string());
    written.seconds.emplace_back(
        o->name,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  // A background write's time is its own thread's, not the moment it took to start.
  for (auto& [name, seconds] : written.seconds) {
    if (const double background = folder.Await(name); background > 0) seconds = background;
  }
  folder.Publish();
  return written;
}

}  // namespace gaitkit
