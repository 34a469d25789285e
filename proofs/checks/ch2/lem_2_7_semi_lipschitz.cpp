// Lemma 2.7 (thesis.txt lines 2401-2404): "Let Q be a set of weighted points in Rⁿ. Then the
// vector field v_Q is 2-semi-Lipschitz, i.e. for any x, y ∈ Rⁿ,
// ⟨x − y, v_Q(x) − v_Q(y)⟩ ≤ 2‖x − y‖²."
//
// Measured exactly (rationals) on random pairs of probes, on close pairs (y = x + a tiny offset,
// which often straddle a Voronoi face) and on consecutive breakpoints of traced flow lines.
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

static Verdict run_lemma_2_7(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "max ⟨x − y, v_Q(x) − v_Q(y)⟩ / (2‖x − y‖²)";
  InstanceTally tally(Bound::AtMost);
  auto measure = [&](const ExactPoint& x, const ExactPoint& y, const char* origin) {
    const ExactPoint d = minus(x, y);
    const Rational len2 = squared_length(d);
    if (len2 == 0) return tally.skip("x = y");
    const GeneralizedGradient gx = sample.gradient(x), gy = sample.gradient(y);
    const Rational lhs = inner(d, minus(gx.vector, gy.vector));
    const Rational ratio = lhs / (2 * len2);
    tally.record_decided(ratio <= 1, ratio.get_d(), [&] {
      return nlohmann::json{{"origin", origin}, {"x", point_json(x)}, {"y", point_json(y)},
                            {"ratio", to_exact_string(ratio)}};
    });
  };
  const auto& probes = sample.probes();
  for (std::size_t i = 0; i + 1 < probes.size(); i += 2) measure(probes[i].x, probes[i + 1].x, "random pair");
  const Rational tiny(1, 1 << 20);
  for (std::size_t i = 0; i + 1 < probes.size(); i += 2) {
    ExactPoint y = probes[i].x;
    for (std::size_t a = 0; a < y.size(); ++a) y[a] += tiny * (probes[i + 1].x[a] - probes[i].x[a]);
    measure(probes[i].x, y, "close pair");
  }
  for (const FlowLine& line : traced_probe_lines(sample))
    for (const FlowPiece& piece : line.pieces)
      if (!piece.end.empty()) measure(piece.start, piece.end, "flow piece ends");
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_2_7() {
  Check c;
  c.id = "lem-2.7";
  c.reference = "Lemma 2.7";
  c.lines = "2401-2404";
  c.statement = "⟨x − y, v_Q(x) − v_Q(y)⟩ ≤ 2‖x − y‖² for all x, y";
  c.measures = "exact rationals on random, close and flow-piece pairs";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_7(c, s); };
  return c;
}

}  // namespace flowcert::checks
