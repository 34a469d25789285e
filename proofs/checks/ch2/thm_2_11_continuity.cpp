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
#include "flowcert/proofs/checks/testing/doctors.h"

namespace flowcert::checks {

namespace {

std::function<void(FlowLine&)>& second_line_doctor() {
  static std::function<void(FlowLine&)> doctor;
  return doctor;
}

struct Placed {
  std::vector<Ival> position;
  std::size_t piece = 0;  ///< index of the piece t falls on
};

/// φ(t, x) on a traced line, certified; nullopt when t cannot be placed in one piece.
std::optional<Placed> position_at(const FlowLine& line, const Ival& t) {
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
      return Placed{p, i};
    }
    if (!before_end) return std::nullopt;  // t too close to a breakpoint to place
    if (last) {
      if (line.end == FlowEnd::CriticalPoint) return Placed{to_ival(piece.end), i};  // rests at the critical point
      return std::nullopt;
    }
    start_time = end_time;
  }
  return std::nullopt;
}

/// Both moduli over the same traced pairs: e^t (the proof's) and e^{2t} (Grönwall with Lemma 2.7's
/// constant). Shared by thm-2.11 and thm-2.11-corrected (traced once per sample).
struct Moduli {
  InstanceTally printed{Bound::AtMost}, doubled{Bound::AtMost};
};

Moduli measure_moduli(SampleContext& sample) {
  Moduli m;
  const auto& probes = sample.probes();
  const std::size_t pairs = std::min<std::size_t>(sample.options().traced_lines, probes.size() / 2);
  const Rational tiny(1, 1 << 20);
  for (std::size_t i = 0; i < pairs; ++i) {
    const ExactPoint& x = probes[2 * i].x;
    ExactPoint y = x;
    for (std::size_t a = 0; a < y.size(); ++a) y[a] += tiny * (probes[2 * i + 1].x[a] - x[a]);
    const FlowLine lx = trace_flow(sample.kernel(), sample.complex(), x);
    FlowLine ly = trace_flow(sample.kernel(), sample.complex(), y);
    if (second_line_doctor()) second_line_doctor()(ly);
    const Ival initial = sqrt(rational_ival(squared_length(minus(x, y))));
    for (int k : {16, 8, 4, 2, 1}) {
      const Ival t = Ival(Rational(1, k));
      const auto px = position_at(lx, t), py = position_at(ly, t);
      if (!px || !py) {
        m.printed.skip("t not placed on a piece");
        m.doubled.skip("t not placed on a piece");
        continue;
      }
      const Ival gap = sqrt(squared_norm(difference(px->position, py->position)));
      const auto witness = [&] {
        return nlohmann::json{{"pair", i}, {"x", point_json(x)}, {"y", point_json(y)}, {"t", to_exact_string(Rational(1, k))},
                              {"distance_t", interval_json(gap)}, {"distance_0", interval_json(initial)}};
      };
      m.printed.record(gap / (exp(t) * initial), Ival(1), witness);
      // Both still on their first piece with one driver d: φ(t,x) − φ(t,y) = e^{2t}(x − y) exactly
      // (φ(t,z) = d + e^{2t}(z − d)), so the ratio is exactly 1; intervals alone cannot decide ≤ 1.
      const bool same_first_piece = px->piece == 0 && py->piece == 0 && !lx.pieces.empty() &&
                                    !ly.pieces.empty() && lx.pieces[0].driver == ly.pieces[0].driver &&
                                    lx.pieces[0].start == x && ly.pieces[0].start == y;
      if (same_first_piece)
        m.doubled.record_decided(true, 1, witness);
      else
        m.doubled.record(gap / (exp(Ival(2) * t) * initial), Ival(1), witness);
    }
  }
  return m;
}

Verdict run_theorem_2_11(const Check& check, SampleContext& sample, bool corrected) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = corrected ? "max ‖φ(t,x) − φ(t,y)‖ / (e^{2t}‖x − y‖) over close pairs and t ≤ 1"
                         : "max ‖φ(t,x) − φ(t,y)‖ / (e^t‖x − y‖) over close pairs and t ≤ 1";
  const Moduli& m = sample.shared_result<Moduli>("thm-2.11.moduli", [&] { return measure_moduli(sample); });
  v.bound = 1;
  if (corrected) {
    finish_verdict(v, m.doubled, sample);
    return v;
  }
  finish_verdict(v, m.printed, sample);
  Verdict scratch;
  m.doubled.finish_secondary(scratch, "e2t", "max ‖φ(t,x) − φ(t,y)‖ / (e^{2t}‖x − y‖) (≤ 1)");
  v.measured["doubled_exponent"] = scratch.measured["e2t"];
  return v;
}

}  // namespace

void testing::tamper_theorem_2_11_line(std::function<void(FlowLine& line)> doctor) {
  second_line_doctor() = std::move(doctor);
}

Check theorem_2_11() {
  Check c;
  c.id = "thm-2.11";
  c.reference = "Theorem 2.11";
  c.lines = "2628-2696";
  c.statement = "φ_Q is continuous in x, with the proof's modulus ‖φ_Q(t, x) − φ_Q(t, y)‖ ≤ e^t‖x − y‖";
  c.measures = "close pairs traced exactly, compared at t = 1/16 … 1 with certified times";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_theorem_2_11(c, s, false); };
  return c;
}

// The corrected modulus (docs/errata.md, thm-2.11): Lemma 2.7 gives dλ/dτ ≤ 4λ for λ = ‖x − y‖²,
// so the proof's argument yields ‖φ(t, x) − φ(t, y)‖ ≤ e^{2t}‖x − y‖ and δ ≤ ε/e^{2t}.
Check theorem_2_11_corrected() {
  const Check printed = theorem_2_11();
  return corrected_check(
      printed, "Theorem 2.11 (corrected modulus)",
      "φ_Q is continuous in x, with the modulus the proof's argument gives: ‖φ_Q(t, x) − φ_Q(t, y)‖ ≤ e^{2t}‖x − y‖",
      [](const Check& c, SampleContext& s) { return run_theorem_2_11(c, s, true); },
      printed.measures + "; a pair on the first piece of one driver is decided exactly (ratio 1)");
}

}  // namespace flowcert::checks
