// Theorem 4.23 (thesis.txt lines 5961-5962): "For ε ≤ 0.14 the union of unstable manifolds of
// inner medial axis critical point, S̃ is homotopy equivalent to S. Moreover, S_{ε²} ⊂ S̃ ⊂ S ∪ Σ_{ε²}."
//
// The symbol is S̃, which Fig. 4.1 (line 4508) defines as the union of the *stable* manifolds of the
// inner medial axis critical points (the proof works with S̃ so defined; the union of unstable
// ones is the core, Thm 5.3): that S̃ is measured. Homotopy equivalence is measured through its
// necessary condition, equal Betti numbers over Z/2 and Z/3, on the order-complex model of the
// union of open stable manifolds (algorithms/reconstruct/reconstruct.h: it has the homotopy type of S̃ itself).
// In R³ the maxima's cones are not triangulated, so the model is the order complex Δ(A) of the
// inner cells A under the closure order of the stable flow complex, read off the saddle poset
// (algorithms/complex/saddle_poset_3.h: 2-saddle < maximum by the traced unstable lines, 1-saddle < c′ by
// Outflow and Lemma 2.21), closed transitively. For a regular cell complex the union of the open
// cells of A deformation retracts to Δ(A) (the subcomplex of the barycentric subdivision on the
// barycentres of A), which the planar model realises geometrically; the flow complex is taken to
// be regular in both, as the planar check does.
// The inclusions are measured on the sample's random probes x: x ∈ S̃ iff the exact flow line
// from x ends at an inner medial axis critical point; x ∈ S_{ε²} iff x ∈ S and s(x) > ε² f(x̂),
// x ∈ Σ_{ε²} iff s(x) < ε² f(x̂) (certified enclosures). Probes are evidence, not a proof of the
// inclusions; a probe outside is a counterexample.
#include "flowcert/algorithms/flow/flow_end_cache.h"
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/checks/reconstruction_guarantees.h"

#include <functional>
#include <map>
#include <set>

