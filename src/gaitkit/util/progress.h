#pragma once

// A progress line on stderr for long work: frames done (of the total when known), frames per
// second and the time left. It draws only when stderr is a terminal and CI is not set, so logs
// of pipes and CI runs stay clean (DESIGN.md §3); it redraws at most ten times a second.

#include <chrono>
#include <string>

namespace gaitkit {

class Progress {
 public:
  // `total` <= 0: unknown (no bar and no time left, only the count and the rate).
  Progress(std::string label, int total);
  ~Progress();
  void Update(int done);

  // The line as drawn after `done` items in `elapsed_s` seconds (for tests).
  static std::string Line(const std::string& label, int done, int total, double elapsed_s);

 private:
  std::string label_;
  int total_ = 0;
  bool enabled_ = false, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace gaitkit
