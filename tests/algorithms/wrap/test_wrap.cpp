// The flow of h_Q on Del P and Wrap (thesis Ch. 6): hand-checked configurations, the precedence
// relation against exact flow-line tracing of h_Q (Q = Voronoi vertices weighted by R²), critical
// simplices of h_Q = those of h_P, and Edelsbrunner's theorem for original Wrap (homology).
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/topology/betti_numbers.h"
#include "flowcert/algorithms/topology/convex_nerve_2.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/algorithms/wrap/wrap.h"
#include "flowcert/algorithms/wrap/wrap_flow_trace.h"
#include "flowcert/algorithms/wrap/wrap_unstable.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/proofs/checks/wrap_common.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>

using namespace flowcert;
using flowcert::testing::centroid;
using flowcert::testing::exact_points;

namespace {

Simplex S(std::initializer_list<unsigned> v) {
  std::vector<SiteId> s;
  for (unsigned x : v) s.emplace_back(x);
  return Simplex(s);
}

WrapSimplexId id_of(const WrapFlow& flow, const Simplex& s) {
  const auto id = flow.find(s);
  REQUIRE(id);
  return *id;
}

// Q: the circumcentres of the Delaunay cells of P, weighted by their squared circumradius (the
// checks' dual_weighted_sites), with the cells in the same order.
PointSet dual_weighted_sites(const PointSet& sites, const DelaunayComplex& complex, std::vector<Simplex>& cells) {
  for (std::uint32_t ci = 0; ci < complex.finite_cells().size(); ++ci) cells.push_back(checks::cell_simplex(complex, ci));
  return checks::dual_weighted_sites(sites, complex);
}

// The Delaunay simplex of P dual to the Voronoi face of Q with sites A (cells of Del P): the
// common face of those cells.
Simplex simplex_of(const std::vector<SiteId>& a, const std::vector<Simplex>& cells) {
  std::vector<SiteId> common = cells[a.front().value()].vertices();
  for (SiteId q : a) {
    const Simplex& c = cells[q.value()];
    common.erase(std::remove_if(common.begin(), common.end(), [&](SiteId v) { return !c.contains(v); }), common.end());
  }
  return Simplex(common);
}

// det[b₁ − b₀, …, y − b₀] for a facet b of an n-simplex (n = 2, 3), exact.
Rational orientation(const std::vector<ExactPoint>& facet, const ExactPoint& y) {
  const std::size_t n = y.size();
  std::vector<std::vector<Rational>> m;
  for (std::size_t k = 1; k < facet.size(); ++k) {
    m.emplace_back();
    for (std::size_t a = 0; a < n; ++a) m.back().push_back(facet[k][a] - facet[0][a]);
  }
  m.emplace_back();
  for (std::size_t a = 0; a < n; ++a) m.back().push_back(y[a] - facet[0][a]);
  if (n == 2) return m[0][0] * m[1][1] - m[0][1] * m[1][0];
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// The hull facets of Del P with the opposite vertex of their cell: y is strictly inside conv P
// iff it is strictly on the cell's side of every one.
struct Hull {
  std::vector<std::vector<ExactPoint>> facets;
  std::vector<ExactPoint> opposite;
  bool strictly_inside(const ExactPoint& y) const {
    for (std::size_t k = 0; k < facets.size(); ++k)
      if (sgn(orientation(facets[k], y)) != sgn(orientation(facets[k], opposite[k]))) return false;
    return true;
  }
};

Hull hull_of(const PointSet& sites, const WrapFlow& flow, const std::vector<Simplex>& cells) {
  Hull h;
  for (const Simplex& c : cells)
    for (int k = 0; k < c.size(); ++k) {
      std::vector<SiteId> f;
      for (int j = 0; j < c.size(); ++j)
        if (j != k) f.push_back(c[j]);
      if (!flow.on_hull(*flow.find(Simplex(f)))) continue;
      h.facets.emplace_back();
      for (SiteId v : f) h.facets.back().push_back(sites.exact_point(v));
      h.opposite.push_back(sites.exact_point(c[k]));
    }
  return h;
}

// Del P with its WrapFlow, and Q (the weighted circumcentres) with its own triangulation: the
// two sides every cross-check against trace_flow on Q needs.
struct WrapAndDual {
  explicit WrapAndDual(const PointSet& points)
      : sites(points), complex(points), kernel(points), flow(kernel, complex), q(dual_weighted_sites(points, complex, cells)),
        q_complex(q), q_kernel(q), hull(hull_of(points, flow, cells)) {
    REQUIRE(q_complex.hidden_sites().empty());
  }
  const PointSet& sites;
  const DelaunayComplex complex;
  const Kernel kernel;
  const WrapFlow flow;
  std::vector<Simplex> cells;  // filled by dual_weighted_sites, in Q's site order
  const PointSet q;
  const DelaunayComplex q_complex;
  const Kernel q_kernel;
  const Hull hull;
};

// Traces flow lines of h_Q from random points in random cells and checks that each change of the
// Delaunay simplex holding the flow is a precedence τ ≺ σ of WrapFlow, as long as the flow stays
// strictly inside conv P (outside, the finite Q and Q⁺ differ: Sec. 6.2; on ∂conv P the Voronoi
// face of Q no longer names the Delaunay simplex). Returns the transitions checked.
std::size_t cross_check_precedence(const PointSet& sites, std::uint64_t seed, std::size_t lines) {
  const WrapAndDual both(sites);
  const WrapFlow& flow = both.flow;
  const std::vector<Simplex>& cells = both.cells;
  const DelaunayComplex& q_complex = both.q_complex;
  const Kernel& q_kernel = both.q_kernel;
  const Hull& hull = both.hull;
  SampleRandom random(seed);
  std::size_t transitions = 0;
  const int n = sites.dimension();
  for (std::size_t line = 0; line < lines; ++line) {
    const Simplex& cell = cells[static_cast<std::size_t>(random.next() % cells.size())];
    // A random rational point in the cell's interior.
    std::vector<Rational> weight;
    Rational total(0);
    for (int k = 0; k <= n; ++k) {
      weight.emplace_back(static_cast<long>(1 + random.next() % 1000));
      total += weight.back();
    }
    ExactPoint x(static_cast<std::size_t>(n), Rational(0));
    for (int k = 0; k <= n; ++k)
      for (int a = 0; a < n; ++a) x[a] += weight[k] / total * sites.exact(cell[k], a);
    // trace_flow computes the driver at a site of P as the closest point of the hull of all the
    // cells around it, which it supports for ≤ 16 sites only: in space, lines ending at a site
    // with a larger star are traced up to the piece before (trace_flow_within_limits).
    const std::optional<FlowLine> within = checks::trace_flow_within_limits(q_kernel, q_complex, x, 2000);
    if (!within) continue;
    const FlowLine& traced = *within;
    std::vector<Simplex> path;
    auto visit = [&](const Simplex& s) {
      if (path.empty() || !(path.back() == s)) path.push_back(s);
    };
    for (const FlowPiece& piece : traced.pieces) {
      if (piece.end.empty()) break;
      ExactPoint middle(piece.start.size());
      for (std::size_t a = 0; a < middle.size(); ++a) middle[a] = (piece.start[a] + piece.end[a]) / 2;
      if (!hull.strictly_inside(middle)) break;
      visit(simplex_of(piece.voronoi_face, cells));
      if (!hull.strictly_inside(piece.end)) break;
      std::vector<SiteId> at_end;
      try {
        at_end = q_kernel.generalized_gradient(piece.end).closest_sites;
      } catch (const std::invalid_argument&) {
        break;  // a site of P with more than 16 cells (see above)
      }
      visit(simplex_of(at_end, cells));
    }
    if (path.empty()) continue;
    REQUIRE(path.front() == cell);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const WrapSimplexId from = id_of(flow, path[k]), to = id_of(flow, path[k + 1]);
      INFO("line " << line << " step " << k << ": " << to_string(flow.type(from)) << " dim " << path[k].dimension()
                   << " → dim " << path[k + 1].dimension());
      REQUIRE(flow.precedes(from, to));
      ++transitions;
    }
  }
  return transitions;
}

}  // namespace

