#include "flowcert/kernel/arithmetic.h"

#include <mpfr.h>

#include <cctype>

namespace flowcert {

std::string to_string(ArithmeticMode mode) {
  return mode == ArithmeticMode::ExactRational ? "exact-rational" : "double-input";
}

std::string to_exact_string(const Rational& value) {
  Rational canonical(value);
  canonical.canonicalize();
  return canonical.get_str();
}

double nearest_double(const Rational& value) {
  // binary64 emulated in MPFR: 53 bits, its exponent range and subnormals. A plain 53-bit
  // mpfr_set_q followed by mpfr_get_d rounds twice below 2^-1022 (can round a value just above
  // half the least subnormal to 0).
  const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  mpfr_set_emin(-1073);
  mpfr_set_emax(1024);
  mpfr_t x;
  mpfr_init2(x, 53);
  const int ternary = mpfr_set_q(x, value.get_mpq_t(), MPFR_RNDN);
  mpfr_subnormalize(x, ternary, MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
  return d;
}

namespace {

bool all_digits(const std::string& s, std::size_t begin, std::size_t end) {
  if (begin >= end) return false;
  for (std::size_t i = begin; i < end; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// [+-]digits
bool parse_integer(const std::string& s, mpz_class& out) {
  std::size_t start = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (!all_digits(s, start, s.size())) return false;
  std::string digits = s[0] == '+' ? s.substr(1) : s;
  return out.set_str(digits, 10) == 0;
}

}  // namespace

bool parse_exact_rational(const std::string& text, Rational& out, std::string& error) {
  if (text.empty()) {
    error = "empty number";
    return false;
  }
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos) {
    error = "'" + text + "' is not a finite number";
    return false;
  }
  const auto slash = text.find('/');
  if (slash != std::string::npos) {
    mpz_class num, den;
    if (!parse_integer(text.substr(0, slash), num) || !parse_integer(text.substr(slash + 1), den)) {
      error = "'" + text + "' is not a rational p/q";
      return false;
    }
    if (den == 0) {
      error = "'" + text + "' has a zero denominator";
      return false;
    }
    out = Rational(num, den);
    out.canonicalize();
    return true;
  }
  // Decimal: [+-] digits [. digits] [e [+-] digits]
  std::size_t i = 0;
  bool negative = false;
  if (text[i] == '+' || text[i] == '-') negative = text[i++] == '-';
  std::string mantissa_digits;
  long fraction_digits = 0;
  bool seen_point = false, seen_digit = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      mantissa_digits += c;
      seen_digit = true;
      if (seen_point) ++fraction_digits;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      break;
    }
  }
  if (!seen_digit) {
    error = "'" + text + "' is not a number";
    return false;
  }
  long exponent = 0;
  if (i < text.size()) {
    if (text[i] != 'e' && text[i] != 'E') {
      error = "'" + text + "' is not a number";
      return false;
    }
    mpz_class e;
    const std::string exponent_text = text.substr(i + 1);
    if (!parse_integer(exponent_text, e) || !e.fits_slong_p() || abs(e) > 100000) {
      error = "'" + text + "' has an invalid or absurd exponent";
      return false;
    }
    exponent = e.get_si();
  }
  mpz_class mantissa(mantissa_digits, 10);
  if (negative) mantissa = -mantissa;
  const long power = exponent - fraction_digits;
  mpz_class ten_power;
  mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, static_cast<unsigned long>(power < 0 ? -power : power));
  out = power >= 0 ? Rational(mantissa * ten_power) : Rational(mantissa, ten_power);
  out.canonicalize();
  return true;
}

}  // namespace flowcert
