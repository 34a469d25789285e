// The registry of theorem checks (issue [ch3-checks]; STYLE.md practice 1): one unit per thesis
// statement, each a `Check` whose `run` measures the statement on one sample and returns a
// Verdict (DESIGN.md "Verdicts").
#pragma once

#include "flowcert/proofs/checks/sample_context.h"
#include "flowcert/proofs/checks/verdict.h"

#include <functional>
#include <string>
#include <vector>

namespace flowcert::checks {

struct Check {
  std::string id;         ///< "thm-3.3"
  std::string reference;  ///< "Theorem 3.3"
  std::string lines;      ///< thesis.txt lines
  std::string statement;  ///< hypotheses and conclusion, as the thesis states them
  std::string measures;   ///< what is measured, and how
  bool needs_surface = true;
  std::function<Verdict(SampleContext&)> run;
};

/// Every implemented check, in thesis order. A check is a function `Check name()` defined at the
/// start of a line in its own file of proofs/checks/ch<chapter>/: the build generates the table
/// from those files (cmake/check_table.cmake), so adding a check touches nothing else.
const std::vector<Check>& registry();
/// nullptr if unknown.
const Check* find_check(const std::string& id);

/// The check of a corrected statement (docs/errata.md), listed right after `printed`: the same
/// thesis lines, id "<printed id>-corrected", `run` measuring the corrected reading; `measures`
/// empty keeps the printed check's.
Check corrected_check(const Check& printed, std::string reference, std::string statement,
                      std::function<Verdict(const Check&, SampleContext&)> run, std::string measures = "");

/// A verdict with the check's identity and the sample's label filled in.
Verdict start_verdict(const Check& check, SampleContext& sample);
/// Tally → status; an unmet general-position hypothesis gives `degenerate` with the offending
/// simplices as witness.
void finish_verdict(Verdict& verdict, const InstanceTally& tally, SampleContext& sample);

/// For a statement about a surface run without one: sets `verdict` to hypothesis-unmet and
/// returns true (run_checks filters these out already; direct callers get a verdict too).
bool missing_surface(Verdict& verdict, SampleContext& sample);

/// Witness of one critical point: its simplex (site ids), index, exact location, ground truth.
nlohmann::json critical_witness(SampleContext& sample, std::size_t critical);
nlohmann::json site_list(const Simplex& sigma);

}  // namespace flowcert::checks