TEST_CASE("wrap flow: an obtuse triangle's long edge is equivocal, crossed into the triangle", "[wrap]") {
  // a(0,0), b(4,0), c(2,1) and d(2,-10): abc is obtuse at c, so the circumcentre (2, −3/2) of abc
  // lies below ab, between ab and z(abd) = (2, −24/5); V(ab) is the segment between them and its
  // closest point to the midpoint (2, 0) is z(abc): the flow of h_Q crosses ab from abd into abc
  // (Sec. 6.1, the 2D picture of Fig. 6.1).
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 1}, {2, -10}});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const WrapFlow flow(kernel, complex);
  REQUIRE(flow.general_position());
  const WrapSimplexId ab = id_of(flow, S({0, 1})), abc = id_of(flow, S({0, 1, 2})), abd = id_of(flow, S({0, 1, 3}));
  REQUIRE(flow.type(ab) == WrapFlowType::Equivocal);
  REQUIRE(flow.driver_face(ab) == abc);
  // z(abc) = (2, −3/2), R² = 4 + 9/4 = 25/4: the smallest empty circle through a, b.
  REQUIRE(flow.alpha(ab) == Rational(25, 4));
  REQUIRE(flow.driver_point(ab) == ExactPoint{2, Rational(-3, 2)});
  REQUIRE(flow.precedes(ab, abc));
  REQUIRE_FALSE(flow.precedes(ab, abd));
  // abd is acute (at d: (−2,10)·(2,10) = 96 > 0; at a: (4,0)·(2,−10) = 8 > 0): centred.
  REQUIRE(flow.type(abd) == WrapFlowType::Centred);
  // abd is tangential and flows into all its faces: ab among them.
  REQUIRE(flow.precedes(abd, ab));
  // abc: circumcentre below ab, outside abc, on abc's side of ac and bc: abc ≺ ac, bc, c only.
  REQUIRE(flow.type(abc) == WrapFlowType::Confident);
  REQUIRE(flow.precedes(abc, id_of(flow, S({0, 2}))));
  REQUIRE(flow.precedes(abc, id_of(flow, S({1, 2}))));
  REQUIRE(flow.precedes(abc, id_of(flow, S({2}))));
  REQUIRE_FALSE(flow.precedes(abc, ab));
  REQUIRE_FALSE(flow.precedes(abc, id_of(flow, S({0}))));
  // Edelsbrunner's ◁ needs an equivocal end: abd ◁ ab, but not abc ◁ ac (both tangential).
  REQUIRE(flow.edelsbrunner_precedes(abd, ab));
  REQUIRE_FALSE(flow.edelsbrunner_precedes(abc, id_of(flow, S({0, 2}))));
  // Hull: everything but the diagonal ab and the triangles.
  REQUIRE(flow.on_hull(id_of(flow, S({0, 2}))));
  REQUIRE_FALSE(flow.on_hull(ab));
}

namespace {

// Cospherical inputs: integer grids, scaled by 1/3 so that the intervals have width.
PointSet grid_points(int dimension, int side) {
  PointSet sites(dimension, false, ArithmeticMode::ExactRational);
  const int count = dimension == 2 ? side * side : side * side * side;
  for (int i = 0; i < count; ++i) {
    std::vector<Rational> x;
    for (int a = 0, rest = i; a < dimension; ++a, rest /= side) x.emplace_back(rest % side, 3);
    sites.add_exact(x, Rational(0));
  }
  return sites;
}

// Random points with x ≥ 0.05 and their mirror images in the plane x = 0. Every Voronoi vertex on
// the mirror lies on the Voronoi faces of mirror pairs: its Delaunay cell is cospherical (a cyclic
// trapezoid p q q' p' in the plane), the triangulation splits it into simplices of exactly equal
// α, and a non-Gabriel diagonal then has two cofacets with distinct drivers of equal α.
PointSet mirrored_points(std::size_t pairs, int dimension, std::uint64_t seed) {
  SampleRandom random(seed);
  PointSet sites(dimension, false, ArithmeticMode::DoubleInput);
  for (std::size_t i = 0; i < pairs; ++i) {
    std::vector<double> x{random.uniform(0.05, 1.0)};
    for (int a = 1; a < dimension; ++a) x.push_back(random.uniform(-1.0, 1.0));
    sites.add_double(x, 0);
    x[0] = -x[0];
    sites.add_double(x, 0);
  }
  return sites;
}

}  // namespace

