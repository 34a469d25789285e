// Forward-mode automatic differentiation over certified intervals.
//
// `Ad` carries an enclosure of a function's value over a box and enclosures of its partial
// derivatives over the same box. The prover uses the derivatives for the mean-value form
// f(X) ⊂ f(c) + Σ ∂f/∂x_i(X)·(X_i − c_i) and for monotonicity (a partial derivative of constant
// sign moves the minimum to a face of the box). When a derivative cannot be enclosed (e.g. sqrt
// at 0), `has_gradient` is false and only the plain interval value is used.
#pragma once

#include "flowcert/kernel/certified/interval.h"

#include <vector>

namespace flowcert::certified {

struct Ad {
  Ival value;
  std::vector<Ival> gradient;  ///< empty = constant (all partials 0)
  bool has_gradient = true;

  Ad() = default;
  Ad(int v) : value(v) {}
  Ad(const Rational& v) : value(v) {}
  Ad(const Ival& v) : value(v) {}
  /// The i-th of n variables ranging over `range`.
  static Ad variable(const Ival& range, std::size_t i, std::size_t n) {
    Ad x(range);
    x.gradient.assign(n, Ival(0));
    x.gradient[i] = Ival(1);
    return x;
  }
};

namespace ad_detail {
// r.gradient = a.gradient * fa + b.gradient * fb (an absent gradient is 0).
inline void combine(Ad& r, const Ad& a, const Ival& fa, const Ad* b, const Ival* fb) {
  r.has_gradient = a.has_gradient && (b == nullptr || b->has_gradient);
  if (!r.has_gradient) return;
  const std::size_t n = std::max(a.gradient.size(), b ? b->gradient.size() : 0);
  r.gradient.assign(n, Ival(0));
  for (std::size_t i = 0; i < n; ++i) {
    if (i < a.gradient.size()) r.gradient[i] = r.gradient[i] + a.gradient[i] * fa;
    if (b && i < b->gradient.size()) r.gradient[i] = r.gradient[i] + b->gradient[i] * *fb;
  }
}
// Chain rule for r = g(a), with `derivative` computing g'(a.value) (may throw: then no gradient).
template <class D>
Ad chain(Ival value, const Ad& a, D derivative) {
  Ad r(value);
  if (a.gradient.empty() && a.has_gradient) return r;
  try {
    const Ival d = derivative(a.value);
    combine(r, a, d, nullptr, nullptr);
  } catch (const IntervalDomainError&) {
    r.has_gradient = false;
  }
  return r;
}
}  // namespace ad_detail

inline Ad operator+(const Ad& a, const Ad& b) {
  Ad r(a.value + b.value);
  const Ival one(1);
  ad_detail::combine(r, a, one, &b, &one);
  return r;
}
inline Ad operator-(const Ad& a, const Ad& b) {
  Ad r(a.value - b.value);
  const Ival one(1), minus(-1);
  ad_detail::combine(r, a, one, &b, &minus);
  return r;
}
inline Ad operator-(const Ad& a) {
  Ad r(-a.value);
  ad_detail::combine(r, a, Ival(-1), nullptr, nullptr);
  return r;
}
inline Ad operator*(const Ad& a, const Ad& b) {
  Ad r(a.value * b.value);
  ad_detail::combine(r, a, b.value, &b, &a.value);
  return r;
}
inline Ad operator/(const Ad& a, const Ad& b) {
  Ad r(a.value / b.value);  // throws if b may vanish
  const Ival inv = Ival(1) / b.value;
  const Ival fb = -(r.value * inv);  // d(a/b)/db = -a/b^2 = -(a/b)(1/b)
  ad_detail::combine(r, a, inv, &b, &fb);
  return r;
}
inline Ad sqr(const Ad& a) {
  return ad_detail::chain(sqr(a.value), a, [](const Ival& v) { return Ival(2) * v; });
}
inline Ad pow(const Ad& a, int n) {
  return ad_detail::chain(pow(a.value, n), a,
                          [n](const Ival& v) { return n == 0 ? Ival(0) : Ival(n) * pow(v, n - 1); });
}
inline Ad sqrt(const Ad& a) {
  const Ival s = sqrt(a.value);
  return ad_detail::chain(s, a, [&s](const Ival&) { return Ival(1) / (Ival(2) * s); });
}
inline Ad sin(const Ad& a) {
  return ad_detail::chain(sin(a.value), a, [](const Ival& v) { return cos(v); });
}
inline Ad cos(const Ad& a) {
  return ad_detail::chain(cos(a.value), a, [](const Ival& v) { return -sin(v); });
}
inline Ad tan(const Ad& a) {
  const Ival t = tan(a.value);
  return ad_detail::chain(t, a, [&t](const Ival&) { return Ival(1) + sqr(t); });
}
inline Ad asin(const Ad& a) {
  return ad_detail::chain(asin(a.value), a,
                          [](const Ival& v) { return Ival(1) / sqrt(Ival(1) - sqr(v)); });
}
inline Ad acos(const Ad& a) {
  return ad_detail::chain(acos(a.value), a,
                          [](const Ival& v) { return -(Ival(1) / sqrt(Ival(1) - sqr(v))); });
}
inline Ad atan(const Ad& a) {
  return ad_detail::chain(atan(a.value), a,
                          [](const Ival& v) { return Ival(1) / (Ival(1) + sqr(v)); });
}
inline Ad exp(const Ad& a) {
  const Ival e = exp(a.value);
  return ad_detail::chain(e, a, [&e](const Ival&) { return e; });
}
inline Ad log(const Ad& a) {
  return ad_detail::chain(log(a.value), a, [](const Ival& v) { return Ival(1) / v; });
}
/// sinc'(t) = (t cos t − sin t)/t² ∈ [−t/3, 0] on [0, 3], since |t cos t − sin t| =
/// |∫₀ᵗ s sin s ds| ≤ t³/3 and t cos t < sin t there.
inline Ad sinc(const Ad& a) {
  return ad_detail::chain(sinc(a.value), a, [](const Ival& v) {
    return Ival(-v.upper() / 3, Rational(0));
  });
}
/// asinc(t) = Σ c_k t^{2k} with 0 < c_k ≤ 1/(2k+1), so 0 ≤ asinc'(t) ≤ t/(1 − t²) on [0, 1).
inline Ad asinc(const Ad& a) {
  return ad_detail::chain(asinc(a.value), a, [](const Ival& v) {
    const Rational hi = v.upper();
    if (hi >= 1) throw IntervalDomainError("asinc derivative unbounded at 1");
    return Ival(Rational(0), hi / (1 - hi * hi));
  });
}

}  // namespace flowcert::certified
