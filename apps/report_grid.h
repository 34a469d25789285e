// The statement × sample grid that opens the HTML report (issue 26): one row per statement in
// thesis order, one column per sample as the document names it, each cell the status of that
// statement's verdict on that sample (colour and symbol) linking to the verdict's table row; and
// the margin plots beneath it, one small multiple per statement, margin against the sample's
// certified ε. Both only read verdicts (a suite run, or a `flowcert check --json` document).
#pragma once

#include "flowcert/proofs/checks/verdict.h"

#include <string>
#include <vector>

namespace flowcert::app {

struct VerdictGrid {
  /// Check ids: registered ones in the registry's (thesis) order, then unknown ones in the
  /// order they first appear.
  std::vector<std::string> statements;
  /// Sample names in the order they first appear.
  std::vector<std::string> samples;
  /// cells[row][column]: indices into the verdicts of statement `row` on sample `column`, in
  /// document order; empty when there is none.
  std::vector<std::vector<std::vector<std::size_t>>> cells;
};

VerdictGrid verdict_grid(const std::vector<checks::Verdict>& verdicts);

/// The id of verdict `index`'s row in the report's verdict table ("v-1" for the first).
std::string verdict_row_id(std::size_t index);

/// The grid as an HTML (XHTML) table with its legend. A cell shows the most severe status of its
/// verdicts (violated, inconclusive, degenerate, hypothesis-unmet, holds) as colour and symbol, and
/// links each verdict to its table row; a cell without a verdict is hatched and has no link.
std::string verdict_grid_html(const VerdictGrid& grid, const std::vector<checks::Verdict>& verdicts);

/// The margin plots: for each statement with at least one verdict that has a margin (bound −
/// worst for an upper bound, worst − bound for a lower one, computed exactly from the certified
/// values and rounded down) and a certified ε (measured.sample.epsilon_upper), one SVG with a
/// point per such verdict at (ε, margin), the zero line, violated points as red crosses, each
/// point linked to its table row; HTML <figure>s in a wrapping block, and a note naming the
/// statements without numeric margins.
std::string margin_plots_html(const VerdictGrid& grid, const std::vector<checks::Verdict>& verdicts);

/// The CSS of the grid, its legend and the margin plots (one palette with the plots' markers).
std::string verdict_grid_css();

}  // namespace flowcert::app
