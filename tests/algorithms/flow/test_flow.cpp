// Exact flow lines (thesis Sec. 2.3, Lemma 2.6, Cor. 2.10): hand-traced paths and properties
// on random inputs.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {
ExactPoint P(Rational x, Rational y) { return {x, y}; }
}  // namespace

TEST_CASE("flow line through two Voronoi faces to infinity, traced by hand", "[algorithms][flow]") {
  // a(0,0), b(2,0), c(−1,8). From (1/2, 1/10) ∈ V_a the flow moves radially away from a and
  // meets the bisector x₁ = 1 at (1, 1/5) (s = 2); on V(ab) it moves away from the midpoint (1,0)
  // until c is equidistant at the Voronoi vertex (1, 67/16) (s = 335/16). The triangle is obtuse
  // at a, so that vertex is not a maximum: the driver is the midpoint (1/2, 4) of bc and the
  // flow leaves along the unbounded Voronoi edge V(bc).
  const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {-1, 8}});
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const FlowLine line = trace_flow(kernel, complex, P(Rational(1, 2), Rational(1, 10)));
  REQUIRE(line.end == FlowEnd::Infinity);
  REQUIRE(line.pieces.size() == 3);
  REQUIRE(line.pieces[0].voronoi_face == std::vector<SiteId>{SiteId(0)});
  REQUIRE(line.pieces[0].driver == P(0, 0));
  REQUIRE(line.pieces[0].end == P(1, Rational(1, 5)));
  REQUIRE(line.pieces[0].ratio == 2);
  REQUIRE(line.pieces[1].voronoi_face == std::vector<SiteId>{SiteId(0), SiteId(1)});
  REQUIRE(line.pieces[1].driver == P(1, 0));
  REQUIRE(line.pieces[1].end == P(1, Rational(67, 16)));
  REQUIRE(line.pieces[1].ratio == Rational(335, 16));
  REQUIRE(line.pieces[2].voronoi_face == std::vector<SiteId>{SiteId(1), SiteId(2)});
  REQUIRE(line.pieces[2].driver == P(Rational(1, 2), 4));
  REQUIRE(line.pieces[2].end.empty());
  // Piece times ½ ln s enclose the true values.
  REQUIRE(line.pieces[0].time_lower <= 0.5 * std::log(2.0));
  REQUIRE(line.pieces[0].time_upper >= 0.5 * std::log(2.0));
  REQUIRE(line.pieces[0].time_upper - line.pieces[0].time_lower < 1e-12);
  REQUIRE(line.degeneracies.empty());
}

TEST_CASE("flow line into a saddle and into a maximum", "[algorithms][flow]") {
  SECTION("Gabriel edge: from (1/2, 0) straight to the midpoint (1, 0)") {
    const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {0, 10}});
    const FlowLine line = trace_flow(Kernel(sites), DelaunayComplex(sites), P(Rational(1, 2), 0));
    REQUIRE(line.end == FlowEnd::CriticalPoint);
    REQUIRE(line.critical == Simplex{SiteId(0), SiteId(1)});
    REQUIRE(line.pieces.size() == 1);
    REQUIRE(line.pieces[0].end == P(1, 0));
  }
  SECTION("acute triangle: via V(ab) to the circumcenter (2, 5/6)") {
    // a(0,0), b(4,0), c(2,3): from (1, 1/5) radially to (2, 2/5) on x₁ = 2 (before the bisector
    // of ac, met at t = 5/2), then up V(ab) to z = (2, 5/6) with s = 25/12.
    const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 3}});
    const FlowLine line = trace_flow(Kernel(sites), DelaunayComplex(sites), P(1, Rational(1, 5)));
    REQUIRE(line.end == FlowEnd::CriticalPoint);
    REQUIRE(line.critical == Simplex{SiteId(0), SiteId(1), SiteId(2)});
    REQUIRE(line.pieces.size() == 2);
    REQUIRE(line.pieces[0].end == P(2, Rational(2, 5)));
    REQUIRE(line.pieces[1].driver == P(2, 0));
    REQUIRE(line.pieces[1].ratio == Rational(25, 12));
    REQUIRE(line.pieces[1].end == P(2, Rational(5, 6)));
  }
  SECTION("weighted: the bisector of (0,0) w 1 and (2,0) w 0 is x₁ = 5/4") {
    const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {0, -50}}, {1, 0, 0});
    const FlowLine line = trace_flow(Kernel(sites), DelaunayComplex(sites), P(Rational(1, 2), 0));
    REQUIRE(line.end == FlowEnd::CriticalPoint);
    REQUIRE(line.pieces.back().end == P(Rational(5, 4), 0));
  }
  SECTION("a start at a critical point has no piece") {
    const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {2, 3}});
    const FlowLine line = trace_flow(Kernel(sites), DelaunayComplex(sites), P(2, Rational(5, 6)));
    REQUIRE(line.end == FlowEnd::CriticalPoint);
    REQUIRE(line.pieces.empty());
  }
}

