// Decimal text FlowCert writes: coordinates read back to the same double, certified bounds are
// rounded outward (a printed lower bound is ≤ the exact value, a printed upper bound ≥ it).
#include "flowcert/io/decimal.h"
#include "support/exact_text.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

using namespace flowcert;

namespace {

Rational exact(const std::string& text) { return flowcert::testing::exact_value_of(text); }

std::vector<double> awkward_doubles() {
  std::vector<double> xs = {0.1, 0.0804231051790, 1.0 / 3, 2.0 / 3, 1e-300, 5e-324, 1.7976931348623157e308,
                            0.078888, 123456.5, 999999.5, 9.9999995, 1e-5, 1e-4, 123456789.0, 1.0, 70.0};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(1, 10);
  std::uniform_int_distribution<int> exponent(-320, 300);
  for (int i = 0; i < 3000; ++i) xs.push_back(mantissa(random) * std::pow(10.0, exponent(random)));
  for (int i = 0, n = static_cast<int>(xs.size()); i < n; ++i) xs.push_back(-xs[i]);
  return xs;
}

}  // namespace

TEST_CASE("shortest_decimal reads back to the same double", "[io][decimal]") {
  for (double x : awkward_doubles()) {
    if (!std::isfinite(x) || x == 0) continue;
    const std::string text = shortest_decimal(x);
    INFO(text);
    REQUIRE(std::strtod(text.c_str(), nullptr) == x);
  }
  REQUIRE(shortest_decimal(0.1) == "0.1");
  REQUIRE(shortest_decimal(std::numeric_limits<double>::quiet_NaN()) == "nan");
}

TEST_CASE("rounded_decimal rounds outward and exactly", "[io][decimal]") {
  for (double x : awkward_doubles()) {
    if (x == 0 || std::abs(x) < 1e-300) continue;
    const Rational value(x);
    for (int digits : {1, 3, 6, 12}) {
      const std::string down = rounded_decimal(x, digits, Rounding::Down);
      const std::string up = rounded_decimal(x, digits, Rounding::Up);
      INFO(x << " " << digits << ": " << down << " " << up);
      REQUIRE(exact(down) <= value);
      REQUIRE(exact(up) >= value);
      // one unit of the last digit apart at most: |up − down| ≤ 10^(1−digits)·|x|·10
      mpz_class scale;
      mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits - 1));
      REQUIRE(exact(up) - exact(down) <= abs(value) * 10 / Rational(scale));
    }
  }
  // the example: the certified upper bound 0.08042310517… printed as 0.0804231 was below it
  REQUIRE(rounded_decimal(0.0804231051790, 6, Rounding::Up) == "0.0804232");
  REQUIRE(rounded_decimal(0.0804231051790, 6, Rounding::Down) == "0.0804231");
  REQUIRE(rounded_decimal(Rational(1, 10), 6, Rounding::Up) == "0.1");  // exact: no noise
  REQUIRE(rounded_decimal(Rational(-1, 8), 6, Rounding::Down) == "-0.125");
  REQUIRE(rounded_decimal(Rational(999999999, 1000), 3, Rounding::Up) == "1e+06");
  REQUIRE(rounded_decimal(Rational(1, 3), 3, Rounding::Down) == "0.333");
  REQUIRE(rounded_decimal(Rational(1, 3), 3, Rounding::Up) == "0.334");
  REQUIRE(rounded_decimal(Rational(-1, 3), 3, Rounding::Up) == "-0.333");
  REQUIRE(rounded_decimal(Rational(3, 100000), 2, Rounding::Up) == "3e-05");
  REQUIRE(rounded_decimal(Rational(70), 6, Rounding::Down) == "70");
  // beyond the double range (get_d() is ±∞ or 0 there; fuzz regression reconstruct/decimal_beyond_doubles)
  const Rational huge = Rational(mpz_class(1) << 1100) * 3, tiny = Rational(mpz_class(1), mpz_class(1) << 1100) * 3;
  for (const Rational& q : std::vector<Rational>{huge, tiny, Rational(-huge)}) {
    const std::string down = rounded_decimal(q, 6, Rounding::Down), up = rounded_decimal(q, 6, Rounding::Up);
    INFO(down << " " << up);
    REQUIRE(exact(down) <= q);
    REQUIRE(exact(up) >= q);
    REQUIRE(exact(up) - exact(down) <= abs(q) * 10 / Rational(100000));
  }
  REQUIRE(rounded_decimal(huge, 3, Rounding::Down) == "4.07e+331");  // 3·2^1100 = 4.0748…·10^331
}
