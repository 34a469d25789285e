// Exact samples (issue [3d-checks], item 6): ε-samples whose points are rationals exactly on Σ,
// for every family with a rational parametrisation, and their certified bounds; the exact
// medial-sphere decisions of the torus.
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace flowcert;
using namespace flowcert::surfaces;

namespace {

// max over a parameter grid of dist(X(u), P)/f(X(u)) with P's doubles: an estimate from below
// of ε(P) up to the grid and to P's rounding (≈ 1e-16), never a bound.
double grid_epsilon(const Surface& s, const std::vector<SamplePoint>& P, int steps) {
  double worst = 0;
  for (const ParamBox& dom : s.parameter_domain())
    for (int i = 0; i < steps; ++i)
      for (int j = 0; j < (s.parameter_dimension() == 1 ? 1 : steps); ++j) {
        const double u[2] = {dom.lo[0] + (dom.hi[0] - dom.lo[0]) * (i + 0.5) / steps,
                             dom.lo[1] + (dom.hi[1] - dom.lo[1]) * (j + 0.5) / steps};
        const SamplePoint y = s.point_double(dom.patch, u);
        double best = 1e300;
        for (const SamplePoint& p : P) best = std::min(best, SampleIndex::squared(y, p, s.dimension()));
        worst = std::max(worst, std::sqrt(best) / s.feature_size_double(dom.patch, u));
      }
  return worst;
}

SiteId site(std::size_t i) { return SiteId(static_cast<std::uint32_t>(i)); }

}  // namespace

TEST_CASE("exact ε-samples lie exactly on Σ and meet the requested ε, on every rational family",
          "[surfaces][samplers][exact]") {
  const std::vector<std::pair<std::string, double>> cases = {
      {"circle:r=3/2", 0.2},        {"ellipse:a=2,b=1", 0.1}, {"sphere:r=1", 0.3},
      {"spheroid:a=1,c=1/2", 0.3},  {"ellipsoid:a=2,b=1.5,c=1", 0.3},
      {"torus:R=2,r=0.7", 0.3},     {"torus-in-sphere:R=2,r=0.7,Rs=8", 0.3}};
  for (const auto& [spec, eps] : cases) {
    INFO(spec << " at eps " << eps);
    const auto s = make_surface(spec);
    const ExactSurfaceSample sample = sample_epsilon_exact(*s, eps, 3);
    REQUIRE(sample.points.mode() == ArithmeticMode::ExactRational);
    REQUIRE(sample.points.size() == sample.rounded.size());
    REQUIRE(sample.points.size() > 10);
    std::set<ExactPoint> distinct;
    for (std::size_t i = 0; i < sample.points.size(); ++i) {
      const ExactPoint p = sample.points.exact_point(site(i));
      REQUIRE(s->implicit(p) == 0);  // F(p) = 0 exactly: p ∈ Σ
      distinct.insert(p);
      for (int a = 0; a < s->dimension(); ++a) REQUIRE(sample.rounded[i][static_cast<std::size_t>(a)] == nearest_double(p[static_cast<std::size_t>(a)]));
    }
    REQUIRE(distinct.size() == sample.points.size());
    const ExactSampleBounds b = exact_sample_bounds(*s, sample.points, sample.target);
    REQUIRE(b.on_surface);
    REQUIRE(b.spacing.offset_upper == 0);
    REQUIRE(b.spacing.duplicates == 0);
    REQUIRE(b.rounding > 0);
    REQUIRE(b.rounding < 1e-14);
    REQUIRE(b.epsilon.upper <= eps);
    REQUIRE(b.epsilon.lower <= b.epsilon.upper);
    // the certified bounds bracket a grid estimate of ε (an estimate from below)
    REQUIRE(grid_epsilon(*s, sample.rounded, s->parameter_dimension() == 1 ? 4000 : 120) <= b.epsilon.upper);
    REQUIRE(b.spacing.delta_lower > 0);
  }
}

TEST_CASE("the exact sampler refuses surfaces without a rational parametrisation", "[surfaces][samplers][exact]") {
  const auto stadium = make_surface("stadium:a=1,r=1");
  REQUIRE_THROWS_AS(sample_epsilon_exact(*stadium, 0.3, 1), InputError);
  const auto capsule = make_surface("capsule:a=1,r=1");
  REQUIRE_THROWS_AS(sample_epsilon_exact(*capsule, 0.3, 1), InputError);
}

