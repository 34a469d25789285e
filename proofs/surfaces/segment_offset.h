// Offsets of a segment: Σ = {x : dist(x, K) = r} for the core segment K = [−a, a] × {0}ⁿ⁻¹,
// a > 0, r > 0. n = 2: the stadium (two straight sides and two half circles); n = 3: the
// capsule (a cylinder and two hemispherical caps). Both are C^{1,1}, not C²: the curvature
// jumps where a side meets a cap (thesis line 1434 footnote: C^{1,1} suffices).
// F(x) = dist(x, K)² − r² = (x₀ − a)₊² + (−x₀ − a)₊² + Σ_{i≥1} xᵢ² − r²   (C¹, exact on rationals).
//
// Patches (a box never straddles two; the rational half-turn c(t) = −1 + 2/(1 + t²),
// s(t) = 2t/(1 + t²) runs exactly over a quarter turn as t goes from 0 to 1, so every patch
// boundary is an exact parameter value):
//   stadium, t ∈ [−1, 1]: 0 top side (a t, r); 1 right cap (a, 0) + r(c(t), s(t));
//                         2 bottom side (−a t, −r); 3 left cap (−a, 0) − r(c(t), s(t)).
//   capsule, u = (θ, t):  0 cylinder (a t, r cos θ, r sin θ), t ∈ [−1, 1];
//                         1, 2 caps (±(a + r c(t)), r s(t) cos θ, r s(t) sin θ), t ∈ [0, 1].
//
// Medial axis (derivation). Let k(x) be the point of K nearest x (clamp x₀ to [−a, a], zero the
// other coordinates) and d = ‖x − k(x)‖. Σ is the level set d = r of the distance to the convex
// set K, so for x ∉ K the unique closest point of Σ is x̂ = k + r(x − k)/d: every y ∈ Σ has
// ‖x − y‖ ≥ |dist(y, K) − dist(x, K)| = |r − d| (1-Lipschitz), and equality forces equality in
// a triangle inequality through the nearest point of K (k itself, K being convex), i.e. y on
// the ray from k through x at distance r from k. For x ∈ K the whole sphere (circle) of radius r about x meets Σ in at least
// two points at distance r: M(S) = K exactly. The shape S = {d < r} is convex, so the outer
// medial axis is empty and x̌ is at infinity outside. Inside, x̂ − t·n (n the outward normal
// (x − k)/d) has closest point x̂ until t = r, where it reaches k ∈ K: x̌ = k(x), µ = r, m = d.
// Every y ∈ Σ has dist(y, K) = r, so f ≡ r and f₀ = r.
#pragma once

#include "flowcert/proofs/surfaces/surface_impl.h"

namespace flowcert::surfaces {

class SegmentOffset : public ParametricSurface<SegmentOffset> {
 public:
  /// n = 2 (stadium) or 3 (capsule); a, r > 0.
  SegmentOffset(int n, const Rational& a, const Rational& r);

  std::string name() const override { return n_ == 2 ? "stadium" : "capsule"; }
  std::string spec() const override;
  int dimension() const override { return n_; }
  std::vector<ParamBox> parameter_domain() const override;
  Ival medial_distance(const std::vector<Rational>& z) const override;
  Ival feature_size_over(const ParamBox&) const override { return Ival(r_); }
  double feature_size_double(int, const double*) const override { return r_.get_d(); }
  Ival min_feature_size() const override { return Ival(r_); }
  GroundTruth ground_truth(const std::vector<Rational>& x) const override;
  Betti betti_surface() const override { return n_ == 2 ? Betti{1, 1, 0} : Betti{1, 0, 1}; }
  Betti betti_inner_shape() const override { return {1, 0, 0}; }

  const Rational& a() const { return a_; }
  const Rational& r() const { return r_; }
  /// The point of K nearest x (exact).
  std::vector<Rational> nearest_core_point(const std::vector<Rational>& x) const;

  template <class T>
  std::array<T, 3> eval(int patch, const T* u) const {
    using std::cos;
    using std::sin;
    const T a = constant<T>(a_), r = constant<T>(r_);
    if (n_ == 2) {
      const T t = u[0];
      switch (patch) {
        case 0: return {a * t, r, T(0)};
        case 1: return {a + r * half_turn_cos(t), r * half_turn_sin(t), T(0)};
        case 2: return {-(a * t), -r, T(0)};
        default: return {-(a + r * half_turn_cos(t)), -(r * half_turn_sin(t)), T(0)};
      }
    }
    const T theta = u[0], t = u[1];
    if (patch == 0) return {a * t, r * cos(theta), r * sin(theta)};
    const T x0 = a + r * half_turn_cos(t), rho = r * half_turn_sin(t);
    return {patch == 1 ? x0 : -x0, rho * cos(theta), rho * sin(theta)};
  }
  template <class T>
  T implicit_t(const T* x) const {
    const T a = constant<T>(a_);
    T s = positive_part_squared(x[0] - a) + positive_part_squared(-x[0] - a) -
          constant<T>(r_ * r_);
    for (int i = 1; i < n_; ++i) s = s + x[i] * x[i];
    return s;
  }
  Rational implicit_exact(const std::vector<Rational>& x) const;

 private:
  template <class T>
  static T half_turn_cos(const T& t) {
    return constant<T>(Rational(2)) / (constant<T>(Rational(1)) + t * t) - constant<T>(Rational(1));
  }
  template <class T>
  static T half_turn_sin(const T& t) {
    return constant<T>(Rational(2)) * t / (constant<T>(Rational(1)) + t * t);
  }
  /// max(v, 0)²: C¹ with derivative 2·max(v, 0) (monotone, so enclosed by its endpoints).
  static double positive_part_squared(double v) { return v > 0 ? v * v : 0.0; }
  static Ival positive_part_squared(const Ival& v) { return sqr(ival_max(v, Ival(0))); }
  static Ad positive_part_squared(const Ad& v) {
    return certified::ad_detail::chain(sqr(ival_max(v.value, Ival(0))), v,
                                    [](const Ival& w) { return Ival(2) * ival_max(w, Ival(0)); });
  }

  int n_;
  Rational a_, r_;
};

}  // namespace flowcert::surfaces
