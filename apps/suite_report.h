// What `flowcert report` does after its suite — the bound sweeps, the `critical` figure, the page
// and DIR/verdicts.json — shared with `flowcert merge --report DIR`, which gives the same page
// for verdicts merged from shards (docs/sweeps.md).
#pragma once

#include "flowcert/apps/progress.h"
#include "flowcert/apps/report_html.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace flowcert::app {

/// The report's options beyond its suite.
struct ReportExtras {
  std::string bounds = "cor-3.4", bound_surface = "ellipse:a=2,b=1", bound_range = "0.02:0.3:8";
  std::string figure_surface = "ellipse:a=2,b=1";
  double figure_eps = 0.1;
};

/// --bounds, --bound-surface, --bound-range, --figure-surface, --figure-eps.
void add_report_extra_options(CLI::App* command, ReportExtras& extras);
/// " --bounds ... --figure-surface ..." as the report's command line shows them.
std::string report_extras_command(const ReportExtras& extras);

/// The sweeps and the figure of a report, validated when constructed (before any work).
class ReportExtrasRun {
 public:
  explicit ReportExtrasRun(const ReportExtras& extras);
  std::size_t steps() const;  ///< progress steps: one per sweep sample, one for the figure
  /// Runs them into `content` (steps done..done + steps() of `total` overall); returns the
  /// seconds of the sweeps and of the figure.
  std::pair<double, double> run(ReportContent& content, ProgressLine& progress, std::size_t done, std::size_t total) const;

 private:
  ReportExtras extras_;
  std::vector<const checks::Check*> bound_checks_;
  std::shared_ptr<const checks::Surface> bound_surface_, figure_surface_;
  std::vector<double> targets_;
};

/// Writes DIR/index.html and DIR/verdicts.json (`document`) and prints the one-line summary.
void write_report(const std::string& dir, const ReportContent& content, const nlohmann::json& document,
                  double seconds);

/// The environment: build_environment(), the arithmetic mode, "elapsed" (total, then suite, bound
/// sweeps and figure; `suite_note` after the suite's time), "suite samples".
std::vector<std::pair<std::string, std::string>> report_environment(double seconds, double suite_seconds,
                                                                    const std::string& suite_note,
                                                                    std::pair<double, double> extras_seconds,
                                                                    std::size_t samples, std::size_t probes);

}  // namespace flowcert::app
