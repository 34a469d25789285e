// Unstable manifolds of h_P (thesis Sec. 2.4.1, Prop. 2.19, Lemma 2.21): Outflow in R³
// (unstable_manifold_3) and the planar manifolds embedded at z = 0 (unstable_manifold_2_embedded),
// on small degenerate unweighted site sets (≤ 6 sites), for every critical point of
// find_critical_points. The first byte chooses R² or R³. On any input, aborts unless:
//  - no exception on a reported critical simplex; in R³ the filtered and exact-only kernels give
//    identical manifolds (pieces, traced lines, the critical points found, the events);
//  - Outflow stops by itself (no work limit on ≤ 6 sites);
//  - c ∈ Um(c), and Um(c) lists c among the critical points it holds (in general position, only
//    reported ones); Um(maximum) = {c};
//  - h increases along the flow: every other critical point c′ found in Um(c) has h(c′) > h(c)
//    (exact power distances);
//  - Outflow's lineage against the exact tracer: the witness point unstable_witness gives for
//    c′ (or for infinity) flows to c′ (to infinity);
//  - in R³ and general position, Lemma 2.21 from the other side: c′ ∈ Um(c) for a maximum c′
//    puts c in cl Sm(c′) (Inflow's exact pieces).
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"

#include <algorithm>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

using namespace flowcert;

namespace {

constexpr std::size_t kMaxSites = 6;
constexpr std::size_t kMaxPieces = 1000;

bool same_manifolds(const UnstableManifold3& a, const UnstableManifold3& b) {
  auto same_polygons = [](const std::vector<UnstablePolygon>& p, const std::vector<UnstablePolygon>& q) {
    if (p.size() != q.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!(p[i].face == q[i].face) || p[i].vertices != q[i].vertices) return false;
    return true;
  };
  if (a.segments.size() != b.segments.size() || a.flow_lines.size() != b.flow_lines.size() ||
      a.events.size() != b.events.size())
    return false;
  for (std::size_t i = 0; i < a.segments.size(); ++i)
    if (std::tie(a.segments[i].face, a.segments[i].a, a.segments[i].b) != std::tie(b.segments[i].face, b.segments[i].a, b.segments[i].b))
      return false;
  for (std::size_t i = 0; i < a.flow_lines.size(); ++i)
    if (std::tie(a.flow_lines[i].points, a.flow_lines[i].ray) != std::tie(b.flow_lines[i].points, b.flow_lines[i].ray)) return false;
  for (std::size_t i = 0; i < a.events.size(); ++i)
    if (std::tie(a.events[i].assumption, a.events[i].simplex, a.events[i].detail) !=
        std::tie(b.events[i].assumption, b.events[i].simplex, b.events[i].detail))
      return false;
  return a.critical == b.critical && a.index == b.index && a.location == b.location &&
         same_polygons(a.cell_facets, b.cell_facets) && same_polygons(a.polygons, b.polygons) &&
         a.contains == b.contains && a.contains_infinity == b.contains_infinity && a.piece_limit == b.piece_limit;
}

void fail_with(const PointSet& sites, const UnstableManifold3& um, const char* what) {
  std::cerr << "fuzz_unstable: " << what << " (critical simplex";
  for (SiteId v : um.critical) std::cerr << " " << v.value();
  std::cerr << ", index " << um.index << ", " << um.polygons.size() << " polygons, " << um.segments.size()
            << " segments, " << um.flow_lines.size() << " lines, " << um.contains.size() << " critical points)\n";
  for (const Simplex& c : um.contains) {
    std::cerr << "  holds critical simplex";
    for (SiteId v : c) std::cerr << " " << v.value();
    std::cerr << "\n";
  }
  for (std::size_t k = 0; k < um.flow_lines.size(); ++k) {
    const FlowLine& line = um.flow_lines[k].line;
    std::cerr << "  traced line " << k << " (step " << (k < um.flow_line_step.size() ? um.flow_line_step[k] : -9) << ") ends "
              << (line.end == FlowEnd::Infinity ? "at infinity" : line.end == FlowEnd::PieceLimit ? "at the piece limit" : "at");
    for (SiteId v : line.critical) std::cerr << " " << v.value();
    std::cerr << "\n";
  }
  for (const Degeneracy& d : um.events) std::cerr << "  event: " << d.detail << "\n";
  std::cerr << fuzz::describe(sites);
}

std::string point_text(const ExactPoint& x) {
  std::string out = "(";
  for (std::size_t i = 0; i < x.size(); ++i) out += (i ? ", " : "") + to_exact_string(x[i]);
  return out + ")";
}

#define UNSTABLE_CHECK(condition, sites, um, what) \
  do {                                             \
    if (!(condition)) fail_with(sites, um, what);  \
    FUZZ_CHECK(condition, what);                   \
  } while (false)

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const int n = in.byte() & 1 ? 3 : 2;
  const PointSet sites = fuzz::decode_sites(in, n, kMaxSites, /*weighted=*/false);
  if (sites.size() < static_cast<std::size_t>(n + 1) || affine_rank(sites) < n) return 0;
  SiteAnalysis pipeline(sites);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel filtered(sites, Evaluation::Filtered), exact(sites, Evaluation::ExactOnly);
  const CriticalAnalysis& critical = pipeline.critical();
  std::optional<VoronoiGeometry3> geometry, exact_geometry;
  if (n == 3) geometry.emplace(filtered, complex), exact_geometry.emplace(exact, complex);

