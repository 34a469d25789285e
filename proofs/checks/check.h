// The registry of theorem checks (issue [ch3-checks]; STYLE.md practice 1): one unit per thesis
// statement, each a `Check` whose `run` measures the statement on one sample and returns a
// Verdict (DESIGN.md "Verdicts").
#pragma once

#include "proofs/checks/sample_context.h"
#include "proofs/checks/verdict.h"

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

/// Every implemented check, in thesis order.
const std::vector<Check>& registry();
/// nullptr if unknown.
const Check* find_check(const std::string& id);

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

// The checks (one file each, proofs/checks/<id>_*.cpp).
Check proposition_2_1();
Check theorem_2_3();
Check lemma_2_6();
Check lemma_2_7();
Check lemma_2_8();
Check corollary_2_10();
Check theorem_2_11();
Check proposition_2_14();
Check lemma_2_15();
Check lemma_2_18();
Check proposition_2_19();
Check proposition_2_20();
Check lemma_2_21();
Check corollary_2_22();
Check lemma_3_1();
Check lemma_3_2_part1();
Check lemma_3_2_part2();
Check lemma_3_2_part3();
Check theorem_3_3();
Check corollary_3_4();
Check lemma_3_5();
Check corollary_3_6();
Check lemma_3_7();
Check lemma_3_8();
Check corollary_3_9();
Check lemma_3_10();
Check corollary_3_11();
Check theorem_3_12();
Check lemma_3_16();
Check lemma_3_17();
Check lemma_3_20();
Check proposition_6_2();
Check theorem_6_11();
Check theorem_6_15();
Check lemma_3_21();
Check lemma_4_2();
Check lemma_4_3();
Check lemma_4_4();
Check corollary_4_7();
Check lemma_4_8();
Check lemma_4_9();
Check lemma_4_10();
Check theorem_4_23();
Check lemma_5_1();
Check lemma_5_2();
Check theorem_5_3();
Check theorem_5_4();
Check lemma_5_6();
Check corollary_5_11();

}  // namespace flowcert::checks
