// Theorem 5.4 (thesis.txt lines 6241-6243): "Under the the assumptions of Theorem 5.3, let
// W ⊂ S_{2ε²} be any set of points. Then C_P ∪ φ_P(W) is homotopy equivalent to S, where φ_P(W)
// is the flow-closure of W under φ_P."
//
// Measured with W = the Voronoi vertices of P certified in S_{2ε²} (inside S and s > 2ε² f), a
// finite set of exact points, so φ_P(W) is the union of their exact flow lines: Betti numbers of
// C_P ∪ φ_P(W) over Z/2 and Z/3 against those of S. In R³ C_P is the refined union of Outflow's
// unstable manifolds (as for thm-5.3) and W's lines are added to it (algorithms/medial_core_3.h);
// a large W is capped (any subset of S_{2ε²} is a W of the theorem): the Voronoi vertices of at
// most kMaxExamined3 evenly spread Delaunay cells are examined, and at most kMaxTraced3 of those
// certified, evenly spread, are traced; the counts are in `measured`.
#include "algorithms/medial_core_3.h"
#include "proofs/checks/chapter45_common.h"

#include <set>

namespace flowcert::checks {

namespace {

/// W's points traced in R³ at most (the quick suite's torus at ε ≈ 0.11 has thousands).
constexpr std::size_t kMaxTraced3 = 400;
/// Delaunay cells whose Voronoi vertices are examined for W at most.
constexpr std::size_t kMaxExamined3 = 4000;

Verdict run_theorem_5_4_3(Verdict v, SampleContext& sample) {
  const std::vector<bool> inner = *inner_by_truth(sample);
  const Ival two_eps2 = rational_ival(2 * sample.epsilon_rational() * sample.epsilon_rational());
  // The Voronoi vertices of an evenly spread subset of at most kMaxExamined3 Delaunay cells
  // (certifying all of them would dominate the check's time: ~90k on the quick suite's torus).
  const std::vector<DelaunayComplex::Cell>& cells = sample.complex().finite_cells();
  const std::size_t examined = std::min(cells.size(), kMaxExamined3);
  std::vector<ExactPoint> certified;
  std::set<ExactPoint> seen;
  std::size_t candidates = 0;
  for (std::size_t i = 0; i < examined; ++i) {
    const DelaunayComplex::Cell& t = cells[i * cells.size() / examined];
    const ExactPoint c = sample.kernel().weighted_circumcenter(Simplex{SiteId(t[0]), SiteId(t[1]), SiteId(t[2]), SiteId(t[3])});
    if (!seen.insert(c).second) continue;
    ++candidates;
    const GroundTruth g = sample.truth_at(c);
    if (g.side == CGAL::ON_NEGATIVE_SIDE &&
        compare(g.distance, Bound::Above, two_eps2 * g.feature_size) == std::optional<bool>(true))
      certified.push_back(c);
  }
  CoreExtension w;
  if (certified.size() <= kMaxTraced3) {
    w.points = certified;
  } else {
    for (std::size_t i = 0; i < kMaxTraced3; ++i) w.points.push_back(certified[i * certified.size() / kMaxTraced3]);
  }
  std::vector<UnstableManifold3> manifolds;
  std::vector<Simplex> critical;
  for (std::size_t i = 0; i < sample.critical_points().size(); ++i) {
    critical.push_back(sample.critical_points()[i].simplex);
    if (inner[i]) manifolds.push_back(sample.unstable_manifold(sample.critical_points()[i].simplex));
  }
  VoronoiGeometry3 geometry(sample.kernel(), sample.complex());
  const ExtendedCore3 extended = medial_core_3(geometry, manifolds, critical, w);
  const topology::TopologySummary t = topology::summarize(extended.core.complex);
  v.quantity = "fields over which the Betti numbers of C_P ∪ φ_P(W) differ from those of S (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (extended.core.incomplete) {
    tally.skip("Outflow stopped at its work limit on an inner critical point: C_P not determined");
  } else if (extended.lines_at_piece_limit) {
    tally.skip("a flow line of W reached the tracer's piece limit: φ_P(W) not determined");
  } else {
    tally_betti(tally, t, sample.surface()->betti_inner_shape(), "C_P ∪ φ_P(W)");
  }
  v.measured["extended_core"] = betti_measured(t);
  v.measured["betti_of_S"] = sample.surface()->betti_inner_shape();
  v.measured["W_certified"] = certified.size();
  v.measured["W_points"] = w.points.size();
  v.measured["W_capped_at"] = kMaxTraced3;
  v.measured["W_lines_to_infinity"] = extended.lines_unbounded;
  v.measured["delaunay_cells"] = cells.size();
  v.measured["voronoi_vertices_examined"] = candidates;
  v.measured["inner_maxima"] = extended.core.maxima;
  v.measured["inner_2_saddles"] = extended.core.saddles_2;
  v.measured["inner_1_saddles"] = extended.core.saddles_1;
  v.measured["clipped_by_box"] = extended.core.clipped;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

}  // namespace

static Verdict run_theorem_5_4(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample, true)) return v;
  if (sample.points().dimension() == 3) return run_theorem_5_4_3(std::move(v), sample);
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
  c.measures = "unweighted, R² and R³: W = Voronoi vertices certified in S_{2ε²} (R³: at most 400, evenly spread); Betti numbers (Z/2, Z/3) of the exact union vs S";
  c.run = [c](SampleContext& s) { return run_theorem_5_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
