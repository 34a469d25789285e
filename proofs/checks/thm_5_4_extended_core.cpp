// Theorem 5.4 (thesis.txt lines 6241-6243): "Under the the assumptions of Theorem 5.3, let
// W ⊂ S_{2ε²} be any set of points. Then C_P ∪ φ_P(W) is homotopy equivalent to S, where φ_P(W)
// is the flow-closure of W under φ_P."
//
// Measured with W = the Voronoi vertices of P certified in S_{2ε²} (inside S and s > 2ε² f), a
// finite set of exact points, so φ_P(W) is the union of their exact flow lines: Betti numbers of
// C_P ∪ φ_P(W) over Z/2 and Z/3 against those of S.
#include "proofs/checks/chapter45_common.h"

#include <set>

namespace flowcert::checks {

static Verdict run_theorem_5_4(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample)) return v;
  const Ival two_eps2 = rational_ival(2 * sample.epsilon_rational() * sample.epsilon_rational());
  CoreExtension w;
  std::set<ExactPoint> seen;
  std::size_t candidates = 0;
  for (const DelaunayComplex::Cell& t : sample.complex().finite_cells()) {
    const ExactPoint c = sample.kernel().weighted_circumcenter(Simplex{SiteId(t[0]), SiteId(t[1]), SiteId(t[2])});
    if (!seen.insert(c).second) continue;
    ++candidates;
    const GroundTruth g = sample.truth_at(c);
    if (g.side == CGAL::ON_NEGATIVE_SIDE &&
        compare(g.distance, Bound::Above, two_eps2 * g.feature_size) == std::optional<bool>(true))
      w.points.push_back(c);
  }
  const MedialCore core = medial_core_2(sample.kernel(), sample.complex(), sample.flow_complex(), *inner_by_truth(sample), w);
  const topology::TopologySummary t = topology::summarize(core.complex);
  v.quantity = "fields over which the Betti numbers of C_P ∪ φ_P(W) differ from those of S (must be 0)";
  InstanceTally tally(Bound::AtMost);
  tally_betti(tally, t, sample.surface()->betti_inner_shape(), "C_P ∪ φ_P(W)");
  v.measured["extended_core"] = betti_measured(t);
  v.measured["betti_of_S"] = sample.surface()->betti_inner_shape();
  v.measured["W_points"] = w.points.size();
  v.measured["voronoi_vertices"] = candidates;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check theorem_5_4() {
  Check c;
  c.id = "thm-5.4";
  c.reference = "Theorem 5.4";
  c.lines = "6241-6243";
  c.statement = "under Thm 5.3's assumptions, W ⊂ S_{2ε²} ⇒ C_P ∪ φ_P(W) ≃ S";
  c.measures = "planar unweighted: W = Voronoi vertices certified in S_{2ε²}; Betti numbers (Z/2, Z/3) of the exact union vs S";
  c.run = [c](SampleContext& s) { return run_theorem_5_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
