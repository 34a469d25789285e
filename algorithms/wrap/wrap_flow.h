// The flow of h_Q on Del P, combinatorially and exactly (thesis Sec. 6.1, Fig. 6.1; DESIGN.md
// "Wrap").
//
// Q = the Voronoi vertices of P weighted by their squared circumradius, so Vor Q = Del P and every
// Delaunay simplex τ of P is a Voronoi face of Q. For x ∈ rel int τ, A_Q(x) is the vertex set of
// the Voronoi polytope V(τ) of P, and since aff τ ⊥ aff V(τ) meet in z(τ), the driver d_Q(x) is
// the closest point of V(τ) to z(τ), the same for every x ∈ τ. On aff V(τ) the common power of
// the vertices of τ is π_τ(y) = π_τ(z(τ)) + ‖y − z(τ)‖², so d_Q(τ) is the centre of the smallest
// empty sphere through the vertices of τ; it is z(τ*) for the coface τ* ⊇ τ whose dual face holds
// it in its relative interior, and its squared radius α(τ) is the alpha value of τ. Hence, from
// the top dimension down,
//   τ* = τ, α(τ) = R²(τ)                    if z(τ) ∈ V(τ) (no link site inside the smallest
//                                             circumsphere of τ: τ is "Gabriel"),
//   τ* = σ*, α(τ) = min_σ α(σ)              otherwise, σ over the cofacets of τ
// (the minimum of π_τ over V(τ) lies on its boundary ∪ V(σ), where π_τ = π_σ). The flow on τ:
//   centred   τ* = τ and z(τ) ∈ rel int τ: τ holds the critical point z(τ) (same as of h_P);
//   confident τ* = τ, z(τ) ∉ rel int τ: tangential, flow lines move in τ straight away from z(τ);
//   equivocal τ* ≠ τ: transversal, v_Q = 2(x − z(τ*)) has a component normal to τ, and the flow
//             crosses τ into rel int τ* (Prop. 2.4: the sites of A_Q(x) minimising
//             ⟨x − q, x − d⟩ are the vertices of V(τ*)).
// Precedence τ ≺ σ (a flow line leaves rel int τ and at once enters rel int σ):
//   τ equivocal: τ ≺ τ* only;
//   τ tangential (confident, centred, every n-simplex): τ ≺ G for each proper face G of τ with
//             β_j(z(τ)) > 0 for every vertex j ∉ G (β the barycentric coordinates of z(τ) in τ):
//             exactly then points y + s(z(τ) − y), y ∈ rel int G, s > 0 small, lie in rel int τ;
//   ω ≺ τ for every simplex τ on the boundary of conv P (the symbolic minimum at infinity).
// Edelsbrunner's ◁ (Remark after Fig. 6.3) is ≺ with τ or σ equivocal (ω ◁ every hull simplex).
// For a hull simplex V(τ) is unbounded (the Voronoi face of Q⁺, whose extra point at infinity has
// infinite weight); the rule above uses the unbounded face, so the flow never leaves conv P.
//
// Every decision is a sign: the smallest-circumsphere test and barycentric signs are the kernel's
// filtered predicates; α values are compared by certified (outward-rounded) intervals and, when
// the intervals overlap — always so for equal values —, as exact rationals recomputed from the
// simplices, so every comparison has the exact answer. α is stored as neither: alpha() recomputes
// it exactly (the memory of an mpq per simplex made 10⁶ points infeasible). General-position failures are
// reported with their simplices, never broken silently: a link site on the smallest circumsphere
// of a Gabriel simplex (z(τ) on the relative boundary of V(τ); then α(τ) equals the α of a coface,
// CGAL issue #3460), a zero barycentric coordinate of z(τ) of a tangential simplex, and two
// cofacets whose drivers differ but have equal α (the closest point of V(τ) would not be unique:
// cospherical sites). In each case the computation continues with a stated choice (the site on the
// sphere does not count; a zero coordinate makes no precedence; the lower simplex index wins).
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/general_position.h"
#include "flowcert/kernel/power_kernel.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flowcert {

struct WrapSimplexTag {};
/// Index of a Delaunay simplex of P in a WrapFlow (all dimensions; sorted by dimension, then
/// lexicographically by vertex ids).
using WrapSimplexId = StrongId<WrapSimplexTag>;

enum class WrapFlowType : std::uint8_t { Centred, Confident, Equivocal };
std::string to_string(WrapFlowType type);  // "centred" | "confident" | "equivocal"