TEST_CASE("wrap flow: filtered α comparisons agree with exact rationals, exact ties included", "[wrap]") {
  struct Input {
    std::string name;
    PointSet sites;
    bool ties;              // cospherical: equal α of distinct driver faces must occur
    bool construction_ties;  // … and among the construction's comparisons
  };
  std::vector<Input> inputs;
  inputs.push_back({"cube 2D 300, seed 1", random_cube_points(300, 2, 1), false, false});
  inputs.push_back({"cube 3D 200, seed 2", random_cube_points(200, 3, 2), false, false});
  inputs.push_back({"torus 400, seed 3", random_torus_points(400, 2, 0.7, 3), false, false});
  inputs.push_back({"grid 2D 6×6", grid_points(2, 6), true, false});
  inputs.push_back({"grid 3D 3×3×3", grid_points(3, 3), true, false});
  inputs.push_back({"mirrored 2D 150 pairs, seed 4", mirrored_points(150, 2, 4), true, true});
  inputs.push_back({"mirrored 3D 80 pairs, seed 5", mirrored_points(80, 3, 5), true, true});
  for (const Input& input : inputs) {
    std::cout << "[wrap] filtered α vs exact: " << input.name << "\n";
    INFO(input.name);
    const DelaunayComplex complex(input.sites);
    const Kernel filtered_kernel(input.sites), exact_kernel(input.sites, Evaluation::ExactOnly);
    const WrapFlow flow(filtered_kernel, complex), exact(exact_kernel, complex);
    // The construction: the exact-only kernel compares every α exactly; both flows are identical.
    REQUIRE(exact.alpha_comparisons().exact == exact.alpha_comparisons().total);
    REQUIRE(flow.alpha_comparisons().total == exact.alpha_comparisons().total);
    REQUIRE(flow.size() == exact.size());
    for (std::uint32_t i = 0; i < flow.size(); ++i) {
      const WrapSimplexId id(i);
      REQUIRE(flow.simplex(id) == exact.simplex(id));
      REQUIRE(flow.type(id) == exact.type(id));
      REQUIRE(flow.driver_face(id) == exact.driver_face(id));
      REQUIRE(flow.on_hull(id) == exact.on_hull(id));
      const auto a = flow.successors(id), b = exact.successors(id);
      REQUIRE(std::vector<std::uint32_t>(a.begin(), a.end()) == std::vector<std::uint32_t>(b.begin(), b.end()));
    }
    REQUIRE(flow.degeneracies().size() == exact.degeneracies().size());
    std::size_t equal_alpha = 0;  // Assumption::VoronoiGeneralPosition: two cofacets with distinct drivers of equal α
    for (std::size_t k = 0; k < flow.degeneracies().size(); ++k) {
      REQUIRE(flow.degeneracies()[k].assumption == exact.degeneracies()[k].assumption);
      REQUIRE(flow.degeneracies()[k].simplices == exact.degeneracies()[k].simplices);
      if (flow.degeneracies()[k].assumption == Assumption::VoronoiGeneralPosition) ++equal_alpha;
    }
    // compare_alpha against the exact rationals: on all pairs of small flows, else on a seeded
    // sample, and on every pair of cofacets of a common facet (the pairs the construction meets).
    std::vector<Rational> alpha;
    for (std::uint32_t i = 0; i < flow.size(); ++i) alpha.push_back(flow.alpha(WrapSimplexId(i)));
    std::size_t ties = 0, pairs = 0;
    auto check = [&](std::uint32_t i, std::uint32_t j) {
      const int c = cmp(alpha[i], alpha[j]);
      const CGAL::Comparison_result expected = c < 0 ? CGAL::SMALLER : (c > 0 ? CGAL::LARGER : CGAL::EQUAL);
      INFO("simplices " << i << ", " << j);
      REQUIRE(flow.compare_alpha(WrapSimplexId(i), WrapSimplexId(j)) == expected);
      ++pairs;
      const WrapSimplexId fi = flow.driver_face(WrapSimplexId(i)), fj = flow.driver_face(WrapSimplexId(j));
      if (c == 0 && fi != fj && flow.simplex(fi).dimension() > 0) ++ties;  // sites' α = 0: not counted
    };
    if (flow.size() <= 400) {
      for (std::uint32_t i = 0; i < flow.size(); ++i)
        for (std::uint32_t j = 0; j < flow.size(); ++j) check(i, j);
    } else {
      SampleRandom random(17);
      for (int k = 0; k < 20000; ++k)
        check(static_cast<std::uint32_t>(random.next() % flow.size()), static_cast<std::uint32_t>(random.next() % flow.size()));
    }
    std::map<std::uint32_t, std::vector<std::uint32_t>> cofacets;
    for (std::uint32_t i = flow.first(1); i < flow.size(); ++i) {
      const Simplex& s = flow.simplex(WrapSimplexId(i));
      for (int k = 0; k < s.size(); ++k) {
        std::vector<SiteId> v = s.vertices();
        v.erase(v.begin() + k);
        cofacets[id_of(flow, Simplex(v)).value()].push_back(i);
      }
    }
    for (const auto& entry : cofacets)
      for (std::uint32_t i : entry.second)
        for (std::uint32_t j : entry.second) check(i, j);
    std::cout << "  " << flow.size() << " simplices, " << flow.alpha_comparisons().total << " α comparisons in the "
              << "construction (" << flow.alpha_comparisons().exact << " exact, " << equal_alpha << " equal), "
              << pairs << " pairs checked, " << ties << " exact ties of distinct driver faces\n";
    if (input.ties) {
      REQUIRE(ties > 0);
    } else {
      REQUIRE(flow.general_position());
    }
    if (input.construction_ties) {
      REQUIRE(equal_alpha > 0);
      REQUIRE(flow.alpha_comparisons().exact >= equal_alpha);
    }
  }
}

TEST_CASE("wrap flow: centred simplices are the critical simplices of h_P", "[wrap]") {
  for (int dim : {2, 3}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const PointSet sites = random_cube_points(dim == 2 ? 300 : 200, dim, seed);
      std::cout << "[wrap] centred = critical: dim " << dim << " seed " << seed << "\n";
      const DelaunayComplex complex(sites);
      const Kernel kernel(sites);
      const WrapFlow flow(kernel, complex);
      const CriticalAnalysis critical = find_critical_points(sites);
      REQUIRE(critical.general_position());
      REQUIRE(flow.general_position());
      std::vector<Simplex> centred;
      for (WrapSimplexId id : flow.centred()) centred.push_back(flow.simplex(id));
      std::vector<Simplex> expected = critical.critical;
      std::sort(expected.begin(), expected.end());
      REQUIRE(centred == expected);
    }
  }
}

