// Stable manifolds in the plane by Inflow, cross-checked with the flow tracer (Prop. 2.14) and
// for tiling (Prop. 2.20): probes flow to the critical point whose stable manifold holds them.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using flowcert::testing::exact_points;

TEST_CASE("stable manifold of an acute triangle's maximum is the triangle", "[algorithms][stable]") {
  // Three sites, acute: every Voronoi edge is a ray through its Gabriel edge's midpoint, so
  // Sm(max) = the six triangles (site, midpoint, circumcenter) = the Delaunay triangle.
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 3}});
  const StableManifold2 sm = stable_manifold_2(Kernel(sites), DelaunayComplex(sites), Simplex{SiteId(0), SiteId(1), SiteId(2)});
  REQUIRE(sm.triangles.size() == 6);
  REQUIRE(stable_manifold_contains(sm, {1, 1}));
  REQUIRE(stable_manifold_contains(sm, {2, Rational(29, 10)}));
  REQUIRE_FALSE(stable_manifold_contains(sm, {2, Rational(31, 10)}));
  REQUIRE_FALSE(stable_manifold_contains(sm, {-1, 0}));
  REQUIRE(sm.degeneracies.empty());
}

TEST_CASE("stable manifolds: simplices without a critical point are rejected", "[algorithms][stable]") {
  // a(0,0), b(2,0), c(−1,8): obtuse at a, so the circumcenter is outside the triangle, and a lies
  // inside the diametral circle of bc.
  const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {-1, 8}});
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  REQUIRE_THROWS_AS(stable_manifold_2(kernel, complex, Simplex{SiteId(0), SiteId(1), SiteId(2)}), std::invalid_argument);
  REQUIRE_THROWS_AS(stable_manifold_2(kernel, complex, Simplex{SiteId(1), SiteId(2)}), std::invalid_argument);
  REQUIRE(stable_manifold_2(kernel, complex, Simplex{SiteId(0), SiteId(1)}).segments.size() == 1);
  REQUIRE_THROWS_AS(stable_manifold_2(kernel, complex, Simplex{SiteId(0), SiteId(7)}), std::invalid_argument);
}

TEST_CASE("stable manifold of a maximum whose saddle sits at a Voronoi vertex (Assumption 2.2)",
          "[algorithms][stable][degenerate]") {
  // fuzz/regressions/stable/maximum_with_saddles_at_voronoi_vertices, reduced: the acute
  // triangle (0,0),(4,0),(2,3) with c = (2, 5/6), and (2,−2) across its bottom edge, whose right
  // triangle has its circumcenter at the edge's midpoint (2, 0). The Voronoi edge from c down to
  // (2, 0) still flows into c.
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 3}, {2, -2}});
  const StableManifold2 sm =
      stable_manifold_2(Kernel(sites), DelaunayComplex(sites), Simplex{SiteId(0), SiteId(1), SiteId(2)});
  REQUIRE(sm.triangles.size() == 6);
  REQUIRE(stable_manifold_contains(sm, {2, Rational(1, 2)}));
  REQUIRE_FALSE(stable_manifold_contains(sm, {2, Rational(-1, 2)}));
  REQUIRE_FALSE(sm.degeneracies.empty());
}

namespace {

/// Prop. 2.14 (b) and the tiling: each of 400 random probes in [−1.1, 1.1]² lies in exactly the
/// closure of the maximum its exact flow line reaches, in none when it flows to ∞.
void require_probes_tile(const Kernel& kernel, const DelaunayComplex& complex, const std::vector<StableManifold2>& maxima,
                         std::uint64_t seed) {
  SampleRandom random(seed + 1000);
  for (int probe = 0; probe < 400; ++probe) {
    const ExactPoint x{Rational(random.uniform(-1.1, 1.1)), Rational(random.uniform(-1.1, 1.1))};
    const FlowLine line = trace_flow(kernel, complex, x);
    std::size_t holding = 0;
    const StableManifold2* holder = nullptr;
    for (const StableManifold2& sm : maxima)
      if (stable_manifold_contains(sm, x)) {
        ++holding;
        holder = &sm;
      }
    INFO("probe (" << x[0].get_d() << ", " << x[1].get_d() << "), " << line.pieces.size() << " flow pieces");
    if (line.end == FlowEnd::Infinity) {
      REQUIRE(holding == 0);  // in the stable manifold of the maximum at infinity
    } else {
      REQUIRE(line.end == FlowEnd::CriticalPoint);
      REQUIRE(line.critical.dimension() == 2);  // random probes miss the lower-dimensional Sm
      REQUIRE(holding == 1);
      REQUIRE(holder->critical == line.critical);
    }
  }
}

}  // namespace

