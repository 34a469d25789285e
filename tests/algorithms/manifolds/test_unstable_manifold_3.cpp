// 3D unstable manifolds by Outflow (Prop. 2.19) and the incidence poset from the unstable side
// (Lemma 2.21): exact pieces on the Voronoi 2-skeleton, checked against the exact tracer and
// against posets derived by hand from the geometry of the inputs.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/topology/betti_numbers.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/algorithms/complex/unstable_flow_complex.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <iostream>
#include <map>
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

/// x lies on the closed Voronoi face V(face): equidistant to face's sites, no site closer.
bool on_voronoi_face(const Kernel& kernel, const Simplex& face, const ExactPoint& x) {
  const GeneralizedGradient g = kernel.generalized_gradient(x);
  for (SiteId s : face)
    if (std::find(g.closest_sites.begin(), g.closest_sites.end(), s) == g.closest_sites.end()) return false;
  return true;
}

/// Every finite vertex of every piece of Um(c) lies on the closed Voronoi face it is tagged with.
void require_on_skeleton(const Kernel& kernel, const UnstableManifold3& um) {
  for (const UnstablePolygon& p : um.polygons)
    for (const HomPoint& v : p.vertices)
      if (v.finite) REQUIRE(on_voronoi_face(kernel, p.face, v.x));
  for (const UnstableSegment& s : um.segments)
    for (const HomPoint* v : {&s.a, &s.b})
      if (v->finite) REQUIRE(on_voronoi_face(kernel, s.face, v->x));
}

/// Exact points of V(c): its vertices and rational convex combinations, traced; every breakpoint
/// must lie in Um(c) (Prop. 2.19, φ(V(c)) ⊆ Um(c)). Returns the number of points checked.
std::size_t require_flow_closed(const Built3& b, const UnstableManifold3& um, SampleRandom& random) {
  std::vector<ExactPoint> seeds;
  auto finite_vertices = [](const UnstablePolygon& p) {
    std::vector<ExactPoint> out;
    for (const HomPoint& v : p.vertices)
      if (v.finite) out.push_back(v.x);
    return out;
  };
  std::vector<std::vector<ExactPoint>> polys;
  if (um.index == 0)
    for (const UnstablePolygon& f : um.cell_facets) polys.push_back(finite_vertices(f));
  if (um.index == 1) polys.push_back(finite_vertices(um.polygons.front()));
  for (const auto& verts : polys) {
    if (verts.empty()) continue;
    for (int k = 0; k < 3; ++k) {
      // a rational convex combination of the vertices (and of the site for V_p)
      std::vector<Rational> w;
      Rational total = 0;
      for (std::size_t i = 0; i < verts.size(); ++i) {
        w.emplace_back(static_cast<long>(random.next() % 7 + 1));
        total += w.back();
      }
      ExactPoint x{0, 0, 0};
      for (std::size_t i = 0; i < verts.size(); ++i)
        for (int a = 0; a < 3; ++a) x[a] += w[i] / total * verts[i][a];
      if (um.index == 0)
        for (int a = 0; a < 3; ++a) x[a] = (x[a] + um.location[a]) / 2;  // inside V_p
      seeds.push_back(x);
    }
    seeds.push_back(verts.front());
  }
  for (const ExactPoint& x : seeds) {
    REQUIRE(unstable_manifold_contains(b.kernel, um, x));
    const FlowLine line = trace_flow(b.kernel, b.complex, x);
    for (const FlowPiece& piece : line.pieces)
      if (!piece.end.empty()) REQUIRE(unstable_manifold_contains(b.kernel, um, piece.end));
  }
  return seeds.size();
}

}  // namespace

TEST_CASE("an unbounded polygon with two sides holds its wedge, not the opposite one", "[algorithms][unstable3]") {
  // fuzz regression unstable/polygon_contains_opposite_wedge: no two sides disagreeing on a point
  // is also true of the opposite wedge
  const auto p = [](int x, int y) { return ExactPoint{Rational(x), Rational(y), Rational(0)}; };
  const UnstablePolygon wedge{Simplex{SiteId(0), SiteId(1)}, {{p(0, 0), true}, {p(1, 0), false}, {p(0, 1), false}}};
  CHECK(piece_contains(wedge, p(1, 1)));
  CHECK(piece_contains(wedge, p(5, 0)));  // on a side
  CHECK(piece_contains(wedge, p(0, 0)));  // the vertex
  CHECK_FALSE(piece_contains(wedge, p(-1, -1)));  // the opposite wedge
  CHECK_FALSE(piece_contains(wedge, p(-1, 2)));
  CHECK_FALSE(piece_contains(wedge, ExactPoint{Rational(1), Rational(1), Rational(1)}));  // off the plane
  // a bounded triangle, as before
  const UnstablePolygon triangle{Simplex{SiteId(0), SiteId(1)}, {{p(0, 0), true}, {p(4, 0), true}, {p(0, 4), true}}};
  CHECK(piece_contains(triangle, p(1, 1)));
  CHECK_FALSE(piece_contains(triangle, p(-1, -1)));
  CHECK_FALSE(piece_contains(triangle, p(3, 3)));
}

