// Theorem 4.1 (thesis.txt lines 4551-4567): "For any 0 < ρ < 1 there exists ε0 such that given an
// (ε, δ)-sample P from a smooth closed surface Σ, where ε < ε0 and δ/ε ≥ ρ, the algorithm
// Reconstruct outputs a sub-complex Σ̃ of the flow complex of P with the following properties:
//   (1) Σ̃ is contained in the tubular neighborhood Σ_{3ε²}.
//   (2) The normal to every triangle pqr in Σ̃, with p ∈ P, forms an angle of O(ε) with the
//       normal to Σ at p, n_p.
//   (3) Σ̃ is homeomorphic to Σ.
// In particular these claims hold for ρ ≥ 1/3 and ε0 ≤ 0.01."
//
// Hypotheses: the "in particular" — ε < 0.01, δ/ε ≥ 1/3 (certified epsilon_upper, delta_lower),
// P ⊂ Σ, general position (reconstruction_guarantees.h). Unmet on every feasible sample, so the
// verdict is hypothesis-unmet; the conclusions are measured on Σ̃ from the ground-truth inner
// medial axis critical points:
//   (1) decided: s(x) ≤ 3ε² f(x̂) at the exact vertices, edge midpoints and centroids of every
//       triangle (main tally, as s/(ε² f) ≤ 3; an enclosure straddling 3 is undecided);
//   (3) decided as in thm-4.19: closed orientable 2-manifold with Σ's Betti numbers and genus
//       (measured.part3_topology), ζ one-to-one and onto on exact normal fibres
//       (measured.part3_zeta_fibres); both can make the verdict `violated`;
//   (2) not decidable — O(ε) names no constant: the largest acute angle between a triangle's
//       normal and n_p at its sample vertices, and that angle (radians) / ε, are reported in
//       measured.part2_normals (lem-4.10 decides the explicit bound of Lemma 4.10).
#include "flowcert/proofs/checks/reconstruction_guarantees.h"

namespace flowcert::checks {

Check theorem_4_1() {
  Check c;
  c.id = "thm-4.1";
  c.reference = "Theorem 4.1";
  c.lines = "4551-4567";
  c.statement = "ε < ε0 = 0.01, δ/ε ≥ ρ = 1/3: Reconstruct's Σ̃ (1) ⊂ Σ_{3ε²}, (2) triangle normals at p ∈ P within O(ε) "
                "of n_p, (3) homeomorphic to Σ";
  c.measures = "R³ unweighted: Σ̃ from the ground-truth inner critical points; (1) s ≤ 3ε² f at triangles' vertices, edge "
               "midpoints, centroids; (3) as thm-4.19; (2) max angle and angle/ε reported, not decided";
  c.run = [c](SampleContext& s) { return run_reconstruction_check(c, s, &judge_theorem_4_1); };
  return c;
}

}  // namespace flowcert::checks
