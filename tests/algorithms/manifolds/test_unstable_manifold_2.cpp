// Outflow in the plane (algorithms/manifolds/unstable_manifold_2.h), weighted and unweighted, against two
// independent computations: the exact tracer (Prop. 2.19: points of V(c) flow inside Um(c)) and
// Inflow (Lemma 2.21: c′ ∈ Um(c) iff c ∈ cl Sm(c′)).
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {

/// Every breakpoint of the exact flow line from x inside Outflow's box lies in Um; a line that
/// leaves the box (it never returns) or goes to ∞ needs `unbounded`.
void require_flows_inside(const PlanarOutflow& outflow, const Kernel& kernel, const DelaunayComplex& complex,
                          const PlanarUnstableManifold& um, const ExactPoint& x) {
  const FlowLine line = trace_flow(kernel, complex, x);
  INFO("from (" << x[0].get_d() << ", " << x[1].get_d() << "), " << line.pieces.size() << " pieces");
  auto in_box = [&](const ExactPoint& y) {
    for (int a = 0; a < 2; ++a)
      if (y[a] < outflow.box_lo()[a] || y[a] > outflow.box_hi()[a]) return false;
    return true;
  };
  for (const FlowPiece& piece : line.pieces) {
    if (piece.end.empty()) break;
    INFO("breakpoint (" << piece.end[0].get_d() << ", " << piece.end[1].get_d() << "), driver (" << piece.driver[0].get_d()
                        << ", " << piece.driver[1].get_d() << ")");
    if (!in_box(piece.end)) {
      REQUIRE(um.unbounded);
      return;
    }
    REQUIRE(planar_unstable_contains(um, piece.end));
  }
  if (line.end == FlowEnd::Infinity) REQUIRE(um.unbounded);
}

/// Random points of V(c): rational convex combinations of the cell polygon's vertices (sites), or
/// points of V(l) between z(l) and its ends (saddles).
std::vector<ExactPoint> points_of_voronoi_face(const PlanarUnstableManifold& um, SampleRandom& random) {
  std::vector<ExactPoint> out;
  if (um.critical.dimension() == 0) {
    const std::vector<ExactPoint>& cell = um.regions.at(0);
    for (int k = 0; k < 6; ++k) {
      std::vector<Rational> w;
      Rational total = 0;
      for (std::size_t i = 0; i < cell.size(); ++i) {
        w.push_back(Rational(static_cast<long>(random.uniform(1, 1000))));
        total += w.back();
      }
      ExactPoint x{0, 0};
      for (std::size_t i = 0; i < cell.size(); ++i)
        for (int a = 0; a < 2; ++a) x[a] += w[i] / total * cell[i][a];
      out.push_back(x);
    }
  } else if (um.critical.dimension() == 1) {
    for (std::size_t s = 0; s < um.segments.size() && s < 2; ++s)
      for (const Rational& t : {Rational(1, 3), Rational(2, 3)})
        out.push_back({um.segments[s][0][0] + t * (um.segments[s][1][0] - um.segments[s][0][0]),
                       um.segments[s][0][1] + t * (um.segments[s][1][1] - um.segments[s][0][1])});
  }
  return out;
}

}  // namespace

TEST_CASE("planar Outflow: a site's cell and its vertices' flow lines when unweighted", "[algorithms][unstable][prop-2.19]") {
  const PointSet sites = random_cube_points(150, 2, 3);
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const PlanarOutflow outflow(kernel, complex);
  SampleRandom random(11);
  for (std::uint32_t i = 0; i < sites.size(); i += 7) {
    const PlanarUnstableManifold um = outflow.manifold(Simplex{SiteId(i)});
    const SiteUnstableManifold2 reference = site_unstable_manifold_2(kernel, complex, SiteId(i));
    REQUIRE(um.transversal_sweeps == 0);  // no transversal Voronoi edge without weights
    REQUIRE(um.regions.size() == 1);
    for (const ExactPoint& v : reference.cell) REQUIRE(planar_unstable_contains(um, v));
    for (const UnstableBranch& b : reference.flow_lines)
      for (const ExactPoint& x : b.points) REQUIRE(planar_unstable_contains(um, x));
    bool line_to_infinity = false;
    for (const UnstableBranch& b : reference.flow_lines) line_to_infinity |= b.ray.has_value();
    REQUIRE(um.unbounded == (!reference.rays.empty() || line_to_infinity));
    for (const ExactPoint& x : points_of_voronoi_face(um, random)) require_flows_inside(outflow, kernel, complex, um, x);
  }
}

