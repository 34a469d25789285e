// Stable manifolds in R³ by Inflow (thesis Fig. 2.2, Prop. 2.14, Sec. 2.4.1), cross-checked with
// the exact flow tracer and for tiling (Prop. 2.20): exact volumes and areas, centroids of the
// pieces flow to their critical point, probes lie in the Sm of the maximum they flow to.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <map>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {

ExactPoint sub(const ExactPoint& a, const ExactPoint& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
ExactPoint cross(const ExactPoint& a, const ExactPoint& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Rational dot(const ExactPoint& a, const ExactPoint& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Rational det(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d) {
  return dot(cross(sub(b, a), sub(c, a)), sub(d, a));
}
Rational abs_q(const Rational& x) { return x < 0 ? Rational(-x) : x; }

/// 6 × the volume of a 3D piece: its facets fanned to the centroid of its vertices.
Rational six_volume(const StablePiece3& piece) {
  const ExactPoint g = piece_centroid(piece);
  Rational v = 0;
  for (const auto& f : piece.facets)
    for (std::size_t i = 1; i + 1 < f.size(); ++i) v += abs_q(det(g, f[0], f[i], f[i + 1]));
  return v;
}

const Simplex& critical_of(const FlowLine& line) { return line.critical; }

}  // namespace

TEST_CASE("stable manifolds of a regular tetrahedron: the tetrahedron and its faces", "[algorithms][stable3]") {
  const PointSet sites = exact_points(3, {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  const Simplex tet{SiteId(0), SiteId(1), SiteId(2), SiteId(3)};
  const StableManifold3 sm = stable_manifold_3(kernel, complex, tet);
  REQUIRE(sm.index == 3);
  REQUIRE(sm.degeneracies.empty());
  REQUIRE_FALSE(sm.pieces.empty());
  // the cones tile the tetrahedron: their volumes add up to its volume, exactly
  Rational volume = 0;
  for (const StablePiece3& piece : sm.pieces) {
    REQUIRE(piece.dimension == 3);
    REQUIRE(piece.apex);
    REQUIRE(*piece.apex == sites.exact_point(piece.face[0]));
    volume += six_volume(piece);
  }
  const ExactPoint a = sites.exact_point(SiteId(0)), b = sites.exact_point(SiteId(1)), c = sites.exact_point(SiteId(2)),
                   d = sites.exact_point(SiteId(3));
  REQUIRE(volume == abs_q(det(a, b, c, d)));
  REQUIRE(stable_manifold_contains(sm, {0, 0, 0}));
  REQUIRE(stable_manifold_contains(sm, {Rational(9, 10), Rational(9, 10), Rational(9, 10)}));
  REQUIRE_FALSE(stable_manifold_contains(sm, {Rational(11, 10), Rational(11, 10), Rational(11, 10)}));
  REQUIRE_FALSE(stable_manifold_contains(sm, {1, 1, 0}));  // outside (the edge midpoint is (1,0,0))
  // the critical drivers on ∂Sm: the four 2-saddles, the six 1-saddles, the four sites
  std::map<int, int> drivers;
  for (const Simplex& s : sm.boundary_drivers) ++drivers[s.dimension()];
  REQUIRE(drivers[2] == 4);
  REQUIRE(drivers[1] == 6);
  REQUIRE(drivers[0] == 4);
  // a face's Sm: patch triangles with one vertex in P whose areas add up to the face's
  const Simplex face{SiteId(0), SiteId(1), SiteId(2)};
  const StableManifold3 saddle = stable_manifold_3(kernel, complex, face);
  REQUIRE(saddle.index == 2);
  REQUIRE(saddle.patch_violations.empty());
  REQUIRE(saddle.pieces.size() == 6);
  const ExactPoint n = cross(sub(b, a), sub(c, a));
  Rational area = 0;
  for (const StablePiece3& piece : saddle.pieces) area += abs_q(dot(n, cross(sub(piece.polygon[1], piece.polygon[0]), sub(piece.polygon[2], piece.polygon[0]))));
  REQUIRE(area == dot(n, n));
  REQUIRE(stable_manifold_contains(saddle, {Rational(1, 3), Rational(1, 3), Rational(-1, 3)}));
  REQUIRE_FALSE(stable_manifold_contains(saddle, {0, 0, 0}));
  // a 1-saddle: the Gabriel edge; a site: itself
  const StableManifold3 edge = stable_manifold_3(kernel, complex, Simplex{SiteId(0), SiteId(1)});
  REQUIRE(edge.pieces.size() == 2);
  REQUIRE(stable_manifold_contains(edge, {1, Rational(1, 2), Rational(1, 2)}));
  REQUIRE_FALSE(stable_manifold_contains(edge, {1, Rational(1, 2), 0}));
  const StableManifold3 site = stable_manifold_3(kernel, complex, Simplex{SiteId(3)});
  REQUIRE(site.pieces.size() == 1);
  REQUIRE(stable_manifold_contains(site, {-1, -1, 1}));
}

TEST_CASE("stable manifolds in 3D: simplices without a critical point are rejected", "[algorithms][stable3]") {
  // an obtuse tetrahedron: its circumcenter lies outside it
  const PointSet sites = exact_points(3, {{0, 0, 0}, {10, 0, 0}, {5, 1, 0}, {5, 0, 1}});
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  REQUIRE_THROWS_AS(stable_manifold_3(kernel, complex, Simplex{SiteId(0), SiteId(1), SiteId(2), SiteId(3)}), std::invalid_argument);
  REQUIRE_THROWS_AS(stable_manifold_3(kernel, complex, Simplex{SiteId(0), SiteId(1)}), std::invalid_argument);  // not Gabriel
  REQUIRE_THROWS_AS(stable_manifold_3(kernel, complex, Simplex{SiteId(0), SiteId(9)}), std::invalid_argument);
}

namespace {

/// Prop. 2.14 both ways and the tiling, on one site set.
void cross_check(const PointSet& sites, std::uint64_t seed, int probes) {
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  const CriticalAnalysis critical = find_critical_points(sites);
  REQUIRE(critical.general_position());
  std::map<Simplex, StableManifold3> maxima;
  std::size_t pieces_checked = 0;
  for (const Simplex& s : critical.critical) {
    const StableManifold3 sm = stable_manifold_3(kernel, complex, s);
    INFO("critical simplex of index " << s.dimension());
    REQUIRE(sm.general_position());
    if (!sites.weighted() && s.dimension() == 2) REQUIRE(sm.patch_violations.empty());
    // (a) a point inside every piece flows to c (exactly: the tracer ends at c)
    if (s.dimension() >= 1)
      for (std::size_t i = 0; i < sm.pieces.size(); i += 1 + sm.pieces.size() / 40) {  // ≤ 40 pieces each
        const StablePiece3& piece = sm.pieces[i];
        const FlowLine line = trace_flow(kernel, complex, piece_centroid(piece));
        REQUIRE(line.end == FlowEnd::CriticalPoint);
        REQUIRE(critical_of(line) == s);
        ++pieces_checked;
      }
    if (s.dimension() == 3) maxima.emplace(s, sm);
  }
  REQUIRE(pieces_checked > 0);
  // (b) traced probes lie in the Sm they reach, and in exactly one maximum's or none (∞)
  SampleRandom random(seed + 1000);
  for (int probe = 0; probe < probes; ++probe) {
    const ExactPoint x{Rational(random.uniform(-1.2, 1.2)), Rational(random.uniform(-1.2, 1.2)), Rational(random.uniform(-1.2, 1.2))};
    const FlowLine line = trace_flow(kernel, complex, x);
    const std::vector<SiteId> closest = kernel.generalized_gradient(x).closest_sites;
    std::size_t holding = 0;
    const Simplex* holder = nullptr;
    for (const auto& [s, sm] : maxima)
      if (stable_manifold_contains(sm, x, closest)) {
        ++holding;
        holder = &s;
        REQUIRE(stable_manifold_contains(sm, x));  // local point location = global
      }
    if (line.end == FlowEnd::Infinity) {
      REQUIRE(holding == 0);
    } else {
      REQUIRE(line.end == FlowEnd::CriticalPoint);
      REQUIRE(line.critical.dimension() == 3);
      REQUIRE(holding == 1);
      REQUIRE(*holder == line.critical);
    }
  }
}

}  // namespace

TEST_CASE("Inflow and the flow tracer agree in 3D, and the stable manifolds tile space (random points)",
          "[algorithms][stable3][prop-2.14][prop-2.20]") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO("seed " << seed);
    std::printf("stable3 random seed %llu\n", static_cast<unsigned long long>(seed));
    cross_check(random_cube_points(25, 3, seed), seed, 80);
  }
}

TEST_CASE("Inflow and the flow tracer agree in 3D for weighted sites", "[algorithms][stable3][weighted][prop-2.14]") {
  for (std::uint64_t seed = 11; seed <= 12; ++seed) {
    INFO("seed " << seed);
    std::printf("stable3 weighted seed %llu\n", static_cast<unsigned long long>(seed));
    cross_check(random_cube_points(25, 3, seed, 0.05), seed, 80);
  }
}

TEST_CASE("Assumption 2.17: a 2-saddle's stable manifold through a Voronoi vertex is reported with its sites",
          "[algorithms][stable3][degenerate][lem-2.15]") {
  // A, B, C in the plane z = 0 (acute: z(ABC) is a 2-saddle) and a pair D, D′ mirrored in that
  // plane. By the symmetry the plane is invariant under the flow, and in it D and D′ act as one
  // site of weight −h² (h = 1/2). The in-plane bisector of AB leaves z(ABC) = (0, 11/60, 0)
  // downwards and meets V(ABDD′) — a Voronoi vertex in the plane, at (0, 11/160, 0), where
  // 1 + y² = (y + 4/5)² + 1/4 — before it reaches the midpoint of AB: all of that piece of the
  // bisector flows into z(ABC), so Sm(z(ABC)) ∋ V(ABDD′), a face of dimension 0 = n − k − 1.
  const PointSet sites = exact_points(3, {{-1, 0, 0}, {1, 0, 0}, {0, Rational(6, 5), 0},
                                          {0, Rational(-4, 5), Rational(1, 2)}, {0, Rational(-4, 5), Rational(-1, 2)}});
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  const CriticalAnalysis critical = find_critical_points(sites);
  REQUIRE(critical.general_position());  // the critical points themselves are generic
  const Simplex abc{SiteId(0), SiteId(1), SiteId(2)};
  REQUIRE(std::find(critical.critical.begin(), critical.critical.end(), abc) != critical.critical.end());
  const StableManifold3 sm = stable_manifold_3(kernel, complex, abc);
  REQUIRE(sm.degeneracies.size() == 1);
  CHECK(sm.degeneracies[0].assumption == Assumption::StableManifoldGeneralPosition);
  CHECK(sm.degeneracies[0].simplex == std::vector<SiteId>{SiteId(0), SiteId(1), SiteId(3), SiteId(4)});
  CHECK_FALSE(sm.general_position());
  // the vertex lies in cl Sm, and Inflow ran through the event (Prop. 2.14 needs no 2.17): every
  // piece's centroid flows to z(ABC), and every point of the plane that flows to z(ABC) — also
  // past the vertex, on the facet V(DD′), whose flow runs up x = 0 through the vertex — is in cl Sm
  CHECK(stable_manifold_contains(sm, ExactPoint{0, Rational(11, 160), 0}));
  std::size_t flowing_in = 0, beyond_vertex = 0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -10; j <= 14; ++j) {
      const ExactPoint x{Rational(i, 10) + Rational(1, 97), Rational(j, 10) + Rational(1, 89), 0};
      const FlowLine line = trace_flow(kernel, complex, x);
      if (line.end != FlowEnd::CriticalPoint || !(line.critical == abc)) continue;
      ++flowing_in;
      beyond_vertex += x[1] < Rational(11, 160) && kernel.generalized_gradient(x).closest_sites.size() == 2 &&
                       kernel.generalized_gradient(x).closest_sites[0] == SiteId(3);
      INFO("x = (" << x[0] << ", " << x[1] << ", 0)");
      CHECK(stable_manifold_contains(sm, x));
    }
  CHECK(flowing_in > 20);
  CHECK(beyond_vertex > 0);
  for (const StablePiece3& piece : sm.pieces) {
    const FlowLine line = trace_flow(kernel, complex, piece_centroid(piece));
    REQUIRE(line.end == FlowEnd::CriticalPoint);
    REQUIRE(line.critical == abc);
  }
  // the other 2-saddles' manifolds meet no vertex
  for (const Simplex& s : critical.critical)
    if (s.dimension() == 2 && !(s == abc)) CHECK(stable_manifold_3(kernel, complex, s).general_position());
}
