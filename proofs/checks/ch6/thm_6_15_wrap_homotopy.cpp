// Theorem 6.15 (thesis.txt lines 8067-8069): "Let P be an ε-sample of a surface Σ embedded in R³
// with ε < 0.03. Then the output I of the Wrap algorithm is homotopy equivalent to the bounded
// shape S enclosed by Σ."
//
// Measured: the modified Wrap (Fig. 6.5) on the sample's Delaunay complex, with Δ* = the critical
// simplices whose certified ground-truth class is outer medial axis (Separate's answer, given as
// input in space; docs/wrap.md) plus ω; the Betti numbers of I (the closure of the kept simplices,
// GUDHI over Z/2 and Z/3) against those of S. Homotopy equivalent spaces have equal Betti numbers,
// so unequal ones refute the statement on this sample; equal ones are evidence, not a proof.
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {

static Verdict run_theorem_6_15(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  push_wrap_hypotheses(v, sample, Rational(3, 100), "0.03", true);
  v.quantity = "fields over which the Betti numbers of I differ from those of S (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  if (beyond_measuring_budget(v, sample, 50000)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  WrapRun run = run_modified_wrap(sample);
  push_flow_hypotheses(v, *run.flow, &run.undecided);
  const surfaces::Betti s = sample.surface()->betti_inner_shape();
  const std::vector<int> expected{s[0], s[1], s[2], 0};
  nlohmann::json betti_i = nlohmann::json::object();
  for (const topology::FieldBetti& b : run.topology.betti) {
    std::vector<int> got = b.values;
    got.resize(4, 0);
    betti_i["Z/" + std::to_string(b.prime)] = got;
    const bool equal = got == expected;
    tally.record_decided(equal, equal ? 0 : 1, [&, got] {
      return nlohmann::json{{"field", "Z/" + std::to_string(b.prime)}, {"betti_I", got}, {"betti_S", expected},
                            {"I_is_subcomplex", run.result.closed},
                            {"kept_per_dimension", run.result.kept_per_dimension}};
    });
  }
  v.measured["betti_I"] = betti_i;
  v.measured["betti_S"] = expected;
  v.measured["euler_characteristic_I"] = run.topology.euler_characteristic;
  v.measured["I_is_subcomplex"] = run.result.closed;
  v.measured["kept_per_dimension"] = run.result.kept_per_dimension;
  v.measured["removed_per_dimension"] = run.result.removed_per_dimension;
  v.measured["outer_medial_critical_simplices"] = run.outer.size();
  v.measured["critical_classes"] = run.classes;
  finish_verdict(v, tally, sample);
  return v;
}

Check theorem_6_15() {
  Check c;
  c.id = "thm-6.15";
  c.reference = "Theorem 6.15";
  c.lines = "8067-8069";
  c.statement = "P an ε-sample of Σ ⊂ R³, ε < 0.03 ⇒ the output I of (modified) Wrap is homotopy equivalent to S";
  c.measures = "modified Wrap with Δ* = ground-truth outer medial-axis critical simplices + ω; Betti numbers of I "
               "(Z/2, Z/3) = those of S";
  c.run = [c](SampleContext& s) { return run_theorem_6_15(c, s); };
  return c;
}

}  // namespace flowcert::checks
