// The planar stable flow complex's incidence poset (Prop. 2.20, Lemma 2.21): computed from
// Inflow's stable manifolds and, independently, from the traced unstable flow lines; the two
// must agree, and the saddles' unstable manifolds are exact ascending polylines.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <iostream>
#include <algorithm>
#include <map>
#include <set>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {

struct Built {
  PointSet sites;
  Kernel kernel;
  DelaunayComplex complex;
  CriticalAnalysis analysis;
  explicit Built(PointSet s) : sites(std::move(s)), kernel(sites), complex(sites), analysis(find_critical_points(sites)) {}
};

CriticalId cell_of(const FlowComplex2& fc, const Simplex& s) {
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i)
    if (fc.cells[i].simplex == s) return CriticalId(static_cast<std::uint32_t>(i));
  FAIL("no such critical simplex");
  return CriticalId();
}

}  // namespace

TEST_CASE("flow complex of an acute triangle: every face below the maximum and infinity", "[algorithms][poset]") {
  const Built b(exact_points(2, {{0, 0}, {4, 0}, {1, 3}}));
  REQUIRE(b.analysis.critical.size() == 7);
  const FlowComplex2 fc = stable_flow_complex_2(b.kernel, b.complex, b.analysis.critical);
  REQUIRE(fc.cells.size() == 8);
  REQUIRE(fc.cells.back().at_infinity);
  const CriticalId max = cell_of(fc, Simplex{SiteId(0), SiteId(1), SiteId(2)}), inf = fc.infinity();
  const CriticalId p0 = cell_of(fc, Simplex{SiteId(0)}), e01 = cell_of(fc, Simplex{SiteId(0), SiteId(1)});
  const CriticalId e12 = cell_of(fc, Simplex{SiteId(1), SiteId(2)});
  REQUIRE(fc.less(p0, e01));
  REQUIRE_FALSE(fc.less(p0, e12));
  REQUIRE(fc.less(e01, max));
  REQUIRE(fc.less(e01, inf));
  REQUIRE(fc.less(p0, max));
  REQUIRE(fc.less(p0, inf));
  REQUIRE_FALSE(fc.less(max, inf));
  REQUIRE_FALSE(fc.less(e01, p0));
  REQUIRE(fc.incidences.size() == 18);  // 3·2 site–saddle, 3·2 saddle–maximum, 3·2 site–maximum
  std::vector<std::string> degeneracies;
  REQUIRE(traced_incidences_2(b.kernel, b.complex, fc.cells, degeneracies) == fc.incidences);
  REQUIRE(degeneracies.empty());
}

TEST_CASE("flow complex of an obtuse triangle: no finite maximum, everything below infinity", "[algorithms][poset]") {
  const Built b(exact_points(2, {{0, 0}, {4, 0}, {2, 1}}));
  REQUIRE(b.analysis.critical.size() == 5);  // 3 sites, the 2 short edges
  const FlowComplex2 fc = stable_flow_complex_2(b.kernel, b.complex, b.analysis.critical);
  REQUIRE(fc.incidences.size() == 9);  // 4 site–saddle, 2 saddle–∞, 3 site–∞
  for (const Incidence& i : fc.incidences)
    if (fc.cells[i.face.value()].index == 1) REQUIRE(i.coface == fc.infinity());
  std::vector<std::string> degeneracies;
  REQUIRE(traced_incidences_2(b.kernel, b.complex, fc.cells, degeneracies) == fc.incidences);
}

