#include "flowcert/io/decimal.h"

#include <charconv>
#include <cmath>
#include <string>

namespace flowcert {

std::string shortest_decimal(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

namespace {

mpz_class power_of_ten(long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e));
  return p;
}

/// 10^e as a rational, for any integer e.
Rational ten_to(long e) {
  return e >= 0 ? Rational(power_of_ten(e)) : Rational(mpz_class(1), power_of_ten(-e));
}

/// The digits of a positive integer M < 10^significant at decimal exponent e (value M·10^(e−s+1)),
/// in %g style, trailing zeros dropped.
std::string format_digits(const mpz_class& m, long e, int significant) {
  std::string digits = m.get_str();
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  std::string out;
  if (e < -4 || e >= significant) {
    out = digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    out += e < 0 ? "e-" : "e+";
    const std::string exponent = std::to_string(e < 0 ? -e : e);
    out += (exponent.size() < 2 ? "0" : "") + exponent;
  } else if (e < 0) {
    out = "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + digits;
  } else {
    const std::size_t point = static_cast<std::size_t>(e) + 1;
    if (digits.size() <= point) out = digits + std::string(point - digits.size(), '0');
    else out = digits.substr(0, point) + "." + digits.substr(point);
  }
  return out;
}

}  // namespace

std::string rounded_decimal(const Rational& value, int significant, Rounding direction) {
  if (significant < 1) significant = 1;
  if (value == 0) return "0";
  if (value < 0) {
    const Rational magnitude = -value;
    return "-" + rounded_decimal(magnitude, significant, direction == Rounding::Down ? Rounding::Up : Rounding::Down);
  }
  // e = floor(log10 value), exactly: start from the binary exponent (the double estimate is ±∞
  // beyond the double range — undefined in the cast; fuzz_reconstruct) and correct it.
  const long bits = static_cast<long>(mpz_sizeinbase(value.get_num_mpz_t(), 2)) -
                    static_cast<long>(mpz_sizeinbase(value.get_den_mpz_t(), 2));
  long e = static_cast<long>(std::floor(static_cast<double>(bits) * 0.30102999566398120));  // log10(2)
  while (ten_to(e) > value) --e;
  while (ten_to(e + 1) <= value) ++e;
  const Rational scaled = value / ten_to(e - significant + 1);  // in [10^(s−1), 10^s)
  mpz_class m;
  if (direction == Rounding::Down)
    mpz_fdiv_q(m.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else
    mpz_cdiv_q(m.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  if (m == power_of_ten(significant)) {  // rounded up to the next power of ten
    m = power_of_ten(significant - 1);
    ++e;
  }
  return format_digits(m, e, significant);
}

std::string rounded_decimal(double x, int significant, Rounding direction) {
  if (!std::isfinite(x)) return shortest_decimal(x);
  return rounded_decimal(Rational(x), significant, direction);
}

}  // namespace flowcert
