// Exact predicates and constructions on simplices of weighted point sets (DESIGN.md, "The
// mathematics the kernel encodes"; thesis Sec. 1.4 and 2.1).
//
// For σ = {p_0..p_k} put u_j = p̃_j − p̃_0 and let G = (⟨u_i, u_j⟩) be its Gram matrix. The
// weighted circumcenter z(σ) = p̃_0 + Σ λ_j u_j is the point of aff σ with equal power to all
// vertices: G λ = b with b_j = ½(‖u_j‖² + w_0 − w_j). With D = det G (> 0 iff σ is not flat) and
// N_j the Cramer numerators of G λ' = 2b, the barycentric coordinates of z(σ) are
//     β_0 = (2D − Σ N_j) / 2D,   β_j = N_j / 2D,
// and for a further site p, with v = p̃ − p̃_0,
//     sign(π_p(z) − π_σ(z)) = sign( D(‖v‖² − w_p + w_0) − Σ_i N_i ⟨u_i, v⟩ ).
// Every sign is evaluated on intervals first, on exact rationals when the interval straddles 0.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/simplex.h"

#include <vector>

namespace flowcert {

/// d(σ) = the closest point of σ to z(σ), lying in rel int of the face τ*(σ) (Prop. 2.1).
struct Driver {
  Simplex face;      ///< τ*(σ); equals σ iff σ is centred
  ExactPoint point;  ///< z(τ*(σ)), exact
};

/// v_Q(x) = 2(x − d_Q(x)) with the data it is made of (thesis eq. (2.1)).
struct GeneralizedGradient {
  std::vector<SiteId> closest_sites;  ///< A_Q(x), sorted
  Rational h;                         ///< h_Q(x) = min_q π_q(x)
  /// dim V_Q(x) = n + 1 − |A_Q(x)| when A_Q(x) is affinely independent (general position).
  int voronoi_face_dimension = 0;
  bool affinely_independent = true;  ///< false: conv A_Q(x) is not a simplex (degenerate)
  Simplex driver_face;               ///< face of conv A_Q(x) whose rel int holds d_Q(x)
  ExactPoint driver;                 ///< d_Q(x)
  ExactPoint vector;                 ///< v_Q(x)
  bool critical() const;             ///< v_Q(x) = 0
};

class Kernel {
 public:
  explicit Kernel(const PointSet& sites, Evaluation evaluation = Evaluation::Filtered);

  const PointSet& sites() const { return sites_; }
  Evaluation evaluation() const { return evaluation_; }
  /// Filter statistics accumulated by this kernel's filtered predicates.
  const FilterStats& stats() const { return stats_; }
  void reset_stats() { stats_ = FilterStats(); }

  /// True iff the vertices of σ are affinely dependent (D = 0): a flat simplex.
  bool is_flat(const Simplex& sigma) const;

  /// Signs of the barycentric coordinates of z(σ) in σ, in vertex order. Requires σ not flat.
  /// All positive: z(σ) ∈ rel int σ; a zero: z(σ) on the relative boundary of σ.
  BarycentricSigns circumcenter_barycentric_signs(const Simplex& sigma) const;

  /// Signs of the barycentric coordinates, in σ, of the orthogonal projection of x onto aff σ.
  BarycentricSigns barycentric_signs(const Simplex& sigma, const ExactPoint& x) const;

  /// The three-valued test of site p against the smallest orthogonal sphere of σ (the sphere
  /// centred at z(σ) orthogonal to all vertices): ON_BOUNDED_SIDE if π_p(z) < π_σ(z) (p is in
  /// conflict: z(σ) ∉ V(σ) side of p), ON_BOUNDARY if equal, ON_UNBOUNDED_SIDE otherwise.
  /// Unweighted, this is p against the smallest circumsphere of σ.
  CGAL::Bounded_side side_of_orthogonal_sphere(const Simplex& sigma, SiteId p) const;

