// Samplers and certificates (issue [surfaces], items 3, 4, 6): the certified ε(P) bounds against
// a dense brute-force estimate, every sampler reaching the requested ε on every family, δ(P)
// against brute force, and the exact degenerate families.
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "surface_fixtures.h"

#include "flowcert/proofs/surfaces/random_samples.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::surfaces;
using namespace flowcert::surfaces::test;

namespace {

// max over a dense parameter grid of dist(y, P)/f(y), f from the surface's own certified
// enclosure midpoint (brute force in doubles: an estimate, below the true ε up to the grid).
double brute_force_epsilon(const Surface& s, const std::vector<SamplePoint>& P, int steps) {
  double worst = 0;
  const bool curve = s.parameter_dimension() == 1;
  const int n0 = curve ? steps * steps : steps;
  for (const ParamBox& dom : s.parameter_domain())
    for (int i = 0; i < n0; ++i)
      for (int j = 0; j < (curve ? 1 : steps); ++j) {
        const std::array<double, 2> u{dom.lo[0] + (dom.hi[0] - dom.lo[0]) * (i + 0.5) / n0,
                                      curve ? 0.0 : dom.lo[1] + (dom.hi[1] - dom.lo[1]) * (j + 0.5) / steps};
        const SamplePoint y = s.point_double(dom.patch, u.data());
        double best = 1e300;
        for (const SamplePoint& p : P) best = std::min(best, SampleIndex::squared(y, p, s.dimension()));
        worst = std::max(worst, std::sqrt(best) / s.feature_size_double(dom.patch, u.data()));
      }
  return worst;
}

}  // namespace

TEST_CASE("ε certificate brackets the dense brute-force ε within 10% on small samples",
          "[surfaces][certificate]") {
  for (const auto& [spec, n] : std::vector<std::pair<std::string, std::size_t>>{
           {"ellipse:a=2,b=1", 60}, {"circle:r=1", 40}, {"torus:R=2,r=0.7", 300},
           {"sphere:r=1", 150}, {"ellipsoid:a=2,b=1.5,c=1", 200}, {"stadium:a=1.5,r=0.7", 60},
           {"capsule:a=1,r=0.6", 200}, {"torus-in-sphere:R=2,r=0.7,Rs=4", 600}}) {
    const std::uint64_t seed = 17;
    INFO(spec << " n=" << n << " seed " << seed);
    const auto s = make_surface(spec);
    const std::vector<SamplePoint> P = sample_uniform(*s, n, seed);
    const EpsilonBounds e = certify_epsilon(*s, P);
    const double bf = brute_force_epsilon(*s, P, s->dimension() == 2 ? 300 : 250);
    INFO("certified [" << e.lower << ", " << e.upper << "], brute force " << bf);
    REQUIRE(e.complete);
    REQUIRE(e.lower <= e.upper);
    REQUIRE(e.upper >= bf);          // never below the brute-force estimate
    REQUIRE(e.upper <= 1.10 * bf);   // and within 10% above it
    REQUIRE(e.lower >= 0.9 * bf);
  }
}

TEST_CASE("the ε certificate is tight on a one-point sample of the circle (ε = 2)",
          "[surfaces][certificate]") {
  // A single point p on the circle of radius 1: max_x ‖x − p‖/f = 2/1 (the antipode).
  const auto s = make_surface("circle:r=1");
  const EpsilonBounds e = certify_epsilon(*s, {{1, 0, 0}});
  REQUIRE(e.lower <= 2.0);
  REQUIRE(e.upper >= 2.0);
  REQUIRE(e.upper <= 2.0 * 1.03);
}

namespace {
void check_sampler_reaches(const std::string& spec, double eps, double ratio) {
  const std::uint64_t seed = 5;
  INFO(spec << " eps " << eps << " delta ratio " << ratio << " seed " << seed);
  const auto s = make_surface(spec);
  const std::vector<SamplePoint> P = sample_epsilon(*s, eps, seed, ratio);
  // Independent check: branch and bound until every leaf is proved ≤ eps.
  CertifyOptions prove;
  prove.relative_gap = 0;
  prove.stop_at = eps;
  prove.max_boxes = 2'000'000;
  const EpsilonBounds e = certify_epsilon(*s, P, prove);
  INFO(P.size() << " points, certified upper " << e.upper);
  REQUIRE(e.complete);
  REQUIRE(e.upper <= eps);
  if (ratio > 0) {
    const SampleBounds d = certify_delta(*s, P);
    INFO("delta lower " << d.delta_lower);
    REQUIRE(d.delta_lower >= ratio * eps);
  }
}
}  // namespace

// Every family at every ε of the issue (0.3, 0.2, 0.1, 0.05), plain and tight. The surfaces at
// small ε take tens of seconds each, so ctest runs the cheap part of the matrix and the rest is
// tagged [slow] (run `flowcert_tests "[slow]"`).
TEST_CASE("samplers reach every ε on the curves (0.3, 0.2, 0.1, 0.05)", "[surfaces][samplers]") {
  for (const std::string spec : {"circle:r=1", "ellipse:a=2,b=1", "stadium:a=1.5,r=0.7"})
    for (double eps : {0.3, 0.2, 0.1, 0.05}) {
      check_sampler_reaches(spec, eps, 0);
      check_sampler_reaches(spec, eps, 0.5);
    }
}

