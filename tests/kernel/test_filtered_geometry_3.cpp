// The exact stage of the filtered 3D signs (kernel/filtered_geometry_3.h): integer determinants on
// the points' homogeneous forms, checked against the same determinants in rationals, formed
// here, on points the intervals cannot decide (exactly coplanar ones, and ones 10⁻⁶⁰ off).
#include "flowcert/kernel/filtered_geometry_3.h"

#include <catch2/catch.hpp>

#include <random>

using flowcert::ExactPoint;
using flowcert::FilteredPlane3;
using flowcert::FilteredPoint3;
using flowcert::Rational;

namespace {

/// A rational with a large random numerator and denominator, either sign.
Rational random_rational(std::mt19937_64& rng) {
  std::uniform_int_distribution<long> numerator(-1000000007L, 1000000007L), denominator(1, 999999937L);
  Rational q(numerator(rng), denominator(rng));
  q *= Rational(numerator(rng), denominator(rng));
  q.canonicalize();
  return q;
}

ExactPoint random_point(std::mt19937_64& rng) { return {random_rational(rng), random_rational(rng), random_rational(rng)}; }

ExactPoint combination(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const Rational& s, const Rational& t) {
  ExactPoint p(3);
  for (std::size_t i = 0; i < 3; ++i) p[i] = a[i] + s * (b[i] - a[i]) + t * (c[i] - a[i]);
  return p;
}

ExactPoint minus(const ExactPoint& a, const ExactPoint& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

ExactPoint cross(const ExactPoint& u, const ExactPoint& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

int sign_of_dot(const ExactPoint& u, const ExactPoint& v) {
  const Rational d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  return sgn(d);
}

/// sign det(b − a, c − a, d − a) in rationals.
int reference_orientation(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d) {
  return sign_of_dot(cross(minus(b, a), minus(c, a)), minus(d, a));
}

/// Points on the plane abc, and points just off it on either side (the intervals cannot tell).
std::vector<ExactPoint> hard_points(std::mt19937_64& rng, const ExactPoint& a, const ExactPoint& b, const ExactPoint& c) {
  std::vector<ExactPoint> out;
  const ExactPoint normal = cross(minus(b, a), minus(c, a));
  Rational tiny(1);
  for (int i = 0; i < 200; ++i) tiny /= 2;  // 2⁻²⁰⁰
  for (int k = 0; k < 4; ++k) {
    const ExactPoint on = combination(a, b, c, random_rational(rng), random_rational(rng));
    out.push_back(on);
    for (const int side : {-1, 1}) {
      ExactPoint off = on;
      for (std::size_t i = 0; i < 3; ++i) off[i] += side * tiny * normal[i];
      out.push_back(off);
    }
  }
  out.push_back(a);
  out.push_back(b);
  return out;
}

}  // namespace

TEST_CASE("orientation's exact stage agrees with rational determinants on coplanar and nearly coplanar points",
          "[kernel][filtered3]") {
  std::mt19937_64 rng(17);
  flowcert::FilterStats& stats = flowcert::geometry_3_filter_stats();
  const std::uint64_t failures_before = stats.failures;
  int zeros = 0, nonzeros = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const ExactPoint a = random_point(rng), b = random_point(rng), c = random_point(rng);
    for (const ExactPoint& d : hard_points(rng, a, b, c)) {
      const int expected = reference_orientation(a, b, c, d);
      REQUIRE(static_cast<int>(flowcert::orientation(FilteredPoint3(a), FilteredPoint3(b), FilteredPoint3(c), FilteredPoint3(d))) ==
              expected);
      (expected == 0 ? zeros : nonzeros) += 1;
    }
    // random points: the intervals decide most of them, and must agree too
    const ExactPoint d = random_point(rng);
    REQUIRE(static_cast<int>(flowcert::orientation(FilteredPoint3(a), FilteredPoint3(b), FilteredPoint3(c), FilteredPoint3(d))) ==
            reference_orientation(a, b, c, d));
  }
  REQUIRE(zeros >= 40 * 6);
  REQUIRE(nonzeros >= 40 * 8);
  // the points off the plane by 2⁻²⁰⁰ of the normal went to the exact stage
  REQUIRE(stats.failures - failures_before >= 40 * 8);
}

TEST_CASE("plane sides' exact stage agrees with rational values for planes through points and edge planes",
          "[kernel][filtered3]") {
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 30; ++trial) {
    const ExactPoint a = random_point(rng), b = random_point(rng), c = random_point(rng);
    const FilteredPlane3 through = FilteredPlane3::through(FilteredPoint3(a), FilteredPoint3(b), FilteredPoint3(c));
    for (const ExactPoint& x : hard_points(rng, a, b, c)) {
      const int expected = reference_orientation(a, b, c, x);
      REQUIRE(static_cast<int>(through.side(FilteredPoint3(x))) == expected);
      REQUIRE(static_cast<int>(through.flipped().side(FilteredPoint3(x))) == -expected);
      REQUIRE(sgn(through.value(x)) == expected);
    }
    // the plane through the edge ab of the polygon pqr, perpendicular to it: value ⟨(b − a) × n, x − a⟩
    const ExactPoint p = random_point(rng), q = random_point(rng), r = random_point(rng);
    const FilteredPlane3 edge = FilteredPlane3::edge_plane(FilteredPoint3(a), FilteredPoint3(b), FilteredPoint3(p),
                                                           FilteredPoint3(q), FilteredPoint3(r));
    const ExactPoint n = cross(minus(q, p), minus(r, p));
    const ExactPoint normal = cross(minus(b, a), n);
    // points on that plane: a + s(b − a) + t n, and 2⁻²⁰⁰ of its normal either side
    Rational tiny(1);
    for (int i = 0; i < 200; ++i) tiny /= 2;
    for (int k = 0; k < 4; ++k) {
      const Rational s = random_rational(rng), t = random_rational(rng);
      ExactPoint on(3);
      for (std::size_t i = 0; i < 3; ++i) on[i] = a[i] + s * (b[i] - a[i]) + t * n[i];
      for (const int side : {0, -1, 1}) {
        ExactPoint x = on;
        for (std::size_t i = 0; i < 3; ++i) x[i] += side * tiny * normal[i];
        const int expected = sign_of_dot(normal, minus(x, a));
        REQUIRE(expected == side);
        REQUIRE(static_cast<int>(edge.side(FilteredPoint3(x))) == expected);
        REQUIRE(sgn(edge.value(x)) == expected);
      }
    }
  }
}

