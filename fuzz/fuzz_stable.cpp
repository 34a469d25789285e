// Stable manifolds of h_P in the plane by Inflow (stable_manifold_2: exact triangles, segments,
// points) on small degenerate unweighted site sets, every critical point of find_critical_points.
// On any input, aborts unless:
//  - stable_manifold_2 throws nothing on a reported critical simplex, and the filtered and
//    exact-only kernels give identical manifolds; on a triangle or edge of the triangulation it
//    throws std::invalid_argument exactly when the simplex carries no critical point (decided
//    here from the definition: circumcenter outside / a site inside the diametral circle);
//  - dim Sm(c) = index: a site is the point itself; a saddle is its Delaunay edge (one segment);
//    a maximum is a non-empty union of triangles and nothing else;
//  - c lies in the closure of its own stable manifold (stable_manifold_contains).
// In general position (no degeneracy reported by find_critical_points), also:
//  - Inflow meets no degeneracy (Assumption 2.17 is vacuous in the plane once 2.2 holds);
//  - every triangle is non-degenerate, and the triangles of all stable manifolds have pairwise
//    disjoint interiors (one manifold's or two different ones');
//  - Prop. 2.14, Inflow against the flow tracer: the centroid of every triangle of Sm(c) flows
//    to c; a probe point (decoded from the input) flowing to c lies in the closure of Sm(c) and
//    in the interior of no triangle of another manifold (one flowing to infinity: of none).
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"

#include <CGAL/mpq_class.h>

#include <iostream>
#include <stdexcept>

using namespace flowcert;

namespace {

using Triangle = std::array<ExactPoint, 3>;

CGAL::Sign orientation(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return CGAL::sign(Rational((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])));
}

bool strictly_inside(const Triangle& t, const ExactPoint& x) {
  const CGAL::Sign s = orientation(t[0], t[1], t[2]);
  return s != CGAL::ZERO && orientation(t[0], t[1], x) == s && orientation(t[1], t[2], x) == s &&
         orientation(t[2], t[0], x) == s;
}

// Two non-degenerate triangles have disjoint interiors iff the line of some edge of one has the
// other triangle weakly on its far side (separating axes; in the plane edge lines suffice).
bool interiors_disjoint(const Triangle& a, const Triangle& b) {
  const auto separates = [](const Triangle& t, const Triangle& other) {
    const CGAL::Sign inner = orientation(t[0], t[1], t[2]);
    for (int i = 0; i < 3; ++i) {
      const ExactPoint &p = t[i], &q = t[(i + 1) % 3];
      bool all_outside = true;
      for (const ExactPoint& v : other) all_outside = all_outside && orientation(p, q, v) != inner;
      if (all_outside) return true;
    }
    return false;
  };
  return separates(a, b) || separates(b, a);
}

