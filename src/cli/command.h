#pragma once

// The subcommand table. Each subcommand lives in its own file, adds its options to a CLI11
// subcommand and returns the action to run once the command line is parsed. Actions return
// the exit code; library errors propagate as exceptions and main maps them (DESIGN.md §3).

#include <CLI/CLI.hpp>
#include <functional>

namespace gaitkit::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadUsage = 2;
inline constexpr int kExitInternal = 3;

using Action = std::function<int()>;

struct Command {
  const char* name;
  const char* summary;
  std::function<Action(CLI::App* sub)> setup;
};

Command PaperCommand();
Command SynthCommand();
Command CalibrateCommand();
Command TrackCommand();
Command FitCommand();
Command RunCommand();
Command ExportCommand();
Command ReportCommand();
Command StudyCommand();

}  // namespace gaitkit::cli