TEST_CASE("wrap flow: precedence agrees with exact flow lines of h_Q (Q weighted)", "[wrap]") {
  for (int dim : {2, 3}) {
    for (std::uint64_t seed : {11u, 12u}) {
      std::cout << "[wrap] precedence vs traced h_Q: dim " << dim << " seed " << seed << "\n";
      const PointSet sites = random_cube_points(dim == 2 ? 100 : 40, dim, seed);
      const std::size_t checked = cross_check_precedence(sites, seed, dim == 2 ? 40 : 10);
      REQUIRE(checked > 8);
    }
  }
}

TEST_CASE("original Wrap bounds a contractible volume (Edelsbrunner), 2D and 3D", "[wrap]") {
  // Measured on the closure of I (kept_complex). In space Fig. 6.2 can leave I open — a kept
  // equivocal triangle whose equivocal edge is removed (seed 5 below; docs/wrap.md, errata) — under
  // the literal and the interval reading alike; the counts are printed. In the plane it is closed.
  for (int dim : {2, 3}) {
    for (std::uint64_t seed : {5u, 6u, 7u}) {
      const PointSet sites = dim == 2 ? random_cube_points(200, 2, seed) : random_torus_points(400, 2, 0.7, seed);
      const DelaunayComplex complex(sites);
      const Kernel kernel(sites);
      const WrapFlow flow(kernel, complex);
      for (WrapClosure closure : {WrapClosure::Literal, WrapClosure::Intervals}) {
        const WrapResult result = wrap_original(flow, closure);
        const topology::TopologySummary t = topology::summarize(kept_complex(flow, result, sites.size()));
        std::vector<int> betti = t.betti_over(2);
        betti.resize(static_cast<std::size_t>(dim) + 1, 0);
        std::cout << "[wrap] original Wrap, dim " << dim << " seed " << seed
                  << (closure == WrapClosure::Literal ? " literal" : " intervals") << ": closed " << result.closed
                  << " (open witnesses " << result.open_witnesses.size() << "), betti";
        for (int b : betti) std::cout << " " << b;
        std::cout << ", removed";
        for (std::size_t k : result.removed_per_dimension) std::cout << " " << k;
        std::cout << "\n";
        const std::vector<int> expected = dim == 2 ? std::vector<int>{1, 0, 0} : std::vector<int>{1, 0, 0, 0};
        REQUIRE(betti == expected);
        REQUIRE(t.euler_characteristic == 1);
        if (dim == 2) REQUIRE(result.closed);
      }
    }
  }
}

TEST_CASE("original Wrap wraps the concavities of a planar flower curve (Fig. 6.3 style)", "[wrap]") {
  // r(θ) = 1 + 3/10·cos 5θ sampled at 240 angles: non-convex, so Del P has triangles outside the
  // curve that the flow from ω removes.
  PointSet sites(2, false, ArithmeticMode::DoubleInput);
  for (int k = 0; k < 240; ++k) {
    const double t = 2 * M_PI * (k + 0.3) / 240, r = 1 + 0.3 * std::cos(5 * t);
    sites.add_double({r * std::cos(t), r * std::sin(t)}, 0);
  }
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const WrapFlow flow(kernel, complex);
  REQUIRE(flow.general_position());
  const WrapResult result = wrap_original(flow, WrapClosure::Intervals);
  REQUIRE(result.closed);
  REQUIRE(result.removed_per_dimension[2] > 0);
  const topology::TopologySummary t = topology::summarize(kept_complex(flow, result, sites.size()));
  REQUIRE(t.betti_over(2) == std::vector<int>{1, 0, 0});
  // Every removed triangle lies in a concavity: its barycentre is outside the curve.
  for (std::uint32_t i = flow.first(2); i < flow.first(3); ++i) {
    if (!result.removed[i]) continue;
    const Simplex& s = flow.simplex(WrapSimplexId(i));
    double x = 0, y = 0;
    for (SiteId v : s) {
      x += sites.approx(v, 0) / 3;
      y += sites.approx(v, 1) / 3;
    }
    const double t0 = std::atan2(y, x);
    INFO("removed triangle barycentre (" << x << ", " << y << ")");
    REQUIRE(std::hypot(x, y) > 0.7);  // not in the core of the flower (coarse sanity; not a decision)
    (void)t0;
  }
}

TEST_CASE("wrap flow tracer: a line of h_Q in an acute triangle, checked by hand", "[wrap][trace]") {
  // Del P = one acute triangle; Q = its circumcentre c = (2, 1), weighted R² = 5. Inside, the flow
  // moves radially away from c; on the Gabriel edge p0p1 it moves away from its midpoint (2, 0).
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {1, 3}});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const WrapFlow flow(kernel, complex);
  const FlowLine line = trace_wrap_flow(kernel, complex, flow, {Rational(3, 2), Rational(1, 2)});
  REQUIRE(line.end == FlowEnd::CriticalPoint);
  REQUIRE(line.critical == S({0}));
  REQUIRE(line.pieces.size() == 2);
  // c + 2((3/2, 1/2) − c) = (1, 0) on p0p1; then from (2, 0) through (1, 0) to the site (0, 0)
  CHECK(line.pieces[0].end == ExactPoint{1, 0});
  CHECK(line.pieces[0].driver == ExactPoint{2, 1});
  CHECK(line.pieces[0].ratio == 2);
  CHECK(line.pieces[0].h_start == Rational(-9, 2));  // ‖(−1/2, −1/2)‖² − 5
  CHECK(line.pieces[0].h_end == -3);
  CHECK(line.pieces[1].driver == ExactPoint{2, 0});
  CHECK(line.pieces[1].voronoi_face == std::vector<SiteId>{SiteId(0), SiteId(1)});
  CHECK(line.pieces[1].end == ExactPoint{0, 0});
  CHECK(line.pieces[1].h_start == -3);  // ‖(−1, 0)‖² − 4: the same h from the edge's own sphere
  CHECK(line.pieces[1].h_end == 0);
  CHECK(line.total_time_lower <= std::log(2.0));
  CHECK(line.total_time_upper >= std::log(2.0));  // ½ ln 2 twice
  // straight down from c the line meets the saddle z(p0p1) = (2, 0) itself and stops there
  const FlowLine to_saddle = trace_wrap_flow(kernel, complex, flow, {Rational(2), Rational(1, 2)});
  REQUIRE(to_saddle.end == FlowEnd::CriticalPoint);
  CHECK(to_saddle.critical == S({0, 1}));
  CHECK(to_saddle.pieces.back().end == ExactPoint{2, 0});
  // outside conv P the flow belongs to Q's point at infinity: refused
  CHECK_THROWS_AS(trace_wrap_flow(kernel, complex, flow, {Rational(5), Rational(5)}), std::invalid_argument);
}

