// Corollary 2.10 (thesis.txt lines 2616-2626): "For any x ∈ Rⁿ and any t ∈ [0, +∞),
// h_Q(φ_Q(t, x)) = h_Q(x) + ∫₀ᵗ ‖v_Q(φ_Q(τ, x))‖² dτ. In particular, the map t ↦ h_Q(φ_Q(t, x))
// is strictly increasing."
//
// Measured exactly, piece by piece, on traced flow lines: on a piece from y₀ with driver d and
// ratio s* = e^{2T}, φ(τ) − d = e^{2τ}(y₀ − d), so ∫₀ᵀ ‖v_Q‖² = ∫₀ᵀ 4e^{4τ}‖y₀ − d‖² dτ
// = (s*² − 1)‖y₀ − d‖². h_Q at both ends is recomputed from scratch (min over all sites), not taken
// from the tracer, and must differ by exactly that; every piece must raise h strictly.
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

static Verdict run_corollary_2_10(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "pieces where h(end) − h(start) ≠ ∫‖v_Q‖² (must be 0)";
  InstanceTally energy(Bound::AtMost), increasing(Bound::AtMost);
  std::size_t line_index = 0;
  for (const FlowLine& line : traced_probe_lines(sample)) {
    for (std::size_t i = 0; i < line.pieces.size(); ++i) {
      const FlowPiece& piece = line.pieces[i];
      if (piece.end.empty()) continue;
      const Rational h0 = sample.gradient(piece.start).h, h1 = sample.gradient(piece.end).h;
      const Rational s = piece.ratio;
      const Rational integral = (s * s - 1) * squared_length(minus(piece.start, piece.driver));
      const auto witness = [&] {
        return nlohmann::json{{"line", line_index}, {"piece", i}, {"start", point_json(piece.start)},
                              {"h_start", to_exact_string(h0)}, {"h_end", to_exact_string(h1)},
                              {"integral", to_exact_string(integral)}};
      };
      const bool exact = h1 - h0 == integral;
      energy.record_decided(exact, exact ? 0 : 1, witness);
      increasing.record_decided(h1 > h0, h1 > h0 ? 0 : 1, witness);
    }
    ++line_index;
  }
  v.bound = 0;
  finish_verdict(v, energy, sample);
  increasing.finish_secondary(v, "strictly_increasing", "pieces along which h does not increase (must be 0)");
  return v;
}

Check corollary_2_10() {
  Check c;
  c.id = "cor-2.10";
  c.reference = "Corollary 2.10";
  c.lines = "2616-2626";
  c.statement = "h_Q(φ_Q(t, x)) = h_Q(x) + ∫₀ᵗ ‖v_Q(φ_Q(τ, x))‖² dτ; t ↦ h_Q(φ_Q(t, x)) strictly increasing";
  c.measures = "exact h at both ends of every traced piece against the exact integral (s*² − 1)‖y₀ − d‖²";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_corollary_2_10(c, s); };
  return c;
}

}  // namespace flowcert::checks