TEST_CASE("Inflow and the flow tracer agree, and stable manifolds tile the plane (2D)",
          "[algorithms][stable][prop-2.14][prop-2.20]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    INFO("seed " << seed);
    const PointSet sites = random_cube_points(200, 2, seed);
    const DelaunayComplex complex(sites);
    const Kernel kernel(sites);
    const CriticalAnalysis critical = find_critical_points(sites);
    REQUIRE(critical.general_position());
    std::vector<StableManifold2> maxima;
    for (const Simplex& s : critical.critical)
      if (s.dimension() == 2) maxima.push_back(stable_manifold_2(kernel, complex, s));
    REQUIRE(maxima.size() == critical.critical_counts[2]);
    require_probes_tile(kernel, complex, maxima, seed);
  }
}

TEST_CASE("weighted planar Inflow: the tracer agrees, the maxima tile the plane, sites outside their power cells",
          "[algorithms][stable][weighted][prop-2.14][prop-2.20]") {
  std::size_t outside_cells = 0, clipped_saddles = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const double max_weight = seed <= 4 ? 0.02 : 0.06;  // hidden sites, sites off their cells
    INFO("seed " << seed << ", weights below " << max_weight);
    const PointSet sites = random_cube_points(120, 2, seed, max_weight);
    REQUIRE(sites.weighted());
    const DelaunayComplex complex(sites);
    const Kernel kernel(sites);
    const CriticalAnalysis critical = find_critical_points(sites);
    REQUIRE(critical.general_position());
    std::vector<StableManifold2> maxima;
    for (const Simplex& s : critical.critical) {
      const StableManifold2 sm = stable_manifold_2(kernel, complex, s);
      REQUIRE(sm.degeneracies.empty());
      if (s.dimension() == 2) {
        REQUIRE(!sm.triangles.empty());
        // (a) every triangle's centroid flows to c
        for (const auto& t : sm.triangles) {
          const ExactPoint g{(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3};
          const FlowLine line = trace_flow(kernel, complex, g);
          REQUIRE(line.end == FlowEnd::CriticalPoint);
          REQUIRE(line.critical == s);
        }
        maxima.push_back(sm);
      } else if (s.dimension() == 1) {
        // the segments' quarter points flow to the saddle; segments other than the two halves
        // of the edge are clipped or bent ones
        REQUIRE(sm.segments.size() >= 2);
        clipped_saddles += sm.segments.size() > 2 || !(sm.segments[0][1] == sites.exact_point(s[0]) &&
                                                       sm.segments[1][1] == sites.exact_point(s[1]));
        for (const auto& seg : sm.segments)
          for (const Rational& t : {Rational(1, 4), Rational(3, 4)}) {
            const ExactPoint x{seg[0][0] + t * (seg[1][0] - seg[0][0]), seg[0][1] + t * (seg[1][1] - seg[0][1])};
            const FlowLine line = trace_flow(kernel, complex, x);
            REQUIRE(line.end == FlowEnd::CriticalPoint);
            REQUIRE(line.critical == s);
          }
      }
    }
    // sites outside their own power cell (their triangles are clipped)
    for (std::uint32_t i = 0; i < sites.size(); ++i) {
      const std::optional<std::vector<SiteId>> link = complex.link({SiteId(i)});
      if (!link) continue;
      const ExactPoint p = sites.exact_point(SiteId(i));
      for (SiteId s : *link)
        if (kernel.power(SiteId(i), p) > kernel.power(s, p)) {
          ++outside_cells;
          break;
        }
    }
    // (b) and the tiling: a probe flowing to a maximum lies in exactly its closure; none for ∞
    require_probes_tile(kernel, complex, maxima, seed);
  }
  CHECK(outside_cells > 0);   // the weighted cases were exercised
  CHECK(clipped_saddles > 0);
}
