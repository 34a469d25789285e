// The cone envelopes of Sec. 4.1.1 (thesis.txt lines 4568-4766), shared by lem-4.5, thm-4.6 and
// cor-4.7: ∇ = ⋃ O_p, ∆ = ⋃ M_p (O_p = cone(p, n⁺_p, θ, f(p) cos θ), M_p with n⁻_p, θ = π/2 − 1.1ε,
// line 4630), the outer envelope Σ_O = {x ∈ ∇ : the segment x x̂ has no point of ∇ in its relative
// interior}, Σ_M likewise with ∆, and the cone neighbourhood Σ^O_M, the closed volume between them
// (lines 4758-4760).
//
// Fibre description. Each cone lies in the medial ball tangent to Σ at p on its side (Lemma 4.2's
// proof: O_p is tangent to B(c, f(p) sin θ) and ‖x − p‖ ≤ f(p) cos θ puts it in B(c, f(p))), so ∇
// lies outside int S and ∆ inside S. On the normal fibre y + λn(y) of y ∈ Σ every point with
// 0 ≤ λ < f(y) has closest point y (reconstruction_guarantees.h), so the points of Σ_O over y are
// exactly the first point y + λ*_O(y)n(y) of ∇ on the fibre (λ*_O > 0), and Σ_M's the first point
// y − λ*_M(y)n(y) of ∆. With s(x) the signed distance (positive outside S):
//   x ∈ Σ^O_M  iff  −λ*_M(x̂) ≤ s(x) ≤ λ*_O(x̂);
//   x in the unbounded component of R³∖Σ_O  iff  s(x) > λ*_O(x̂);
//   x in the bounded component of R³∖Σ_M    iff  s(x) < −λ*_M(x̂),
// once Σ_O, Σ_M are the graphs of λ*_O, λ*_M over Σ (what lem-4.5 measures on the fibres: every
// fibre hits, within the reach). Σ connected; a point on the medial axis is located from the
// closest point the ground truth reports.
//
// The first hit, certified. For a cone with apex p (the sample point; P ⊂ Σ up to rounding), axis
// ±n_p and reach f(p) cos θ (n_p, f(p) at p̂), the fibre meets the infinite double cone where the
// exact quadratic of line_cone_quadratic vanishes (enclosures: cos θ is transcendental); a root is
// a hit when it lies in the searched range, on the cone's nappe, and within the reach. A root whose
// range, nappe or reach test the enclosures do not decide (a hit on the boundary circle, a
// tangency, the fibre nearly along a generator) is "uncertain"; the result is undecided when an
// uncertain root could precede the certain hits, and never guessed. λ* is the minimum over the
// certain hits (the minimum of enclosures encloses the minimum; which cone realises it is reported
// only when the hits are ordered). Candidate cones: those whose apex lies within L + r_max of y, L
// the searched length and r_max the largest reach — every cone meeting the segment (PointGrid box
// query, padded far beyond the doubles' rounding: a filter that only discards).
#pragma once

#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/proofs/checks/chapter4_local.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flowcert::checks {

/// A normal fibre of Σ: y ∈ Σ (an enclosure), the outward unit normal n(y), f(y).
struct Fibre {
  std::vector<Ival> y, normal;
  Ival f;
};

/// The first point of ∇ (side +1: y + λn, λ > 0) or of ∆ (side −1: y − λn) on a fibre.
struct FirstHit {
  enum class Kind { Hit, None, Undecided };
  Kind kind = Kind::Undecided;
  Ival lambda;                 ///< Hit: λ*, enclosed
  Rational searched;           ///< the fibre was searched for 0 < λ ≤ searched (None: no hit there)
  std::optional<SiteId> site;  ///< Hit: the cone realising λ* when the hits are ordered
  std::size_t candidates = 0;  ///< cones examined
  std::string why;             ///< Undecided: the reason
};

/// Where a rational point lies with respect to the envelopes.
struct EnvelopePosition {
  enum class Kind { Within, BeyondOuter, BeyondInner, Undecided };
  Kind kind = Kind::Undecided;
  GroundTruth truth;
  int side = 0;  ///< +1 outside S, −1 inside, 0 on Σ
  FirstHit hit;  ///< the envelope on x's side over x̂ (unset on Σ)
  Ival ratio;    ///< s(x)/λ*(x̂) (0 on Σ; beyond every cone point: s(x) over that distance)
  std::string why;
};