TEST_CASE("a plane's crossing with a segment, on integers, is the rational interpolation", "[kernel][filtered3]") {
  // crossing() forms (V_a B − V_b A)/(V_a β − V_b α) on integers; the reference is
  // a + v(a)/(v(a) − v(b))·(b − a) in rationals, for planes given by coefficients (integer path)
  // and through points (rational path), on points with unrelated denominators.
  std::mt19937_64 random(3);
  std::uniform_int_distribution<int> numerator(-50, 50), denominator(1, 40);
  const auto rational = [&] {
    flowcert::Rational r(numerator(random), denominator(random));
    r.canonicalize();
    return r;
  };
  const auto point = [&] { return flowcert::FilteredPoint3({rational(), rational(), rational()}); };
  int crossed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const flowcert::FilteredPoint3 p = point(), q = point(), r = point();
    const flowcert::FilteredPlane3 planes[] = {
        flowcert::FilteredPlane3({rational(), rational(), rational()}, rational()),
        flowcert::FilteredPlane3::through(p, q, r).flipped()};
    for (const flowcert::FilteredPlane3& h : planes) {
      const flowcert::FilteredPoint3 a = point(), b = point();
      const flowcert::Rational va = h.value(a.exact), vb = h.value(b.exact);
      if (sgn(va) * sgn(vb) >= 0) continue;
      ++crossed;
      const flowcert::Rational t = va / (va - vb);
      const flowcert::ExactPoint expected{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
      const flowcert::FilteredPoint3 x = h.crossing(a, b);
      REQUIRE(x.exact == expected);
      REQUIRE(h.value(x.exact) == 0);
    }
  }
  REQUIRE(crossed > 100);
}