TEST_CASE("planar Outflow, weighted: V(c) flows inside Um(c) (Prop. 2.19) and the poset matches Inflow's (Lemma 2.21)",
          "[algorithms][unstable][weighted][prop-2.19][lem-2.21]") {
  std::size_t sweeps = 0, pairs_in = 0, pairs_checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const double max_weight = seed <= 3 ? 0.02 : 0.06;
    INFO("seed " << seed << ", weights below " << max_weight);
    const PointSet sites = random_cube_points(100, 2, seed, max_weight);
    const DelaunayComplex complex(sites);
    const Kernel kernel(sites);
    const CriticalAnalysis critical = find_critical_points(sites);
    REQUIRE(critical.general_position());
    const PlanarOutflow outflow(kernel, complex);
    SampleRandom random(seed + 77);
    std::vector<PlanarUnstableManifold> um;
    std::vector<StableManifold2> sm;
    for (const Simplex& c : critical.critical) {
      um.push_back(outflow.manifold(c));
      sm.push_back(stable_manifold_2(kernel, complex, c));
      REQUIRE(um.back().degeneracies.empty());
      sweeps += um.back().transversal_sweeps;
      for (const ExactPoint& x : points_of_voronoi_face(um.back(), random)) require_flows_inside(outflow, kernel, complex, um.back(), x);
    }
    // Lemma 2.21 on the finite critical points: c′ ∈ Um(c) iff c ∈ cl Sm(c′), c ≠ c′.
    for (std::size_t i = 0; i < um.size(); ++i)
      for (std::size_t j = 0; j < um.size(); ++j) {
        if (i == j || critical.critical[j].dimension() <= critical.critical[i].dimension()) continue;
        const bool outflow_says = planar_unstable_contains(um[i], um[j].location);
        const bool inflow_says = stable_manifold_contains(sm[j], um[i].location);
        INFO("c = " << i << " (index " << critical.critical[i].dimension() << "), c' = " << j << " (index "
                    << critical.critical[j].dimension() << ") at (" << um[j].location[0].get_d() << ", "
                    << um[j].location[1].get_d() << "); Um(c): " << um[i].regions.size() << " regions, "
                    << um[i].segments.size() << " segments, " << um[i].lines.size() << " lines, "
                    << um[i].transversal_sweeps << " sweeps; Sm(c'): " << sm[j].triangles.size() << " triangles");
        REQUIRE(outflow_says == inflow_says);
        pairs_in += outflow_says;
        ++pairs_checked;
      }
  }
  CHECK(sweeps > 0);  // transversal edges were swept
  CHECK(pairs_in > 0);
  INFO(pairs_checked);
}

TEST_CASE("planar Outflow: a sweep across a transversal edge", "[algorithms][unstable][weighted]") {
  // p = (0,0) with weight 3/2 and q = (1,0) unweighted: the power bisector is x = 5/4, beyond q,
  // so q lies in V(p) (no minimum) and the edge V(pq) is transversal into V(q): its driver is q
  // and Um(p) goes on into V(q), radially from q.
  const PointSet sites = exact_points(2, {{0, 0}, {1, 0}, {Rational(1, 2), 3}, {Rational(1, 2), -3}},
                                      {Rational(3, 2), 0, 0, 0});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const PlanarOutflow outflow(kernel, complex);
  const PlanarUnstableManifold um = outflow.manifold(Simplex{SiteId(0)});
  REQUIRE(um.degeneracies.empty());
  REQUIRE(um.transversal_sweeps >= 1);
  REQUIRE(planar_unstable_contains(um, {1, 0}));                // q, inside V(p)
  REQUIRE(planar_unstable_contains(um, {2, 0}));                // swept: in V(q), beyond the edge
  REQUIRE(planar_unstable_contains(um, {3, Rational(1, 5)}));
  REQUIRE_FALSE(planar_unstable_contains(um, {Rational(1, 2), 4}));  // V(a) above: not reached
  REQUIRE_THROWS_AS(outflow.manifold(Simplex{SiteId(1)}), std::invalid_argument);  // q ∉ V(q)
  SampleRandom random(5);
  for (const ExactPoint& x : points_of_voronoi_face(um, random)) require_flows_inside(outflow, kernel, complex, um, x);
}
