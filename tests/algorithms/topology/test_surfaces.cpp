// Surfaces whose topology is known from mathematics: the classification of compact surfaces
// gives χ, the Betti numbers over Z/2 and Z/3, orientability, boundary circles and genus.
#include "flowcert/algorithms/topology/topology_summary.h"
#include "tests/algorithms/topology/standard_complexes.h"

#include <catch2/catch.hpp>

#include <array>

using namespace flowcert::topology;
using namespace flowcert::topology::test;

namespace {

struct KnownSurface {
  long long chi;
  std::vector<int> betti_z2, betti_z3;
  bool closed, orientable;
  std::size_t boundary_circles;
  long long genus;  // orientable genus, or crosscap number when non-orientable
};

void require_surface(const SimplicialComplex& complex, const KnownSurface& known) {
  const TopologySummary s = summarize(complex);
  REQUIRE(s.dimension == 2);
  REQUIRE(s.euler_characteristic == known.chi);
  REQUIRE(s.betti_over(2) == known.betti_z2);
  REQUIRE(s.betti_over(3) == known.betti_z3);
  REQUIRE(s.components == 1);
  REQUIRE(s.surface);
  const SurfaceTopology& surface = *s.surface;
  INFO((surface.witness ? surface.witness->reason : std::string("manifold")));
  REQUIRE(surface.is_manifold);
  REQUIRE(surface.is_closed == known.closed);
  REQUIRE(surface.orientable == known.orientable);
  REQUIRE(surface.boundary_components == known.boundary_circles);
  REQUIRE(surface.components.size() == 1);
  REQUIRE(surface.components[0].euler_characteristic == known.chi);
  if (known.orientable) {
    REQUIRE(surface.genus == known.genus);
    REQUIRE_FALSE(surface.crosscaps);
  } else {
    REQUIRE(surface.crosscaps == known.genus);
    REQUIRE_FALSE(surface.genus);
  }
}

}  // namespace

TEST_CASE("spheres: chi 2, Betti (1,0,1), closed orientable genus 0", "[topology][surface]") {
  const KnownSurface sphere{2, {1, 0, 1}, {1, 0, 1}, true, true, 0, 0};
  require_surface(tetrahedron_boundary().complex(), sphere);
  require_surface(octahedron_boundary().complex(), sphere);
  // The top Betti number is the one GUDHI 3.7.1 drops without persistence_dim_max (GUDHI #878).
  REQUIRE(summarize(tetrahedron_boundary().complex()).betti_over(2).at(2) == 1);
}

TEST_CASE("tori: chi 0, Betti (1,2,1), genus 1", "[topology][surface]") {
  const KnownSurface torus_known{0, {1, 2, 1}, {1, 2, 1}, true, true, 0, 1};
  for (auto [n, m] : {std::pair{3, 3}, std::pair{4, 3}, std::pair{7, 5}}) {
    INFO("torus grid " << n << "x" << m);
    const SimplicialComplex t = torus(n, m).complex();
    REQUIRE(t.f_vector() == std::vector<std::size_t>{std::size_t(n * m), std::size_t(3 * n * m), std::size_t(2 * n * m)});
    require_surface(t, torus_known);
  }
}

TEST_CASE("double torus (T # T): chi -2, Betti (1,4,1), genus 2", "[topology][surface]") {
  require_surface(connected_sum(torus(4, 4), torus(3, 5)).complex(), {-2, {1, 4, 1}, {1, 4, 1}, true, true, 0, 2});
  // Genus 3 as a further connected sum: chi = 2 - 2g.
  require_surface(connected_sum(connected_sum(torus(4, 4), torus(3, 5)), torus(3, 3)).complex(),
                  {-4, {1, 6, 1}, {1, 6, 1}, true, true, 0, 3});
}

TEST_CASE("Klein bottle: non-orientable, H_1 = Z + Z/2, so Z/2 and Z/3 Betti numbers differ",
          "[topology][surface]") {
  // Over Z/2: (1, 2, 1); over Z/3: (1, 1, 0). Crosscap number 2 - chi = 2.
  require_surface(klein_bottle(4, 4).complex(), {0, {1, 2, 1}, {1, 1, 0}, true, false, 0, 2});
  require_surface(klein_bottle(5, 3).complex(), {0, {1, 2, 1}, {1, 1, 0}, true, false, 0, 2});
  // K # K = 4 crosscaps; T # RP^2 = 3 crosscaps (Dyck's theorem: T # RP^2 = RP^2 # RP^2 # RP^2).
  require_surface(connected_sum(klein_bottle(4, 4), klein_bottle(4, 4)).complex(),
                  {-2, {1, 4, 1}, {1, 3, 0}, true, false, 0, 4});
  require_surface(connected_sum(torus(3, 3), projective_plane()).complex(),
                  {-1, {1, 3, 1}, {1, 2, 0}, true, false, 0, 3});
}

