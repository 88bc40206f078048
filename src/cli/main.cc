// gaitkit: one binary, a table of subcommands (DESIGN.md §3).

#include <exception>
#include <iostream>
#include <vector>

#include "cli/command.h"
#include "cli/library_logging.h"
#include "gaitkit/util/error.h"

int main(int argc, char** argv) {
  using namespace gaitkit::cli;
  const std::vector<Command> commands = {PaperCommand(), SynthCommand(), CalibrateCommand(),
                                         TrackCommand(), FitCommand(),  RunCommand(),
                                         ExportCommand(), ReportCommand(), StudyCommand()};

  CLI::App app{"gaitkit: measure legged walking from video (dove and bird-leg robot)"};
  app.set_version_flag("--version", std::string("gaitkit ") + GAITKIT_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // --verbose after the subcommand too
  bool verbose = false;
  app.add_flag("--verbose", verbose,
               "Show the libraries' own log (FFmpeg, GStreamer, Ceres), normally hidden");
  Action action;
  for (const Command& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    Action run = command.setup(sub);
    sub->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? kExitOk : kExitBadUsage;
  }
  SetLibraryLogging(argv[0], verbose);
  try {
    return action();
  } catch (const gaitkit::Error& e) {
    std::cerr << "gaitkit: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gaitkit: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