  /// sign⟨ã − õ, b̃ − õ⟩: the angle at `apex` between a and b is acute (+), right (0) or obtuse (−).
  /// Unweighted, apex p is outside / on / inside the diametral sphere of edge ab, and the signs
  /// at the three corners of a triangle are the signs of its circumcenter's barycentric
  /// coordinates. A semi-static double filter (round-off bound 2⁻⁴⁹·Σ|terms|, valid in any
  /// rounding mode) runs before the interval and exact stages.
  CGAL::Sign angle_sign(SiteId a, SiteId apex, SiteId b) const {
    if (plain_doubles_) {
      // Inline semi-static stage on the exact input doubles: each term (a−o)(b−o) carries ≤ 3
      // roundings, the sum ≤ 2 more, so |fl(s) − s| ≤ γ₅/(1−γ₅)·fl(Σ|terms|) < 2⁻⁴⁹·fl(Σ|terms|)
      // with u ≤ 2⁻⁵² in any rounding mode; magnitudes outside [2⁻⁶⁰⁰, 2⁹⁰⁰] go on.
      double sum = 0, magnitude = 0;
      for (int axis = 0; axis < sites_.dimension(); ++axis) {
        const double term = (sites_.approx(a, axis) - sites_.approx(apex, axis)) *
                            (sites_.approx(b, axis) - sites_.approx(apex, axis));
        sum += term;
        magnitude += term < 0 ? -term : term;
      }
      if (magnitude >= 0x1.0p-600 && magnitude <= 0x1.0p+900) {
        const double bound = magnitude * 0x1.0p-49;
        if (sum > bound || sum < -bound) {
          ++stats_.evaluations;
          return sum > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
        }
      }
    }
    return angle_sign_staged(a, apex, b);
  }

  /// z(σ), exact. Requires σ not flat.
  ExactPoint weighted_circumcenter(const Simplex& sigma) const;
  /// π_σ(z(σ)) — the value of h at z(σ) if z(σ) ∈ V(σ).
  Rational circumcenter_power(const Simplex& sigma) const;
  /// An outward-rounded interval holding π_σ(z(σ)) (sets the rounding mode itself). Unweighted
  /// edges, triangles, tetrahedra: R² in closed form (power_kernel.cpp; narrow on slivers); else,
  /// with the Cramer numerators N_j of G λ' = 2b, π_σ(z(σ)) = Σ_j N_j (2b)_j / 4D − w_0. Unbounded
  /// when the denominator's interval reaches 0. A vertex's is −w exactly.
  Interval circumcenter_power_interval(const Simplex& sigma) const;
  /// Exact comparison of π_a(z(a)) with π_b(z(b)) given intervals holding them: disjoint ones decide,
  /// overlapping ones (equal values always overlap) go to exact rationals; `exact_used` (optional)
  /// says which. Evaluation::ExactOnly: always exact.
  CGAL::Comparison_result compare_circumcenter_power(const Simplex& a, const Interval& a_power, const Simplex& b,
                                                     const Interval& b_power, bool* exact_used = nullptr) const;
  /// π_q(x), exact.
  Rational power(SiteId q, const ExactPoint& x) const;

  /// The driver d(σ) and its face τ*(σ). Requires σ not flat.
  Driver driver(const Simplex& sigma) const;

  /// Closest point to x of the convex hull of `sites` (any finite set, e.g. A_Q(x)), and a
  /// smallest face whose relative interior holds it. Exact.
  Driver closest_point_of_hull(const std::vector<SiteId>& sites, const ExactPoint& x) const;

  /// The closest point of conv A to x for every x with equal power to all sites of A (the
  /// Voronoi face of A, e.g. A = A_Q(x)) — closest_point_of_hull(A, x) without x. For an
  /// affinely independent T ⊂ A, x − z(T) ⊥ aff T, so the projection of x onto aff T is z(T), and
  /// 2⟨x − z(T), s̃ − z(T)⟩ = π_s(z(T)) − π_T(z(T)) for s ∈ A; the optimality conditions become
  /// "z(T) ∈ rel int T and no s ∈ A outside T's orthogonal sphere": filtered predicates on the
  /// sites alone (semi-static doubles first) and one exact circumcenter. Same subset order, so
  /// the same face as closest_point_of_hull.
  Driver driver_of_voronoi_face(const std::vector<SiteId>& equidistant) const;
  /// d_Q(x) given A_Q(x) exactly: driver_of_voronoi_face when filtered; Evaluation::ExactOnly keeps
  /// the projection of x (closest_point_of_hull), the eager reference the tests compare with.
  Driver driver_given_closest_sites(const std::vector<SiteId>& closest_sites, const ExactPoint& x) const;
  /// The sites of A that stay equidistant when x moves from the Voronoi face of A along v_Q(x):
  /// argmin over A of ⟨x − q̃, x − d⟩. By the identity above these are the driver face T and the
  /// sites of A on T's orthogonal sphere (ON_BOUNDARY; none in general position), sorted.
  std::vector<SiteId> sites_staying_on_flow(const Simplex& driver_face, const std::vector<SiteId>& equidistant) const;

  /// v_Q(x) at an exact point x, by exact comparison of the powers of all sites (filtered).
  GeneralizedGradient generalized_gradient(const ExactPoint& x) const;

 private:
  CGAL::Sign angle_sign_staged(SiteId a, SiteId apex, SiteId b) const;

  const PointSet& sites_;
  Evaluation evaluation_;
  bool plain_doubles_;  ///< filtered, double input, moderate magnitudes: inline fast paths apply
  mutable FilterStats stats_;
};

}  // namespace flowcert
