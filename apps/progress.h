// Progress of long runs on stderr: one self-overwriting line "[done/total] elapsed, ETA  what".
// Shown only when stderr is a terminal and the user did not ask for --quiet, so logs and pipes
// stay clean; the line is erased when the ProgressLine goes out of scope.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace flowcert::app {

class ProgressLine {
 public:
  /// Called before each step: what is being done, steps done, total steps (the signature of
  /// checks::Progress, so a ProgressLine can drive the suite runner directly).
  using Callback = std::function<void(const std::string& what, std::size_t done, std::size_t total)>;

  explicit ProgressLine(bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(const std::string& what, std::size_t done, std::size_t total);
  /// Shows the stage within the current step ("what: stage"), at most a few times a second.
  void detail(const std::string& stage);
  Callback callback() {
    return [this](const std::string& what, std::size_t done, std::size_t total) { update(what, done, total); };
  }
  /// A callback for one phase of a longer run: its steps 0..phase_total count as
  /// offset..offset+phase_total of `total` overall steps.
  Callback phase(std::size_t offset, std::size_t total) {
    return [this, offset, total](const std::string& what, std::size_t done, std::size_t) {
      update(what, offset + done, total);
    };
  }
  /// Erases the line (call before writing to stdout, which may share the terminal).
  void clear();
  bool enabled() const { return enabled_; }

 private:
  using Clock = std::chrono::steady_clock;
  void show(const std::string& text, std::size_t done, std::size_t total);

  bool enabled_, shown_ = false;
  Clock::time_point start_, last_detail_;
  std::string what_;
  std::size_t done_ = 0, total_ = 0;
};

}  // namespace flowcert::app
