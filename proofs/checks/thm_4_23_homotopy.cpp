// Theorem 4.23 (thesis.txt lines 5961-5962): "For ε ≤ 0.14 the union of unstable manifolds of
// inner medial axis critical point, S̃ is homotopy equivalent to S. Moreover, S_{ε²} ⊂ S̃ ⊂ S ∪ Σ_{ε²}."
//
// The symbol is S̃, which Fig. 4.1 (line 4508) defines as the union of the *stable* manifolds of the
// inner medial axis critical points (the proof works with S̃ so defined; the union of unstable
// ones is the core, Thm 5.3): that S̃ is measured. Homotopy equivalence is measured through its
// necessary condition, equal Betti numbers over Z/2 and Z/3, on the order-complex model of the
// union of open stable manifolds (algorithms/reconstruct.h: it has the homotopy type of S̃ itself).
// The inclusions are measured on the sample's random probes x: x ∈ S̃ iff the exact flow line
// from x ends at an inner medial axis critical point; x ∈ S_{ε²} iff x ∈ S and s(x) > ε² f(x̂),
// x ∈ Σ_{ε²} iff s(x) < ε² f(x̂) (certified enclosures). Probes are evidence, not a proof of the
// inclusions; a probe outside is a counterexample.
#include "proofs/checks/chapter45_common.h"

namespace flowcert::checks {

static Verdict run_theorem_4_23(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample)) return v;
  const std::vector<bool> inner = *inner_by_truth(sample);
  const Reconstruction r = sample_reconstruction(sample, inner);
  const topology::TopologySummary open = topology::summarize(r.open_volume_model);
  v.quantity = "Betti numbers of S̃ different from those of S, and probes breaking S_{ε²} ⊂ S̃ ⊂ S ∪ Σ_{ε²} (must be 0)";
  InstanceTally tally(Bound::AtMost);
  tally_betti(tally, open, sample.surface()->betti_inner_shape(), "S̃ (order-complex model)");
  InstanceTally lower(Bound::AtMost), upper(Bound::AtMost);
  const auto cells = cells_by_simplex(sample.flow_complex());
  const Ival eps2 = rational_ival(sample.epsilon_rational() * sample.epsilon_rational());
  std::size_t in_tilde = 0;
  for (const Probe& p : sample.probes()) {
    const std::optional<std::size_t> to = flow_destination(sample, cells, p.x);
    const bool in_s_tilde = to && inner[*to];
    in_tilde += in_s_tilde;
    const GroundTruth& t = p.truth;
    auto witness = [&] {
      nlohmann::json w{{"x", point_json(p.x)}, {"in_S_tilde", in_s_tilde}, {"inside_S", t.side == CGAL::ON_NEGATIVE_SIDE},
                       {"s", interval_json(t.distance)}, {"eps2_f", interval_json(eps2 * t.feature_size)}};
      if (to) w["flows_to"] = cell_json(sample.flow_complex(), CriticalId(static_cast<std::uint32_t>(*to)));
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
  v.measured["S_tilde"] = betti_measured(open);
  v.measured["S_tilde_closure"] = betti_measured(topology::summarize(r.volume));
  v.measured["betti_of_S"] = sample.surface()->betti_inner_shape();
  v.measured["probes"] = sample.probes().size();
  v.measured["probes_in_S_tilde"] = in_tilde;
  v.measured["inconsistencies"] = r.inconsistencies;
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
  c.measures = "planar unweighted: Betti numbers (Z/2, Z/3) of the union of open inner stable manifolds vs S; inclusions on traced random probes";
  c.run = [c](SampleContext& s) { return run_theorem_4_23(c, s); };
  return c;
}

}  // namespace flowcert::checks
