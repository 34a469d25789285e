// Shared plumbing for the families: one templated formula per family serves doubles, certified
// intervals and interval derivatives (CRTP), so the parametrisation is written once.
#pragma once

#include "flowcert/proofs/surfaces/surface.h"

#include <cmath>

namespace flowcert::surfaces {

/// A rational constant as the number type T.
template <class T>
T constant(const Rational& q);
template <>
inline double constant<double>(const Rational& q) { return q.get_d(); }
template <>
inline Ival constant<Ival>(const Rational& q) { return Ival(q); }
template <>
inline Ad constant<Ad>(const Rational& q) { return Ad(q); }

/// Derived provides `template <class T> std::array<T, 3> eval(int patch, const T* u) const`
/// (unused trailing coordinates for curves) and `template <class T> T implicit_t(const T* x) const`.
template <class Derived>
class ParametricSurface : public Surface {
 public:
  std::vector<Ival> point(int patch, const std::vector<Ival>& u) const override {
    const auto X = self().template eval<Ival>(patch, u.data());
    return {X.begin(), X.begin() + dimension()};
  }
  std::vector<Ad> point_ad(int patch, const std::vector<Ad>& u) const override {
    const auto X = self().template eval<Ad>(patch, u.data());
    return {X.begin(), X.begin() + dimension()};
  }
  std::array<double, 3> point_double(int patch, const double* u) const override {
    return self().template eval<double>(patch, u);
  }
  Rational implicit(const std::vector<Rational>& x) const override {
    return self().implicit_exact(x);
  }
  Ad implicit_ad(const std::vector<Ad>& x) const override {
    return self().template implicit_t<Ad>(x.data());
  }
  using Surface::point;

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

/// Upper end of parameter ranges: 6.2832 > 2π and 1.5708 > π/2 (the images of the extra
/// parameters lie on Σ too, so covering more than one period is harmless).
constexpr double kTwoPiUpper = 6.2832;
constexpr double kHalfPiUpper = 1.5708;

}  // namespace flowcert::surfaces
