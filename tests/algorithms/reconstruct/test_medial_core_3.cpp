// The extended medial-axis core in R³ (thesis Thm 5.4, Sec. 5.2.2, 5.4; algorithms/reconstruct/medial_core_3.h):
// W points' exact flow lines joined to the core at exact vertices, facets' flow closures, the
// Dey–Zhao filter. Expected values come from the geometry of the inputs, not from the code.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/reconstruct/medial_core_3.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/topology/betti_numbers.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>
#include <set>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {

struct Built3 {
  PointSet sites;
  Kernel kernel;
  DelaunayComplex complex;
  CriticalAnalysis analysis;
  explicit Built3(PointSet s) : sites(std::move(s)), kernel(sites), complex(sites), analysis(find_critical_points(sites)) {}
};

/// β over Z/2 and Z/3, padded with zeros to three numbers.
void require_betti(const topology::SimplicialComplex& complex, const std::vector<int>& expected) {
  for (const auto& field : topology::betti_numbers(complex, {2, 3})) {
    std::vector<int> b = field.values;
    b.resize(3, 0);
    CAPTURE(field.prime, field.values, complex.f_vector());
    REQUIRE(b == expected);
  }
}

/// Whether the exact point y is a vertex of a triangle of the complex.
bool vertex_of_a_triangle(const topology::SimplicialComplex& complex, const ExactPoint& y) {
  for (std::size_t t = 0; t < complex.count(2); ++t)
    for (topology::VertexId v : complex.simplex(2, t))
      if (complex.position(v) == y) return true;
  return false;
}

Built3 acute_tetrahedron() { return Built3(exact_points(3, {{0, 0, 0}, {4, 0, 0}, {2, 4, 0}, {2, 1, 3}})); }

/// A perturbed octahedron around the site 0 = origin: V_0 is bounded, the other cells are not.
Built3 octahedron_with_centre() {
  return Built3(exact_points(3, {{0, 0, 0},
                                 {2, Rational(1, 7), Rational(1, 11)},
                                 {-2, Rational(1, 13), Rational(-1, 5)},
                                 {Rational(1, 9), 2, Rational(-1, 17)},
                                 {Rational(-1, 3), -2, Rational(1, 19)},
                                 {Rational(1, 23), Rational(-1, 29), 2},
                                 {Rational(1, 31), Rational(1, 37), -2}}));
}

}  // namespace

TEST_CASE("extended core in R³: a W point's line entering a 1-saddle's surface is joined at an exact vertex",
          "[algorithms][medial_core_3]") {
  // The acute tetrahedron's edge 01 is Gabriel: its saddle m = (2, 0, 0) lies strictly inside the
  // facet V(01) ⊂ {x = 2} (squared distances 4 to sites 0, 1; 16 to site 2, 10 to site 3), and
  // Um(m) is V(01) with its sides (cut by the box): a disc, β = (1, 0, 0). Points of V_0 flow
  // radially from site 0 (Lemma 2.6):
  //   (1, 0, 0)        reaches m itself and stops (m is critical);
  //   (1, 1/4, 1/8)    lands on y = (2, 1/2, 1/4) strictly inside V(01) (squared distances 4.3125
  //                    to 0, 12.3125 to 2, 7.8125 to 3) and continues in V(01), inside Um(m);
  //   m                W at the saddle: a point of Um(m).
  // Each union is the disc with a segment attached at one point (or nothing added): β stays
  // (1, 0, 0) — unless the entry point is not a vertex of the disc's triangles, when the segment
  // is a second component.
  const Built3 b = acute_tetrahedron();
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  const Simplex edge{SiteId(0), SiteId(1)};
  const UnstableManifold3 um = unstable_manifold_3(geometry, edge, b.analysis.critical);
  const ExactPoint m{2, 0, 0};
  REQUIRE(um.location == m);
  const ExtendedCore3 alone = medial_core_3(geometry, {um}, b.analysis.critical, CoreExtension{});
  require_betti(alone.core.complex, {1, 0, 0});
  REQUIRE(alone.core.saddles_1 == 1);
  const ExactPoint to_saddle{1, 0, 0}, to_facet{1, Rational(1, 4), Rational(1, 8)};
  const ExactPoint y{2, Rational(1, 2), Rational(1, 4)};
  for (const std::vector<ExactPoint>& w : {std::vector<ExactPoint>{to_saddle}, std::vector<ExactPoint>{to_facet},
                                          std::vector<ExactPoint>{m}, std::vector<ExactPoint>{to_saddle, to_facet, m}}) {
    CoreExtension e;
    e.points = w;
    const ExtendedCore3 x = medial_core_3(geometry, {um}, b.analysis.critical, e);
    CAPTURE(w.size(), w.front());
    REQUIRE(x.points == w.size());
    REQUIRE(x.lines_at_piece_limit == 0);
    require_betti(x.core.complex, {1, 0, 0});
    if (w.front() != to_facet) REQUIRE(vertex_of_a_triangle(x.core.complex, m));  // the line's end, or W's point
    if (w.front() == to_facet || w.size() == 3) REQUIRE(vertex_of_a_triangle(x.core.complex, y));  // where it lands
  }
  // Overlapping pieces are identified: Um(m) given twice is the same complex as once (X ∪ X = X).
  const ExtendedCore3 twice = medial_core_3(geometry, {um, um}, b.analysis.critical, CoreExtension{});
  REQUIRE(twice.core.complex.f_vector() == alone.core.complex.f_vector());
  // Without the 1-saddle's surface the line from (1, 0, 0) is a segment on its own: β = (1, 0, 0)
  // too, and a W point far from it adds a component.
  CoreExtension two;
  two.points = {to_saddle, ExactPoint{2, 10, 10}};
  const ExtendedCore3 apart = medial_core_3(geometry, {}, b.analysis.critical, two);
  // (2, 10, 10) flows to infinity (no finite maximum owns it: its line is unbounded, cut by the box)
  REQUIRE(apart.lines_unbounded == 1);
  for (const auto& field : topology::betti_numbers(apart.core.complex, {2})) REQUIRE(field.values[0] == 2);
}