TEST_CASE("unstable manifolds of an acute tetrahedron: the poset is the face order plus infinity", "[algorithms][unstable3]") {
  // Acute tetrahedron, all faces acute, circumcenter inside: every face is critical (1+4+6+4).
  const Built3 b(exact_points(3, {{0, 0, 0}, {4, 0, 0}, {2, 4, 0}, {2, 1, 3}}));
  REQUIRE(b.analysis.critical.size() == 15);
  REQUIRE(b.analysis.general_position());
  const std::vector<FlowCell> cells = unstable_cells_3(b.kernel, b.analysis.critical);
  std::vector<std::string> events;
  const std::vector<Incidence> traced = traced_incidences_3(b.kernel, b.complex, cells, events);
  CAPTURE(events);
  REQUIRE(events.empty());
  // By hand: Um(σ) contains z(τ) for every proper coface τ of σ and ∞ (every face but the cell
  // is on the hull: its Voronoi face is unbounded); the maximum's Um is the point.
  std::set<Incidence> expected;
  const CriticalId inf(static_cast<std::uint32_t>(cells.size() - 1));
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    if (cells[i].index < 3) expected.insert({CriticalId(static_cast<std::uint32_t>(i)), inf});
    for (std::size_t j = 0; j + 1 < cells.size(); ++j) {
      if (cells[j].index <= cells[i].index) continue;
      const Simplex& s = cells[i].simplex;
      if (std::all_of(s.begin(), s.end(), [&](SiteId v) { return cells[j].simplex.contains(v); }))
        expected.insert({CriticalId(static_cast<std::uint32_t>(i)), CriticalId(static_cast<std::uint32_t>(j))});
    }
  }
  REQUIRE(expected.size() == 64);
  REQUIRE(std::set<Incidence>(traced.begin(), traced.end()) == expected);
}

TEST_CASE("unstable manifolds of random points in a cube: exact, on the 2-skeleton, flow-closed", "[algorithms][unstable3]") {
  for (std::uint64_t seed : {11u, 12u}) {
    std::cout << "unstable3 random cube seed " << seed << std::endl;
    const Built3 b(random_cube_points(18, 3, seed));
    REQUIRE(b.analysis.euler_sum() == 1);
    VoronoiGeometry3 geometry(b.kernel, b.complex);
    SampleRandom random(seed);
    std::size_t probes = 0;
    std::map<Simplex, int> index;
    for (const Simplex& c : b.analysis.critical) index[c] = c.dimension();
    for (const Simplex& c : b.analysis.critical) {
      const UnstableManifold3 um = unstable_manifold_3(geometry, c, b.analysis.critical);
      CAPTURE(seed, c.dimension());
      REQUIRE_FALSE(um.piece_limit);
      REQUIRE(std::find(um.contains.begin(), um.contains.end(), c) != um.contains.end());
      // Lemma 2.21 + Prop. 2.20 (2): every other critical point in Um(c) has a larger index.
      for (const Simplex& other : um.contains)
        if (!(other == c)) REQUIRE(index.at(other) > c.dimension());
      if (c.dimension() == 3) REQUIRE(um.contains.size() == 1);
      if (c.dimension() == 3) REQUIRE(um.polygons.empty());
      if (c.dimension() >= 1) require_on_skeleton(b.kernel, um);
      if (c.dimension() <= 1) probes += require_flow_closed(b, um, random);
    }
    REQUIRE(probes > 0);
  }
}

