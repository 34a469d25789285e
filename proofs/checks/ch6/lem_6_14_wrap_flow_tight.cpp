// Lemma 6.14 (thesis.txt lines 8037-8063): "Let E be as in Lemma 6.13 [the union of the unstable
// manifolds of all surface and inner medial axis critical points of h_Q]. If ε ≤ 0.03, then the
// output I of the algorithm Wrap is homotopy equivalent to E."
//
// A homotopy equivalence to E (which is not computed) is not decidable here; the proof obtains it
// from Theorem 4.20 with three claims, and the check measures the two that are exact and
// combinatorial on the modified Wrap (Δ* as for thm-6.15: ground-truth outer medial-axis critical
// simplices + ω):
//   (1) "I is flow-tight for φ_Q1" (line 8040): no flow line leaves rel int τ for rel int σ with
//       τ ∈ I and σ ∈ O, i.e. no pair τ ≺ σ (WrapFlow's exact precedence) with τ kept, σ removed;
//   (2) "the points in I ∖ E are at a positive distance from every outer medial axis critical
//       point" (lines 8059-8061): the critical point c ∈ rel int σ of an outer medial-axis critical
//       simplex σ is in no simplex of the closure of I, i.e. σ is removed and no kept simplex has σ
//       as a face (|I| is closed, so c ∉ |I| gives the positive distance, and v_Q(c) = 0).
// The third, E ⊆ I, holds by the construction of O (simplices ≺-reachable from Δ ∖ Δ* are kept)
// and is not re-measured. Both counts must be 0; a violation refutes the proof's argument on the
// sample (the equivalence itself is thm-6.15's Betti comparison with S, through Lemmas 6.12, 6.13).
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {

static Verdict run_lemma_6_14(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  push_wrap_hypotheses(v, sample, Rational(3, 100), "0.03");
  v.quantity = "precedences τ ≺ σ leaving I for O, plus outer medial-axis critical simplices in the closure of I (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  // Below the hypotheses only small samples are measured (tests, the quick suite's coarse torus):
  // the work is costly and the verdict is decided.
  if (beyond_measuring_budget(v, sample, 5000)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  WrapRun run = run_modified_wrap(sample);
  push_flow_hypotheses(v, *run.flow, &run.undecided);
  const WrapFlow& flow = *run.flow;
  const std::vector<bool>& removed = run.result.removed;
  // (1) flow-tightness of I.
  std::size_t leaving = 0;
  for (std::uint32_t i = 0; i < flow.size(); ++i) {
    if (removed[i]) continue;
    for (std::uint32_t j : flow.successors(WrapSimplexId(i))) {
      const bool stays = !removed[j];
      if (!stays) ++leaving;
      if (stays && i % 97 != 0) continue;  // record the holding pairs sparsely: the count is what matters
      tally.record_decided(stays, stays ? 0 : 1, [&, i, j] {
        return nlohmann::json{{"claim", "I is flow-tight"}, {"kept", site_list(flow.simplex(WrapSimplexId(i)))},
                              {"kept_type", to_string(flow.type(WrapSimplexId(i)))},
                              {"removed_successor", site_list(flow.simplex(WrapSimplexId(j)))}};
      });
    }
  }
  // (2) outer medial-axis critical points outside the closure of I.
  const topology::SimplicialComplex closure = kept_complex(flow, run.result, sample.points().size());
  std::size_t outer_in_i = 0;
  for (WrapSimplexId s : run.outer) {
    const Simplex& sigma = flow.simplex(s);
    std::vector<topology::VertexId> ids;
    for (SiteId q : sigma) ids.emplace_back(q.value());
    const bool in_closure =
        sigma.dimension() <= closure.dimension() &&
        closure.index_of(ids.data(), ids.size()) != topology::SimplicialComplex::npos;
    const bool outside = removed[s.value()] && !in_closure;
    if (!outside) ++outer_in_i;
    tally.record_decided(outside, outside ? 0 : 1, [&, s] {
      return nlohmann::json{{"claim", "outer medial-axis critical points are at positive distance from I"},
                            {"critical_simplex", site_list(flow.simplex(s))},
                            {"kept", !removed[s.value()]}};
    });
  }
  v.measured["precedences_leaving_I"] = leaving;
  v.measured["outer_critical_simplices_in_closure_of_I"] = outer_in_i;
  v.measured["outer_medial_critical_simplices"] = run.outer.size();
  v.measured["I_is_subcomplex"] = run.result.closed;
  v.measured["kept_per_dimension"] = run.result.kept_per_dimension;
  v.measured["removed_per_dimension"] = run.result.removed_per_dimension;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_14() {
  Check c;
  c.id = "lem-6.14";
  c.reference = "Lemma 6.14";
  c.lines = "8037-8063";
  c.statement = "ε ≤ 0.03 ⇒ modified Wrap's I ≃ E; measured: the proof's claims that I is flow-tight and that outer "
                "medial-axis critical points are at positive distance from I";
  c.measures = "exact precedence pairs τ ≺ σ with τ ∈ I, σ ∈ O (must be 0); outer medial-axis critical simplices "
               "(ground-truth classes) in the closure of I (must be 0)";
  c.run = [c](SampleContext& s) { return run_lemma_6_14(c, s); };
  return c;
}

}  // namespace flowcert::checks