class ConeEnvelope {
 public:
  explicit ConeEnvelope(SampleContext& sample);

  /// The fibre over an enclosure y ⊂ Σ: n(y) = ∇F/‖∇F‖; f(y) from the ground truth at the rational
  /// z = midpoint(y) (so a doctored surface's f is used consistently): f is 1-Lipschitz and
  /// ‖y − ẑ‖ ≤ ‖y − z‖ + s(z) ≤ 2 sup‖y − z‖, so f(y) ∈ f(ẑ) ± 2e, e = sup‖y − z‖.
  Fibre fibre_at(const std::vector<Ival>& y) const;
  /// The fibre over x̂ of a ground truth (f = f(x̂) as reported).
  Fibre fibre_of(const GroundTruth& truth) const;

  /// λ* searched in (0, limit].
  FirstHit first_hit_within(const Fibre& fibre, int side, const Rational& limit) const;
  /// λ*: searched first in (0, L₁], L₁ = max(at_least, 4ε²f(y)) (capped at the reach), then, if
  /// no cone is hit there, in the whole reach (0, inf f(y)]. None: no hit within the reach.
  FirstHit first_hit(const Fibre& fibre, int side, const Rational& at_least = Rational(0)) const;

  /// Locates a rational point: Within Σ^O_M (strictly between the envelopes or on Σ), beyond
  /// Σ_O (unbounded component), beyond Σ_M (bounded component), or undecided (on an envelope up
  /// to the enclosures, an undecided first hit, no envelope point within the reach). A point
  /// farther from Σ than every cone point — s(x) > max_p (f(p) cos θ + s(p)), s 1-Lipschitz — is
  /// beyond without a fibre computation (deep points have poorly conditioned x̂, e.g. near the
  /// sphere's centre, and would need every cone as a candidate); the ratio is then s(x)/that bound.
  EnvelopePosition locate(const ExactPoint& x) const;

  const Rational& eps() const { return eps_; }
  const SampleContext& sample() const { return *sample_; }

 private:
  struct Cone {
    std::vector<Ival> apex, normal;
    Ival reach2;  ///< (f(p) cos θ)²
  };
  const SampleContext* sample_;
  Rational eps_;
  Ival cos2_, four_eps2_;
  std::vector<Cone> cones_;
  PointGrid grid_{std::vector<std::vector<double>>{}};
  double reach_max_ = 0, pad_ = 0;
  Rational depth_bound_ = 0;  ///< max over p of f(p) cos θ + s(p): every point of ∇ ∪ ∆ is within it of Σ
};

/// The envelope's hits on a certified fibre set of Σ (surface_grid), computed once per sample
/// (SampleContext::shared_result) and shared by lem-4.5, thm-4.6 and cor-4.7.
struct EnvelopeFibre {
  Fibre fibre;
  FirstHit outer, inner;
};
struct EnvelopeFibres {
  std::vector<EnvelopeFibre> fibres;
  double seconds = 0;
};
/// The sample's ConeEnvelope (cached).
const ConeEnvelope& sample_cone_envelope(SampleContext& sample);
/// About 3000 fibres of Σ (2D and 3D), cached.
const EnvelopeFibres& sample_envelope_fibres(SampleContext& sample);

/// Thm 4.6 "Reconstruct's output lies in Σ^O_M" at the exact vertices, edge midpoints and
/// centroids of `output`: s(x)/λ*(x̂) ≤ 1 on x's side (x on Σ: 0). A vertex that is a sample point
/// is on Σ by the hypothesis P ⊂ Σ (its fibre would run through its own cone's apex, a tangency the
/// enclosures cannot decide) and holds with value 0. A point on an envelope up to the
/// enclosures is an undecided instance; one whose first hit is undecided is skipped and counted.
void judge_output_in_cone_neighbourhood(const topology::SimplicialComplex& output, const ConeEnvelope& envelope,
                                        InstanceTally& tally);

/// lem-4.5: applies the doctor set by tamper_lemma_4_5_line, if any.
void apply_lemma_4_5_doctor(FlowLine& line, const ExactPoint& x);

}  // namespace flowcert::checks