TEST_CASE("unstable manifold of a 1-saddle contains its facet and the saddle's neighbours", "[algorithms][unstable3]") {
  const Built3 b(random_cube_points(30, 3, 5));
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  std::size_t saddles = 0;
  for (const Simplex& c : b.analysis.critical) {
    if (c.dimension() != 1) continue;
    ++saddles;
    const UnstableManifold3 um = unstable_manifold_3(geometry, c, b.analysis.critical);
    REQUIRE(!um.polygons.empty());
    REQUIRE(um.polygons.front().face == c);
    // The midpoint of the facet's edge is the saddle: it is in the first polygon.
    REQUIRE(piece_contains(um.polygons.front(), um.location));
    // Every polygon of Um is in the plane of its facet: equidistant to the facet's two sites.
    for (const UnstablePolygon& p : um.polygons) {
      const ExactPoint a = b.sites.exact_point(p.face[0]), q = b.sites.exact_point(p.face[1]);
      for (const HomPoint& v : p.vertices) {
        if (!v.finite) continue;
        Rational da = 0, dq = 0;
        for (int k = 0; k < 3; ++k) {
          da += (v.x[k] - a[k]) * (v.x[k] - a[k]);
          dq += (v.x[k] - q[k]) * (v.x[k] - q[k]);
        }
        REQUIRE(da == dq);
      }
    }
  }
  REQUIRE(saddles > 0);
}

TEST_CASE("unstable manifolds on cospherical input report Assumption 1.3 and do not throw", "[algorithms][unstable3]") {
  // The eight corners of a cube plus its centre: every cube facet holds 4 cocircular sites, the
  // corners are cospherical (Assumption 1.3 fails), flow lines run through Voronoi vertices.
  std::vector<std::vector<Rational>> rows;
  for (int x : {0, 2})
    for (int y : {0, 2})
      for (int z : {0, 2}) rows.push_back({x, y, z});
  rows.push_back({1, 1, 1});
  const Built3 b(exact_points(3, rows));
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  std::size_t events = 0;
  for (const Simplex& c : b.analysis.critical) {
    const UnstableManifold3 um = unstable_manifold_3(geometry, c, b.analysis.critical);
    events += um.events.size();
    if (c.dimension() >= 1) require_on_skeleton(b.kernel, um);
  }
  for (std::uint32_t p = 0; p < 9; ++p) {
    const UnstableManifold3 um = unstable_manifold_3(geometry, Simplex{SiteId(p)}, b.analysis.critical);
    events += um.events.size();
  }
  REQUIRE(events > 0);
}

TEST_CASE("union of the unstable manifolds of an acute tetrahedron's saddles and maximum is contractible",
          "[algorithms][unstable3][union]") {
  // Every Voronoi facet of the 4 sites contains the Voronoi vertex c (the maximum): the union of
  // the 2-skeleton pieces is star-shaped from c, so β = (1, 0, 0) and χ = 1 — from the geometry,
  // not from the code. The box cut keeps that (each facet is a cone from c).
  const Built3 b(exact_points(3, {{0, 0, 0}, {4, 0, 0}, {2, 4, 0}, {2, 1, 3}}));
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  std::vector<UnstableManifold3> ums;
  for (const Simplex& c : b.analysis.critical)
    if (c.dimension() >= 1) ums.push_back(unstable_manifold_3(geometry, c, b.analysis.critical));
  const UnstableUnion u = union_of_unstable_manifolds(ums);
  REQUIRE(u.clipped);
  const auto betti = topology::betti_numbers(u.complex, {2, 3});
  for (const auto& field : betti) {
    CAPTURE(field.prime, field.values);
    REQUIRE(field.values.size() == 3);
    REQUIRE(field.values[0] == 1);
    REQUIRE(field.values[1] == 0);
    REQUIRE(field.values[2] == 0);
  }
  REQUIRE(topology::euler_characteristic(u.complex) == 1);
  // One facet alone (Um of one 1-saddle without its outflow pieces' duplicates) is a disk too.
}

TEST_CASE("union of two unstable manifolds sharing a 2-saddle glues along the common flow line",
          "[algorithms][unstable3][union]") {
  // Um of two 1-saddles of an acute tetrahedron whose edges share a triangle t: both facets
  // contain the Voronoi edge V(t) through z(t) and c; their union is two disks glued along an arc
  // (contractible), and the refinement labels the shared arc with both manifolds.
  const Built3 b(exact_points(3, {{0, 0, 0}, {4, 0, 0}, {2, 4, 0}, {2, 1, 3}}));
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  const UnstableManifold3 a = unstable_manifold_3(geometry, Simplex{SiteId(0), SiteId(1)}, b.analysis.critical);
  const UnstableManifold3 c = unstable_manifold_3(geometry, Simplex{SiteId(0), SiteId(2)}, b.analysis.critical);
  const UnstableUnion u = union_of_unstable_manifolds({a, c});
  const auto betti = topology::betti_numbers(u.complex, {2});
  REQUIRE(betti[0].values[0] == 1);
  REQUIRE(betti[0].values[1] == 0);
  bool shared = false;
  for (const auto& s : u.simplices) shared |= s.simplex.size() == 2 && s.manifolds.size() == 2;
  REQUIRE(shared);
}

