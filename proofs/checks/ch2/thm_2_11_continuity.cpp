// Theorem 2.11 (thesis.txt lines 2628-2696): "The flow map φ_Q is continuous on its second
// variable." The proof establishes the explicit modulus (line 2645, and again at its end)
// "‖x(t_r) − y(t_r)‖ ≤ e^t · ‖x(0) − y(0)‖", i.e. ‖φ_Q(t, x) − φ_Q(t, y)‖ ≤ e^t‖x − y‖, from
// which δ ≤ ε/e^t follows. Continuity itself is not decidable by finite probes; the modulus is,
// and it is what is measured: close pairs (x, y = x + 2⁻²⁰·w) are traced exactly and their
// positions compared at times t ∈ {1/16, 1/8, 1/4, 1/2, 1}, positions on a piece being
// d + e^{2(t − T_k)}(y_k − d) with the piece's start time T_k certified (MPFI). The Grönwall
// bound the proof's own differential inequality gives with Lemma 2.7's constant, e^{2t}, is
// reported as measured.doubled_exponent.
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

namespace {

/// φ(t, x) on a traced line, certified; nullopt when t cannot be placed in one piece.
std::optional<std::vector<Ival>> position_at(const FlowLine& line, const Ival& t) {
  Ival start_time(0);
  for (std::size_t i = 0; i < line.pieces.size(); ++i) {
    const FlowPiece& piece = line.pieces[i];
    const bool last = i + 1 == line.pieces.size();
    const Ival duration = piece.end.empty() ? Ival(0) : log(rational_ival(piece.ratio)) / Ival(2);
    const Ival end_time = start_time + duration;
    const auto before_end = compare(t, Bound::AtMost, end_time);
    const auto after_start = compare(t, Bound::AtLeast, start_time);
    if (!after_start || !*after_start) return std::nullopt;
    if (piece.end.empty() || (before_end && *before_end)) {
      const Ival grow = exp(Ival(2) * (t - start_time));
      std::vector<Ival> p;
      for (std::size_t a = 0; a < piece.start.size(); ++a)
        p.push_back(rational_ival(piece.driver[a]) + grow * rational_ival(piece.start[a] - piece.driver[a]));
      return p;
    }
    if (!before_end) return std::nullopt;  // t too close to a breakpoint to place
    if (last) {
      if (line.end == FlowEnd::CriticalPoint) return to_ival(piece.end);  // rests at the critical point
      return std::nullopt;
    }
    start_time = end_time;
  }
  return std::nullopt;
}

Verdict run_theorem_2_11(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "max ‖φ(t,x) − φ(t,y)‖ / (e^t‖x − y‖) over close pairs and t ≤ 1";
  InstanceTally modulus(Bound::AtMost), doubled(Bound::AtMost);
  const auto& probes = sample.probes();
  const std::size_t pairs = std::min<std::size_t>(sample.options().traced_lines, probes.size() / 2);
  const Rational tiny(1, 1 << 20);
  for (std::size_t i = 0; i < pairs; ++i) {
    const ExactPoint& x = probes[2 * i].x;
    ExactPoint y = x;
    for (std::size_t a = 0; a < y.size(); ++a) y[a] += tiny * (probes[2 * i + 1].x[a] - x[a]);
    const FlowLine lx = trace_flow(sample.kernel(), sample.complex(), x);
    const FlowLine ly = trace_flow(sample.kernel(), sample.complex(), y);
    const Ival initial = sqrt(rational_ival(squared_length(minus(x, y))));
    for (int k : {16, 8, 4, 2, 1}) {
      const Ival t = Ival(Rational(1, k));
      const auto px = position_at(lx, t), py = position_at(ly, t);
      if (!px || !py) {
        modulus.skip("t not placed on a piece");
        continue;
      }
      const Ival gap = sqrt(squared_norm(difference(*px, *py)));
      const auto witness = [&] {
        return nlohmann::json{{"pair", i}, {"x", point_json(x)}, {"y", point_json(y)}, {"t", to_exact_string(Rational(1, k))},
                              {"distance_t", interval_json(gap)}, {"distance_0", interval_json(initial)}};
      };
      modulus.record(gap / (exp(t) * initial), Ival(1), witness);
      doubled.record(gap / (exp(Ival(2) * t) * initial), Ival(1), witness);
    }
  }
  v.bound = 1;
  finish_verdict(v, modulus, sample);
  Verdict scratch;
  doubled.finish_secondary(scratch, "e2t", "max ‖φ(t,x) − φ(t,y)‖ / (e^{2t}‖x − y‖) (≤ 1)");
  v.measured["doubled_exponent"] = scratch.measured["e2t"];
  return v;
}

}  // namespace

Check theorem_2_11() {
  Check c;
  c.id = "thm-2.11";
  c.reference = "Theorem 2.11";
  c.lines = "2628-2696";
  c.statement = "φ_Q is continuous in x, with the proof's modulus ‖φ_Q(t, x) − φ_Q(t, y)‖ ≤ e^t‖x − y‖";
  c.measures = "close pairs traced exactly, compared at t = 1/16 … 1 with certified times";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_theorem_2_11(c, s); };
  return c;
}

}  // namespace flowcert::checks