TEST_CASE("samplers reach ε = 0.3 on the surfaces (plain and tight)", "[surfaces][samplers]") {
  check_sampler_reaches("sphere:r=1", 0.3, 0);
  check_sampler_reaches("sphere:r=1", 0.3, 0.5);
  check_sampler_reaches("torus:R=2,r=0.7", 0.3, 0);
  check_sampler_reaches("ellipsoid:a=2,b=1.5,c=1", 0.3, 0);
  check_sampler_reaches("spheroid:a=1,c=2", 0.3, 0.5);
}

// The stadium runs with the curves above (f ≡ r makes it cheap at every ε).
TEST_CASE("samplers reach ε = 0.2 on the capsule (plain and tight) and the torus-in-sphere",
          "[surfaces][samplers]") {
  check_sampler_reaches("capsule:a=1,r=0.6", 0.2, 0);
  check_sampler_reaches("capsule:a=1,r=0.6", 0.2, 0.5);
  check_sampler_reaches("torus-in-sphere:R=2,r=0.7,Rs=8", 0.2, 0);
}

TEST_CASE("samplers reach every ε on every surface (slow: ~15 min)", "[.][slow]") {
  for (const std::string spec : {"sphere:r=1", "torus:R=2,r=0.7", "torus:R=1,r=0.7", "spheroid:a=2,c=1",
                                 "spheroid:a=1,c=2", "ellipsoid:a=2,b=1.5,c=1", "capsule:a=1,r=0.6",
                                 "torus-in-sphere:R=2,r=0.7,Rs=4"})
    for (double eps : {0.3, 0.2, 0.1, 0.05}) {
      check_sampler_reaches(spec, eps, 0);
      check_sampler_reaches(spec, eps, 0.5);
    }
}

TEST_CASE("δ lower bound never exceeds the brute-force δ, and noise is bounded",
          "[surfaces][certificate]") {
  const std::uint64_t seed = 3;
  INFO("seed " << seed);
  const auto s = make_surface("torus:R=2,r=0.7");
  std::vector<SamplePoint> P = sample_uniform(*s, 400, seed);
  const SampleBounds d = certify_delta(*s, P);
  // Brute force with the torus's closed-form f = min(r, ρ) at the points (on Σ up to rounding).
  double bf = 1e300;
  for (std::size_t i = 0; i < P.size(); ++i) {
    double nearest = 1e300;
    for (std::size_t j = 0; j < P.size(); ++j)
      if (i != j) nearest = std::min(nearest, SampleIndex::squared(P[i], P[j], 3));
    bf = std::min(bf, std::sqrt(nearest) / std::min(0.7, std::hypot(P[i][0], P[i][1])));
  }
  INFO("certified " << d.delta_lower << " brute force " << bf);
  REQUIRE(d.delta_lower <= bf);
  REQUIRE(d.delta_lower >= bf * (1 - 1e-9));
  REQUIRE(d.offset_upper < 1e-12);  // X(u) rounded to doubles
  REQUIRE(d.duplicates == 0);
  // Duplicates: δ = 0 and counted.
  P.push_back(P[0]);
  const SampleBounds dup = certify_delta(*s, P);
  REQUIRE(dup.delta_lower == 0);
  REQUIRE(dup.duplicates == 2);
  // Noise of 0.05·f along the normal: certified offset in (0, 0.05·(1 + 1e-6)].
  P.pop_back();
  add_noise(*s, P, 0.05, seed);
  const SampleBounds noisy = certify_delta(*s, P);
  REQUIRE(noisy.offset_upper > 0.01);
  REQUIRE(noisy.offset_upper <= 0.05 * (1 + 1e-6));
}

TEST_CASE("exact degenerate samples lie exactly on circles and spheres", "[surfaces][samplers]") {
  const auto circle = make_surface("circle:r=3/2");
  const PointSet c = exact_circle_points(Rational(3, 2), 50, 1);
  REQUIRE(c.size() == 50);
  for (std::size_t i = 0; i < c.size(); ++i)
    REQUIRE(circle->side(c.exact_point(SiteId(static_cast<std::uint32_t>(i)))) == CGAL::ON_ORIENTED_BOUNDARY);
  const auto sphere = make_surface("sphere:r=1");
  const PointSet p = exact_sphere_points(1, 60, 2);
  REQUIRE(p.size() == 60);
  for (std::size_t i = 0; i < p.size(); ++i)
    REQUIRE(sphere->side(p.exact_point(SiteId(static_cast<std::uint32_t>(i)))) == CGAL::ON_ORIENTED_BOUNDARY);
  // Lattice points: x² + y² = 25 has 12 integer solutions, x² + y² + z² = 3 has 8.
  REQUIRE(lattice_sphere_points(2, 25).size() == 12);
  REQUIRE(lattice_sphere_points(3, 3).size() == 8);
  REQUIRE(with_duplicates(lattice_sphere_points(2, 25), 5).size() == 17);
}
