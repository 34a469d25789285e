// Stable manifolds of h_P in R³ by Inflow (stable_manifold_3: exact points, segments, patch
// triangles, cones; thesis Fig. 2.2, Prop. 2.14, Sec. 2.4.1) on small degenerate unweighted site
// sets (≤ 6 sites, so that an input costs a few milliseconds), every critical point of
// find_critical_points. On any input, aborts unless:
//  - stable_manifold_3 throws nothing on a reported critical simplex, and the filtered and
//    exact-only kernels give identical manifolds (pieces, drivers, events);
//  - on a simplex of the triangulation it throws std::invalid_argument exactly when the simplex
//    carries no critical point, decided here from the definition against all sites: flat, z(σ)
//    outside the closed simplex, or a site strictly closer to z(σ) than σ's own;
//  - every piece has dimension = index; Sm(site) is the site; Sm(1-saddle) is the two halves of
//    its Gabriel edge, [p, m] and [m, q] with m its midpoint (Sec. 2.4.1, unweighted);
//  - c lies in the closure of its own stable manifold.
// In general position (no degeneracy from find_critical_points, none from Inflow), also:
//  - Sec. 2.4.1: every piece of an index-2 manifold is a triangle in a Voronoi cell V(p) with
//    exactly one vertex in P, p itself (verify_patch_triangles, and Inflow's own patch check);
//  - Prop. 2.14, Inflow against the flow tracer: the centroid of every piece of Sm(c) flows to c;
//  - a probe point (a rational combination of three sites) flowing to a critical point c lies in
//    the closure of Sm(c).
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"

#include <iostream>
#include <stdexcept>
#include <tuple>

using namespace flowcert;

namespace {

constexpr std::size_t kMaxSites = 6;
constexpr std::size_t kMaxPieces = 1000;

bool same_degeneracies(const std::vector<Degeneracy>& a, const std::vector<Degeneracy>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tie(a[i].assumption, a[i].simplex, a[i].detail, a[i].witness) !=
        std::tie(b[i].assumption, b[i].simplex, b[i].detail, b[i].witness))
      return false;
  return true;
}

bool same_manifolds(const StableManifold3& a, const StableManifold3& b) {
  if (a.pieces.size() != b.pieces.size()) return false;
  for (std::size_t i = 0; i < a.pieces.size(); ++i) {
    const StablePiece3 &p = a.pieces[i], &q = b.pieces[i];
    if (std::tie(p.dimension, p.face, p.polygon, p.apex, p.facets, p.vertices) !=
        std::tie(q.dimension, q.face, q.polygon, q.apex, q.facets, q.vertices))
      return false;
  }
  return a.critical == b.critical && a.index == b.index && a.location == b.location &&
         a.lower_pieces == b.lower_pieces && a.boundary_drivers == b.boundary_drivers &&
         a.patch_violations == b.patch_violations && a.by_cell == b.by_cell &&
         same_degeneracies(a.degeneracies, b.degeneracies);
}

void fail_with(const PointSet& sites, const StableManifold3& sm, const char* what) {
  std::cerr << "fuzz_stable_3d: " << what << " (critical simplex";
  for (SiteId v : sm.critical) std::cerr << " " << v.value();
  std::cerr << ", index " << sm.index << ", " << sm.pieces.size() << " pieces)\n";
  for (const Degeneracy& d : sm.degeneracies) std::cerr << "  degeneracy: " << d.detail << "\n";
  for (const std::string& v : sm.patch_violations) std::cerr << "  patch: " << v << "\n";
  std::cerr << fuzz::describe(sites);
}

#define STABLE_CHECK(condition, sites, sm, what)  \
  do {                                            \
    if (!(condition)) fail_with(sites, sm, what); \
    FUZZ_CHECK(condition, what);                  \
  } while (false)

