// The number types FlowCert decides with, and the filter-failure counter.
//
// Every sign that changes a result is evaluated first with CGAL's interval arithmetic and, if
// the interval contains zero, again with exact GMP rationals (DESIGN.md, "Exactness contract").
#pragma once

#include <CGAL/Interval_nt.h>
#include <CGAL/enum.h>
#include <gmpxx.h>

#include <cstdint>
#include <string>

namespace flowcert {

/// Exact rational number.
using Rational = mpq_class;
/// Interval number used by the filters. `false`: the caller sets the rounding mode once, with a
/// `RoundingGuard`, instead of on every operation.
using Interval = CGAL::Interval_nt<false>;
/// Sets the FPU to round towards +inf for the guard's lifetime (needed by `Interval`).
using RoundingGuard = CGAL::Protect_FPU_rounding<true>;

/// How a predicate is evaluated: filtered (interval, exact on failure) or exact only.
enum class Evaluation { Filtered, ExactOnly };

/// How the input's decimal coordinates became the analysed numbers; always stated in output.
enum class ArithmeticMode {
  ExactRational,  ///< each decimal or p/q in the file is the rational number it denotes
  DoubleInput     ///< each coordinate is the double nearest to the decimal in the file
};

std::string to_string(ArithmeticMode mode);  // "exact-rational" | "double-input"

/// Counts filtered sign evaluations and those the interval filter could not decide.
struct FilterStats {
  std::uint64_t evaluations = 0;
  std::uint64_t semi_static_misses = 0;  ///< undecided by the error-bounded doubles
  std::uint64_t failures = 0;            ///< undecided by the intervals too: exact rationals
  void merge(const FilterStats& other) {
    evaluations += other.evaluations;
    semi_static_misses += other.semi_static_misses;
    failures += other.failures;
  }
  double failure_rate() const {
    return evaluations == 0 ? 0.0 : static_cast<double>(failures) / static_cast<double>(evaluations);
  }
};

/// Exact sign of a rational.
inline CGAL::Sign sign_of(const Rational& value) {
  const int s = sgn(value);
  return s < 0 ? CGAL::NEGATIVE : (s > 0 ? CGAL::POSITIVE : CGAL::ZERO);
}

/// The double nearest to `value` (ties to even), subnormals included; ±inf beyond the range.
double nearest_double(const Rational& value);

/// Exact rational text "p/q" (or "p" when q = 1), canonical form.
std::string to_exact_string(const Rational& value);

/// Parses a decimal ("-1.25e-3"), an integer, or "p/q" into the rational it denotes, exactly.
/// Returns false (leaving `out` unspecified) on malformed text, "nan", "inf" or a zero
/// denominator; `error` then says why.
bool parse_exact_rational(const std::string& text, Rational& out, std::string& error);

}  // namespace flowcert