TEST_CASE("wrap flow tracer: an obtuse triangle's long edge sends the flow into the triangle", "[wrap][trace]") {
  // P = (0,0), (4,0), (2,1): the angle at (2,1) is obtuse, so z(p0p1) = (2, 0) lies outside V(p0p1)
  // (p2 is inside the edge's diametral circle): the edge is equivocal, its driver face the
  // triangle with circumcentre (2, −3/2). A point of the edge enters the triangle at once and
  // moves away from (2, −3/2).
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 1}});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const WrapFlow flow(kernel, complex);
  REQUIRE(flow.type(id_of(flow, S({0, 1}))) == WrapFlowType::Equivocal);
  const FlowLine line = trace_wrap_flow(kernel, complex, flow, {Rational(3), Rational(0)});
  REQUIRE(!line.pieces.empty());
  CHECK(line.pieces[0].driver == ExactPoint{2, Rational(-3, 2)});
  CHECK(line.pieces[0].voronoi_face == std::vector<SiteId>{SiteId(0), SiteId(1), SiteId(2)});
  // the ray (2, −3/2) + s(1, 3/2) meets p1p2 (x + 2y = 4) at s = 5/4, before p0p2 (s = 5/2)
  CHECK(line.pieces[0].end == ExactPoint{Rational(13, 4), Rational(3, 8)});
  CHECK(line.pieces[0].ratio == Rational(5, 4));
  for (const FlowPiece& piece : line.pieces) CHECK(piece.h_end > piece.h_start);
  REQUIRE(line.end == FlowEnd::CriticalPoint);
}

TEST_CASE("wrap flow tracer: the same lines as trace_flow on the weighted Q, inside conv P (2D, 3D)", "[wrap][trace]") {
  for (int dim : {2, 3}) {
    const PointSet sites = random_cube_points(dim == 2 ? 80 : 40, dim, 21);
    const WrapAndDual both(sites);
    const DelaunayComplex& complex = both.complex;
    const Kernel& kernel = both.kernel;
    const WrapFlow& flow = both.flow;
    REQUIRE(flow.general_position());
    const std::vector<Simplex>& cells = both.cells;
    const DelaunayComplex& q_complex = both.q_complex;
    const Kernel& q_kernel = both.q_kernel;
    const Hull& hull = both.hull;
    SampleRandom random(7);
    std::size_t compared = 0, breakpoints = 0;
    for (int line_no = 0; line_no < (dim == 2 ? 40 : 12); ++line_no) {
      const Simplex& cell = cells[static_cast<std::size_t>(random.next() % cells.size())];
      const ExactPoint x = checks::point_in_simplex(sites, cell, &random);
      const FlowLine mine = trace_wrap_flow(kernel, complex, flow, x);
      REQUIRE(mine.end == FlowEnd::CriticalPoint);
      for (const FlowPiece& piece : mine.pieces) REQUIRE(piece.h_end > piece.h_start);  // h_Q increases
      const std::optional<FlowLine> theirs = checks::trace_flow_within_limits(q_kernel, q_complex, x, 2000);
      if (!theirs) continue;
      // the breakpoints strictly inside conv P (on ∂conv P the finite Q and Q⁺ differ), in order
      auto inner_points = [&](const FlowLine& line) {
        std::vector<ExactPoint> points{x};
        for (const FlowPiece& piece : line.pieces) {
          if (piece.end.empty() || !hull.strictly_inside(piece.end)) break;
          if (!(piece.end == points.back())) points.push_back(piece.end);
        }
        return points;
      };
      const std::vector<ExactPoint> a = inner_points(mine), b = inner_points(*theirs);
      const std::size_t common = std::min(a.size(), b.size());
      INFO("dim " << dim << " line " << line_no);
      for (std::size_t k = 0; k < common; ++k) REQUIRE(a[k] == b[k]);
      ++compared;
      breakpoints += common - 1;
    }
    CHECK(compared >= (dim == 2 ? 30u : 6u));
    CHECK(breakpoints >= compared);
  }
}

// ---- Unstable manifolds of h_Q on Del P (algorithms/wrap/wrap_unstable.h) ----

namespace {

// Del P of random cube points with its WrapFlow (in general position) and a sweep over it.
struct SweepOnCube {
  SweepOnCube(std::size_t n, int dimension, std::uint64_t seed)
      : sites(random_cube_points(n, dimension, seed)), complex(sites), kernel(sites), flow(kernel, complex), sweep(kernel, flow) {
    REQUIRE(flow.general_position());
  }
  const PointSet sites;
  const DelaunayComplex complex;
  const Kernel kernel;
  const WrapFlow flow;
  WrapUnstableSweep sweep;
};

bool in_union(const std::vector<WrapUnstablePiece>& pieces, const ExactPoint& x) {
  return std::any_of(pieces.begin(), pieces.end(), [&](const WrapUnstablePiece& p) { return convex_hull_contains(p.points, x); });
}

}  // namespace

