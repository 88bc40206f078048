#pragma once

// The trial report (report.html): one self-contained page built from a finished trial's
// output folder. It needs no network, server or script: the figures are gnuplot SVGs inlined
// into the page, the overlay stills are embedded JPEGs. Top to bottom: the header and the
// warnings, the Table 1 row beside the paper's and the strides table, the kinematics figures,
// the energy, the quality, and three overlay frames. Every figure is also written as
// figures/<id>.svg at a journal size. A figure whose input is absent is left out with the
// reason in its place. Every number taken from summary.json carries its key
// (data-key="table1.step_length_mm"), so a test can check the page against the file.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gaitkit/report/report_figure.h"

namespace gaitkit {

struct TrialReport {
  std::string html;
  std::vector<ReportFigure> figures;  // drawn or left out, in page order
  // Report-level notes beside summary.json's warnings (e.g. figures left out).
  std::vector<std::string> notes;
};

// Builds the report from `trial_dir` (throws Error when summary.json is absent or invalid).
// `overlay_ready`, when given, is called after the figures are drawn and before the overlay's
// stills are read: `run` encodes overlay.mp4 on another thread meanwhile, and this waits for it.
TrialReport BuildTrialReport(const std::filesystem::path& trial_dir,
                             const std::function<void()>& overlay_ready = {});

// Builds the report from `trial_dir` and writes report.html and figures/<id>.svg into
// `out_dir` (each atomically; figure files of figures now left out are removed so none is
// stale). Returns the files written, report.html first.
std::vector<std::filesystem::path> WriteReport(const std::filesystem::path& trial_dir,
                                               const std::filesystem::path& out_dir);

// The files WriteReport may write, relative to its out_dir: report.html and figures/*.svg.
std::vector<std::string> ReportFileNames();

}  // namespace gaitkit