TEST_CASE("extended core in R³: the facet filter selects every bounded facet or none", "[algorithms][medial_core_3]") {
  const Built3 b = octahedron_with_centre();
  REQUIRE(b.analysis.general_position());
  // No Delaunay tetrahedron holds its circumcenter (each (0, ≈2e_i, ≈2e_j, ≈2e_k) has it near
  // (±1, ±1, ±1), beyond its far face): no finite maximum, every flow line goes to infinity.
  for (const Simplex& c : b.analysis.critical) REQUIRE(c.dimension() < 3);
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  // ‖p − q‖ ≤ ‖p − v‖ + ‖v − q‖ = 2‖v − p‖ at every Voronoi vertex v of V(pq): ratio 2 selects nothing.
  CoreExtension none;
  none.ratio = Rational(2);
  const ExtendedCore3 n = medial_core_3(geometry, {}, b.analysis.critical, none);
  REQUIRE(n.facets_bounded == 6);  // V(0k), k = 1..6: V_0 is bounded, the other facets are not
  REQUIRE(n.facets_selected == 0);
  REQUIRE(n.outside_filters == 0);
  REQUIRE(n.undecided_filters == 0);
  REQUIRE(n.core.complex.vertex_count() == 0);
  // ratio 0: every bounded facet meets it; every closure reaches infinity (no finite maximum),
  // so none lies in a reduced shape: all six are left out as outside the inner flow.
  CoreExtension all;
  all.ratio = Rational(0);
  const ExtendedCore3 a = medial_core_3(geometry, {}, b.analysis.critical, all);
  REQUIRE(a.facets_bounded == 6);
  REQUIRE(a.outside_filters == 6);
  REQUIRE(a.facets_selected == 0);
  // The angle condition: every ∠pvq at a vertex of V(0k) is > 60° (the triangle p v q has
  // |pv| = |qv| ≈ √3 and |pq| ≈ 2 ⇒ ∠ ≈ 70.5°) and < 90°: cos enclosures of 60° and 90°.
  CoreExtension wide, right;
  wide.angle_cosine = std::make_pair(Rational(1, 2), Rational(1, 2));
  right.angle_cosine = std::make_pair(Rational(0), Rational(0));
  const ExtendedCore3 w = medial_core_3(geometry, {}, b.analysis.critical, wide);
  REQUIRE(w.outside_filters + w.facets_selected == 6);
  const ExtendedCore3 r = medial_core_3(geometry, {}, b.analysis.critical, right);
  REQUIRE(r.outside_filters + r.facets_selected == 0);
  REQUIRE(r.undecided_filters == 0);
}

