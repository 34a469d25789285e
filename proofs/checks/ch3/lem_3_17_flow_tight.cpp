// Lemma 3.17 (thesis.txt lines 4323-4328): "The closure of δ-reduced shape cl S_δ is flow-tight
// under the flow φ_P, for any ε² ≤ δ ≤ 10ε² provided that ε ≤ 0.14."
//
// Measured: from probe points x ∈ ∂S_{δ_x} (δ_x = s(x)/f(x̂) certified, Lemma 3.14), with δ the
// exact lower end of δ_x's enclosure (so x ∈ cl S_δ certainly) and ε² ≤ δ ≤ 10ε², the flow line
// of x is traced exactly (algorithms/flow/flow.h) and every breakpoint and every piece midpoint y
// must lie in cl S_δ: y ∈ S and s(y) ≥ δf(ŷ) (or y ∈ M). A point certainly outside refutes
// flow-tightness; points in between are not examined, so `holds` means no escape among them.
// The proof's route (Lemma 3.15: v_P(x) makes an angle < arctan((1−δ)/(2δ)) with x̌ − x) is
// measured as measured.lemma_3_15_route; failing it alone does not refute the lemma.
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_17(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(7, 50), "0.14");
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "min s(y)/(δf(ŷ)) over breakpoints and piece midpoints y of traced flow lines (≥ 1)";
  const Rational e = sample.epsilon_rational();
  const Ival eps(e);
  const Ival to_degrees = Ival(180) / certified::pi();
  InstanceTally escape(Bound::AtLeast), route(Bound::Below);
  std::size_t traced = 0, pieces = 0;
  for (std::size_t i = 0; i < sample.boundary_probes().size(); ++i) {
    const BoundaryProbe& b = sample.boundary_probes()[i];
    const Rational delta = b.delta.lower();
    if (delta < e * e || b.delta.upper() > 10 * e * e) {
      escape.skip("δ_x not certainly in [ε², 10ε²]");
      continue;
    }
    nlohmann::json w{{"probe", i}, {"x", point_json(b.x)}, {"delta", to_exact_string(delta)}};
    if (!b.gradient.critical()) {
      const Ival d(delta);
      const auto inward = difference(b.truth.centre, to_ival(b.x));
      route.record(angle_degrees(to_ival(b.gradient.vector), inward),
                   atan((Ival(1) - d) / (Ival(2) * d)) * to_degrees, w);
    }
    if (traced >= sample.options().traced_lines) continue;
    ++traced;
    const FlowLine line = trace_flow(sample.kernel(), sample.complex(), b.x);
    auto examine = [&](const ExactPoint& y, std::size_t piece, const char* where) {
      nlohmann::json wy = w;
      wy["piece"] = piece;
      wy["at"] = where;
      wy["y"] = point_json(y);
      const GroundTruth t = sample.truth_at(y);
      if (t.side != CGAL::ON_NEGATIVE_SIDE) return escape.record_decided(false, 0, wy);
      if (t.closest_status == GroundTruth::Closest::OnMedialAxis) return escape.record_decided(true, 1e300, wy);
      escape.record(t.distance / (Ival(delta) * t.feature_size), Ival(1), wy);
    };
    for (std::size_t k = 0; k < line.pieces.size(); ++k) {
      const FlowPiece& piece = line.pieces[k];
      ++pieces;
      if (piece.end.empty()) {  // a piece to infinity leaves the bounded set cl S_δ
        nlohmann::json wy = w;
        wy["piece"] = k;
        wy["at"] = "unbounded piece";
        escape.record_decided(false, 0, wy);
        continue;
      }
      ExactPoint mid(piece.start.size());
      for (std::size_t a = 0; a < mid.size(); ++a) mid[a] = (piece.start[a] + piece.end[a]) / 2;
      examine(mid, k, "midpoint");
      examine(piece.end, k, "end");
    }
  }
  v.bound = 1;
  finish_verdict(v, escape, sample);
  v.measured["traced_lines"] = traced;
  v.measured["pieces"] = pieces;
  Verdict scratch;
  route.finish_secondary(scratch, "route", "∠(v_P(x), x̌ − x) < arctan((1−δ)/(2δ)) in degrees at x ∈ ∂S_δ");
  v.measured["lemma_3_15_route"] = scratch.measured["route"];
  return v;
}

Check lemma_3_17() {
  Check c;
  c.id = "lem-3.17";
  c.reference = "Lemma 3.17";
  c.lines = "4323-4328";
  c.statement = "ε ≤ 0.14, ε² ≤ δ ≤ 10ε² ⇒ cl S_δ is flow-tight under φ_P";
  c.measures = "exact flow lines from points of ∂S_δ: breakpoints and piece midpoints stay in cl S_δ";
  c.run = [c](SampleContext& s) { return run_lemma_3_17(c, s); };
  return c;
}

}  // namespace flowcert::checks
