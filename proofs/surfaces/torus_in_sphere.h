// A two-component surface: the torus T(R, r) of torus.h inside the sphere of radius Rs about the
// origin, Σ = T ∪ Σ₀, R > r > 0, Rs > R + r (so the sphere encloses the torus; nothing else is
// needed below). Thesis Sec. 6.2 (thesis.txt ~line 7139) simulates the minimum at infinity with
// such an enclosing sampled sphere; Sec. 3.4 (line 4434) handles multi-component surfaces.
//
// Inside and outside. R³ ∖ Σ has three components: the open solid torus V, the region
// between W = {‖x‖ < Rs} ∖ cl V and the exterior E = {‖x‖ > Rs}. The thesis (line 4443) calls a
// component inner when a generic path from it to infinity crosses Σ an odd number of times:
// W (one crossing) is the inner shape S; V (two) and E (none) form S*. So
//   F(x) = F_T(x)·(‖x‖² − Rs²)   (F_T the torus's quartic)
// is negative exactly on S, its gradient points into V on the torus and outwards on the sphere
// (the normal n⁺ towards S*), Betti(Σ) = (2, 2, 2) and S ≃ S¹ ∨ S²: Betti(S) = (1, 1, 1)
// (Alexander duality on S³ for V ∪ {∞}).
//
// Medial axis (derivation; docs/surfaces.md has the figure-free version). Work in the meridian
// half-plane (ρ, z), ρ = √(x² + y²) ≥ 0, c = (R, 0) the core point of that half-plane, and
// L = Rs + r. Distances: to the torus |‖q − c‖ − r| (torus.h), to the sphere |Rs − ‖q‖|.
//  * V: a segment from q ∈ V to the sphere leaves V through the torus first, so the torus is
//    always closer: M(V) = the core circle, x̌ = core point, µ = r (as for the torus alone).
//  * E: likewise the sphere is always closer and its closest point q·Rs/‖q‖ is unique, so
//    M(E) = ∅ and x̌ is at infinity (the tangent plane of the sphere separates q from Σ).
//  * W: the torus is closer iff Rs − ‖q‖ > ‖q − c‖ − r, i.e. ‖q‖ + ‖q − c‖ < L: q lies inside
//    the ellipse 𝓔 with foci O and c and semi-axes a = L/2, b = √(L² − R²)/2, centred (R/2, 0).
//    Points of 𝓔 with ρ ≥ 0 are equidistant from both components (and lie in W: ‖q‖ ≥ Rs would
//    give ‖q − c‖ ≤ r, so ‖q‖ ≤ R + r < Rs). Strictly inside, the torus's closest point is unique
//    unless ρ = 0 (a whole parallel circle); strictly outside, the sphere's is (q ≠ O, since
//    O is inside 𝓔). So M(S) = M(W) = (𝓔 ∩ {ρ ≥ 0} revolved: a closed surface through the
//    poles (0, ±z*), z* = (L² − R²)/(2L) = b²/a) ∪ (the axis segment |z| ≤ z*).
//  The inner medial axis is therefore 𝓔-surface ∪ axis segment (≃ S² ∨ S¹ ≃ S, Theorem 1.11), and
//  the outer one is the core circle (the solid torus lies in S* here).
// Medial balls in W. From a sphere point x̂ = Rs·u the inward ray (Rs − t)u keeps x̂ as closest
// point until it meets 𝓔 (the torus distance minus t is non-increasing): with cos α = ρ/‖q‖,
//   x̌ = σ·u,  σ = (L² − R²)/(2(L − R cos α))   (𝓔 in polar form about the focus O),
// µ = Rs − σ, m = ‖x‖ − σ. From a torus point x̂ = c + r·v, v = (cos φ, sin φ), the ray c + w·v
// (w ≥ r) keeps x̂ until it meets 𝓔, at w_𝓔 = (L² − R²)/(2(L + R cos φ)) (polar form about the
// focus c; w_𝓔 ≥ (L − R)/2 > r), or the axis, at w_axis = −R/cos φ when cos φ < 0, whichever
// comes first: w = min(w_𝓔, w_axis), x̌ = c + w·v, µ = w − r, m = w − ‖x − c‖. (The two agree at
// the poles, where 𝓔 meets the axis, so the min needs no decision.)
// Feature size. For q with ρ ≥ 0, dist(q, 𝓔-arc ∪ segment) = min(dist(q, 𝓔), dist(q, segment))
// with 𝓔 the *whole* ellipse: if the ellipse point nearest q has ρ < 0, then q is inside 𝓔
// (outside, Eberly's x̂ = a²X/(a² + λ) with λ > 0 shrinks |X|), that point has |z| < z*, and it is
// farther than the segment (Δρ > ρ(q), |Δz| > |z(q)| − z*). A surface of revolution is nearest
// within the meridian half-plane, so
//   f(y) = dist(y, M) = min(‖y − c‖, dist((ρ, z), axis segment), dist((ρ − R/2, z), 𝓔)),
// and f₀ = min(r, R − r, (Rs − R − r)/2): the radius function dist(m, Σ) over M is r on the core,
// ≥ R − r on the segment (at its midpoint), and Rs − ‖m‖ ≥ Rs − (R/2 + a) on 𝓔 (the far vertex).
#pragma once