  const auto height = [&](const Simplex& c) {  // h(c) = π_σ(z(σ)) (0 at a site)
    return c.dimension() == 0 ? Rational(0) : exact.power(c[0], exact.weighted_circumcenter(c));
  };
  const bool general = critical.general_position();

  std::vector<UnstableManifold3> manifolds;
  for (const Simplex& c : critical.critical) {
    try {
      manifolds.push_back(n == 3 ? unstable_manifold_3(*geometry, c, critical.critical)
                                 : unstable_manifold_2_embedded(filtered, complex, c, critical.critical));
    } catch (const std::exception& error) {
      std::cerr << "fuzz_unstable: Um threw '" << error.what() << "'\n" << fuzz::describe(sites);
      FUZZ_CHECK(false, "Um does not throw on a reported critical simplex");
    }
    const UnstableManifold3& um = manifolds.back();
    if (n == 3)
      UNSTABLE_CHECK(same_manifolds(um, unstable_manifold_3(*exact_geometry, c, critical.critical)), sites, um,
                     "unstable_manifold_3: filtered == exact-only");
    UNSTABLE_CHECK(!um.piece_limit, sites, um, "Outflow ends by itself on ≤ 6 sites");
    UNSTABLE_CHECK(um.critical == c && um.index == c.dimension(), sites, um, "Um(c) names c and its index");
    UNSTABLE_CHECK(std::find(um.contains.begin(), um.contains.end(), c) != um.contains.end(), sites, um, "Um(c) lists c");
    UNSTABLE_CHECK(unstable_manifold_contains(exact, um, um.location), sites, um, "c lies in Um(c)");
    if (um.index == n)
      UNSTABLE_CHECK(um.contains == std::vector<Simplex>{c} && !um.contains_infinity && um.polygons.empty() &&
                         um.segments.empty() && um.flow_lines.empty() && um.cell_facets.empty(),
                     sites, um, "Um(maximum) = {c}");
    for (const Simplex& other : um.contains) {
      if (other == c) continue;
      // (a degenerate critical point, e.g. the midpoint of a right triangle's hypotenuse, is no
      // critical point of the analysis but may lie in Um(c))
      if (general)
        UNSTABLE_CHECK(std::find(critical.critical.begin(), critical.critical.end(), other) != critical.critical.end(), sites, um,
                       "in general position Um(c) holds reported critical points only");
      UNSTABLE_CHECK(height(other) > height(c), sites, um, "h(c') > h(c) for every other critical point c' in Um(c)");
    }
    // The lineage's witnesses against the tracer (a few per manifold: each is one exact trace).
    std::vector<Simplex> targets = um.contains;
    if (um.contains_infinity) targets.push_back(Simplex());
    int witnesses = 0;
    for (const Simplex& target : targets) {
      if (target == c || witnesses == 3) continue;
      const std::optional<ExactPoint> x = unstable_witness(exact, um, target);
      if (!x) continue;
      ++witnesses;
      const FlowLine line = trace_flow(filtered, complex, *x, kMaxPieces);
      const bool reaches = target.size() == 0 ? line.end == FlowEnd::Infinity
                                          : line.end == FlowEnd::CriticalPoint && line.critical == target;
      if (!reaches) {
        std::cerr << "fuzz_unstable: witness for";
        for (SiteId v : target) std::cerr << " " << v.value();
        std::cerr << (target.size() == 0 ? " infinity" : "") << " at " << point_text(*x) << " ends "
                  << (line.end == FlowEnd::Infinity ? "at infinity" : line.end == FlowEnd::PieceLimit ? "at the piece limit" : "at");
        for (SiteId v : line.critical) std::cerr << " " << v.value();
        std::cerr << " after " << line.pieces.size() << " pieces; general position: " << (general ? "yes" : "no") << "\n";
      }
      UNSTABLE_CHECK(reaches, sites, um, "the witness of c' in Um(c) flows to c' (the exact tracer)");
    }
  }
  if (n != 3 || !general) return 0;
  for (const UnstableManifold3& um : manifolds) {
    if (!um.events.empty()) return 0;
  }
  for (const UnstableManifold3& um : manifolds)
    for (const Simplex& top : um.contains) {
      if (top.dimension() != 3 || top == um.critical) continue;
      const StableManifold3 sm = stable_manifold_3(filtered, complex, top);
      if (!sm.general_position()) continue;
      UNSTABLE_CHECK(stable_manifold_contains(sm, um.location), sites, um, "c' in Um(c) puts c in cl Sm(c') (Lemma 2.21)");
    }
  return 0;
}
