#include "flowcert/kernel/arithmetic.h"

#include <catch2/catch.hpp>

using flowcert::Rational;

TEST_CASE("decimals and p/q parse to the rationals they denote", "[kernel][arithmetic]") {
  Rational q;
  std::string error;
  REQUIRE(flowcert::parse_exact_rational("0.1", q, error));
  REQUIRE(q == Rational(1, 10));
  REQUIRE(flowcert::parse_exact_rational("-1.25e-3", q, error));
  REQUIRE(q == Rational(-1, 800));
  REQUIRE(flowcert::parse_exact_rational("3/4", q, error));
  REQUIRE(q == Rational(3, 4));
  REQUIRE(flowcert::parse_exact_rational("+12E2", q, error));
  REQUIRE(q == Rational(1200));
  REQUIRE(flowcert::parse_exact_rational(".5", q, error));
  REQUIRE(q == Rational(1, 2));
  for (const char* bad : {"nan", "inf", "-Infinity", "1/0", "1.2.3", "abc", "", "1e", "0x10", "1/2/3"}) {
    INFO(bad);
    REQUIRE_FALSE(flowcert::parse_exact_rational(bad, q, error));
    REQUIRE_FALSE(error.empty());
  }
}
