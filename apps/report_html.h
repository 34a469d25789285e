// The HTML report of a suite run (`flowcert report`, issue 11): one self-contained page — inline
// CSS and SVG, no scripts, no network resources — that is also well-formed XML (XHTML syntax),
// so it can be parsed and checked by any XML parser. Sections: status summary, verdict table
// (one row per verdict, coloured by status), per-check detail with hypotheses, measured values
// and witnesses in collapsible <details>, bound reproductions (plots + tables), the `critical`
// figure, and the run's environment.
#pragma once

#include "flowcert/proofs/checks/bound_sweep.h"

#include <string>
#include <utility>
#include <vector>

namespace flowcert::app {

struct BoundPlot {
  const checks::Check* check = nullptr;
  std::string surface;  ///< canonical spec
  std::vector<checks::BoundRow> rows;
};

struct ReportContent {
  std::string suite;    ///< "quick", "custom", ...
  std::string command;  ///< the command line that made it
  std::vector<checks::Verdict> verdicts;
  std::vector<BoundPlot> bounds;
  std::string figure_svg;      ///< the `critical` figure (no XML declaration), may be empty
  std::string figure_caption;
  std::vector<std::pair<std::string, std::string>> environment;  ///< name, value
};

/// The page.
std::string report_html(const ReportContent& content);

/// The bound plots of one sweep: the check's worst value and bound against ε and, for the
/// separation theorem, max s/f against ε² and max m/f against 2ε² (SVG, no XML declaration).
std::vector<std::string> bound_plot_svgs(const BoundPlot& plot);

/// flowcert, CGAL, GMP, MPFR, MPFI versions, compiler, host and the current UTC time.
std::vector<std::pair<std::string, std::string>> build_environment();

}  // namespace flowcert::app
