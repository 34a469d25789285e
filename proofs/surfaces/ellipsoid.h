// Axis-aligned ellipses and ellipsoids Σ e: Σᵢ xᵢ²/eᵢ² = 1 with semi-axes e (n = 2 or 3):
// circle (r, r), ellipse (a > b), sphere (r, r, r), spheroid (a, a, c), ellipsoid (a > b > c).
// Parametrisation: (a cos t, b sin t); (a cos φ cos θ, b cos φ sin θ, c sin φ).
//
// Closest point (Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
// hyperellipsoid"): x̂ᵢ = eᵢ² qᵢ/(eᵢ² + λ) where λ is the root in (−e_min², ∞) of
//   F(λ) = Σᵢ eᵢ² qᵢ²/(eᵢ² + λ)² − 1,
// strictly decreasing there. Let K = {i : eᵢ = e_min}. If q_K ≠ 0, F → +∞ at −e_min² and the
// root is unique. If q_K = 0, let F_K(λ) be the sum over i ∉ K; F_K(−e_min²) > 0 gives a root
// with x̂_K = 0, = 0 gives λ = −e_min², and < 0 means x is on the medial axis (x̂_K is any
// vector with ‖x̂_K‖² = e_min²·(−F_K(−e_min²)) > 0: a pair or a circle of closest points).
// All these signs are exact rationals; the root is bracketed by exact bisection.
//
// Medial axis (derivation). Inside, along the inward normal n = (x̂ᵢ/eᵢ²) the points
// x̂ − t·n (0 ≤ t < e_min²) have the root λ = −t and, while their K-coordinates are non-zero,
// x̂ as unique closest point; at t = e_min² the K-coordinates vanish. So
//   x̌ᵢ = x̂ᵢ(1 − e_min²/eᵢ²),   µ = e_min²·‖(x̂ᵢ/eᵢ²)‖,
// and the inner medial axis is the "medial ellipsoid" M = {X_K = 0, Σ_{i∉K} Xᵢ²/αᵢ² ≤ 1} with
// αᵢ = (eᵢ² − e_min²)/eᵢ: the segment |X| ≤ (a² − b²)/a of an ellipse, the elliptic disk of an
// ellipsoid in the plane of its two longest axes, a segment (prolate) or disk (oblate) for
// spheroids, the centre for circles and spheres. Σ bounds a convex body, so the outer medial axis
// is empty and x̌ is at infinity outside. f(y) = dist(y, M) (distance to a solid ellipsoid of
// dimension n − |K|, again by exact bisection), and f₀ = e_min²/e_max: every point of M is x̌ of
// some y with radius µ(y) = e_min²‖(yᵢ/eᵢ²)‖ ≥ e_min²·(Σ yᵢ²/eᵢ²)^{1/2}/e_max = e_min²/e_max, with
// equality at the ends of the longest axis, and min_y dist(y, M) = min_{m∈M} dist(m, Σ).
#pragma once

#include "flowcert/proofs/surfaces/surface_impl.h"

namespace flowcert::surfaces {

class Ellipsoid : public ParametricSurface<Ellipsoid> {
 public:
  /// `family` names it (circle, ellipse, sphere, spheroid, ellipsoid); `spec` is canonical.
  Ellipsoid(std::string family, std::string spec, std::vector<Rational> semi_axes);

  std::string name() const override { return family_; }
  std::string spec() const override { return spec_; }
  int dimension() const override { return static_cast<int>(e_.size()); }
  std::vector<ParamBox> parameter_domain() const override;
  std::optional<std::vector<Rational>> exact_point_near(int patch, const double* u) const override;
  Ival medial_distance(const std::vector<Rational>& z) const override;
  Ival min_feature_size() const override;
  double feature_size_double(int patch, const double* u) const override;
  /// dist(z, M) in doubles (sampler density and brute-force estimates only).
  double medial_distance_double(const double* z) const;
  GroundTruth ground_truth(const std::vector<Rational>& x) const override;
  Betti betti_surface() const override {
    return dimension() == 2 ? Betti{1, 1, 0} : Betti{1, 0, 1};
  }
  Betti betti_inner_shape() const override { return {1, 0, 0}; }

  const std::vector<Rational>& semi_axes() const { return e_; }
  /// The semi-axes αᵢ of the medial ellipsoid (0 on the axes in K).
  std::vector<Rational> medial_semi_axes() const { return alpha_; }

  template <class T>
  std::array<T, 3> eval(int, const T* u) const {
    using std::cos;
    using std::sin;
    if (e_.size() == 2) return {constant<T>(e_[0]) * cos(u[0]), constant<T>(e_[1]) * sin(u[0]), T(0)};
    const T c = cos(u[1]);
    return {constant<T>(e_[0]) * c * cos(u[0]), constant<T>(e_[1]) * c * sin(u[0]),
            constant<T>(e_[2]) * sin(u[1])};
  }
  template <class T>
  T implicit_t(const T* x) const {
    T s = constant<T>(Rational(-1));
    for (std::size_t i = 0; i < e_.size(); ++i) s = s + x[i] * x[i] * constant<T>(1 / (e_[i] * e_[i]));
    return s;
  }
  Rational implicit_exact(const std::vector<Rational>& x) const;

 private:
  std::string family_, spec_;
  std::vector<Rational> e_, e2_, alpha_;
  Rational emin2_;
  std::vector<bool> in_k_;
};

/// Brackets the root of Σᵢ cᵢ qᵢ²/(dᵢ + λ)² − 1 (decreasing on [lo, hi]) by exact bisection until
/// hi − lo ≤ 2^−bits·(hi₀ − lo₀); requires the sign at lo ≥ 0 ≥ the sign at hi.
/// Same bracket, found by a double guess certified by two exact signs (bisection as fallback).
void bracket_root(const std::vector<Rational>& c, const std::vector<Rational>& d,
                  const std::vector<Rational>& q, Rational& lo, Rational& hi, int bits);
void bisect_root(const std::vector<Rational>& c, const std::vector<Rational>& d,
                 const std::vector<Rational>& q, Rational& lo, Rational& hi, int bits);

}  // namespace flowcert::surfaces
