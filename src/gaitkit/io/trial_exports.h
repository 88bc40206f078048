#pragma once

// `gaitkit export DIR --format trc|mot|dlc`: a trial folder's markers.csv / joints.csv
// written as OpenSim markers (trial.trc), OpenSim motion (angles.mot) or a DeepLabCut CSV
// (dlc.csv), through the writers in trc_writer.h, mot_writer.h and dlc_writer.h.

#include <filesystem>
#include <string>
#include <vector>

namespace gaitkit {

enum class ExportFormat { kTrc, kMot, kDlc };

// "trc", "mot" or "dlc"; throws Error naming the accepted values for anything else.
ExportFormat ParseExportFormat(const std::string& name);
// trial.trc, angles.mot, dlc.csv.
std::string ExportFileName(ExportFormat format);

struct ExportOptions {
  std::filesystem::path dir;      // the trial folder (markers.csv, joints.csv, summary.json)
  std::filesystem::path subject;  // for TRC's lateral offsets; empty: summary.json's "subject"
  bool force = false;
};

// Writes DIR/<ExportFileName(format)> atomically and returns its path. Throws Error naming
// the missing input (markers.csv for trc and dlc, joints.csv for mot; the subject for trc).
std::filesystem::path ExportTrial(const ExportOptions& options, ExportFormat format);

}  // namespace gaitkit
