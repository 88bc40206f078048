#pragma once

// The libraries' own logging (FFmpeg, GStreamer through OpenCV, glog through Ceres) is kept
// off the terminal unless --verbose, so that a bad video gives gaitkit's one message naming
// the file instead of 7-10 lines of decoder noise first.

namespace gaitkit::cli {

// Call once, after the command line is parsed and before any video is opened or Ceres runs.
void SetLibraryLogging(const char* argv0, bool verbose);

}  // namespace gaitkit::cli
