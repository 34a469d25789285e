// Lemma 2.15 (thesis.txt lines 2973-2998): "Let Q be a set of (possibly weighted) points in Rⁿ
// and let c be a critical point of h_Q of index k. Then every critical point c′ in the boundary
// of Sm(c) has index less than k, provided that Sm(c) does not intersect the (n − k − 1)-skeleton
// of Vor Q."
//
// Measured on Inflow's stable manifolds (planar unweighted, or any sites in R³): the critical
// points c′ ≠ c in cl Sm(c) (exact point-in-polytope, the poset of the stable flow complex) must
// have ind c′ < k. The hypothesis is per instance: a manifold for which Inflow reported an
// Assumption 2.17 event (it meets the (n − k − 1)-skeleton) is skipped, counted. In R³ the proof's
// observation — every critical point on ∂Sm(c) is a driver Inflow meets in line 3 — is measured
// too: the critical points in cl Sm(c) that Inflow did not meet as drivers (must be 0).
#include "flowcert/proofs/checks/flow_complex_common.h"

#include <set>

namespace flowcert::checks {

static Verdict run_lemma_2_15(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.hypotheses.push_back(stable_complex_implemented(sample));
  v.quantity = "critical points c′ on ∂Sm(c) with ind c′ ≥ ind c (must be 0)";
  InstanceTally tally(Bound::AtMost), drivers(Bound::AtMost);
  if (!stable_complex_available(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const FlowComplex& fc = sample_flow_complex(sample);
  const bool spatial = sample.points().dimension() == 3;
  const std::set<Incidence> met(fc.driver_incidences.begin(), fc.driver_incidences.end());
  for (const Incidence& i : fc.incidences) {
    const FlowCell& coface = fc.cells[i.coface.value()];
    if (coface.at_infinity) continue;  // Sm(∞) is not Inflow's
    if (spatial && !sample.stable_manifold_3(coface.simplex).general_position()) {
      tally.skip("Sm(c) meets the (n − k − 1)-skeleton or another general-position event (Assumption 2.17/2.2/1.3)");
      continue;
    }
    const int lo = fc.cells[i.face.value()].index, hi = coface.index;
    tally.record_decided(lo < hi, lo < hi ? 0 : 1, [&] {
      return nlohmann::json{{"on_boundary", cell_json(fc, i.face)}, {"of_stable_manifold", cell_json(fc, i.coface)}};
    });
    if (spatial) {
      const bool is_driver = met.count(i) > 0;
      drivers.record_decided(is_driver, is_driver ? 0 : 1, [&] {
        return nlohmann::json{{"critical_point", cell_json(fc, i.face)}, {"in_closure_of", cell_json(fc, i.coface)}};
      });
    }
  }
  v.measured["cells"] = fc.cells.size();
  v.measured["incidences"] = fc.incidences.size();
  v.bound = 0;
  finish_verdict(v, tally, sample);
  if (spatial) drivers.finish_secondary(v, "not_met_as_drivers", "critical points in cl Sm(c) Inflow did not meet as drivers (must be 0)");
  return v;
}

Check lemma_2_15() {
  Check c;
  c.id = "lem-2.15";
  c.reference = "Lemma 2.15";
  c.lines = "2973-2998";
  c.statement = "if Sm(c) misses the (n−k−1)-skeleton of Vor Q, every critical point on ∂Sm(c) has index < ind c";
  c.measures = "Inflow's cl Sm(c) ∋ c′ (exact) ⇒ ind c′ < ind c; in 3D c′ is one of Inflow's drivers";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_15(c, s); };
  return c;
}

}  // namespace flowcert::checks
