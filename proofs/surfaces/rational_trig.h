// Exact points of Σ from a trigonometric parametrisation (issue [3d-checks], item 6).
//
// The families write X(u) once, as a template over the number type (surface_impl.h), using only
// +, −, × of rational constants and cos, sin of the parameters. Evaluated with `TrigRational`,
// cos u and sin u become the coordinates (c, s) of a rational point of the unit circle near the
// angle u (c² + s² = 1 exactly, rational_unit_circle_point), so X lands on a rational point of Σ
// whenever F ∘ X = 0 follows from cos² + sin² = 1 — true of the ellipses, ellipsoids and tori.
// `exact_point_near` (surface.h) still verifies F(p) = 0 exactly: the identity is never assumed.
// Any other operation (a cosine of a computed value, a square root) is refused at run time.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/proofs/surfaces/rational_fibres.h"
#include "flowcert/proofs/surfaces/surface_impl.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace flowcert::surfaces {

/// A rational value; a parameter also carries the rational point (cos, sin) of the circle near
/// its angle, computed once (NaN angle for computed values).
struct TrigRational {
  Rational value;
  double angle = std::numeric_limits<double>::quiet_NaN();
  std::array<Rational, 2> circle_point{};
  TrigRational() = default;
  explicit TrigRational(int v) : value(v) {}
  TrigRational(Rational v, double a) : value(std::move(v)), angle(a) {}
  static TrigRational parameter(double u) {
    TrigRational t(Rational(u), u);
    t.circle_point = rational_unit_circle_point(u);
    return t;
  }
};

inline TrigRational operator+(const TrigRational& a, const TrigRational& b) {
  return {a.value + b.value, std::numeric_limits<double>::quiet_NaN()};
}
inline TrigRational operator-(const TrigRational& a, const TrigRational& b) {
  return {a.value - b.value, std::numeric_limits<double>::quiet_NaN()};
}
inline TrigRational operator-(const TrigRational& a) { return {-a.value, std::numeric_limits<double>::quiet_NaN()}; }
inline TrigRational operator*(const TrigRational& a, const TrigRational& b) {
  return {a.value * b.value, std::numeric_limits<double>::quiet_NaN()};
}

inline const std::array<Rational, 2>& parameter_circle_point(const TrigRational& a) {
  if (std::isnan(a.angle)) throw std::logic_error("TrigRational: cos/sin of a computed value");
  return a.circle_point;
}
inline TrigRational cos(const TrigRational& a) {
  return {parameter_circle_point(a)[0], std::numeric_limits<double>::quiet_NaN()};
}
inline TrigRational sin(const TrigRational& a) {
  return {parameter_circle_point(a)[1], std::numeric_limits<double>::quiet_NaN()};
}

template <>
inline TrigRational constant<TrigRational>(const Rational& q) {
  return {q, std::numeric_limits<double>::quiet_NaN()};
}

/// X(u) of `surface` (a family whose eval<T> is trigonometric) at the rational points of the
/// circle near u's angles; nullopt unless F(X) = 0 exactly.
template <class Family>
std::optional<std::vector<Rational>> trigonometric_exact_point(const Family& surface, int patch, const double* u) {
  TrigRational parameters[2];
  for (int i = 0; i < surface.parameter_dimension(); ++i) parameters[i] = TrigRational::parameter(u[i]);
  const auto X = surface.template eval<TrigRational>(patch, parameters);
  std::vector<Rational> point;
  for (int i = 0; i < surface.dimension(); ++i) point.push_back(X[static_cast<std::size_t>(i)].value);
  if (sgn(surface.implicit(point)) != 0) return std::nullopt;
  return point;
}

}  // namespace flowcert::surfaces
