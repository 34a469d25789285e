// Shared by thm-4.1 and thm-4.19 (thesis.txt lines 4551-4567, 5605-5661): the guarantees of
// Reconstruct's output Σ̃ in R³, measured on a given complex against a given surface and ε, so
// that the checks run them on a sample's Σ̃ and the tests on doctored complexes.
//
//  • topology (Thm 4.1 (3), Thm 4.19): Σ̃ a closed 2-manifold — every edge in exactly two
//    triangles, every vertex link a single cycle (algorithms/topology/surface_topology.h) —,
//    orientable, with Σ's Betti numbers over Z/2 and Z/3 and, for connected Σ, Σ's genus. By the
//    classification of closed surfaces a connected closed orientable surface is determined up to
//    homeomorphism by its genus, so for connected Σ these instances decide "Σ̃ ≅ Σ". For several
//    components equal (b0, b1, b2) is only a necessary condition (genera 1 + 1 and 2 + 0 give the
//    same b1); the genus of each component of Σ̃ is reported.
//  • the closest-point map ζ: Σ̃ → Σ, x ↦ x̂, one-to-one and onto (the proof of Thm 4.19, lines
//    5611-5661), on exact fibres: a rational y ∈ Σ with a rational normal direction n
//    (proofs/surfaces/rational_fibres.h) and the segment y ± λn, λ rational with λ‖n‖ < f(y)
//    certified. Every x = y + t·n/‖n‖ with |t| < f(y) has x̂ = y: the medial balls tangent to Σ at
//    y (one on each side) have radius ≥ f(y), since their centres lie on the medial axis; the
//    closed ball B(x, |t|) lies in the open medial ball on x's side except for the point y, so Σ
//    meets it only in y. Hence ζ⁻¹(y) ∩ segment = Σ̃ ∩ segment and ζ one-to-one gives at most one
//    crossing. Conversely, by (1) of Thm 4.1 (Σ̃ ⊂ Σ_{3ε²}) a point x of Σ̃ with x̂ = y has
//    s(x) ≤ 3ε² f(y); when the segment is longer than that (certified; 3ε² < 1 for ε < 0.577),
//    onto gives at least one crossing. The crossings are counted exactly: rational orientation
//    predicates (kernel/filtered_geometry_3.h) on the triangles whose bounding boxes (doubles,
//    padded: a filter that only discards) meet the segment's. A segment through an edge or a
//    vertex of Σ̃, or with an end on a nearby triangle's plane, is skipped and counted as
//    degenerate — never guessed.
//  • Thm 4.1 (1): s(x) ≤ 3ε² f(x̂) at the exact vertices, edge midpoints and centroids of Σ̃'s
//    triangles (certified enclosures; straddling → undecided). Evidence on finitely many points
//    of each triangle, not a proof of the inclusion; a point outside is a counterexample.
//  • Thm 4.1 (2): the acute angle between the normal of each triangle pqr of Σ̃ with p ∈ P and
//    n_p. "O(ε)" names no constant, so nothing decides it: the maximum angle and angle/ε are
//    reported (lem-4.10 decides the thesis's explicit bound on patch triangles).
#pragma once

#include "flowcert/algorithms/complex/saddle_poset_3.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flowcert::checks {

/// Fibres per run: a few hundred per component of the torus at the sampled ε's (milliseconds).
constexpr std::size_t kClosestPointFibres = 2000;

/// A sample point p with n_p (the normal of Σ at p̂: double samples lie off Σ by rounding).
struct SiteNormal {
  ExactPoint position;
  std::vector<Ival> normal;
};

/// What the Thm 4.1 / 4.19 judgements read.
struct ReconstructionEvidence {
  const topology::SimplicialComplex* surface = nullptr;  ///< Σ̃, with exact vertex positions
  const surfaces::Surface* truth = nullptr;              ///< Σ (ground truth)
  Rational eps;                                           ///< ε of the statement (certified epsilon_upper)
  std::vector<SiteNormal> sites;                          ///< P with normals (Thm 4.1 (2))
  std::size_t fibres = kClosestPointFibres;
};

