// Unstable manifolds of h_P for weighted (or unweighted) sites in R³, exactly, by a forward sweep
// through the faces of the power diagram — Outflow for weighted sites (thesis Prop. 2.19, lines
// 3074-3078: Um(c) = φ(V(c)), closed; Sec. 2.4.1).
//
// The flow on the relative interior of a power face V(σ) (Prop. 2.1, Lemma 2.6): the driver is
// d(σ) = z(τ*) (Kernel::driver), the closest point of σ to its weighted circumcentre; τ* ⊆ σ. If
// τ* = σ the flow is tangential: points of V(σ) move inside it straight away from d. Otherwise
// they enter the larger face V(τ*) at once and move there away from d. Weighted, a power facet
// can be transversal (its sites' bisector beyond one of them), so Um of a saddle leaves the
// 2-skeleton, which is why unstable_manifold_3.h's Outflow (unweighted) does not apply.
//
// V(σ) is {x : π_p(x) = π_q(x), q ∈ σ; f_s(x) = π_s(x) − π_p(x) ≥ 0, s in the link of σ} (p the
// first site of σ), each f_s affine; its facets are V(σ ∪ {s}). An exact box holding every site
// and power vertex with a margin bounds the unbounded faces; a flow leaving it is reported
// (`unbounded`: ∞ ∈ cl Um(c)) and not followed (beyond the box it never returns).
// The sweep is the one of wrap_unstable.h with the facet functions f in place of barycentric
// coordinates: an item (σ, A), A a convex polytope in V(σ) whose relative interior lies in
// rel int V(σ) (else it moves to the face V(σ ∪ {s}) with f_s ≡ 0 on A), moves to V(τ*); a ray
// d + t(a − d), t ≥ 1, leaves V(τ*) through the facet g it meets first, which needs g(d) > 0; the
// points of A that leave through g are A_g = A ∩ {g(d) f(a) − f(d) g(a) ≥ 0 for every other
// facet function f} (box planes included, so V(τ*) ∩ box is bounded and A_g avoids the horizon),
// and they arrive at X_g = {(g(d) a − g(a) d) / (g(d) − g(a))}. The piece conv(A ∪ ⋃ X_g) is
// emitted; the exit sets of the largest dimension are new items (the others lie in their closure,
// and the flow is continuous, Thm 2.11). If d ∈ A the rays are those through A's facets that
// miss d. Um(c) of c = z(σ): the root piece V(σ) ∩ box (vertices by exact halfspace clipping of
// the box, pruned by the rank of the tight constraints) and an item per facet of it. A stationary
// point (A = {d} with d critical) ends its line. Exact rationals throughout; zero values of a
// facet function at a driver, where they decide an exit, are reported (Assumption 2.17).
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace flowcert {

/// A closed convex piece: the convex hull of `points` (exact), in the closed power face V(face).
struct WeightedUnstablePiece {
  Simplex face;
  std::vector<ExactPoint> points;
};

struct WeightedUnstableManifold3 {
  Simplex critical;  ///< σ with c = z(σ); index = dim σ
  int index = 0;
  ExactPoint location;
  std::vector<WeightedUnstablePiece> pieces;
  bool unbounded = false;   ///< a flow leaves the box: ∞ ∈ cl Um(c)
  bool work_limit = false;  ///< stopped at max_items (incomplete)
  std::size_t items = 0;
  std::vector<std::string> degeneracies;
};

class WeightedOutflow3 {
 public:
  /// Sites in R³, weighted or not (std::invalid_argument otherwise); `complex` their regular
  /// triangulation, `kernel` a kernel on them.
  WeightedOutflow3(const Kernel& kernel, const DelaunayComplex& complex);
  /// Um(c) of the critical simplex `critical` (c = z(σ) ∈ rel int σ ∩ rel int V(σ); std::invalid_argument
  /// if it is not critical).
  WeightedUnstableManifold3 manifold(const Simplex& critical, std::size_t max_items = 100000);
  const std::array<Rational, 3>& box_lo() const { return lo_; }
  const std::array<Rational, 3>& box_hi() const { return hi_; }

  /// f(x) = ⟨normal, x⟩ + constant ≥ 0 on the face; `site` the link site (or −1 − axis·2 − side
  /// for the box planes).
  struct Facet {
    long site;
    ExactPoint normal;
    Rational constant;
    Rational operator()(const ExactPoint& x) const {
      Rational v = constant;
      for (std::size_t a = 0; a < 3; ++a) v += normal[a] * x[a];
      return v;
    }
  };

 private:
  const std::vector<Facet>& facets(const Simplex& sigma);
  std::vector<Facet> equalities(const Simplex& sigma) const;  // π_q − π_p, q ∈ σ \ {p}
  Facet difference(SiteId p, SiteId s) const;
  const Kernel& kernel_;
  const DelaunayComplex& complex_;
  std::array<Rational, 3> lo_, hi_;
  std::map<Simplex, std::vector<Facet>> facets_;
};

/// Whether x lies in the closed piece (the hull of its points; exact).
bool weighted_piece_contains(const WeightedUnstablePiece& piece, const ExactPoint& x);

}  // namespace flowcert