TEST_CASE("the union of the unstable manifolds of a torus sample's inner medial-axis critical points is a circle",
          "[algorithms][unstable3][union][3d]") {
  // Chapter 5: C_P = ∪ Um(c) over the inner medial-axis critical points. For the torus R = 2,
  // r = 7/10 the inner shape is a solid torus whose medial axis is the core circle, so C_P should
  // have β = (1, 1, 0) — from the surface, not from the code. A critical point is taken as inner
  // medial when it lies within r/2 of the core circle (exactly: (ρ − R)² + z² < (r/2)², squared
  // out); surface critical points lie within O(ε²) of Σ, at distance ≈ r from the core.
  const std::uint64_t seed = 9;
  std::cout << "unstable3 torus seed " << seed << std::endl;
  const Built3 b(random_torus_points(1500, 2.0, 0.7, seed));
  const Rational R = 2, s = Rational(7, 20);
  auto near_core = [&](const ExactPoint& c) {
    const Rational rho2 = c[0] * c[0] + c[1] * c[1];
    const Rational lhs = rho2 + R * R + c[2] * c[2] - s * s;  // < 2Rρ
    if (lhs < 0) return true;
    return lhs * lhs < 4 * R * R * rho2;
  };
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  std::vector<UnstableManifold3> core;
  std::size_t by_index[4] = {0, 0, 0, 0};
  for (const Simplex& c : b.analysis.critical) {
    if (c.dimension() == 0) continue;
    if (!near_core(b.kernel.weighted_circumcenter(c))) continue;
    ++by_index[c.dimension()];
    core.push_back(unstable_manifold_3(geometry, c, b.analysis.critical));
    REQUIRE_FALSE(core.back().piece_limit);
  }
  std::cout << "inner medial-axis critical points of index 1, 2, 3: " << by_index[1] << ", " << by_index[2] << ", " << by_index[3]
            << std::endl;
  REQUIRE(by_index[3] > 0);
  const UnstableUnion u = union_of_unstable_manifolds(core);
  REQUIRE_FALSE(u.clipped);  // the core is bounded: no inner Um reaches infinity
  const auto betti = topology::betti_numbers(u.complex, {2, 3});
  for (const auto& field : betti) {
    CAPTURE(field.prime, field.values, u.complex.f_vector());
    REQUIRE(field.values.size() >= 2);
    REQUIRE(field.values[0] == 1);
    REQUIRE(field.values[1] == 1);
    for (std::size_t k = 2; k < field.values.size(); ++k) REQUIRE(field.values[k] == 0);
  }
}

TEST_CASE("the refinement's 2-cells of two 1-saddles' manifolds: one cell per facet piece class", "[algorithms][unstable3][union]") {
  // Um(m01) ∪ Um(m02) of the acute tetrahedron: the facets V(01) and V(02) are the only 2D pieces
  // (their edges are tangential: the flow stays on the Voronoi edges), each in one manifold only,
  // so the refinement has exactly two 2-cells, signatures {0} and {1}.
  const Built3 b(exact_points(3, {{0, 0, 0}, {4, 0, 0}, {2, 4, 0}, {2, 1, 3}}));
  VoronoiGeometry3 geometry(b.kernel, b.complex);
  const UnstableManifold3 a = unstable_manifold_3(geometry, Simplex{SiteId(0), SiteId(1)}, b.analysis.critical);
  const UnstableManifold3 c = unstable_manifold_3(geometry, Simplex{SiteId(0), SiteId(2)}, b.analysis.critical);
  REQUIRE(a.polygons.size() == 1);
  REQUIRE(c.polygons.size() == 1);
  const UnstableUnion u = union_of_unstable_manifolds({a, c});
  REQUIRE(u.cells.size() == 2);
  std::set<std::vector<std::uint32_t>> signatures;
  for (const auto& cell : u.cells) signatures.insert(cell.manifolds);
  REQUIRE(signatures == std::set<std::vector<std::uint32_t>>{{0}, {1}});
}