TEST_CASE("projective plane: H_1 = Z/2, Betti Z/2 (1,1,1) but Z/3 (1,0,0)", "[topology][surface]") {
  const SimplicialComplex rp2 = projective_plane().complex();
  REQUIRE(rp2.f_vector() == std::vector<std::size_t>{6, 15, 10});
  require_surface(rp2, {1, {1, 1, 1}, {1, 0, 0}, true, false, 0, 1});
  const TopologySummary s = summarize(rp2);
  REQUIRE(s.betti_differ());
}

TEST_CASE("surfaces with boundary: disk, annulus, Moebius strip", "[topology][surface]") {
  // A single triangle: a disk, b = 1, genus 0.
  require_surface(SimplicialComplex::from_facets(3, {{VertexId(0), VertexId(1), VertexId(2)}}),
                  {1, {1, 0, 0}, {1, 0, 0}, false, true, 1, 0});
  // Annulus: chi 0, two boundary circles, orientable genus 0.
  require_surface(annulus(5).complex(), {0, {1, 1, 0}, {1, 1, 0}, false, true, 2, 0});
  // Moebius strip: chi 0, one boundary circle, non-orientable with one crosscap.
  for (int n : {3, 4, 6}) {
    INFO("Moebius strip with " << n << " columns");
    const SimplicialComplex m = mobius_strip(n).complex();
    require_surface(m, {0, {1, 1, 0}, {1, 1, 0}, false, false, 1, 1});
    REQUIRE(summarize(m).surface->boundary_edges == std::size_t(2 * n));
  }
  // A torus minus a triangle: b = 1, genus 1 (chi = 2 - 2g - b = -1).
  Facets punctured = torus(4, 4);
  punctured.facets.erase(punctured.facets.begin());
  require_surface(punctured.complex(), {-1, {1, 2, 0}, {1, 2, 0}, false, true, 1, 1});
}

TEST_CASE("non-manifold 2-complexes are recognised, with a witness", "[topology][surface]") {
  using V = VertexId;
  SECTION("three triangles on one edge") {
    const auto s = surface_topology(SimplicialComplex::from_facets(
        5, {{V(0), V(1), V(2)}, {V(0), V(1), V(3)}, {V(0), V(1), V(4)}}));
    REQUIRE_FALSE(s.is_manifold);
    REQUIRE(s.witness->reason == "edge in 3 triangles");
    REQUIRE(s.witness->simplex == std::vector<V>{V(0), V(1)});
    REQUIRE_FALSE(s.orientable);
  }
  SECTION("two triangles meeting at a vertex (bowtie)") {
    const auto s = surface_topology(SimplicialComplex::from_facets(5, {{V(0), V(1), V(2)}, {V(0), V(3), V(4)}}));
    REQUIRE_FALSE(s.is_manifold);
    // The link of vertex 0 is two disjoint segments {1,2}, {3,4}: four path ends.
    REQUIRE(s.witness->reason == "vertex link has 4 path ends");
    REQUIRE(s.witness->simplex == std::vector<V>{V(0)});
  }
  SECTION("two spheres sharing a vertex (wedge)") {
    Facets wedge{7, {}};
    for (const std::array<std::uint32_t, 4>& q : {std::array<std::uint32_t, 4>{0, 1, 2, 3}, {0, 4, 5, 6}})
      for (std::size_t skip = 0; skip < 4; ++skip) {
        std::vector<V> triangle;
        for (std::size_t i = 0; i < 4; ++i)
          if (i != skip) triangle.push_back(V(q[i]));
        wedge.facets.push_back(triangle);
      }
    const TopologySummary s = summarize(wedge.complex());
    REQUIRE(s.surface->boundary_edges == 0);  // every edge in exactly two triangles...
    REQUIRE_FALSE(s.surface->is_manifold);    // ...but the shared vertex's link is two circles
    REQUIRE(s.surface->witness->reason == "vertex link has 2 components");
    REQUIRE(s.surface->witness->simplex == std::vector<V>{V(0)});
    // S^2 v S^2: chi = 2 + 2 - 1 = 3, Betti (1, 0, 2).
    REQUIRE(s.euler_characteristic == 3);
    REQUIRE(s.betti_over(2) == std::vector<int>{1, 0, 2});
    REQUIRE(s.betti_over(3) == std::vector<int>{1, 0, 2});
  }
  SECTION("a dangling edge") {
    const auto s = surface_topology(SimplicialComplex::from_facets(4, {{V(0), V(1), V(2)}, {V(2), V(3)}}));
    REQUIRE_FALSE(s.is_manifold);
    REQUIRE(s.witness->reason == "edge in 0 triangles");
  }
  SECTION("an isolated vertex next to a triangle") {
    const auto s = surface_topology(SimplicialComplex::from_facets(4, {{V(0), V(1), V(2)}}));
    REQUIRE_FALSE(s.is_manifold);
    REQUIRE(s.witness->reason == "isolated vertex");
    REQUIRE(s.boundary_edges == 3);
  }
}
