// Lemma 2.21 (thesis.txt lines 3148-3153): "Let c and c′ be two critical points of the distance
// function h_Q induced by a weighted set of points Q. Then in Sfc_Q, Sm(c) < Sm(c′) if and only
// if c′ ∈ Um(c)."
//
// Measured for unweighted sites in the plane, both sides computed independently and exactly:
// the left from Inflow's stable manifolds (c ∈ cl Sm(c′), the uncovered rim for ∞), the right
// from the exact tracer alone (Um(saddle) = its two flow lines along V(l); Um(site p) = φ(V_p):
// the saddles in V_p, where V_p's Voronoi vertices flow to, ∞ if V_p is unbounded; Um(maximum) =
// {c}). Every pair in either relation is an instance; it holds iff it is in both.
#include "proofs/checks/flow_complex_common.h"

#include <set>

namespace flowcert::checks {

static Verdict run_lemma_2_21(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.hypotheses.push_back(flow_complex_implemented(sample));
  v.quantity = "pairs (c, c′) in exactly one of Sm(c) < Sm(c′) and c′ ∈ Um(c) (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (!planar_unweighted(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const FlowComplex2& fc = sample_flow_complex(sample);
  std::vector<std::string> degeneracies;
  const std::vector<Incidence> traced = traced_incidences_2(sample.kernel(), sample.complex(), fc.cells, degeneracies);
  std::set<Incidence> all(fc.incidences.begin(), fc.incidences.end());
  all.insert(traced.begin(), traced.end());
  for (const Incidence& i : all) {
    const bool stable = fc.less(i.face, i.coface);
    const bool unstable = std::binary_search(traced.begin(), traced.end(), i);
    tally.record_decided(stable == unstable, stable == unstable ? 0 : 1, [&] {
      return nlohmann::json{{"c", cell_json(fc, i.face)},
                            {"c_prime", cell_json(fc, i.coface)},
                            {"stable_manifold_incidence", stable},
                            {"in_traced_unstable_manifold", unstable}};
    });
  }
  v.measured["cells"] = fc.cells.size();
  v.measured["incidences_from_stable_manifolds"] = fc.incidences.size();
  v.measured["incidences_from_traced_unstable_manifolds"] = traced.size();
  if (!degeneracies.empty()) v.measured["tracer_degeneracies"] = degeneracies;
  if (!fc.degeneracies.empty()) v.measured["inflow_degeneracies"] = fc.degeneracies;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_2_21() {
  Check c;
  c.id = "lem-2.21";
  c.reference = "Lemma 2.21";
  c.lines = "3148-3153";
  c.statement = "Sm(c) < Sm(c′) in Sfc_Q if and only if c′ ∈ Um(c)";
  c.measures = "planar unweighted: the poset from Inflow's stable manifolds equals the one from traced unstable flow lines";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_21(c, s); };
  return c;
}

}  // namespace flowcert::checks
