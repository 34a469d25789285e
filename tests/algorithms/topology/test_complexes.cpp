// Complexes beyond closed surfaces: solids, disjoint unions, graphs, point sets, the empty
// complex, complexes from exact geometry, and random complexes (Euler–Poincaré formula).
#include "flowcert/algorithms/topology/topology_summary.h"
#include "tests/algorithms/topology/standard_complexes.h"

#include <catch2/catch.hpp>

#include <random>

using namespace flowcert::topology;
using namespace flowcert::topology::test;
using flowcert::ExactPoint;
using flowcert::Rational;

namespace {

long long alternating_sum(const std::vector<int>& betti) {
  long long sum = 0;
  for (std::size_t k = 0; k < betti.size(); ++k) sum += (k % 2 == 0 ? 1 : -1) * betti[k];
  return sum;
}

ExactPoint point(Rational x, Rational y, Rational z) { return {x, y, z}; }

}  // namespace

TEST_CASE("tetrahedralised solid torus: Betti (1,1,0,0), chi 0", "[topology][complex]") {
  for (int n : {3, 4, 8}) {
    INFO("ring of " << n << " cubes");
    const SimplicialComplex solid = solid_torus(n).complex();
    REQUIRE(solid.dimension() == 3);
    REQUIRE(solid.vertex_count() == std::size_t(4 * n));
    REQUIRE(solid.count(3) == std::size_t(6 * n));
    const TopologySummary s = summarize(solid);
    REQUIRE(s.euler_characteristic == 0);
    REQUIRE(s.betti_over(2) == std::vector<int>{1, 1, 0, 0});
    REQUIRE(s.betti_over(3) == std::vector<int>{1, 1, 0, 0});
    REQUIRE(s.components == 1);
    REQUIRE_FALSE(s.surface);  // surface tests are for 2-complexes only
  }
}

TEST_CASE("a solid tetrahedron is contractible: top dimension counted (GUDHI #878)", "[topology][complex]") {
  using V = VertexId;
  const TopologySummary s = summarize(SimplicialComplex::from_facets(4, {{V(0), V(1), V(2), V(3)}}));
  REQUIRE(s.f_vector == std::vector<std::size_t>{4, 6, 4, 1});
  REQUIRE(s.euler_characteristic == 1);
  REQUIRE(s.betti_over(2) == std::vector<int>{1, 0, 0, 0});
  REQUIRE(s.betti_over(3) == std::vector<int>{1, 0, 0, 0});
}

TEST_CASE("disjoint unions add Betti numbers and Euler characteristics", "[topology][complex]") {
  // S^2 + T^2 + RP^2: chi = 2 + 0 + 1; Z/2: (3, 0+2+1, 1+1+1); Z/3: (3, 0+2+0, 1+1+0).
  const Facets u = disjoint_union(disjoint_union(tetrahedron_boundary(), torus(3, 3)), projective_plane());
  const TopologySummary s = summarize(u.complex());
  REQUIRE(s.euler_characteristic == 3);
  REQUIRE(s.components == 3);
  REQUIRE(s.betti_over(2) == std::vector<int>{3, 3, 3});
  REQUIRE(s.betti_over(3) == std::vector<int>{3, 2, 2});
  const SurfaceTopology& surface = *s.surface;
  REQUIRE(surface.is_manifold);
  REQUIRE(surface.is_closed);
  REQUIRE(surface.orientable == false);  // one component is not
  REQUIRE_FALSE(surface.genus);          // not connected: per component only
  REQUIRE_FALSE(surface.crosscaps);
  REQUIRE(surface.components.size() == 3);
  // Components in order of their smallest vertex: sphere, torus, projective plane.
  REQUIRE(surface.components[0].orientable);
  REQUIRE(surface.components[0].genus == 0);
  REQUIRE(surface.components[1].orientable);
  REQUIRE(surface.components[1].genus == 1);
  REQUIRE_FALSE(surface.components[2].orientable);
  REQUIRE(surface.components[2].genus == 1);
  REQUIRE(surface.components[2].euler_characteristic == 1);
}