#include "flowcert/proofs/surfaces/torus.h"

namespace flowcert::surfaces {

class TorusInSphere : public ParametricSurface<TorusInSphere> {
 public:
  TorusInSphere(const Rational& R, const Rational& r, const Rational& Rs);

  std::string name() const override { return "torus-in-sphere"; }
  std::string spec() const override;
  int dimension() const override { return 3; }
  /// Patch 0: the torus (θ, φ) as in torus.h; patch 1: the sphere Rs(cos φ cos θ, cos φ sin θ,
  /// sin φ), |φ| ≤ π/2.
  std::vector<ParamBox> parameter_domain() const override;
  std::optional<std::vector<Rational>> exact_point_near(int patch, const double* u) const override;
  Ival medial_distance(const std::vector<Rational>& z) const override;
  /// The same formula in doubles (sampler density and brute-force estimates only).
  double medial_distance_double(const double* z) const;
  /// M is invariant under rotations about the z axis, and so is f: f(X(box)) = f(X({0} × [φ])),
  /// enclosed by the 1-Lipschitz bound on that meridian arc (shorter than the box's diameter).
  Ival feature_size_over(const ParamBox& box) const override;
  double feature_size_double(int patch, const double* u) const override;
  Ival min_feature_size() const override;
  GroundTruth ground_truth(const std::vector<Rational>& x) const override;
  Betti betti_surface() const override { return {2, 2, 2}; }
  Betti betti_inner_shape() const override { return {1, 1, 1}; }

  const Rational& R() const { return torus_.R(); }
  const Rational& r() const { return torus_.r(); }
  const Rational& Rs() const { return Rs_; }
  /// The medial ellipse 𝓔 in the meridian half-plane: centre (R/2, 0), semi-axes a (along ρ),
  /// b = √b2 (along z), and the height z* = b²/a of the poles where it meets the axis.
  const Rational& ellipse_a() const { return a_; }
  const Rational& ellipse_b2() const { return b2_; }
  const Rational& pole_height() const { return zstar_; }
  /// Sign of ‖q‖ + ‖q − c‖ − (Rs + r) (outside / on / inside 𝓔), decided exactly.
  int ellipse_side(const std::vector<Rational>& x) const;

  template <class T>
  std::array<T, 3> eval(int patch, const T* u) const {
    using std::cos;
    using std::sin;
    if (patch == 0) return torus_.eval(0, u);
    const T c = cos(u[1]), rs = constant<T>(Rs_);
    return {rs * c * cos(u[0]), rs * c * sin(u[0]), rs * sin(u[1])};
  }
  template <class T>
  T implicit_t(const T* x) const {
    const T n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    return torus_.implicit_t(x) * (n2 - constant<T>(Rs_ * Rs_));
  }
  Rational implicit_exact(const std::vector<Rational>& x) const;

 private:
  /// dist((X, Z), 𝓔) for the centred ellipse, X an enclosure, Z exact.
  Ival ellipse_distance(const Ival& X, const Rational& Z) const;
  GroundTruth torus_side(const std::vector<Rational>& x, GroundTruth g) const;

  Torus torus_;
  Rational Rs_, L_, a_, b2_, zstar_;
};

}  // namespace flowcert::surfaces