namespace flowcert::checks {

/// R³: Δ(A) from the poset alone — the order complex of the inner cells A under the closure order
/// (the saddle poset's incidences among inner cells, closed transitively: 1 < 2 < 3), one vertex
/// per inner critical point (at its exact location), one simplex per chain.
static topology::SimplicialComplex inner_order_complex(const FlowComplex& fc, const std::vector<bool>& inner) {
  const std::size_t n = fc.cells.size();
  std::vector<std::set<std::size_t>> above(n);
  for (const Incidence& i : fc.incidences)
    if (inner[i.face.value()] && inner[i.coface.value()]) above[i.face.value()].insert(i.coface.value());
  for (int index = 2; index >= 0; --index)  // transitive closure, top down
    for (std::size_t c = 0; c < n; ++c) {
      if (fc.cells[c].at_infinity || fc.cells[c].index != index) continue;
      std::set<std::size_t> all = above[c];
      for (std::size_t b : above[c]) all.insert(above[b].begin(), above[b].end());
      above[c] = std::move(all);
    }
  topology::ComplexBuilder builder;
  for (std::size_t c = 0; c < n; ++c) {
    if (!inner[c]) continue;
    builder.add_simplex(std::vector<ExactPoint>{fc.cells[c].location});
    for (std::size_t b : above[c]) {
      builder.add_simplex(std::vector<ExactPoint>{fc.cells[c].location, fc.cells[b].location});
      for (std::size_t t : above[b]) builder.add_simplex(std::vector<ExactPoint>{fc.cells[c].location, fc.cells[b].location, fc.cells[t].location});
    }
  }
  return builder.build();
}

static Verdict run_theorem_4_23(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  const bool spatial = sample.points().dimension() == 3;
  if (!chapter45_hypotheses(v, sample, spatial)) return v;
  const std::vector<bool> inner = *inner_by_truth(sample);
  v.quantity = "Betti numbers of S̃ different from those of S, and probes breaking S_{ε²} ⊂ S̃ ⊂ S ∪ Σ_{ε²} (must be 0)";
  InstanceTally tally(Bound::AtMost);
  std::function<std::optional<std::size_t>(const ExactPoint&)> destination;
  std::optional<FlowEndCache> ends;
  std::map<Simplex, std::size_t> cells;
  const FlowComplex* fc = nullptr;
  if (!spatial) {
    const Reconstruction r = sample_reconstruction(sample, inner);
    const topology::TopologySummary open = topology::summarize(r.open_volume_model);
    tally_betti(tally, open, sample.surface()->betti_inner_shape(), "S̃ (order-complex model)");
    v.measured["S_tilde"] = betti_measured(open);
    v.measured["S_tilde_closure"] = betti_measured(topology::summarize(r.volume));
    v.measured["inconsistencies"] = r.inconsistencies;
    fc = &sample.flow_complex();
    cells = cells_by_simplex(*fc);
    destination = [&](const ExactPoint& x) { return flow_destination(sample, cells, x); };
  } else {
    const SaddlePoset3& poset = sample_saddle_poset_3(sample);
    fc = &poset.complex;
    if (!poset.incomplete.empty()) {
      tally.skip("Outflow stopped at its work limit on a medial 1-saddle: the poset of S̃'s cells is incomplete");
    } else {
      const topology::TopologySummary model = topology::summarize(inner_order_complex(poset.complex, inner));
      tally_betti(tally, model, sample.surface()->betti_inner_shape(), "S̃ (order complex of its cells' poset)");
      v.measured["S_tilde"] = betti_measured(model);
    }
    cells = cells_by_simplex(*fc);
    ends.emplace(sample.kernel(), sample.complex());
    destination = [&](const ExactPoint& x) -> std::optional<std::size_t> {
      const FlowLineEnd e = ends->end_of(x);
      if (e.end != FlowEnd::CriticalPoint) return std::nullopt;
      const auto it = cells.find(e.critical);
      if (it == cells.end()) return std::nullopt;
      return it->second;
    };
  }
  InstanceTally lower(Bound::AtMost), upper(Bound::AtMost);
  const Ival eps2 = rational_ival(sample.epsilon_rational() * sample.epsilon_rational());
  std::size_t in_tilde = 0;
  for (const Probe& p : sample.probes()) {
    const std::optional<std::size_t> to = destination(p.x);
    const bool in_s_tilde = to && inner[*to];
    in_tilde += in_s_tilde;
    const GroundTruth& t = p.truth;
    auto witness = [&] {
      nlohmann::json w{{"x", point_json(p.x)}, {"in_S_tilde", in_s_tilde}, {"inside_S", t.side == CGAL::ON_NEGATIVE_SIDE},
                       {"s", interval_json(t.distance)}, {"eps2_f", interval_json(eps2 * t.feature_size)}};
      if (to) w["flows_to"] = cell_json(*fc, CriticalId(static_cast<std::uint32_t>(*to)));
      return w;
    };
    const std::optional<bool> deep = t.side == CGAL::ON_NEGATIVE_SIDE
                                         ? compare(t.distance, Bound::Above, eps2 * t.feature_size)
                                         : std::optional<bool>(false);
    if (deep == std::optional<bool>(true)) lower.record_decided(in_s_tilde, in_s_tilde ? 0 : 1, witness);
    if (in_s_tilde && t.side != CGAL::ON_NEGATIVE_SIDE) {
      const std::optional<bool> near = compare(t.distance, Bound::Below, eps2 * t.feature_size);
      if (near) upper.record_decided(*near, *near ? 0 : 1, witness);
      else upper.record(t.distance, eps2 * t.feature_size, witness);  // straddles: inconclusive
    }
  }
  v.measured["betti_of_S"] = sample.surface()->betti_inner_shape();
  v.measured["probes"] = sample.probes().size();
  v.measured["probes_in_S_tilde"] = in_tilde;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  lower.finish_secondary(v, "S_eps2_in_S_tilde", "probes in S_{ε²} that do not flow to an inner medial axis critical point");
  upper.finish_secondary(v, "S_tilde_in_S_union_band", "probes of S̃ outside S ∪ Σ_{ε²}");
  return v;
}

Check theorem_4_23() {
  Check c;
  c.id = "thm-4.23";
  c.reference = "Theorem 4.23";
  c.lines = "5961-5962";
  c.statement = "ε ≤ 0.14: S̃ ≃ S, and S_{ε²} ⊂ S̃ ⊂ S ∪ Σ_{ε²}";
  c.measures = "planar and 3D unweighted: Betti numbers (Z/2, Z/3) of the union of open inner stable manifolds (R²: the order-complex model of its pieces; R³: the order complex of its cells' poset) vs S; inclusions on traced random probes";
  c.run = [c](SampleContext& s) { return run_theorem_4_23(c, s); };
  return c;
}

}  // namespace flowcert::checks