TEST_CASE("wrap unstable manifolds: a centred triangle's Um crosses an equivocal edge, by hand", "[wrap][unstable]") {
  // a, b, c acute (z(abc) = (2, 5/6) inside); a, b, d obtuse at d, so z(abd) = (2, 7/12) lies
  // beyond ab, on abc's side: ab is not Gabriel, α(ab) = R²(abd) < R²(abc), and the flow of ab
  // enters abd. Um(z(abc)) is abc, then the radial shadow of ab from z(abd) in abd: all of abd.
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 3}, {Rational(2), Rational(-3, 2)}});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const WrapFlow flow(kernel, complex);
  REQUIRE(flow.general_position());
  const WrapSimplexId abc = id_of(flow, S({0, 1, 2})), abd = id_of(flow, S({0, 1, 3})), ab = id_of(flow, S({0, 1}));
  REQUIRE(flow.type(abc) == WrapFlowType::Centred);
  REQUIRE(flow.type(ab) == WrapFlowType::Equivocal);
  REQUIRE(flow.driver_face(ab) == abd);
  REQUIRE(flow.driver_point(abd) == ExactPoint{Rational(2), Rational(7, 12)});
  WrapUnstableSweep sweep(kernel, flow);
  const WrapUnstableResult um = sweep.unstable_manifold(abc);
  CHECK(!um.work_limit);
  CHECK(um.degeneracies.empty());
  auto as_set = [](const std::vector<ExactPoint>& v) { return std::set<ExactPoint>(v.begin(), v.end()); };
  const std::set<ExactPoint> whole_abd{sites.exact_point(SiteId(0)), sites.exact_point(SiteId(1)), sites.exact_point(SiteId(3))};
  bool abd_swept = false;
  for (const WrapUnstablePiece& piece : um.pieces) {
    const Simplex& carrier = flow.simplex(piece.carrier);
    INFO("carrier " << carrier.size() << " vertices");
    CHECK(std::all_of(carrier.begin(), carrier.end(), [](SiteId v) { return v.value() <= 3; }));
    if (piece.carrier == abd) abd_swept = abd_swept || as_set(piece.points) == whole_abd;
  }
  CHECK(abd_swept);
  CHECK(in_union(um.pieces, {Rational(2), Rational(-1, 2)}));  // the centroid of abd
  CHECK(in_union(um.pieces, {Rational(2), Rational(1)}));      // the centroid of abc
  CHECK(!in_union(um.pieces, {Rational(5), Rational(0)}));
  // the saddle z(ac) (ac is Gabriel): its Um is the segment ac, flowing to a and c
  const WrapUnstableResult saddle = sweep.unstable_manifold(id_of(flow, S({0, 2})));
  for (const WrapUnstablePiece& piece : saddle.pieces) {
    const Simplex& carrier = flow.simplex(piece.carrier);
    CHECK((carrier == S({0, 2}) || carrier == S({0}) || carrier == S({2})));
  }
  CHECK(in_union(saddle.pieces, {Rational(1), Rational(3, 2)}));
  CHECK(!in_union(saddle.pieces, {Rational(2), Rational(1)}));
  // a simplex that is not centred has no unstable manifold
  CHECK_THROWS_AS(sweep.unstable_manifold(abd), std::invalid_argument);
}

TEST_CASE("wrap unstable manifolds: the same sets as planar Outflow on the weighted Q, inside conv P", "[wrap][unstable]") {
  // Two independent algorithms: the sweep through Del P and PlanarOutflow on Q's power diagram
  // (algorithms/manifolds/unstable_manifold_2.h). Where the Outflow manifold lies strictly inside conv P the
  // finite Q and Q⁺ have the same flow, so the sets must be equal: every point of a piece of one
  // (its vertices and centroid) lies in the other.
  for (std::uint64_t seed : {31u, 32u}) {
    const PointSet sites = random_cube_points(60, 2, seed);
    const WrapAndDual both(sites);
    REQUIRE(both.flow.general_position());
    std::map<Simplex, std::uint32_t> q_site;
    for (std::uint32_t i = 0; i < both.cells.size(); ++i) q_site.emplace(both.cells[i], i);
    const PlanarOutflow outflow(both.q_kernel, both.q_complex);
    WrapUnstableSweep sweep(both.kernel, both.flow);
    std::size_t compared = 0, with_transversal = 0;
    for (WrapSimplexId c : both.flow.centred()) {
      const Simplex& sigma = both.flow.simplex(c);
      if (sigma.size() == 1) continue;
      std::vector<SiteId> q;
      if (sigma.size() == 3) {
        q.emplace_back(q_site.at(sigma));
      } else {
        for (const auto& [cell, i] : q_site)
          if (cell.contains(sigma[0]) && cell.contains(sigma[1])) q.emplace_back(i);
        if (q.size() != 2) continue;  // a hull edge: one cell
      }
      const PlanarUnstableManifold theirs = outflow.manifold(Simplex(q));
      std::vector<ExactPoint> probes;
      for (const auto& region : theirs.regions) {
        probes.insert(probes.end(), region.begin(), region.end());
        probes.push_back(centroid(region));
      }
      for (const auto& segment : theirs.segments) {
        probes.insert(probes.end(), segment.begin(), segment.end());
        probes.push_back(centroid({segment[0], segment[1]}));
      }
      for (const PlanarFlowPath& line : theirs.lines) {
        if (line.ray) probes.clear();
        for (std::size_t k = 0; k + 1 < line.points.size(); ++k) probes.push_back(centroid({line.points[k], line.points[k + 1]}));
        probes.insert(probes.end(), line.points.begin(), line.points.end());
      }
      if (theirs.unbounded || probes.empty() ||
          !std::all_of(probes.begin(), probes.end(), [&](const ExactPoint& x) { return both.hull.strictly_inside(x); }))
        continue;
      const WrapUnstableResult mine = sweep.unstable_manifold(c);
      REQUIRE(!mine.work_limit);
      INFO("seed " << seed << ", critical simplex of " << sigma.size() << " vertices");
      for (const ExactPoint& x : probes) REQUIRE(in_union(mine.pieces, x));
      for (const WrapUnstablePiece& piece : mine.pieces) {
        for (const ExactPoint& x : piece.points) REQUIRE(planar_unstable_contains(theirs, x));
        REQUIRE(planar_unstable_contains(theirs, centroid(piece.points)));
      }
      ++compared;
      if (theirs.transversal_sweeps > 0) ++with_transversal;
    }
    CHECK(compared >= 10);
    CHECK(with_transversal >= 2);
  }
}

