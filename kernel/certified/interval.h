// Certified interval numbers (the claims prover, the surfaces' ground truth, the checks' bounds): an
// RAII wrapper over MPFI's mpfi_t.
//
// Every operation rounds outward (MPFI's contract), so the true value of an expression over the
// box it is evaluated on is always inside the result. An interval built from a rational, and the
// results of + - * / integer powers and square roots of perfect squares on such intervals, also
// carry the exact rational value, so that a point evaluation of a rational expression decides
// its sign exactly (DESIGN.md, "Exactness contract": no epsilon decides anything).
//
// Domain violations (sqrt of an interval reaching below 0, division by an interval containing 0,
// asin/acos outside [-1,1], log of a non-positive interval) throw `IntervalDomainError`: the
// prover then treats the box as undecided, never as proved.
#pragma once

#include "flowcert/kernel/arithmetic.h"

#include <mpfi.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace flowcert::certified {

/// Thrown when an interval operation's argument is not certainly inside its domain.
struct IntervalDomainError : std::domain_error {
  using std::domain_error::domain_error;
};

/// A closed interval [lo, hi] with MPFR endpoints, outward rounded; optionally exact.
class Ival {
 public:
  Ival();                              ///< exactly 0
  Ival(int value);                     ///< exact integer (implicit: claims write `2 * x`)
  Ival(const Rational& value);         ///< exact rational, enclosed outward
  Ival(const Rational& lo, const Rational& hi);  ///< the hull of [lo, hi]
  Ival(const Ival& other);
  Ival(Ival&& other) noexcept;
  Ival& operator=(const Ival& other);
  Ival& operator=(Ival&& other) noexcept;
  ~Ival();

  /// Working precision (bits) of intervals created from now on, per thread.
  static void set_precision(long bits);
  static long precision();

  mpfi_srcptr get() const { return value_; }
  mpfi_ptr get() { return value_; }
  /// The exact rational value, when the interval is known to be that single number.
  const std::optional<Rational>& exact() const { return exact_; }

  bool is_nan() const;
  bool is_bounded() const;
  /// Exact rational values of the endpoints (throws if an endpoint is infinite or NaN).
  Rational lower() const;
  Rational upper() const;
  /// The MPFI endpoints themselves, even when the exact value is known.
  Rational enclosure_lower() const;
  Rational enclosure_upper() const;
  /// Decimal rendering of the endpoints (for humans only; never decides anything).
  std::string to_string(int digits = 12) const;
  /// True iff the rational `q` is certainly inside (checked with MPFI's exact comparison).
  bool contains(const Rational& q) const;

  friend Ival operator+(const Ival& a, const Ival& b);
  friend Ival operator-(const Ival& a, const Ival& b);
  friend Ival operator*(const Ival& a, const Ival& b);
  friend Ival operator/(const Ival& a, const Ival& b);
  friend Ival operator-(const Ival& a);

 private:
  mpfi_t value_;
  std::optional<Rational> exact_;
  friend class IvalAccess;
};

/// Raw access used by the function implementations in interval.cpp.
class IvalAccess {
 public:
  static void set_exact(Ival& x, const Rational& q);
  static void clear_exact(Ival& x) { x.exact_.reset(); }
};

Ival sqr(const Ival& x);
Ival pow(const Ival& x, int n);  ///< n >= 0
Ival sqrt(const Ival& x);
Ival sin(const Ival& x);
Ival cos(const Ival& x);
Ival tan(const Ival& x);
Ival asin(const Ival& x);
Ival acos(const Ival& x);
Ival atan(const Ival& x);
Ival exp(const Ival& x);
Ival log(const Ival& x);
/// sin(x)/x with value 1 at 0; argument must lie in [0, 3] (where it is decreasing).
Ival sinc(const Ival& x);
/// asin(y)/y with value 1 at 0; argument must lie in [0, 1].
Ival asinc(const Ival& y);
/// Hull of two intervals.
Ival hull(const Ival& a, const Ival& b);
/// Enclosure of pi.
Ival pi();
/// Enclosure of `degrees` degrees in radians, degrees * pi / 180.
Ival degrees(const Rational& degrees);

/// Exact rational a/b (shorthand for the thesis's decimal constants: q(7, 50) = 0.14).
inline Rational q(long a, long b = 1) {
  Rational r(a, b);
  r.canonicalize();
  return r;
}

}  // namespace flowcert::certified