TEST_CASE("flow lines on random inputs: exact breakpoints, Cor. 2.10, ends at critical points",
          "[algorithms][flow]") {
  for (int dimension : {2, 3}) {
    for (bool weighted : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 25; ++seed) {
        INFO("dimension " << dimension << " weighted " << weighted << " seed " << seed);
        const PointSet sites = random_cube_points(30, dimension, seed, weighted ? 0.05 : 0.0);
        const DelaunayComplex complex(sites);
        const Kernel kernel(sites);
        const CriticalAnalysis critical = find_critical_points(sites);
        REQUIRE(critical.general_position());
        SampleRandom random(seed * 31);
        for (int trial = 0; trial < 8; ++trial) {
          ExactPoint x;
          for (int a = 0; a < dimension; ++a) x.push_back(Rational(random.uniform(-1.2, 1.2)));
          const FlowLine line = trace_flow(kernel, complex, x);
          REQUIRE(line.end != FlowEnd::PieceLimit);
          REQUIRE(line.degeneracies.empty());
          for (std::size_t i = 0; i < line.pieces.size(); ++i) {
            const FlowPiece& p = line.pieces[i];
            // Lemma 2.6: on a piece x(s) = d + s(x₀ − d); h = h_Q at both ends.
            REQUIRE(kernel.generalized_gradient(p.start).h == p.h_start);
            if (p.end.empty()) {
              REQUIRE(i + 1 == line.pieces.size());
              continue;
            }
            REQUIRE(p.ratio > 1);
            Rational psi0(0), psi1(0);
            for (int a = 0; a < dimension; ++a) {
              REQUIRE(p.end[a] - p.driver[a] == p.ratio * (p.start[a] - p.driver[a]));
              psi0 += (p.start[a] - p.driver[a]) * (p.start[a] - p.driver[a]);
              psi1 += (p.end[a] - p.driver[a]) * (p.end[a] - p.driver[a]);
            }
            REQUIRE(kernel.generalized_gradient(p.end).h == p.h_end);
            // Cor. 2.10: h grows by exactly ψ₁² − ψ₀² on a piece (squared distances to d).
            REQUIRE(p.h_end - p.h_start == psi1 - psi0);
            REQUIRE(p.h_end > p.h_start);
            if (i + 1 < line.pieces.size()) REQUIRE(line.pieces[i + 1].start == p.end);
          }
          if (line.end == FlowEnd::CriticalPoint)
            REQUIRE(std::binary_search(critical.critical.begin(), critical.critical.end(), line.critical));
        }
      }
    }
  }
}

TEST_CASE("flow lines on integer lattices: A_Q and d_Q are exact on every piece", "[algorithms][flow][degenerate]") {
  // Lattices are maximally degenerate (every unit square is cocircular, every unit cube
  // cospherical), and CGAL triangulates each such cell arbitrarily: the sites tied at a breakpoint
  // are more than the triangulation's link shows (fuzz/regressions/flow). Checked against all
  // sites at the middle of every piece.
  for (int dimension : {2, 3}) {
    std::vector<std::vector<Rational>> rows;
    if (dimension == 2) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) rows.push_back({i, j});
    } else {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) rows.push_back({i, j, k});
    }
    const PointSet sites = exact_points(dimension, rows);
    const DelaunayComplex complex(sites);
    const Kernel kernel(sites);
    int with_degeneracies = 0;
    for (int a = -3; a <= 11; a += 2) {
      for (int b = -3; b <= 11; ++b) {
        ExactPoint x{Rational(a, 7), Rational(b, 5)};
        if (dimension == 3) x.push_back(Rational(2 * b + 1, 9));
        INFO("dimension " << dimension << " from " << x[0] << ", " << x[1]);
        const FlowLine line = trace_flow(kernel, complex, x);
        REQUIRE(line.end != FlowEnd::PieceLimit);
        with_degeneracies += !line.degeneracies.empty();
        for (const FlowPiece& p : line.pieces) {
          const Rational s = p.end.empty() ? Rational(2) : (1 + p.ratio) / 2;
          ExactPoint inside;
          for (int i = 0; i < dimension; ++i) inside.push_back(p.driver[i] + s * (p.start[i] - p.driver[i]));
          const GeneralizedGradient g = kernel.generalized_gradient(inside);
          REQUIRE(g.closest_sites == p.voronoi_face);
          REQUIRE(g.driver == p.driver);
        }
      }
    }
    REQUIRE(with_degeneracies > 0);  // the lattice does exercise the degenerate breakpoints
  }
}

