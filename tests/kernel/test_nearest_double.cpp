// Regressions found by fuzz/fuzz_points (issue 8): the doubles standing for exact inputs.
#include "flowcert/io/point_io.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace flowcert;

// Root cause: PointSet::add_exact took to_double(interval) (the midpoint of the enclosure, here
// 1 ulp above 3/5) and get_d() (truncation) for weights, not the nearest double it documents.
TEST_CASE("regression exact_approx_not_nearest_double: approx() is the nearest double", "[kernel][io][fuzz]") {
  PointReadOptions exact;
  exact.mode = ArithmeticMode::ExactRational;
  exact.weighted = true;
  const PointReadResult r = parse_points("3/5 4/5 1/10\n-4/5 3/5 0\n", "t", exact);
  REQUIRE(r.sites.approx(SiteId(0), 0) == 0.6);
  REQUIRE(r.sites.approx(SiteId(0), 1) == 0.8);
  REQUIRE(r.sites.approx_weight(SiteId(0)) == 0.1);
  REQUIRE(nearest_double(Rational(3, 5)) == 0.6);
}

// Root cause: nearest_double rounded to 53 bits, then mpfr_get_d rounded again to the subnormal
// grid: a value just above 2^-1075 became the tie 2^-1075, then 0 ("underflows to 0").
TEST_CASE("regression subnormal_double_rounding_underflow: subnormals are rounded once", "[kernel][io][fuzz]") {
  mpz_class five_power;
  mpz_ui_pow_ui(five_power.get_mpz_t(), 5, 1075);  // 2^-1075 = 5^1075 / 10^1075
  std::string digits = five_power.get_str();
  digits.insert(0, 1075 - digits.size(), '0');
  const std::string just_above_half = "0." + digits + "1";
  const PointReadResult r = parse_points(just_above_half + " 0\n0 1\n", "t", PointReadOptions{});
  REQUIRE(r.sites.approx(SiteId(0), 0) == std::numeric_limits<double>::denorm_min());
  REQUIRE(nearest_double(Rational(1, 3) * std::numeric_limits<double>::denorm_min()) == 0);
  Rational half_min = std::numeric_limits<double>::denorm_min();
  half_min /= 2;
  REQUIRE(nearest_double(half_min) == 0);  // a tie: to even
  REQUIRE(nearest_double(half_min * Rational(3)) == 2 * std::numeric_limits<double>::denorm_min());
}