TEST_CASE("isolated vertices only: Betti (n) (guards GUDHI #1118)", "[topology][complex]") {
  const SimplicialComplex points = SimplicialComplex::from_facets(5, {});
  REQUIRE(points.dimension() == 0);
  const TopologySummary s = summarize(points);
  REQUIRE(s.euler_characteristic == 5);
  REQUIRE(s.components == 5);
  REQUIRE(s.betti_over(2) == std::vector<int>{5});
  REQUIRE(s.betti_over(3) == std::vector<int>{5});
}

TEST_CASE("the empty complex has dimension -1 and no Betti numbers", "[topology][complex]") {
  const TopologySummary s = summarize(SimplicialComplex{});
  REQUIRE(s.dimension == -1);
  REQUIRE(s.euler_characteristic == 0);
  REQUIRE(s.components == 0);
  REQUIRE(s.betti_over(2).empty());
}

TEST_CASE("graphs: a cycle is a circle, a tree is contractible", "[topology][complex]") {
  using V = VertexId;
  Facets cycle{6, {}};
  for (std::uint32_t i = 0; i < 6; ++i) cycle.facets.push_back({V(i), V((i + 1) % 6)});
  const TopologySummary c = summarize(cycle.complex());
  REQUIRE(c.betti_over(2) == std::vector<int>{1, 1});
  REQUIRE(c.betti_over(3) == std::vector<int>{1, 1});
  REQUIRE(c.euler_characteristic == 0);
  Facets tree{6, {{V(0), V(1)}, {V(1), V(2)}, {V(1), V(3)}, {V(3), V(4)}}};  // vertex 5 isolated
  const TopologySummary t = summarize(tree.complex());
  REQUIRE(t.betti_over(2) == std::vector<int>{2, 0});
  REQUIRE(t.components == 2);
}

TEST_CASE("Betti numbers need prime fields", "[topology][complex]") {
  REQUIRE_THROWS_AS(betti_numbers(torus(3, 3).complex(), {4}), std::invalid_argument);
  REQUIRE_THROWS_AS(betti_numbers(torus(3, 3).complex(), {1}), std::invalid_argument);
  REQUIRE(betti_numbers(projective_plane().complex(), {5})[0].values == std::vector<int>{1, 0, 0});
}

TEST_CASE("facets are validated", "[topology][complex]") {
  using V = VertexId;
  REQUIRE_THROWS_AS(SimplicialComplex::from_facets(3, {{V(0), V(1), V(1)}}), std::invalid_argument);
  REQUIRE_THROWS_AS(SimplicialComplex::from_facets(3, {{V(0), V(3)}}), std::invalid_argument);
  REQUIRE_THROWS_AS(SimplicialComplex::from_facets(3, {{}}), std::invalid_argument);
  // Repeated facets and facets that are faces of others are one simplex each.
  const SimplicialComplex k = SimplicialComplex::from_facets(3, {{V(2), V(0), V(1)}, {V(0), V(1), V(2)}, {V(1), V(0)}});
  REQUIRE(k.f_vector() == std::vector<std::size_t>{3, 3, 1});
  const VertexId edge[] = {V(0), V(2)};
  REQUIRE(k.index_of(edge, 2) == 1);  // lexicographic order: {0,1}, {0,2}, {1,2}
}