namespace {
// Every field of two traces, to the bit: the filtered tracer (drivers and staying sites from
// site predicates, exits discarded by intervals) against the eager-exact reference.
void require_identical(const FlowLine& filtered, const FlowLine& exact) {
  REQUIRE(filtered.end == exact.end);
  REQUIRE(filtered.critical == exact.critical);
  REQUIRE(filtered.degeneracies == exact.degeneracies);
  REQUIRE(filtered.total_time_lower == exact.total_time_lower);
  REQUIRE(filtered.total_time_upper == exact.total_time_upper);
  REQUIRE(filtered.pieces.size() == exact.pieces.size());
  for (std::size_t i = 0; i < exact.pieces.size(); ++i) {
    const FlowPiece& f = filtered.pieces[i];
    const FlowPiece& e = exact.pieces[i];
    INFO("piece " << i);
    REQUIRE(f.start == e.start);
    REQUIRE(f.end == e.end);
    REQUIRE(f.driver == e.driver);
    REQUIRE(f.driver_face == e.driver_face);
    REQUIRE(f.voronoi_face == e.voronoi_face);
    REQUIRE(f.ratio == e.ratio);
    REQUIRE(f.time_lower == e.time_lower);
    REQUIRE(f.time_upper == e.time_upper);
    REQUIRE(f.h_start == e.h_start);
    REQUIRE(f.h_end == e.h_end);
  }
}

void require_tracers_agree(const PointSet& sites, const std::vector<ExactPoint>& starts) {
  const DelaunayComplex complex(sites);
  const Kernel filtered(sites), exact(sites, Evaluation::ExactOnly);
  for (const ExactPoint& x : starts) {
    INFO("from " << x[0] << ", " << x[1]);
    require_identical(trace_flow(filtered, complex, x), trace_flow(exact, complex, x));
  }
}
}  // namespace

TEST_CASE("the filtered tracer equals the eager-exact one on random, degenerate and surface inputs",
          "[algorithms][flow][degenerate]") {
  SECTION("random, weighted and unweighted, plane and space") {
    for (int dimension : {2, 3})
      for (bool weighted : {false, true})
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
          const PointSet sites = random_cube_points(30, dimension, seed, weighted ? 0.05 : 0.0);
          SampleRandom random(seed * 17);
          std::vector<ExactPoint> starts(6);
          for (ExactPoint& x : starts)
            for (int a = 0; a < dimension; ++a) x.push_back(Rational(random.uniform(-1.2, 1.2)));
          require_tracers_agree(sites, starts);
        }
  }
  SECTION("integer lattices (cocircular and cospherical cells, Assumption 1.3 fails everywhere)") {
    std::vector<std::vector<Rational>> rows;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) rows.push_back({i, j, k});
    std::vector<ExactPoint> starts;
    for (int b = -3; b <= 11; ++b) starts.push_back({Rational(b, 7), Rational(b, 5), Rational(2 * b + 1, 9)});
    require_tracers_agree(exact_points(3, rows), starts);
  }
  SECTION("a torus sample: long lines through many Voronoi faces") {
    const PointSet sites = random_torus_points(400, 2.0, 0.7, 3);
    SampleRandom random(5);
    std::vector<ExactPoint> starts;
    for (int k = 0; k < 6; ++k) {
      ExactPoint x = sites.exact_point(SiteId(static_cast<std::uint32_t>(random.next() % sites.size())));
      for (Rational& c : x) c += Rational(0.2 * (2 * random.uniform() - 1));
      starts.push_back(x);
    }
    require_tracers_agree(sites, starts);
  }
}