struct WrapDegeneracy {
  Assumption assumption = Assumption::VoronoiGeneralPosition;  ///< 1.3 or 2.2
  std::vector<Simplex> simplices;  ///< the simplex concerned first, then the others involved
  std::vector<SiteId> sites;       ///< e.g. the link site on the smallest circumsphere
  std::string detail;
};

class WrapFlow {
 public:
  /// The flow of h_Q on Del P for unweighted `sites` (throws std::invalid_argument for weighted
  /// ones). `complex` must be the Delaunay complex of `sites`; `kernel` a kernel on them.
  WrapFlow(const Kernel& kernel, const DelaunayComplex& complex);

  int dimension() const { return dimension_; }
  std::size_t size() const { return simplices_.size(); }
  /// Simplices of dimension d are the ids [first(d), first(d + 1)).
  std::uint32_t first(int d) const { return offsets_[static_cast<std::size_t>(d)]; }
  const Simplex& simplex(WrapSimplexId id) const { return simplices_[id.value()]; }
  std::optional<WrapSimplexId> find(const Simplex& sigma) const;

  WrapFlowType type(WrapSimplexId id) const { return type_[id.value()]; }
  bool tangential(WrapSimplexId id) const { return type(id) != WrapFlowType::Equivocal; }
  /// τ*: the coface whose dual face holds d_Q(τ) = z(τ*) in its relative interior.
  WrapSimplexId driver_face(WrapSimplexId id) const { return WrapSimplexId(driver_[id.value()]); }
  /// α(τ) = π_τ(d_Q(τ)): the squared radius of the smallest empty sphere through τ, exact
  /// (recomputed from τ* on each call).
  Rational alpha(WrapSimplexId id) const;
  /// sign(α(a) − α(b)), exact: certified intervals first, exact rationals when they overlap (the
  /// same filter the construction compares with).
  CGAL::Comparison_result compare_alpha(WrapSimplexId a, WrapSimplexId b) const;
  /// The construction's α comparisons of distinct driver faces, and how many the intervals left
  /// to the exact stage (every comparison of equal α goes there).
  struct AlphaComparisons {
    std::uint64_t total = 0;
    std::uint64_t exact = 0;
  };
  AlphaComparisons alpha_comparisons() const { return alpha_comparisons_; }
  /// d_Q(τ) = z(τ*), exact (computed on demand).
  ExactPoint driver_point(WrapSimplexId id) const;
  /// τ lies in the boundary of conv P: ω ≺ τ.
  bool on_hull(WrapSimplexId id) const { return hull_[id.value()]; }

  /// The simplices σ with τ ≺ σ.
  struct Range {
    const std::uint32_t* first;
    const std::uint32_t* last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };
  Range successors(WrapSimplexId id) const {
    return {successor_.data() + successor_begin_[id.value()], successor_.data() + successor_begin_[id.value() + 1]};
  }
  /// τ ≺ σ (incident simplices only; false otherwise).
  bool precedes(WrapSimplexId tau, WrapSimplexId sigma) const;
  /// Edelsbrunner's τ ◁ σ: τ ≺ σ and the flow on τ or on σ is transversal.
  bool edelsbrunner_precedes(WrapSimplexId tau, WrapSimplexId sigma) const {
    return precedes(tau, sigma) && (!tangential(tau) || !tangential(sigma));
  }

  /// The centred simplices (the critical simplices of h_Q = those of h_P), in id order.
  std::vector<WrapSimplexId> centred() const;
  const std::vector<WrapDegeneracy>& degeneracies() const { return degeneracies_; }
  bool general_position() const { return degeneracies_.empty(); }
  /// Simplices per flow type, per dimension: counts[type][dim].
  std::vector<std::vector<std::size_t>> type_counts() const;

 private:
  int dimension_;
  std::uint32_t site_count_;
  std::vector<Simplex> simplices_;
  std::vector<std::uint32_t> offsets_;     // per dimension, plus the end
  std::vector<std::uint32_t> by_vertex_;   // [d·(site_count_ + 1) + v]: first id of dim d with first vertex ≥ v
  std::vector<WrapFlowType> type_;
  std::vector<std::uint32_t> driver_;
  std::vector<bool> hull_;
  std::vector<std::uint32_t> successor_begin_;
  std::vector<std::uint32_t> successor_;
  AlphaComparisons alpha_comparisons_;
  std::vector<WrapDegeneracy> degeneracies_;
  const Kernel& kernel_;
};

}  // namespace flowcert