TEST_CASE("exact polytopes: vertices are merged by exact coordinates only", "[topology][complex]") {
  // The boundary of the unit cube from its six square faces: 8 distinct corners shared by
  // three faces each; fan-triangulated, a sphere.
  const Rational o(0), l(1);
  std::vector<std::vector<ExactPoint>> squares = {
      {point(o, o, o), point(l, o, o), point(l, l, o), point(o, l, o)}, {point(o, o, l), point(l, o, l), point(l, l, l), point(o, l, l)},
      {point(o, o, o), point(l, o, o), point(l, o, l), point(o, o, l)}, {point(o, l, o), point(l, l, o), point(l, l, l), point(o, l, l)},
      {point(o, o, o), point(o, l, o), point(o, l, l), point(o, o, l)}, {point(l, o, o), point(l, l, o), point(l, l, l), point(l, o, l)}};
  const TopologySummary cube = summarize(complex_from_polygons(squares));
  REQUIRE(cube.f_vector == std::vector<std::size_t>{8, 18, 12});
  REQUIRE(cube.surface->is_closed);
  REQUIRE(cube.surface->genus == 0);

  // Two triangles meeting at (1/3, 0, 0) share a vertex; when the second uses the double
  // nearest to 1/3 instead, they do not (no tolerance): two components.
  const Rational third(1, 3);
  Rational near_third;
  near_third = 1.0 / 3.0;  // the double, exactly
  REQUIRE(near_third != third);
  const SimplicialComplex shared = complex_from_simplices(
      {{point(third, o, o), point(l, o, o), point(l, l, o)}, {point(third, o, o), point(o, l, o), point(o, o, l)}});
  REQUIRE(shared.vertex_count() == 5);
  REQUIRE(summarize(shared).components == 1);
  const SimplicialComplex apart = complex_from_simplices(
      {{point(third, o, o), point(l, o, o), point(l, l, o)}, {point(near_third, o, o), point(o, l, o), point(o, o, l)}});
  REQUIRE(apart.vertex_count() == 6);
  REQUIRE(summarize(apart).components == 2);
  REQUIRE(apart.position(VertexId(3)) == point(near_third, o, o));
  // A simplex whose points coincide exactly is rejected.
  REQUIRE_THROWS_AS(complex_from_simplices({{point(third, o, o), point(Rational(2, 6), o, o), point(l, l, o)}}),
                    std::invalid_argument);
}

TEST_CASE("random complexes satisfy Euler–Poincaré over Z/2 and Z/3", "[topology][complex][random]") {
  const std::uint32_t seed = std::random_device{}();
  INFO("seed " << seed);
  std::mt19937 random(seed);
  for (int trial = 0; trial < 40; ++trial) {
    const int vertices = 5 + static_cast<int>(random() % 6);
    const Facets f = random_complex(static_cast<std::uint32_t>(random()), vertices,
                                    1 + static_cast<int>(random() % 12), 1 + static_cast<int>(random() % 3));
    const TopologySummary s = summarize(f.complex());
    INFO("trial " << trial);
    REQUIRE(alternating_sum(s.betti_over(2)) == s.euler_characteristic);
    REQUIRE(alternating_sum(s.betti_over(3)) == s.euler_characteristic);
    REQUIRE(s.betti_over(2).at(0) == static_cast<int>(s.components));
    REQUIRE(s.betti_over(3).at(0) == static_cast<int>(s.components));
  }
  // Random subcomplexes of a torus, a solid torus and a Klein bottle (random facet subsets).
  for (int trial = 0; trial < 20; ++trial) {
    int shape = 0;
    for (const Facets& f : {torus(5, 4), solid_torus(5), klein_bottle(4, 4)}) {
      Facets sub{f.vertex_count, {}};
      for (const auto& facet : f.facets)
        if (random() % 3 != 0) sub.facets.push_back(facet);
      const TopologySummary s = summarize(sub.complex());
      INFO("trial " << trial << ", shape " << shape << ", " << sub.facets.size() << " of " << f.facets.size() << " facets");
      REQUIRE(alternating_sum(s.betti_over(2)) == s.euler_characteristic);
      REQUIRE(alternating_sum(s.betti_over(3)) == s.euler_characteristic);
      REQUIRE(s.betti_over(2).at(0) == static_cast<int>(s.components));
      // A subsurface of an orientable surface is orientable, and a proper one has boundary.
      if (shape == 0 && s.surface && s.surface->is_manifold) {
        REQUIRE(s.surface->orientable == true);
        REQUIRE(s.surface->is_closed == (sub.facets.size() == f.facets.size()));
      }
      ++shape;
    }
  }
}