TEST_CASE("flow complex: the Inflow poset equals the traced poset on random planar points", "[algorithms][poset]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::cout << "flow complex poset: random_cube_points(150, 2, " << seed << ")\n";
    const Built b(random_cube_points(150, 2, seed));
    REQUIRE(b.analysis.general_position());
    const FlowComplex2 fc = stable_flow_complex_2(b.kernel, b.complex, b.analysis.critical);
    REQUIRE(fc.degeneracies.empty());
    std::vector<std::string> degeneracies;
    const std::vector<Incidence> traced = traced_incidences_2(b.kernel, b.complex, fc.cells, degeneracies);
    REQUIRE(degeneracies.empty());
    REQUIRE(traced == fc.incidences);
    // Prop. 2.20 (2), and the cell structure: a saddle has two sites below, one or two maxima
    // above; a site is below a maximum iff some saddle lies between them.
    std::map<std::uint32_t, int> faces, cofaces;
    for (const Incidence& i : fc.incidences) {
      const FlowCell &lo = fc.cells[i.face.value()], &hi = fc.cells[i.coface.value()];
      REQUIRE(lo.index < hi.index);
      if (lo.index == 0 && hi.index == 1) ++faces[i.coface.value()];
      if (lo.index == 1) ++cofaces[i.face.value()];
      if (lo.index == 0 && hi.index == 2) {
        bool between = false;
        for (const Incidence& j : fc.incidences)
          if (j.face == i.face && fc.cells[j.coface.value()].index == 1 && fc.less(j.coface, i.coface)) between = true;
        REQUIRE(between);
      }
    }
    for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i)
      if (fc.cells[i].index == 1) {
        REQUIRE(faces[static_cast<std::uint32_t>(i)] == 2);
        REQUIRE(cofaces[static_cast<std::uint32_t>(i)] >= 1);
        REQUIRE(cofaces[static_cast<std::uint32_t>(i)] <= 2);
      }
  }
}

TEST_CASE("unstable manifold of a saddle: two exact polylines on which h increases", "[algorithms][poset][unstable]") {
  const Built b(random_cube_points(80, 2, 11));
  std::size_t saddles = 0;
  for (const Simplex& s : b.analysis.critical) {
    if (s.dimension() != 1) continue;
    ++saddles;
    const UnstableManifold2 um = saddle_unstable_manifold_2(b.kernel, b.complex, s);
    REQUIRE(um.branches.size() == 2);
    REQUIRE(um.degeneracies.empty());
    for (const UnstableBranch& br : um.branches) {
      REQUIRE(br.points.front() == um.location);
      REQUIRE(br.line.end != FlowEnd::PieceLimit);
      REQUIRE(br.ray.has_value() == (br.line.end == FlowEnd::Infinity));
      for (std::size_t k = 1; k < br.points.size(); ++k)
        REQUIRE(b.kernel.generalized_gradient(br.points[k - 1]).h < b.kernel.generalized_gradient(br.points[k]).h);
      if (br.line.end == FlowEnd::CriticalPoint) {
        REQUIRE(br.line.critical.dimension() == 2);
        REQUIRE(br.points.back() == b.kernel.weighted_circumcenter(br.line.critical));
      }
    }
    // the two branches leave z(l) in opposite directions along V(l)
    const ExactPoint& m = um.location;
    const ExactPoint &a = um.branches[0].points[1], &c = um.branches[1].points[1];
    REQUIRE((a[0] - m[0]) * (c[1] - m[1]) - (a[1] - m[1]) * (c[0] - m[0]) == 0);
    REQUIRE((a[0] - m[0]) * (c[0] - m[0]) + (a[1] - m[1]) * (c[1] - m[1]) < 0);
  }
  REQUIRE(saddles > 0);
  REQUIRE_THROWS_AS(saddle_unstable_manifold_2(b.kernel, b.complex, Simplex{SiteId(0)}), std::invalid_argument);
}

TEST_CASE("weighted planar flow complex: Inflow's poset equals Outflow's (Lemma 2.21), ∞ included", "[algorithms][poset][weighted]") {
  std::size_t to_infinity = 0, bent = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    INFO("seed " << seed);
    const Built b(random_cube_points(90, 2, seed, seed <= 2 ? 0.02 : 0.06));
    REQUIRE(b.analysis.general_position());
    const FlowComplex2 fc = stable_flow_complex_2(b.kernel, b.complex, b.analysis.critical);
    std::vector<std::string> degeneracies;
    const std::vector<Incidence> outflow = traced_incidences_2(b.kernel, b.complex, fc.cells, degeneracies);
    REQUIRE(degeneracies.empty());
    REQUIRE(fc.incidences == outflow);
    for (const Incidence& i : fc.incidences) to_infinity += i.coface == fc.infinity();
    for (const Simplex& c : b.analysis.critical)
      if (c.dimension() == 1) bent += stable_manifold_2(b.kernel, b.complex, c).segments.size() > 2;
  }
  CHECK(to_infinity > 0);
  CHECK(bent > 0);  // saddles whose stable manifold bends across a transversal power edge
}