/// Turns the main tally into the verdict's status (a sample's finish_verdict, which reports an
/// unmet general-position hypothesis as `degenerate`; InstanceTally::finish by default).
using FinishVerdict = std::function<void(Verdict&, const InstanceTally&)>;

/// Thm 4.19 on `evidence`: the main tally is the topology, measured.zeta_fibres the fibres.
/// `v` carries the identity and the hypotheses (none: the conclusions alone are judged).
Verdict judge_theorem_4_19(Verdict v, const ReconstructionEvidence& evidence, const FinishVerdict& finish = {});

/// Thm 4.1 on `evidence`: the main tally is (1) as max s/(ε² f) ≤ 3; measured.part3_topology and
/// measured.part3_zeta_fibres are (3) (secondary: they can make it `violated`); measured.part2_normals
/// is reported only.
Verdict judge_theorem_4_1(Verdict v, const ReconstructionEvidence& evidence, const FinishVerdict& finish = {});

/// The instances "closed orientable 2-manifold with Σ's Betti numbers (and genus)" into `tally`,
/// the complex's invariants into `measured`.
void judge_surface_topology(const topology::SimplicialComplex& surface, const surfaces::Betti& betti_of_sigma,
                            InstanceTally& tally, nlohmann::json& measured);

/// Counts the crossings of Σ̃ on the exact fibres of `truth` (instances: count = 1). Returns
/// false, with measured.measured = false, when the surface has no exact fibres.
bool judge_closest_point_fibres(const topology::SimplicialComplex& surface, const surfaces::Surface& truth,
                                const Rational& eps, std::size_t count, InstanceTally& tally, nlohmann::json& measured);

/// Thm 4.1 (1) at the vertices, edge midpoints and centroids of the triangles: s(x)/(ε² f(x̂)) ≤ 3.
void judge_tubular_neighbourhood(const topology::SimplicialComplex& surface, const surfaces::Surface& truth,
                                 const Rational& eps, InstanceTally& tally);

/// Thm 4.1 (2): max acute ∠(n_pqr, n_p) over triangles with a vertex p ∈ P, in degrees and / ε.
nlohmann::json measure_triangle_normals(const topology::SimplicialComplex& surface, const std::vector<SiteNormal>& sites,
                                        const Rational& eps);

/// Σ̃ of a sample in R³ from the ground-truth inner medial axis critical points (as thm-5.3 takes
/// the core's): the saddle poset (algorithms/complex/saddle_poset_3.h, cofaces of every non-surface
/// 1-saddle), then reconstruct_3. nullopt with `why` when the classes are undecided or Outflow
/// stopped at its work limit (Σ̃ not determined).
struct SampleSigmaTilde {
  std::optional<topology::SimplicialComplex> surface;
  std::string why_not;
  std::size_t inner_critical_points = 0;
  std::vector<std::string> inconsistencies;
};
/// Computed once per sample (SampleContext::shared_result), shared by thm-4.1 and thm-4.19.
const SampleSigmaTilde& sample_sigma_tilde_3(SampleContext& sample);
/// The sample's saddle poset (algorithms/complex/saddle_poset_3.h) with the cofaces of every non-surface
/// 1-saddle (ground-truth classes), computed once; Σ̃ and thm-4.23 in R³ read it.
const SaddlePoset3& sample_saddle_poset_3(SampleContext& sample);

/// The hypotheses of Thm 4.1 (and so of Thm 4.19), measured on the sample: Σ known, P unweighted
/// in R³, ε < 0.01 and δ/ε ≥ 1/3 (the "in particular" of line 4567; ε = certified epsilon_upper,
/// δ = certified delta_lower, so the certified ratio is a lower bound), P ⊂ Σ, general position,
/// classes decided. (chapter45_hypotheses' ε ≤ 0.14 is implied by ε < 0.01.)
void theorem_4_1_hypotheses(Verdict& v, SampleContext& sample);

/// The sample's sites with n_p.
std::vector<SiteNormal> site_normals(SampleContext& sample);

/// Runs `judge` on the sample's Σ̃ (or finishes v without measuring when it cannot be built).
Verdict run_reconstruction_check(const Check& check, SampleContext& sample,
                                 Verdict (*judge)(Verdict, const ReconstructionEvidence&, const FinishVerdict&));

}  // namespace flowcert::checks
