// Lemma 2.6 (thesis.txt lines 2321-2334): "Let x ∈ Rⁿ and T ∈ R⁺ be such that the flow path
// φ_Q([0, T], x) consists of a single line segment. Then for all t ∈ [0, T],
// φ_Q(t, x) = x + ½ v_Q(x)(e^{2t} − 1)."
//
// Measured exactly on every bounded piece of traced flow lines: with e^{2T} = s* (the piece's
// exact ratio, T = ½ ln s* its certified duration), the end must equal
// start + ½ v_Q(start)(s* − 1), v_Q(start) recomputed from scratch; and at the interior point
// of parameter s = (1 + s*)/2 the driver must be the same (the path is one segment there).
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

static Verdict run_lemma_2_6(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "bounded flow pieces whose end ≠ start + ½v_Q(start)(e^{2T} − 1) (must be 0)";
  InstanceTally formula(Bound::AtMost), segment(Bound::AtMost);
  std::size_t line_index = 0;
  for (const FlowLine& line : traced_probe_lines(sample)) {
    for (std::size_t i = 0; i < line.pieces.size(); ++i) {
      const FlowPiece& piece = line.pieces[i];
      if (piece.end.empty()) continue;
      const GeneralizedGradient g = sample.gradient(piece.start);
      const Rational s = piece.ratio;
      ExactPoint predicted(piece.start.size()), inside(piece.start.size());
      for (std::size_t a = 0; a < predicted.size(); ++a) {
        predicted[a] = piece.start[a] + g.vector[a] * (s - 1) / 2;
        inside[a] = piece.start[a] + g.vector[a] * ((1 + s) / 2 - 1) / 2;
      }
      const auto witness = [&] {
        return nlohmann::json{{"line", line_index}, {"piece", i}, {"start", point_json(piece.start)},
                              {"end", point_json(piece.end)}, {"predicted", point_json(predicted)},
                              {"ratio", to_exact_string(s)}};
      };
      const bool equal = predicted == piece.end;
      formula.record_decided(equal, equal ? 0 : 1, witness);
      const bool same_driver = sample.gradient(inside).driver == g.driver;
      segment.record_decided(same_driver, same_driver ? 0 : 1, witness);
    }
    ++line_index;
  }
  v.bound = 0;
  finish_verdict(v, formula, sample);
  segment.finish_secondary(v, "single_segment", "pieces whose interior point has another driver (must be 0)");
  return v;
}

Check lemma_2_6() {
  Check c;
  c.id = "lem-2.6";
  c.reference = "Lemma 2.6";
  c.lines = "2321-2334";
  c.statement = "φ_Q([0,T], x) one segment ⇒ φ_Q(t, x) = x + ½v_Q(x)(e^{2t} − 1) on [0, T]";
  c.measures = "exact ends of traced pieces against the formula with v_Q recomputed";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_6(c, s); };
  return c;
}

}  // namespace flowcert::checks