// Whether `simplex` (of the triangulation) carries a critical point, from the definition: not
// flat, z(σ) in the closed simplex, no site strictly closer to z(σ) (power distance) than σ's.
bool carries_critical_point(const Kernel& exact, const Simplex& simplex) {
  const PointSet& sites = exact.sites();
  if (simplex.dimension() == 0) return true;  // a site is its own minimum
  if (exact.is_flat(simplex)) return false;
  const ExactPoint z = exact.weighted_circumcenter(simplex);
  if (exact.barycentric_signs(simplex, z).any_negative()) return false;
  const Rational own = exact.power(simplex[0], z);
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (exact.power(SiteId(i), z) < own) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const PointSet sites = fuzz::decode_sites(in, 3, kMaxSites, /*weighted=*/false);
  if (sites.size() < 4 || affine_rank(sites) < 3) return 0;
  SiteAnalysis pipeline(sites);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel filtered(sites, Evaluation::Filtered), exact(sites, Evaluation::ExactOnly);
  const CriticalAnalysis& critical = pipeline.critical();
  bool general = critical.general_position();

  std::vector<StableManifold3> manifolds;
  for (const Simplex& c : critical.critical) {
    try {
      manifolds.push_back(stable_manifold_3(filtered, complex, c));
    } catch (const std::exception& error) {
      std::cerr << "fuzz_stable_3d: stable_manifold_3 threw '" << error.what() << "'\n" << fuzz::describe(sites);
      FUZZ_CHECK(false, "stable_manifold_3 does not throw on a reported critical simplex");
    }
    const StableManifold3& sm = manifolds.back();
    STABLE_CHECK(same_manifolds(sm, stable_manifold_3(exact, complex, c)), sites, sm, "stable_manifold_3: filtered == exact-only");
    const ExactPoint z = c.dimension() == 0 ? sites.exact_point(c[0]) : exact.weighted_circumcenter(c);
    STABLE_CHECK(sm.critical == c && sm.index == c.dimension() && sm.location == z, sites, sm, "Sm(c) names c, its index and its location");
    for (const StablePiece3& piece : sm.pieces)
      STABLE_CHECK(piece.dimension == sm.index, sites, sm, "every piece of Sm(c) has dimension index(c)");
    if (sm.index == 0)
      STABLE_CHECK(sm.pieces.size() == 1 && sm.pieces[0].polygon == std::vector<ExactPoint>{z}, sites, sm, "Sm(site) is the site");
    if (sm.index == 1) {
      const ExactPoint p = sites.exact_point(c[0]), q = sites.exact_point(c[1]);
      std::vector<std::vector<ExactPoint>> halves;
      for (const StablePiece3& piece : sm.pieces) {
        std::vector<ExactPoint> ends = piece.polygon;
        std::sort(ends.begin(), ends.end());
        halves.push_back(ends);
      }
      std::sort(halves.begin(), halves.end());
      std::vector<std::vector<ExactPoint>> expected{{p, z}, {z, q}};
      for (auto& e : expected) std::sort(e.begin(), e.end());
      std::sort(expected.begin(), expected.end());
      STABLE_CHECK(halves == expected, sites, sm, "Sm(1-saddle) is its Gabriel edge, halved at the midpoint");
    }
    STABLE_CHECK(stable_manifold_contains(sm, z), sites, sm, "c lies in the closure of Sm(c)");
    general = general && sm.general_position();
  }

  // The documented rejection on one simplex of the triangulation (a cell or one of its faces).
  {
    const DelaunayComplex::Cell& cell = complex.finite_cells()[in.byte() % complex.finite_cells().size()];
    const int faces = in.byte() % 15 + 1;  // a non-empty subset of the cell's four sites
    std::vector<SiteId> members;
    for (int k = 0; k < 4; ++k)
      if (faces & (1 << k)) members.emplace_back(cell[static_cast<std::size_t>(k)]);
    const Simplex simplex(members);
    bool threw = false;
    try {
      stable_manifold_3(filtered, complex, simplex);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    const bool none = !carries_critical_point(exact, simplex);
    if (threw != none) std::cerr << "fuzz_stable_3d: simplex of dimension " << simplex.dimension() << (threw ? " threw" : " did not throw") << "\n" << fuzz::describe(sites);
    FUZZ_CHECK(threw == none, "stable_manifold_3 throws exactly on the simplices without a critical point");
  }
  if (!general) return 0;

  for (const StableManifold3& sm : manifolds) {
    if (sm.index == 2) {
      STABLE_CHECK(sm.patch_violations.empty(), sites, sm, "Inflow's patch check passes in general position");
      STABLE_CHECK(verify_patch_triangles(exact, sm).empty(), sites, sm, "Sec. 2.4.1: an index-2 Sm is triangles with one vertex in P");
    }
    if (sm.index == 0) continue;
    for (const StablePiece3& piece : sm.pieces) {
      const FlowLine line = trace_flow(filtered, complex, piece_centroid(piece), kMaxPieces);
      STABLE_CHECK(line.end == FlowEnd::CriticalPoint && line.critical == sm.critical, sites, sm,
                   "the centroid of a piece of Sm(c) flows to c (Prop. 2.14)");
    }
  }
  const std::uint32_t m = static_cast<std::uint32_t>(sites.size());
  for (int round = 0; round < 2 && !in.exhausted(); ++round) {
    const SiteId a(in.byte() % m), b(in.byte() % m), c(in.byte() % m);
    const Rational wa = fuzz::read_fraction(in, 0, 8, 8), wb = fuzz::read_fraction(in, 0, 8, 8),
                   wc = fuzz::read_fraction(in, 0, 8, 8);
    const Rational total = wa + wb + wc == 0 ? Rational(1) : wa + wb + wc;
    ExactPoint x(3);
    for (int i = 0; i < 3; ++i) x[i] = (wa * sites.exact(a, i) + wb * sites.exact(b, i) + wc * sites.exact(c, i)) / total;
    const FlowLine line = trace_flow(filtered, complex, x, kMaxPieces);
    FUZZ_CHECK(line.end != FlowEnd::PieceLimit, "a flow line on ≤ 6 sites ends");
    if (line.end != FlowEnd::CriticalPoint) continue;
    const StableManifold3* target = nullptr;
    for (const StableManifold3& sm : manifolds)
      if (sm.critical == line.critical) target = &sm;
    FUZZ_CHECK(target != nullptr, "a flow line ends at a reported critical point");
    if (!stable_manifold_contains(*target, x)) fail_with(sites, *target, "a probe flowing to c is outside cl Sm(c)");
    FUZZ_CHECK(stable_manifold_contains(*target, x), "a point flowing to c lies in the closure of Sm(c)");
  }
  return 0;
}