TEST_CASE("flow complex: 3D sites are rejected, and the unweighted saddle helper rejects weighted sites", "[algorithms][poset]") {
  const PointSet sites = random_cube_points(20, 3, 5);
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  REQUIRE_THROWS_AS(stable_flow_complex_2(kernel, complex, {}), std::invalid_argument);
  const PointSet weighted = random_cube_points(20, 2, 5, 0.1);
  const Kernel wk(weighted);
  const DelaunayComplex wc(weighted);
  REQUIRE_THROWS_AS(saddle_unstable_manifold_2(wk, wc, Simplex{SiteId(0), SiteId(1)}), std::invalid_argument);
}

TEST_CASE("unstable manifold of a site: its exact Voronoi cell and the flow of its vertices", "[algorithms][poset][unstable]") {
  {
    const Built b(exact_points(2, {{0, 0}, {4, 0}, {1, 3}}));
    const SiteUnstableManifold2 um = site_unstable_manifold_2(b.kernel, b.complex, SiteId(0));
    REQUIRE(um.cell.size() == 1);  // the circumcenter, a maximum: φ(it) is the point
    REQUIRE(um.rays.size() == 2);
    REQUIRE(um.flow_lines.size() == 1);
    REQUIRE(um.flow_lines[0].points == std::vector<ExactPoint>{um.cell[0]});
    REQUIRE(um.flow_lines[0].line.end == FlowEnd::CriticalPoint);
  }
  const Built b(random_cube_points(80, 2, 13));
  const FlowComplex2 fc = stable_flow_complex_2(b.kernel, b.complex, b.analysis.critical);
  std::map<Simplex, CriticalId> ids;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) ids.emplace(fc.cells[i].simplex, CriticalId(static_cast<std::uint32_t>(i)));
  std::size_t bounded = 0;
  for (std::uint32_t s = 0; s < b.sites.size(); ++s) {
    const SiteUnstableManifold2 um = site_unstable_manifold_2(b.kernel, b.complex, SiteId(s));
    const ExactPoint p = b.sites.exact_point(SiteId(s));
    REQUIRE((um.rays.empty() || um.rays.size() == 2));
    for (const ExactPoint& v : um.cell) {
      const auto closest = b.kernel.generalized_gradient(v).closest_sites;
      REQUIRE(std::find(closest.begin(), closest.end(), SiteId(s)) != closest.end());
    }
    if (um.rays.empty()) {  // a bounded cell is a convex polygon, counter-clockwise around p
      ++bounded;
      const std::size_t k = um.cell.size();
      REQUIRE(k >= 3);
      for (std::size_t i = 0; i < k; ++i) {
        const ExactPoint &a = um.cell[i], &c = um.cell[(i + 1) % k], &d = um.cell[(i + 2) % k];
        REQUIRE((c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0]) > 0);
        REQUIRE((a[0] - p[0]) * (c[1] - p[1]) - (a[1] - p[1]) * (c[0] - p[0]) > 0);
      }
    }
    // what Um(p) reaches equals the poset's cofaces of p that are not saddles
    std::set<std::uint32_t> reached, above;
    for (const UnstableBranch& br : um.flow_lines) {
      REQUIRE(br.line.end != FlowEnd::PieceLimit);
      reached.insert(br.line.end == FlowEnd::Infinity ? fc.infinity().value() : ids.at(br.line.critical).value());
    }
    if (!um.rays.empty()) reached.insert(fc.infinity().value());
    const CriticalId self = ids.at(Simplex{SiteId(s)});
    for (const Incidence& i : fc.incidences)
      if (i.face == self && fc.cells[i.coface.value()].index == 2) above.insert(i.coface.value());
    REQUIRE(reached == above);
  }
  REQUIRE(bounded > 0);
}
