// A double carrying a rigorous bound on its own round-off: the semi-static first stage of
// every filtered predicate (before intervals and exact rationals).
//
// For a straight-line program of +, −, × on inputs, each computed value ŷ satisfies
// |ŷ − y| ≤ γ_d · ȳ where ȳ is the same program evaluated on |inputs| with every − replaced by
// +, d is the longest chain of roundings leading to y, and γ_d = d·u/(1 − d·u). We track ȳ (as
// `magnitude`, itself rounded) and d (`depth`). With u = 2⁻⁵² — valid in round-to-nearest and
// under the upward rounding CGAL's intervals set — and d < 2¹⁰,
//     |ŷ − y| ≤ (d + 1)·2⁻⁵¹·magnitude,
// the +1 absorbing the rounding of the magnitude itself and gradual underflow, which the
// caller excludes by requiring inputs of magnitude ≤ 2¹⁰⁰ and results of magnitude in
// [2⁻⁶⁰⁰, 2⁹⁰⁰] (see `certain_sign`). Geogram's and CGAL's static filters rest on the same
// forward error analysis (Higham, Accuracy and Stability of Numerical Algorithms, §3.1).
#pragma once

#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace flowcert {

class ErrorBoundedDouble {
 public:
  ErrorBoundedDouble() = default;
  /// An exact double (depth 0) — e.g. a constant or a double-input coordinate.
  explicit ErrorBoundedDouble(double exact) : value_(exact), magnitude_(std::fabs(exact)) {}
  /// A double already carrying `depth` roundings (e.g. a rational rounded to nearest: 1).
  ErrorBoundedDouble(double value, int depth) : value_(value), magnitude_(std::fabs(value)), depth_(depth) {}

  double value() const { return value_; }
  double magnitude() const { return magnitude_; }
  int depth() const { return depth_; }

  friend ErrorBoundedDouble operator+(const ErrorBoundedDouble& a, const ErrorBoundedDouble& b) {
    return {a.value_ + b.value_, a.magnitude_ + b.magnitude_, std::max(a.depth_, b.depth_) + 1};
  }
  friend ErrorBoundedDouble operator-(const ErrorBoundedDouble& a, const ErrorBoundedDouble& b) {
    return {a.value_ - b.value_, a.magnitude_ + b.magnitude_, std::max(a.depth_, b.depth_) + 1};
  }
  friend ErrorBoundedDouble operator*(const ErrorBoundedDouble& a, const ErrorBoundedDouble& b) {
    return {a.value_ * b.value_, a.magnitude_ * b.magnitude_, std::max(a.depth_, b.depth_) + 1};
  }
  ErrorBoundedDouble operator-() const { return {-value_, magnitude_, depth_}; }
  ErrorBoundedDouble& operator+=(const ErrorBoundedDouble& b) { return *this = *this + b; }
  ErrorBoundedDouble& operator-=(const ErrorBoundedDouble& b) { return *this = *this - b; }
  ErrorBoundedDouble& operator*=(const ErrorBoundedDouble& b) { return *this = *this * b; }

  /// The sign if the round-off bound decides it, nullopt otherwise (the next stage decides).
  friend std::optional<CGAL::Sign> certain_sign(const ErrorBoundedDouble& x) {
    if (!(x.magnitude_ >= 0x1.0p-600 && x.magnitude_ <= 0x1.0p+900) || x.depth_ >= 1024) return std::nullopt;
    const double bound = x.magnitude_ * (static_cast<double>(x.depth_ + 1) * 0x1.0p-51);
    if (x.value_ > bound) return CGAL::POSITIVE;
    if (x.value_ < -bound) return CGAL::NEGATIVE;
    return std::nullopt;
  }

 private:
  ErrorBoundedDouble(double value, double magnitude, int depth)
      : value_(value), magnitude_(magnitude), depth_(depth) {}
  double value_ = 0, magnitude_ = 0;
  int depth_ = 0;
};

}  // namespace flowcert