ExactPoint centroid(const Triangle& t) {
  return {(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3};
}

bool same_manifolds(const StableManifold2& a, const StableManifold2& b) {
  return a.critical == b.critical && a.triangles == b.triangles && a.segments == b.segments &&
         a.points == b.points && a.degeneracies == b.degeneracies;
}

void fail_with(const PointSet& sites, const StableManifold2& sm, const char* what) {
  std::cerr << "fuzz_stable: " << what << " (critical simplex";
  for (SiteId v : sm.critical) std::cerr << " " << v.value();
  std::cerr << ", " << sm.triangles.size() << " triangles, " << sm.segments.size() << " segments, "
            << sm.points.size() << " points)\n";
  for (const std::string& d : sm.degeneracies) std::cerr << "  degeneracy: " << d << "\n";
  std::cerr << fuzz::describe(sites);
}

// FUZZ_CHECK, with the manifold and the sites printed first.
#define STABLE_CHECK(condition, sites, sm, what)          \
  do {                                                    \
    if (!(condition)) fail_with(sites, sm, what);         \
    FUZZ_CHECK(condition, what);                          \
  } while (false)

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const PointSet sites = fuzz::decode_sites(in, 2, 8, /*weighted=*/false);
  if (sites.size() < 3 || affine_rank(sites) < 2) return 0;
  SiteAnalysis pipeline(sites);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel filtered(sites, Evaluation::Filtered), exact(sites, Evaluation::ExactOnly);
  const CriticalAnalysis& critical = pipeline.critical();
  const bool general = critical.general_position();

  std::vector<StableManifold2> manifolds;
  for (const Simplex& c : critical.critical) {
    try {
      manifolds.push_back(stable_manifold_2(filtered, complex, c));
    } catch (const std::exception& error) {
      std::cerr << "fuzz_stable: stable_manifold_2 threw '" << error.what() << "'\n" << fuzz::describe(sites);
      FUZZ_CHECK(false, "stable_manifold_2 does not throw on a reported critical simplex");
    }
    const StableManifold2& sm = manifolds.back();
    STABLE_CHECK(same_manifolds(sm, stable_manifold_2(exact, complex, c)), sites, sm, "stable_manifold_2: filtered == exact-only");
    const ExactPoint z = c.dimension() == 0 ? sites.exact_point(c[0]) : exact.weighted_circumcenter(c);
    switch (c.dimension()) {
      case 0:
        STABLE_CHECK(sm.points.size() == 1 && sm.points[0] == z && sm.segments.empty() && sm.triangles.empty(), sites, sm, "Sm(site) is the site");
        break;
      case 1:
        STABLE_CHECK(sm.points.empty() && sm.segments.size() == 1 && sm.triangles.empty(), sites, sm, "Sm(saddle) is one segment");
        STABLE_CHECK((sm.segments[0] == std::array<ExactPoint, 2>{sites.exact_point(c[0]), sites.exact_point(c[1])}), sites, sm, "Sm(saddle) is its Delaunay edge");
        break;
      case 2:
        STABLE_CHECK(sm.points.empty() && sm.segments.empty() && !sm.triangles.empty(), sites, sm, "Sm(maximum) is a non-empty union of triangles");
        break;
    }
    STABLE_CHECK(stable_manifold_contains(sm, z), sites, sm, "c lies in the closure of Sm(c)");
  }

  // The documented rejection, decided here from the definition against all sites: a triangle of
  // the triangulation whose circumcenter is outside it, or an edge with a site strictly inside its
  // diametral circle, carries no critical point and makes stable_manifold_2 throw
  // std::invalid_argument; any other one (critical, perhaps degenerate) is walked.
  {
    const DelaunayComplex::Cell& cell = complex.finite_cells()[in.byte() % complex.finite_cells().size()];
    const int skip = in.byte() % 3;
    const Simplex t{SiteId(cell[0]), SiteId(cell[1]), SiteId(cell[2])};
    const Simplex edge{SiteId(cell[(skip + 1) % 3]), SiteId(cell[(skip + 2) % 3])};
    const Triangle corners{sites.exact_point(t[0]), sites.exact_point(t[1]), sites.exact_point(t[2])};
    const ExactPoint z = exact.weighted_circumcenter(t);
    const CGAL::Sign inner = orientation(corners[0], corners[1], corners[2]);
    bool outside = false;
    for (int i = 0; i < 3; ++i) outside = outside || orientation(corners[i], corners[(i + 1) % 3], z) == -inner;
    bool blocked = false;
    const ExactPoint a = sites.exact_point(edge[0]), b = sites.exact_point(edge[1]);
    for (std::uint32_t i = 0; i < sites.size(); ++i) {
      const ExactPoint s = sites.exact_point(SiteId(i));
      blocked = blocked || (a[0] - s[0]) * (b[0] - s[0]) + (a[1] - s[1]) * (b[1] - s[1]) < 0;
    }
    for (const auto& [simplex, none] : {std::pair<Simplex, bool>{t, outside}, std::pair<Simplex, bool>{edge, blocked}}) {
      bool threw = false;
      try {
        stable_manifold_2(filtered, complex, simplex);
      } catch (const std::invalid_argument&) {
        threw = true;
      }
      if (threw != none) std::cerr << "fuzz_stable: simplex of dimension " << simplex.dimension() << "\n" << fuzz::describe(sites);
      FUZZ_CHECK(threw == none, "stable_manifold_2 throws exactly on the simplices without a critical point");
    }
  }
  if (!general) return 0;

  std::vector<std::pair<const StableManifold2*, const Triangle*>> triangles;
  for (const StableManifold2& sm : manifolds) {
    STABLE_CHECK(sm.degeneracies.empty(), sites, sm, "in general position Inflow meets no degeneracy");
    for (const Triangle& t : sm.triangles) {
      STABLE_CHECK(orientation(t[0], t[1], t[2]) != CGAL::ZERO, sites, sm, "stable-manifold triangles are non-degenerate");
      triangles.emplace_back(&sm, &t);
    }
  }
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (std::size_t j = i + 1; j < triangles.size(); ++j)
      if (!interiors_disjoint(*triangles[i].second, *triangles[j].second)) {
        fail_with(sites, *triangles[i].first, "overlapping triangles");
        FUZZ_CHECK(false, "the triangles of the stable manifolds have disjoint interiors");
      }

  // Prop. 2.14: Inflow and the tracer agree.
  constexpr std::size_t kMaxPieces = 1000;
  for (const auto& [sm, t] : triangles) {
    const FlowLine line = trace_flow(filtered, complex, centroid(*t), kMaxPieces);
    STABLE_CHECK(line.end == FlowEnd::CriticalPoint && line.critical == sm->critical, sites, *sm,
                 "the centroid of a triangle of Sm(c) flows to c (Prop. 2.14)");
  }
  const std::uint32_t m = static_cast<std::uint32_t>(sites.size());
  for (int round = 0; round < 3 && !in.exhausted(); ++round) {
    const SiteId a(in.byte() % m), b(in.byte() % m), c(in.byte() % m);
    const Rational wa = fuzz::read_fraction(in, 0, 8, 8), wb = fuzz::read_fraction(in, 0, 8, 8),
                   wc = fuzz::read_fraction(in, 0, 8, 8);
    const Rational total = wa + wb + wc == 0 ? Rational(1) : wa + wb + wc;
    ExactPoint x(2);  // a rational combination of three sites (on an edge, at a site, ...)
    for (int i = 0; i < 2; ++i) x[i] = (wa * sites.exact(a, i) + wb * sites.exact(b, i) + wc * sites.exact(c, i)) / total;
    const FlowLine line = trace_flow(filtered, complex, x, kMaxPieces);
    FUZZ_CHECK(line.end != FlowEnd::PieceLimit, "a flow line on ≤ 8 sites ends");
    const StableManifold2* target = nullptr;
    if (line.end == FlowEnd::CriticalPoint)
      for (const StableManifold2& sm : manifolds)
        if (sm.critical == line.critical) target = &sm;
    FUZZ_CHECK(line.end == FlowEnd::Infinity || target != nullptr, "a flow line ends at a reported critical point");
    if (target) FUZZ_CHECK(stable_manifold_contains(*target, x), "a point flowing to c lies in the closure of Sm(c)");
    for (const auto& [sm, t] : triangles)
      if (sm != target && strictly_inside(*t, x)) {
        fail_with(sites, *sm, "a probe inside a triangle of Sm(c) flows elsewhere");
        FUZZ_CHECK(false, "a point strictly inside a triangle of Sm(c) flows to c");
      }
  }
  return 0;
}
