#pragma once

// The output registry: every file a stage writes into the output folder DIR, one entry each,
// with the one writer that makes it. `track`, `fit` and `run` write through it, and every
// "already exists; pass --force" check reads it, so a file is named in one place only.
//
// Writing is whole-folder atomic (util/staged_folder.h): all of a command's files go into a
// staging folder beside DIR, every write is checked (the overlay is read back and its frames
// counted), and the folder is swapped into place only when all are complete. With --force the
// files gaitkit wrote into DIR earlier are dropped from the stage the command starts at onward
// (a `run` replaces all of them, a `fit` keeps the earlier `track`'s markers.csv and
// track.json); files gaitkit does not know are always kept.
//
// Adding an output file: write its writer (a function `void(const TrialResults&,
// StagedFolder&, const std::string& name)` in the layer that owns the format; a text file calls
// folder.WriteFile(name, content)), then add ONE entry to kOutputs in output_registry.cc: the
// file name, the stage whose result it shows, a one-line description, when it applies, and the
// writer. If it needs a stage result that TrialResults does not hold yet, add that member to
// pipeline/trial_results.h and fill it where the stage runs (pipeline/trial_run.cc).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gaitkit/pipeline/trial_results.h"
#include "gaitkit/util/staged_folder.h"

namespace gaitkit {

// Stages in the order they run; an output belongs to the stage whose result it shows.
enum class OutputStage { kTrack = 0, kFit, kGait, kEnergy, kSummary, kReport };

struct OutputFile {
  const char* name;    // inside DIR
  OutputStage stage;   // which command writes it: track ≤ kTrack, fit ≤ kFit, run all
  const char* what;    // one line, for the README and messages
  bool (*applies)(const TrialResults& results);  // written for these results?
  void (*write)(const TrialResults& results, StagedFolder& folder, const std::string& name);
};

// Every output, in writing order.
const std::vector<OutputFile>& OutputRegistry();

// The outputs a command writes: those of stages in [first, last] that apply to `results`.
// Only the flags of `results` (write_markers, video, track, overlay) are read, so this works on
// a TrialResults whose stages have not run yet (for the early --force check).
std::vector<const OutputFile*> OutputsFor(const TrialResults& results, OutputStage first,
                                          OutputStage last);
std::vector<std::string> OutputNames(const std::vector<const OutputFile*>& outputs);

// Throws Error naming an output that already exists in `dir`, unless `force`.
void CheckOutputsFree(const std::vector<const OutputFile*>& outputs,
                      const std::filesystem::path& dir, bool force);

struct WrittenOutputs {
  std::vector<std::string> files;                         // DIR/name, in writing order
  std::vector<std::pair<std::string, double>> seconds;    // per file, wall time
};

// Writes `outputs` for `results` into `dir` through a staging folder and swaps it into place.
// Throws Error (DIR unchanged) when a file exists without `force`, or any write fails.
WrittenOutputs WriteOutputs(const TrialResults& results,
                            const std::vector<const OutputFile*>& outputs,
                            const std::filesystem::path& dir, bool force);

}  // namespace gaitkit
