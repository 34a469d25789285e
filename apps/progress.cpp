#include "apps/progress.h"

#include <cstdio>
#include <unistd.h>

namespace flowcert::app {

ProgressLine::ProgressLine(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)), start_(Clock::now()) {}

ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::clear() {
  if (enabled_ && shown_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  shown_ = false;
}

void ProgressLine::update(const std::string& what, std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::string eta = "?";
  if (done > 0 && total >= done) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0fs",
                  elapsed * static_cast<double>(total - done) / static_cast<double>(done));
    eta = buffer;
  }
  const std::string w = what.size() > 60 ? what.substr(0, 57) + "..." : what;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %.0fs elapsed, ETA %s  %s", done, total, elapsed, eta.c_str(), w.c_str());
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace flowcert::app
