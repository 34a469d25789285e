#include "flowcert/apps/progress.h"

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
  what_ = what;
  done_ = done;
  total_ = total;
  show(what, done, total);
}

void ProgressLine::detail(const std::string& stage) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - last_detail_ < std::chrono::milliseconds(250)) return;
  last_detail_ = now;
  show(what_.empty() ? stage : what_ + ": " + stage, done_, total_);
}

void ProgressLine::show(const std::string& what, std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::string eta = "?";
  if (done > 0 && total >= done) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0fs",
                  elapsed * static_cast<double>(total - done) / static_cast<double>(done));
    eta = buffer;
  }
  const std::string w = what.size() > 100 ? what.substr(0, 97) + "..." : what;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %.0fs elapsed, ETA %s  %s", done, total, elapsed, eta.c_str(), w.c_str());
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace flowcert::app
