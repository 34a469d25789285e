// Theorem 5.4 (thesis.txt lines 6241-6243): "Under the the assumptions of Theorem 5.3, let
// W ⊂ S_{2ε²} be any set of points. Then C_P ∪ φ_P(W) is homotopy equivalent to S, where φ_P(W)
// is the flow-closure of W under φ_P."
//
// Measured with W = the Voronoi vertices of P certified in S_{2ε²} (inside S and s > 2ε² f), a
// finite set of exact points, so φ_P(W) is the union of their exact flow lines: Betti numbers of
// C_P ∪ φ_P(W) over Z/2 and Z/3 against those of S. In R³ C_P is the refined union of Outflow's
// unstable manifolds (as for thm-5.3) and W's lines are added to it (algorithms/reconstruct/medial_core_3.h);
// a large W is capped (any subset of S_{2ε²} is a W of the theorem): Delaunay cells are visited
// in an evenly spreading order and their Voronoi vertices certified until kMaxTraced3 are in
// S_{2ε²} (or kMaxExamined3 cells were visited); the counts are in `measured`.
#include "flowcert/algorithms/reconstruct/medial_core_3.h"
#include "flowcert/proofs/checks/chapter45_common.h"

#include <numeric>
#include <set>

namespace flowcert::checks {

namespace {

/// W's points traced in R³ at most (the quick suite's torus at ε ≈ 0.11 has ~60k candidates).
constexpr std::size_t kMaxTraced3 = 200;
/// Delaunay cells whose Voronoi vertices are examined for W at most (ground truth costs ~30 ms a
/// point on the ellipsoid: certifying them all would dominate the check).
constexpr std::size_t kMaxExamined3 = 4000;

Verdict run_theorem_5_4_3(Verdict v, SampleContext& sample) {
  const std::vector<bool> inner = *inner_by_truth(sample);
  const Ival two_eps2 = rational_ival(2 * sample.epsilon_rational() * sample.epsilon_rational());
  // The Delaunay cells are visited in the order i·step mod n, step ≈ n/φ coprime to n (golden-ratio
  // stride: every prefix is spread evenly over the cells, which CGAL lists roughly by location), and
  // their Voronoi vertices certified until kMaxTraced3 lie in S_{2ε²} or kMaxExamined3 cells were seen.
  const std::vector<DelaunayComplex::Cell>& cells = sample.complex().finite_cells();
  const std::size_t n = cells.size();
  std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<double>(n) * 0.6180339887));
  while (std::gcd(step, n) != 1) ++step;
  std::vector<ExactPoint> certified;
  std::set<ExactPoint> seen;
  std::size_t candidates = 0, visited = 0;
  for (std::size_t i = 0; i < n && visited < kMaxExamined3 && certified.size() < kMaxTraced3; ++i, ++visited) {
    const DelaunayComplex::Cell& t = cells[(i * step) % n];
    const ExactPoint c = sample.kernel().weighted_circumcenter(Simplex{SiteId(t[0]), SiteId(t[1]), SiteId(t[2]), SiteId(t[3])});
    if (!seen.insert(c).second) continue;
    ++candidates;
    const GroundTruth g = sample.truth_at(c);
    if (g.side == CGAL::ON_NEGATIVE_SIDE &&
        compare(g.distance, Bound::Above, two_eps2 * g.feature_size) == std::optional<bool>(true))
      certified.push_back(c);
  }
  CoreExtension w;
  w.points = certified;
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
  v.measured["W_points"] = w.points.size();
  v.measured["W_capped_at"] = kMaxTraced3;
  v.measured["delaunay_cells_visited"] = visited;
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
  c.measures = "unweighted, R² and R³: W = Voronoi vertices certified in S_{2ε²} (R³: the first 200 in an evenly spreading order); Betti numbers (Z/2, Z/3) of the exact union vs S";
  c.run = [c](SampleContext& s) { return run_theorem_5_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
