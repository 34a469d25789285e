// Weighted Outflow in R³ (algorithms/manifolds/unstable_weighted_3.h): the same sets as the unweighted
// Outflow (unstable_manifold_3.h, an independent algorithm) when every weight is zero, and, for
// weighted sites, forward invariance under the exact flow and pieces off the 2-skeleton.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "flowcert/proofs/checks/wrap_common.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace flowcert;
using flowcert::testing::centroid;

namespace {

// x ∈ the union of Um's pieces; the root cell V(p) of a site's Um is tested by powers (x ∈ V(p)
// iff π_p(x) ≤ π_s(x) for every site s), the other pieces by their hulls.
bool in_union(const Kernel& kernel, const WeightedUnstableManifold3& um, const ExactPoint& x) {
  for (std::size_t k = 0; k < um.pieces.size(); ++k) {
    const WeightedUnstablePiece& p = um.pieces[k];
    if (k == 0 && um.index == 0) {
      bool in_cell = true;
      for (std::uint32_t s = 0; s < kernel.sites().size() && in_cell; ++s)
        in_cell = kernel.power(um.critical[0], x) <= kernel.power(SiteId(s), x);
      if (in_cell) return true;
      continue;
    }
    if (weighted_piece_contains(p, x)) return true;
  }
  return false;
}

bool inside_box(const WeightedOutflow3& outflow, const ExactPoint& x) {
  for (std::size_t a = 0; a < 3; ++a)
    if (!(outflow.box_lo()[a] < x[a] && x[a] < outflow.box_hi()[a])) return false;
  return true;
}

}  // namespace

TEST_CASE("weighted Outflow in R³: zero weights give the unweighted Outflow's sets", "[unstable][weighted]") {
  const PointSet plain = random_cube_points(24, 3, 61);
  PointSet zero(3, true, ArithmeticMode::ExactRational);
  for (std::uint32_t i = 0; i < plain.size(); ++i) zero.add_exact(plain.exact_point(SiteId(i)), Rational(0));
  const CriticalAnalysis critical = find_critical_points(plain);
  REQUIRE(critical.general_position());
  const DelaunayComplex plain_complex(plain), zero_complex(zero);
  const Kernel plain_kernel(plain), zero_kernel(zero);
  VoronoiGeometry3 geometry(plain_kernel, plain_complex);
  WeightedOutflow3 outflow(zero_kernel, zero_complex);
  std::size_t compared = 0;
  std::vector<int> by_index(4, 0);
  for (const Simplex& c : critical.critical) {
    const UnstableManifold3 theirs = unstable_manifold_3(geometry, c, critical.critical);
    if (theirs.contains_infinity || theirs.piece_limit) continue;
    const WeightedUnstableManifold3 mine = outflow.manifold(c);
    REQUIRE(!mine.work_limit);
    INFO("critical simplex of dimension " << c.dimension());
    CHECK(!mine.unbounded);
    CHECK(mine.location == theirs.location);
    for (const WeightedUnstablePiece& piece : mine.pieces) {
      for (const ExactPoint& x : piece.points) REQUIRE(unstable_manifold_contains(plain_kernel, theirs, x));
      REQUIRE(unstable_manifold_contains(plain_kernel, theirs, centroid(piece.points)));
    }
    std::vector<ExactPoint> probes;
    auto polygons = [&](const std::vector<UnstablePolygon>& list) {
      for (const UnstablePolygon& p : list) {
        std::vector<ExactPoint> v;
        for (const HomPoint& h : p.vertices) v.push_back(h.x);
        probes.insert(probes.end(), v.begin(), v.end());
        probes.push_back(centroid(v));
      }
    };
    polygons(theirs.cell_facets);
    polygons(theirs.polygons);
    for (const UnstableSegment& s : theirs.segments) probes.push_back(centroid({s.a.x, s.b.x}));
    for (const UnstableBranch& b : theirs.flow_lines)
      for (std::size_t k = 0; k + 1 < b.points.size(); ++k) probes.push_back(centroid({b.points[k], b.points[k + 1]}));
    for (const ExactPoint& x : probes) REQUIRE(in_union(zero_kernel, mine, x));
    ++compared;
    ++by_index[static_cast<std::size_t>(c.dimension())];
  }
  CHECK(compared >= 8);
  for (int k = 1; k <= 3; ++k) CHECK(by_index[static_cast<std::size_t>(k)] >= 1);
}

TEST_CASE("weighted Outflow in R³: forward-invariant under the exact weighted flow, leaving the 2-skeleton", "[unstable][weighted]") {
  const PointSet sites = random_cube_points(30, 3, 62, 0.5);
  const CriticalAnalysis critical = find_critical_points(sites);
  REQUIRE(critical.general_position());
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  WeightedOutflow3 outflow(kernel, complex);
  std::size_t manifolds = 0, lines = 0, breakpoints = 0, in_cells = 0;
  for (const Simplex& c : critical.critical) {
    const WeightedUnstableManifold3 um = outflow.manifold(c);
    REQUIRE(!um.work_limit);
    ++manifolds;
    for (const WeightedUnstablePiece& piece : um.pieces)
      if (c.dimension() >= 1 && piece.face.size() == 1 && piece.points.size() >= 2) ++in_cells;
    for (std::size_t k = 0; k < um.pieces.size(); k += 2) {
      if (um.pieces[k].points.size() < 2) continue;
      const std::optional<FlowLine> line = checks::trace_flow_within_limits(kernel, complex, centroid(um.pieces[k].points), 60);
      if (!line) continue;
      ++lines;
      for (const FlowPiece& piece : line->pieces) {
        if (piece.end.empty() || !inside_box(outflow, piece.end)) break;  // beyond the box the sweep stops
        INFO("critical simplex of dimension " << c.dimension() << ", piece " << k);
        REQUIRE(in_union(kernel, um, piece.end));
        ++breakpoints;
      }
    }
  }
  CHECK(manifolds >= 10);
  CHECK(lines >= 20);
  CHECK(breakpoints >= lines);
  CHECK(in_cells >= 3);  // saddles' Um swept into 3-cells (a 2D fan, a segment): off the 2-skeleton
}
