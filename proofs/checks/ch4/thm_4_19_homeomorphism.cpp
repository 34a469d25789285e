// Theorem 4.19 (thesis.txt lines 5605-5606): "Under assumptions of Theorem 4.1, the output Σ̃
// produced by the algorithm Reconstruct is a 2-manifold without boundary and is homeomorphic to Σ."
// Its proof (lines 5607-5661) takes Σ̃ = ∂ ⋃ Sm(c) over the inner medial axis critical points and
// shows that the closest-point map ζ: Σ̃ → Σ, x ↦ x̂, is continuous, one-to-one and onto.
//
// Hypotheses (Thm 4.1, lines 4551-4567, "in particular ... ρ ≥ 1/3 and ε0 ≤ 0.01"): ε < 0.01 and
// δ/ε ≥ 1/3 (certified epsilon_upper and delta_lower), P ⊂ Σ, general position
// (reconstruction_guarantees.h). No feasible sample meets ε < 0.01 (millions of points on the
// torus), so on every sample the verdict is hypothesis-unmet, with the conclusions measured:
//   • Σ̃ from the ground-truth inner medial axis critical points (as thm-5.3 takes the core's) —
//     a closed orientable 2-manifold with Σ's Betti numbers over Z/2, Z/3 and, Σ connected, its
//     genus: by the classification of closed orientable surfaces that is Σ̃ ≅ Σ; for several
//     components only the necessary condition (b0, b1, b2) is decided (main tally);
//   • ζ one-to-one and onto on exact normal fibres of Σ: each must cross Σ̃ exactly once
//     (measured.zeta_fibres; the argument is in reconstruction_guarantees.h). Surfaces without
//     exact fibres report it as not measured.
// Any failed instance is `violated` with its witness (tests/proofs/checks/test_reconstruction_checks.cpp
// build such complexes).
#include "flowcert/proofs/checks/reconstruction_guarantees.h"

namespace flowcert::checks {

Check theorem_4_19() {
  Check c;
  c.id = "thm-4.19";
  c.reference = "Theorem 4.19";
  c.lines = "5605-5606";
  c.statement = "under Thm 4.1's assumptions (ε < 0.01, δ/ε ≥ 1/3): Σ̃ is a 2-manifold without boundary homeomorphic to Σ";
  c.measures = "R³ unweighted: Σ̃ from the ground-truth inner critical points; closed orientable 2-manifold, Betti numbers "
               "(Z/2, Z/3) and genus vs Σ; ζ: x ↦ x̂ one-to-one and onto on exact normal fibres (exact crossing counts)";
  c.run = [c](SampleContext& s) { return run_reconstruction_check(c, s, &judge_theorem_4_19); };
  return c;
}

}  // namespace flowcert::checks