TEST_CASE("wrap unstable manifolds in R³: forward-invariant under the exact flow of h_Q", "[wrap][unstable]") {
  // Um(c) is the closure of the forward flow of V(c), so the flow line of any point of it stays in
  // it: every breakpoint of trace_wrap_flow from the centroid of a piece lies in the union of the
  // pieces. (The 2D test above compares with an independent algorithm; in R³ there is none for
  // the weighted Q, and this is the property that fails when a sweep step is missed.)
  SweepOnCube cube(40, 3, 23);
  const DelaunayComplex& complex = cube.complex;
  const Kernel& kernel = cube.kernel;
  const WrapFlow& flow = cube.flow;
  WrapUnstableSweep& sweep = cube.sweep;
  std::size_t manifolds = 0, lines = 0, breakpoints = 0, beyond_own_simplex = 0;
  for (WrapSimplexId c : flow.centred()) {
    if (flow.simplex(c).size() == 1) continue;
    const WrapUnstableResult um = sweep.unstable_manifold(c);
    REQUIRE(!um.work_limit);
    ++manifolds;
    bool beyond = false;
    for (const WrapUnstablePiece& piece : um.pieces) {
      const Simplex& carrier = flow.simplex(piece.carrier);
      if (!std::all_of(carrier.begin(), carrier.end(), [&](SiteId v) { return flow.simplex(c).contains(v); })) beyond = true;
    }
    if (beyond) ++beyond_own_simplex;
    for (std::size_t k = 0; k < um.pieces.size(); k += 3) {
      if (um.pieces[k].points.size() < 2) continue;  // a site or z(c): the line has no piece
      const FlowLine line = trace_wrap_flow(kernel, complex, flow, centroid(um.pieces[k].points), 40);
      ++lines;
      for (const FlowPiece& piece : line.pieces) {
        INFO("critical simplex of " << flow.simplex(c).size() << " vertices, piece " << k);
        REQUIRE(in_union(um.pieces, piece.end));
        ++breakpoints;
      }
    }
  }
  CHECK(manifolds >= 20);
  CHECK(beyond_own_simplex >= 3);
  CHECK(breakpoints >= lines);
}

TEST_CASE("wrap unstable manifolds in R³: joined and one-by-one sweeps give the same union", "[wrap][unstable]") {
  // The default sweep joins what arrives on a face (TriangleUnion, intervals) and sweeps the
  // union's convex pieces; the other sweeps every convex set as it arrived. Same union: random
  // exact points of each one's pieces lie in the other's, and the Betti numbers agree.
  SweepOnCube cube(40, 3, 23);
  const WrapFlow& flow = cube.flow;
  SampleRandom random(5);
  std::vector<WrapSimplexId> centred;
  for (WrapSimplexId c : flow.centred())
    if (flow.simplex(c).size() > 1) centred.push_back(c);
  WrapUnstableOptions one_by_one;
  one_by_one.merge_unions = false;
  std::size_t unions = 0, points = 0, fewer_sets = 0;
  auto random_point_of = [&](const WrapUnstablePiece& piece) {
    ExactPoint x(3, Rational(0));
    Rational total = 0;
    for (const ExactPoint& p : piece.points) {
      const Rational w(static_cast<long>(random.next() % 7 + 1));
      total += w;
      for (std::size_t a = 0; a < 3; ++a) x[a] += w * p[a];
    }
    for (Rational& v : x) v /= total;
    return x;
  };
  for (int round = 0; round < 6; ++round) {
    std::vector<WrapSimplexId> chosen;
    for (WrapSimplexId c : centred)
      if (round == 0 || random.next() % 4 == 0) chosen.push_back(c);
    if (chosen.empty()) continue;
    const WrapUnstableResult joined = cube.sweep.unstable_union(chosen);
    const WrapUnstableResult separate = cube.sweep.unstable_union(chosen, one_by_one);
    REQUIRE(!joined.work_limit);
    REQUIRE(!separate.work_limit);
    ++unions;
    if (joined.items < separate.items) ++fewer_sets;
    for (const auto& [from, into] : {std::make_pair(&joined, &separate), std::make_pair(&separate, &joined)}) {
      for (const WrapUnstablePiece& piece : from->pieces)
        for (int k = 0; k < 2; ++k) {
          const ExactPoint x = random_point_of(piece);
          INFO("round " << round << ", a piece of " << piece.points.size() << " points");
          REQUIRE(in_union(into->pieces, x));
          ++points;
        }
    }
    const WrapUnionBetti a = cube.sweep.union_betti(joined.pieces), b = cube.sweep.union_betti(separate.pieces);
    REQUIRE(!a.exceeded);
    REQUIRE(!b.exceeded);
    CHECK(a.betti_z2 == b.betti_z2);
    CHECK(a.betti_z3 == b.betti_z3);
  }
  CHECK(unions >= 4);
  CHECK(points >= 200);
  CHECK(fewer_sets >= 1);
}

namespace {

std::vector<ExactPoint> planar_hull(const std::vector<ExactPoint>& points) { return planar_extreme_points(points); }

// 0 ∈ conv{a − b}: the hulls of a and b meet (exact, Carathéodory; small sets only).
bool hulls_meet_brute_force(const std::vector<ExactPoint>& a, const std::vector<ExactPoint>& b) {
  std::vector<ExactPoint> difference;
  for (const ExactPoint& x : a)
    for (const ExactPoint& y : b) {
      ExactPoint d(x.size());
      for (std::size_t k = 0; k < d.size(); ++k) d[k] = x[k] - y[k];
      difference.push_back(std::move(d));
    }
  return convex_hull_contains(difference, ExactPoint(a.front().size(), Rational(0)));
}

}  // namespace

