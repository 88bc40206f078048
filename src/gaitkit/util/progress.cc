#include "gaitkit/util/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gaitkit {

Progress::Progress(std::string label, int total)
    : label_(std::move(label)),
      total_(std::max(0, total)),
      enabled_(isatty(STDERR_FILENO) && std::getenv("CI") == nullptr),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
}

std::string Progress::Line(const std::string& label, int done, int total, double elapsed_s) {
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0;
  char text[256];
  if (total > 0) {
    const int percent = std::clamp(static_cast<int>(100.0 * done / total), 0, 100);
    const int width = 24, filled = width * percent / 100;
    const double left_s = rate > 0 ? std::max(0, total - done) / rate : NAN;
    char left[32] = "--:--";
    if (std::isfinite(left_s)) {
      const int s = static_cast<int>(std::lround(left_s));
      std::snprintf(left, sizeof left, "%d:%02d", s / 60, s % 60);
    }
    std::snprintf(text, sizeof text, "%s [%.*s%*s] %3d%%  %d/%d frames  %.0f fps  %s left",
                  label.c_str(), filled, "########################", width - filled, "", percent,
                  done, total, rate, left);
  } else {
    std::snprintf(text, sizeof text, "%s  %d frames  %.0f fps", label.c_str(), done, rate);
  }
  return text;
}

void Progress::Update(int done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool last = total_ > 0 && done >= total_;
  if (drawn_ && !last && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // \033[K clears what a longer earlier line left behind.
  std::fprintf(stderr, "\r%s\033[K", Line(label_, done, total_, elapsed).c_str());
  std::fflush(stderr);
}

}  // namespace gaitkit
