// The torus of revolution about the z axis with core radius R and tube radius r, R > r > 0:
// X(θ, φ) = ((R + r cos φ) cos θ, (R + r cos φ) sin θ, r sin φ),
// F(x) = (‖x‖² + R² − r²)² − 4R²(x² + y²).
//
// Medial axis (derivation). Write a point in its meridian half-plane as (ρ, z), ρ = √(x²+y²),
// and c = (R, 0) the core point of that half-plane. The tube meets the half-plane in the circle
// of radius r about c, so among the points of that meridian the closest one is c + r(q − c)/‖q − c‖;
// points of other meridians are farther (the distance from q to the core point at angle θ' grows
// with |θ − θ'|). Hence x̂ is unique unless q = c (x on the core circle: the whole tube circle is
// closest) or ρ = 0 (x on the z axis: a whole parallel circle is closest). So the inner medial
// axis is the core circle, the outer one the z axis, and
//   f(y) = dist(y, M) = min(r, ρ(y)) = min(r, R + r cos φ),   f₀ = min(r, R − r).
// Medial balls: inside, x̌ = R(x, y, 0)/ρ (core point), µ = r. Outside, the outward normal
// n = (cos φ cos θ, cos φ sin θ, sin φ) meets the axis iff cos φ < 0 (⇔ ρ(x) < R), at
// x̌ = (0, 0, −R tan φ) with µ = (R + r cos φ)/(−cos φ); for cos φ ≥ 0 the tangent plane
// separates x from Σ and x̌ is at infinity.
#pragma once

#include "flowcert/proofs/surfaces/surface_impl.h"

namespace flowcert::surfaces {

class Torus : public ParametricSurface<Torus> {
 public:
  Torus(const Rational& R, const Rational& r);

  std::string name() const override { return "torus"; }
  std::string spec() const override;
  int dimension() const override { return 3; }
  std::vector<ParamBox> parameter_domain() const override;
  std::optional<std::vector<Rational>> exact_point_near(int patch, const double* u) const override;
  Ival medial_distance(const std::vector<Rational>& z) const override;
  Ival feature_size_over(const ParamBox& box) const override;
  double feature_size_double(int patch, const double* u) const override;
  Ival min_feature_size() const override;
  GroundTruth ground_truth(const std::vector<Rational>& x) const override;
  /// Inside S only: x̌ = R·(x₁, x₂, 0)/ρ(x) on the core circle and µ = r (ρ the distance from the axis).
  std::optional<CGAL::Sign> medial_sphere_side(const std::vector<Rational>& x,
                                               const std::vector<Rational>& a) const override;
  /// Inside S with R ≥ 2r: zero, as µ = r and f(x̂) = min(r, ρ(x̂)) with ρ(x̂) ≥ R − r ≥ r.
  std::optional<CGAL::Sign> medial_radius_excess(const std::vector<Rational>& x) const override;
  Betti betti_surface() const override { return {1, 2, 1}; }
  Betti betti_inner_shape() const override { return {1, 1, 0}; }

  const Rational& R() const { return R_; }
  const Rational& r() const { return r_; }

  template <class T>
  std::array<T, 3> eval(int, const T* u) const {
    using std::cos;
    using std::sin;
    const T rho = constant<T>(R_) + constant<T>(r_) * cos(u[1]);
    return {rho * cos(u[0]), rho * sin(u[0]), constant<T>(r_) * sin(u[1])};
  }
  template <class T>
  T implicit_t(const T* x) const {
    const T s = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + constant<T>(R_ * R_ - r_ * r_);
    return s * s - constant<T>(4 * R_ * R_) * (x[0] * x[0] + x[1] * x[1]);
  }
  Rational implicit_exact(const std::vector<Rational>& x) const;

 private:
  Rational R_, r_;
};

}  // namespace flowcert::surfaces