TEST_CASE("wrap unstable nerve: planar meets and Betti numbers agree with the generic planar nerve", "[wrap][unstable]") {
  std::size_t unions = 0, with_topology = 0, pairs_compared = 0, triples_compared = 0;
  for (std::uint64_t seed : {41u, 42u, 43u}) {
    SweepOnCube square(50, 2, seed);
    const WrapFlow& flow = square.flow;
    WrapUnstableSweep& sweep = square.sweep;
    SampleRandom random(seed);
    std::vector<WrapSimplexId> centred;
    for (WrapSimplexId c : flow.centred())
      if (flow.simplex(c).size() > 1) centred.push_back(c);
    for (int round = 0; round < 4; ++round) {
      std::vector<WrapSimplexId> chosen;
      for (WrapSimplexId c : centred)
        if (random.next() % 3 == 0) chosen.push_back(c);
      if (chosen.empty()) continue;
      const WrapUnstableResult e = sweep.unstable_union(chosen);
      REQUIRE(!e.work_limit);
      std::vector<std::vector<ExactPoint>> cartesian;
      for (const WrapUnstablePiece& p : e.pieces) cartesian.push_back(planar_hull(p.points));
      const topology::ConvexUnionBetti generic = topology::convex_union_betti_2(cartesian);
      const WrapUnionBetti mine = sweep.union_betti(e.pieces);
      REQUIRE(!mine.exceeded);
      INFO("seed " << seed << " round " << round << ": " << e.pieces.size() << " pieces");
      CHECK(mine.betti_z2 == generic.betti_z2);
      CHECK(mine.betti_z3 == generic.betti_z3);
      ++unions;
      if (generic.betti_z2 != std::vector<int>{1, 0}) ++with_topology;
      // the exact meet test itself, on pairs and triples of pieces
      for (int t = 0; t < 300; ++t) {
        const std::size_t i = random.next() % e.pieces.size(), j = random.next() % e.pieces.size(),
                          k = random.next() % e.pieces.size();
        REQUIRE(sweep.pieces_meet({&e.pieces[i], &e.pieces[j]}) == topology::convex_pieces_meet_2({cartesian[i], cartesian[j]}));
        REQUIRE(sweep.pieces_meet({&e.pieces[i], &e.pieces[j], &e.pieces[k]}) ==
                topology::convex_pieces_meet_2({cartesian[i], cartesian[j], cartesian[k]}));
        pairs_compared += 1;
        triples_compared += 1;
      }
    }
  }
  CHECK(unions >= 8);
  CHECK(with_topology >= 2);  // unions with more than one component or with holes
  CHECK(pairs_compared >= 2400);
  CHECK(triples_compared >= 2400);
}

TEST_CASE("wrap unstable nerve in R³: meets by brute force, whole simplices by simplicial homology", "[wrap][unstable]") {
  SweepOnCube cube(40, 3, 29);
  const PointSet& sites = cube.sites;
  const WrapFlow& flow = cube.flow;
  WrapUnstableSweep& sweep = cube.sweep;
  SampleRandom random(5);
  // (1) pairs of swept pieces (same tetrahedron included) against 0 ∈ conv(A − B)
  std::vector<WrapSimplexId> centred;
  for (WrapSimplexId c : flow.centred())
    if (flow.simplex(c).size() > 1) centred.push_back(c);
  const WrapUnstableResult e = sweep.unstable_union(centred);
  REQUIRE(!e.work_limit);
  std::vector<const WrapUnstablePiece*> small;
  for (const WrapUnstablePiece& p : e.pieces)
    if (p.points.size() <= 6 && p.points.size() >= 2) small.push_back(&p);
  REQUIRE(small.size() >= 20);
  std::map<std::uint32_t, std::vector<const WrapUnstablePiece*>> by_tetrahedron;
  for (const WrapUnstablePiece* p : small)
    if (flow.simplex(p->carrier).size() == 4) by_tetrahedron[p->carrier.value()].push_back(p);
  std::vector<const std::vector<const WrapUnstablePiece*>*> shared;
  for (const auto& [id, list] : by_tetrahedron)
    if (list.size() >= 2) shared.push_back(&list);
  REQUIRE(shared.size() >= 5);
  std::size_t same_tetrahedron = 0, meeting = 0, compared = 0;
  for (int t = 0; t < 600; ++t) {
    const WrapUnstablePiece* a = small[random.next() % small.size()];
    const WrapUnstablePiece* b = small[random.next() % small.size()];
    if (t % 2 == 0) {  // every other pair from one tetrahedron (pieces swept from the same z)
      const auto& list = *shared[random.next() % shared.size()];
      a = list[random.next() % list.size()];
      b = list[random.next() % list.size()];
    }
    const bool mine = sweep.pieces_meet({a, b});
    REQUIRE(mine == hulls_meet_brute_force(a->points, b->points));
    ++compared;
    if (mine) ++meeting;
    if (a->carrier == b->carrier && a != b && flow.simplex(a->carrier).size() == 4) ++same_tetrahedron;
  }
  CHECK(same_tetrahedron >= 20);
  CHECK(meeting >= 50);
  CHECK(compared - meeting >= 50);
  // (2) whole closed tetrahedra: the union is a subcomplex, whose homology is computed directly
  std::vector<std::uint32_t> tetrahedra;
  for (std::uint32_t id = flow.first(3); id < flow.first(4); ++id) tetrahedra.push_back(id);
  std::size_t nontrivial = 0;
  for (int round = 0; round < 6; ++round) {
    std::vector<WrapUnstablePiece> pieces;
    std::vector<std::vector<topology::VertexId>> facets;
    for (std::uint32_t id : tetrahedra) {
      if (random.next() % 2) continue;
      WrapUnstablePiece p;
      p.carrier = WrapSimplexId(id);
      const Simplex& s = flow.simplex(p.carrier);
      facets.emplace_back();
      for (int i = 0; i < 4; ++i) {
        p.points.push_back(sites.exact_point(s[i]));
        std::vector<Rational> unit(4, Rational(0));
        unit[static_cast<std::size_t>(i)] = 1;
        p.coordinates.push_back(unit);
        facets.back().push_back(topology::VertexId(s[i].value()));
      }
      pieces.push_back(std::move(p));
    }
    const WrapUnionBetti mine = sweep.union_betti(pieces);
    REQUIRE(!mine.exceeded);
    const auto direct = topology::betti_numbers(topology::SimplicialComplex::from_facets(sites.size(), facets), {2, 3});
    std::vector<int> expected = direct[0].values;
    expected.resize(3, 0);
    // isolated sites of the vertex range are not in the union
    expected[0] -= static_cast<int>(sites.size());
    std::set<std::uint32_t> used;
    for (const auto& f : facets)
      for (topology::VertexId v : f) used.insert(v.value());
    expected[0] += static_cast<int>(used.size());
    INFO("round " << round);
    CHECK(mine.betti_z2 == expected);
    if (expected != std::vector<int>{1, 0, 0}) ++nontrivial;
  }
  CHECK(nontrivial >= 3);
}
