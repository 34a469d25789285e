#include "flowcert/kernel/certified/ad.h"

#include <catch2/catch.hpp>

using namespace flowcert::certified;
using flowcert::Rational;

namespace {
// An interval known to contain `q` that is not flagged exact (forces the MPFI path).
Ival inexact(const Rational& v) { return Ival(v) + (pi() - pi()); }
}  // namespace

TEST_CASE("outward rounding: enclosures contain the exact rational", "[claims][interval]") {
  const Rational third(1, 3);
  const Ival t(third);
  REQUIRE(t.enclosure_lower() < third);  // 1/3 is not dyadic: strict on both sides
  REQUIRE(third < t.enclosure_upper());
  REQUIRE(t.enclosure_upper() - t.enclosure_lower() < Rational(1, 1000000000));
  const Ival d = inexact(Rational(1)) / Ival(3);
  REQUIRE_FALSE(d.exact());
  REQUIRE(d.lower() <= third);
  REQUIRE(third <= d.upper());
  const Ival s = sqrt(inexact(Rational(2)));
  REQUIRE(s.lower() * s.lower() <= 2);
  REQUIRE(s.upper() * s.upper() >= 2);
  const Ival p = pi();
  REQUIRE(p.lower() > Rational(314159, 100000));
  REQUIRE(p.upper() < Rational(314160, 100000));
  REQUIRE(p.upper() - p.lower() < Rational(1, 1000000000));
}

TEST_CASE("exact rational arithmetic is carried through", "[claims][interval]") {
  const Ival x = Ival(Rational(1, 3)) * 3 - Ival(1);
  REQUIRE(x.exact());
  REQUIRE(*x.exact() == 0);
  const Ival r = sqrt(Ival(Rational(9, 4)));
  REQUIRE(r.exact());
  REQUIRE(*r.exact() == Rational(3, 2));
  REQUIRE_FALSE(sqrt(Ival(2)).exact());
}

TEST_CASE("domain violations throw instead of returning a guess", "[claims][interval]") {
  REQUIRE_THROWS_AS(sqrt(Ival(Rational(-1), Rational(1))), IntervalDomainError);
  REQUIRE_THROWS_AS(Ival(1) / Ival(Rational(-1), Rational(1)), IntervalDomainError);
  REQUIRE_THROWS_AS(asin(Ival(Rational(0), Rational(2))), IntervalDomainError);
  REQUIRE_THROWS_AS(log(Ival(0)), IntervalDomainError);
  REQUIRE_NOTHROW(asin(Ival(Rational(-1), Rational(1))));
}

TEST_CASE("sinc and asinc enclose sin(x)/x and asin(x)/x", "[claims][interval]") {
  const Ival s = sinc(Ival(Rational(0), Rational(1, 2)));
  REQUIRE(s.contains(Rational(1)));
  REQUIRE(s.lower() <= Rational(95886, 100000));  // sin(1/2)/(1/2) = 0.958851...
  REQUIRE(s.lower() >= Rational(95885, 100000));
  const Ival a = asinc(Ival(Rational(0), Rational(1, 2)));
  REQUIRE(a.contains(Rational(1)));
  REQUIRE(a.upper() >= Rational(1047, 1000));  // asin(1/2)/(1/2) = pi/3 = 1.0471...
}

TEST_CASE("automatic differentiation encloses the derivative", "[claims][interval]") {
  const Ad x = Ad::variable(Ival(Rational(1), Rational(2)), 0, 1);
  const Ad y = sqr(x) + sin(x);
  REQUIRE(y.has_gradient);
  // d/dx (x^2 + sin x) = 2x + cos x in [2 + cos 2, 4 + cos 1] = [1.58.., 4.54..].
  REQUIRE(y.gradient[0].lower() >= Rational(3, 2));
  REQUIRE(y.gradient[0].upper() <= Rational(5));
  REQUIRE(y.gradient[0].contains(Rational(2) + Rational(1, 2)));
  const Ad z = sqrt(Ad::variable(Ival(Rational(0), Rational(1)), 0, 1));
  REQUIRE_FALSE(z.has_gradient);  // sqrt' is unbounded at 0
}