TEST_CASE("the flow closure of a Voronoi facet: Um of its saddle for a Gabriel edge, flow-closed for any",
          "[algorithms][medial_core_3]") {
  const Built3 b = acute_tetrahedron();
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  // every facet of four sites is unbounded
  REQUIRE_THROWS_AS(facet_flow_closure_3(geometry, Simplex{SiteId(0), SiteId(1)}, b.analysis.critical), std::invalid_argument);
  const Built3 t(random_torus_points(600, 2.0, 0.7, 5));
  VoronoiGeometry3 g(t.kernel, t.complex);
  std::set<Simplex> critical(t.analysis.critical.begin(), t.analysis.critical.end());
  std::size_t gabriel = 0, other = 0, probes = 0;
  for (const DelaunayComplex::Cell& c : t.complex.finite_cells()) {
    if (gabriel >= 2 && other >= 3) break;
    const Simplex e{SiteId(c[0]), SiteId(c[1])};
    if (g.facet(e).polygon.unbounded()) continue;
    const bool saddle = critical.count(e) > 0;
    if ((saddle && gabriel >= 2) || (!saddle && other >= 3)) continue;
    const UnstableManifold3 closure = facet_flow_closure_3(g, e, t.analysis.critical);
    REQUIRE_FALSE(closure.piece_limit);
    REQUIRE(std::count(closure.contains.begin(), closure.contains.end(), e) == (saddle ? 1 : 0));
    if (saddle) {
      const UnstableManifold3 um = unstable_manifold_3(g, e, t.analysis.critical);
      REQUIRE(um.polygons.size() == closure.polygons.size());
      REQUIRE(um.segments.size() == closure.segments.size());
      REQUIRE(um.contains == closure.contains);
      ++gabriel;
    } else {
      ++other;
    }
    // φ-closed: the facet's vertices and a point inside, traced exactly, stay in the closure.
    std::vector<ExactPoint> seeds;
    for (const HomPoint& v : g.facet(e).polygon.vertices) seeds.push_back(v.x);
    ExactPoint inside{0, 0, 0};
    for (const ExactPoint& v : seeds)
      for (int k = 0; k < 3; ++k) inside[k] += v[k] / static_cast<long>(seeds.size());
    seeds.push_back(inside);
    for (const ExactPoint& x : seeds) {
      REQUIRE(unstable_manifold_contains(t.kernel, closure, x));
      const FlowLine line = trace_flow(t.kernel, t.complex, x);
      for (const FlowPiece& piece : line.pieces)
        if (!piece.end.empty()) {
          REQUIRE(unstable_manifold_contains(t.kernel, closure, piece.end));
          ++probes;
        }
    }
  }
  REQUIRE(other == 3);
  REQUIRE(probes > 0);
}

TEST_CASE("extended core of a torus sample: W deep inside and Dey–Zhao facets keep the solid torus's Betti numbers",
          "[algorithms][medial_core_3][3d]") {
  // As in test_unstable_manifold_3.cpp: inner medial-axis critical points are those within r/2
  // of the core circle of the torus R = 2, r = 7/10; S is a solid torus, β = (1, 1, 0) — from the
  // surface. W: the Voronoi vertices within r/4 of the core circle (deep in S) and the facets
  // meeting the angle condition ∠pvq > 170° (cos enclosure [−0.98481, −0.98480] ∋ cos 170° ≈ −0.984808).
  const Built3 b(random_torus_points(1500, 2.0, 0.7, 9));
  const Rational R = 2;
  auto within = [&](const ExactPoint& c, const Rational& s) {
    const Rational rho2 = c[0] * c[0] + c[1] * c[1];
    const Rational lhs = rho2 + R * R + c[2] * c[2] - s * s;  // < 2Rρ
    if (lhs < 0) return true;
    return lhs * lhs < 4 * R * R * rho2;
  };
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  std::vector<UnstableManifold3> core;
  for (const Simplex& c : b.analysis.critical)
    if (c.dimension() > 0 && within(b.kernel.weighted_circumcenter(c), Rational(7, 20)))
      core.push_back(unstable_manifold_3(geometry, c, b.analysis.critical));
  CoreExtension e;
  std::set<ExactPoint> seen;
  for (const DelaunayComplex::Cell& t : b.complex.finite_cells()) {
    const ExactPoint v = b.kernel.weighted_circumcenter(Simplex{SiteId(t[0]), SiteId(t[1]), SiteId(t[2]), SiteId(t[3])});
    if (within(v, Rational(7, 40)) && seen.insert(v).second && seen.size() % 5 == 0) e.points.push_back(v);
  }
  e.angle_cosine = std::make_pair(Rational(-98481, 100000), Rational(-98480, 100000));
  const ExtendedCore3 x = medial_core_3(geometry, core, b.analysis.critical, e);
  std::cout << "extended torus core: " << x.points << " W points, " << x.facets_selected << " of " << x.facets_bounded
            << " bounded facets (" << x.outside_filters << " outside, " << x.undecided_filters << " undecided), "
            << x.core.complex.count(0) << " vertices" << std::endl;
  REQUIRE(x.core.incomplete == 0);
  REQUIRE(x.incomplete_facets == 0);
  REQUIRE(x.points > 10);
  REQUIRE(x.facets_selected > 0);
  REQUIRE(x.lines_unbounded == 0);  // deep points flow to inner maxima
  require_betti(x.core.complex, {1, 1, 0});
}
