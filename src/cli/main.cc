// gaitkit: one binary, a table of subcommands (DESIGN.md §3).

#include <malloc.h>

#include <exception>
#include <iostream>
#include <vector>

#include "cli/command.h"
#include "cli/library_logging.h"
#include "gaitkit/util/error.h"

int main(int argc, char** argv) {
  // Freed memory is kept for reuse, not handed back to the kernel: video frames (0.9-25 MB)
  // and the trackers' buffers are allocated and freed hundreds of times, and on this VM every
  // fresh page is a fault (~10-20 us). Measured on `track` (bench clips): page faults
  // 151k -> 109k on the 10 s 720p clip, 100k -> 56k on dove_slow, 0.5-0.7 CPU-s less; same
  // output. 32 MiB is glibc's largest mmap threshold (a 4K frame is 25 MB); the peak memory
  // is unchanged, only its release is deferred to the process's end.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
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