TEST_CASE("exact bounds widen the bounds of the nearest doubles by the rounding, and see points off Σ",
          "[surfaces][certificate][exact]") {
  const auto circle = make_surface("circle:r=1");
  // 1/3-type rationals: no coordinate is a double, so η > 0
  PointSet P(2, false, ArithmeticMode::ExactRational);
  const int n = 40;
  for (int k = 0; k < n; ++k) {
    const Rational t(k - n / 2, 7);  // (1 − t², 2t)/(1 + t²): on the unit circle
    Rational tc = t;
    tc.canonicalize();
    P.add_exact({(1 - tc * tc) / (1 + tc * tc), 2 * tc / (1 + tc * tc)}, 0);
  }
  P.add_exact({Rational(-1), Rational(0)}, 0);
  const ExactSampleBounds b = exact_sample_bounds(*circle, P);
  REQUIRE(b.on_surface);
  const EpsilonBounds doubles = certify_epsilon(*circle, rounded_points(P));
  REQUIRE(b.epsilon.upper >= doubles.upper);
  REQUIRE(b.epsilon.upper <= doubles.upper + 1e-12);
  REQUIRE(b.epsilon.lower <= doubles.lower);
  // the same points, one moved off the circle by 1/1000: P ⊂ Σ fails, and the offset is seen
  PointSet Q(2, false, ArithmeticMode::ExactRational);
  for (std::size_t i = 0; i < P.size(); ++i) {
    ExactPoint p = P.exact_point(site(i));
    if (i == 3) p[0] *= Rational(1001, 1000);
    Q.add_exact(p, 0);
  }
  const ExactSampleBounds off = exact_sample_bounds(*circle, Q);
  REQUIRE_FALSE(off.on_surface);
  REQUIRE(off.spacing.offset_upper > 1e-4);
}

TEST_CASE("torus: a sample point on the circle where the inner medial ball touches Σ is on its sphere, exactly",
          "[surfaces][ground-truth][exact]") {
  const auto torus = make_surface("torus:R=2,r=7/10");
  // x inside, in the meridian plane y = (3/4)x; x̌ = R·(4/5, 3/5, 0) and µ = r
  const std::vector<Rational> x{Rational(8, 5) + Rational(1, 10), Rational(6, 5) + Rational(3, 40), Rational(1, 5)};
  REQUIRE(torus->side(x) == CGAL::ON_NEGATIVE_SIDE);
  // a on the same meridian circle: core point + r·(cos φ·(4/5, 3/5), sin φ) with (cos φ, sin φ) = (5/13, 12/13)
  const Rational r(7, 10), c(5, 13), s(12, 13);
  const std::vector<Rational> a{(2 + r * c) * Rational(4, 5), (2 + r * c) * Rational(3, 5), r * s};
  REQUIRE(torus->implicit(a) == 0);
  REQUIRE(torus->medial_sphere_side(x, a) == CGAL::ZERO);
  // a on Σ in another meridian plane: (4/5, 3/5) turned to (3/5, 4/5): farther than µ from x̌
  const std::vector<Rational> b{(2 + r * c) * Rational(3, 5), (2 + r * c) * Rational(4, 5), r * s};
  REQUIRE(torus->implicit(b) == 0);
  REQUIRE(torus->medial_sphere_side(x, b) == CGAL::POSITIVE);
  // a point inside the tube near x̌ is inside the ball
  const std::vector<Rational> inside{Rational(8, 5), Rational(6, 5), Rational(1, 10)};
  REQUIRE(torus->medial_sphere_side(x, inside) == CGAL::NEGATIVE);
  // outside S, and on the core circle (x ∈ M), the torus does not decide
  REQUIRE_FALSE(torus->medial_sphere_side({Rational(4), Rational(0), Rational(0)}, a).has_value());
  REQUIRE_FALSE(torus->medial_sphere_side({Rational(8, 5), Rational(6, 5), Rational(0)}, a).has_value());
  // µ(x) = f(x̂) inside a torus with R ≥ 2r; not decided for R < 2r
  REQUIRE(torus->medial_radius_excess(x) == CGAL::ZERO);
  const auto fat = make_surface("torus:R=1,r=7/10");
  REQUIRE_FALSE(fat->medial_radius_excess({Rational(1), Rational(0), Rational(1, 10)}).has_value());
  // the other families have no exact decision
  const auto ellipse = make_surface("ellipse:a=2,b=1");
  REQUIRE_FALSE(ellipse->medial_sphere_side({Rational(1, 2), Rational(1, 4)}, {Rational(2), Rational(0)}).has_value());
}
