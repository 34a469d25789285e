// Proposition 2.20 (2) (thesis.txt lines 3136-3146): "If Sm(c) < Sm(c′) where “<” denotes the
// face/coface relation in Sfc_Q, then ind c < ind c′. In other words, the boundary of stable
// manifold of a critical point of index i is made of stable manifolds of critical points of
// index less than i."
//
// Measured for unweighted sites in the plane on the incidence poset computed from Inflow's
// stable manifolds (algorithms/flow_complex_2.h): Sm(c) < Sm(c′) iff c ≠ c′ and c ∈ cl Sm(c′),
// an exact point-in-polytope test over all pairs, the maximum at infinity included; every pair
// must have ind c < ind c′.
#include "proofs/checks/flow_complex_common.h"

namespace flowcert::checks {

static Verdict run_proposition_2_20(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.hypotheses.push_back(flow_complex_implemented(sample));
  v.quantity = "incidences Sm(c) < Sm(c′) with ind c ≥ ind c′ (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (!planar_unweighted(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const FlowComplex2& fc = sample_flow_complex(sample);
  for (const Incidence& i : fc.incidences) {
    const int lo = fc.cells[i.face.value()].index, hi = fc.cells[i.coface.value()].index;
    tally.record_decided(lo < hi, lo < hi ? 0 : 1, [&] {
      return nlohmann::json{{"face", cell_json(fc, i.face)}, {"coface", cell_json(fc, i.coface)}};
    });
  }
  v.measured["cells"] = fc.cells.size();
  v.measured["incidences"] = fc.incidences.size();
  if (!fc.degeneracies.empty()) v.measured["inflow_degeneracies"] = fc.degeneracies;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check proposition_2_20() {
  Check c;
  c.id = "prop-2.20";
  c.reference = "Proposition 2.20 (2)";
  c.lines = "3136-3146";
  c.statement = "if Sm(c) < Sm(c′) in the stable flow complex then ind c < ind c′";
  c.measures = "planar unweighted: the poset from Inflow's cl Sm(c′) ∋ c (exact, ∞ included) has ind c < ind c′";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_20(c, s); };
  return c;
}

}  // namespace flowcert::checks
