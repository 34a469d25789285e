// Corollary 6.6 (thesis.txt lines 7434-7467): "For ε ≤ 1/10 and 9ε² < δ ≤ 3/10 − 2ε, no flow line
// of φ_Q1 leaves the δ-tubular neighborhood Σ_δ. In other words, Σ_δ is flow-tight for φ_Q."
//
// Measured with exact flow lines of h_Q1, Q1 = the circumcentres of Del P1 weighted by their
// squared circumradius, P1 = P ∪ P0 with P0 the sphere of Sec. 6.2 (`sphere_extension`), traced on
// Del P1 itself (Vor Q1 = Del P1; algorithms/wrap/wrap_flow_trace.h, from WrapFlow's drivers: no
// triangulation of the degenerate Q1, so no site budget). Starting points: the rational points
// x = p ± k·f(p)·n_p near the normal lines at up to 40 random sample points p,
// k ∈ {12ε², 1/20, 1/10, 1/5, 3/10 − 2ε}, with δ_x = s(x)/f(x̂) certified in (9ε², 3/10 − 2ε]
// (x ∈ ∂Σ_{δ_x}; other k are skipped). Each line is traced to its critical point (at most 400
// pieces; 60 in space), and at exact points y of every piece (fractions 1/1024, 1/32, 1/4, 1/2, 3/4, 1 of it)
// s(y)/f(ŷ) ≤ δ_x must hold, certified (Σ_δ taken closed: x itself is on its boundary). Probes on
// the medial axis are skipped.
// Points between the probes are not covered: this samples the statement, it does not prove it.
// `tamper_corollary_6_6_line` lets tests doctor the traced lines (a constructed counterexample).
#include "flowcert/algorithms/wrap/wrap_flow_trace.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {

namespace {
std::function<void(FlowLine&, const ExactPoint&, const ExactPoint&)>& line_doctor() {
  static std::function<void(FlowLine&, const ExactPoint&, const ExactPoint&)> d;
  return d;
}
}  // namespace

void testing::tamper_corollary_6_6_line(std::function<void(FlowLine& line, const ExactPoint& x, const ExactPoint& xhat)> doctor) {
  line_doctor() = std::move(doctor);
}

static Verdict run_corollary_6_6(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 10), "1/10"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "max s(y)/(δ f(ŷ)) over points y of flow lines of φ_Q1 from x ∈ ∂Σ_δ, 9ε² < δ ≤ 3/10 − 2ε";
  v.bound = 1;
  InstanceTally tally(Bound::AtMost);
  const Rational e = sample.epsilon_rational();
  const double eps = e.get_d();
  const Ival nine_eps2 = Ival(9) * Ival(e) * Ival(e);
  const Ival top = Ival(Rational(3, 10)) - Ival(2) * Ival(e);
  if (!v.hypotheses_met()) {  // the δ range may be empty (ε > 1/10), and the tracing is costly
    finish_verdict(v, tally, sample);
    return v;
  }
  const ExtendedComplex& p1 = extended_complex(sample);
  const InfinitySimulation& sim = p1.sim;
  // h_Q1 is traced on Del P1 itself (Vor Q1 = Del P1, Sec. 6.1) from WrapFlow's drivers
  // (algorithms/wrap/wrap_flow_trace.h): no triangulation of the degenerate Q1 is built.
  const DelaunayComplex& complex1 = p1.complex();
  const Kernel& kernel1 = p1.kernel();
  const WrapFlow flow1(kernel1, complex1);
  v.hypotheses.push_back({"the flow of h_Q1 on Del P1 in general position (no tie of WrapFlow)", "0 ties",
                          std::to_string(flow1.degeneracies().size()) + " ties", flow1.general_position()});
  if (!v.hypotheses_met()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  std::vector<double> offsets;
  for (double k : {12 * eps * eps, 0.05, 0.1, 0.2, 0.3 - 2 * eps}) {
    offsets.push_back(k);
    offsets.push_back(-k);
  }
  const std::vector<Rational> fractions{Rational(1, 1024), Rational(1, 32), Rational(1, 4), Rational(1, 2),
                                        Rational(3, 4), Rational(1)};
  std::size_t lines = 0, pieces = 0, degenerate_lines = 0, unfinished = 0;
  std::string first_degeneracy;
  // In space a line's exact breakpoints grow by a few hundred bits per piece (each is constructed
  // from the one before), so lines are followed for 60 pieces there (lines_stopped_before_a_critical_point).
  const std::size_t sites = 40, max_pieces = sample.points().dimension() == 3 ? 60 : 400;
  v.measured["budget"] = {{"sites", sites}, {"pieces_per_line", max_pieces}};
  for (const NormalProbe& probe : normal_probes(sample, sample.options().seed * 8209 + 13, sites, offsets, false)) {
    if (!probe_applies(probe, tally, nine_eps2, top, true, "(9ε², 3/10 − 2ε]", false, "")) continue;
    std::optional<FlowLine> line;
    try {
      line = trace_wrap_flow(kernel1, complex1, flow1, probe.x, max_pieces);
    } catch (const std::invalid_argument&) {
      tally.skip("probe outside conv P1");
      continue;
    }
    if (line_doctor()) line_doctor()(*line, probe.x, midpoint(probe.truth.closest));
    ++lines;
    if (line->end == FlowEnd::PieceLimit) ++unfinished;
    if (!line->degeneracies.empty() && degenerate_lines++ == 0) first_degeneracy = line->degeneracies.front();
    for (std::size_t k = 0; k < line->pieces.size(); ++k) {
      const FlowPiece& piece = line->pieces[k];
      ++pieces;
      auto witness = [&, k](const ExactPoint& y, const GroundTruth* t) {
        nlohmann::json w{{"site", probe.site.value()}, {"x", point_json(probe.x)}, {"delta_x", interval_json(probe.delta)},
                         {"piece", k}, {"pieces", line->pieces.size()}, {"y", point_json(y)}};
        if (t) w["s_over_f"] = interval_json(relative_distance(*t));
        return w;
      };
      if (piece.end.empty()) {
        tally.record_decided(false, 1e300, [&] { return witness(piece.start, nullptr); });
        break;
      }
      for (const Rational& fr : fractions) {
        ExactPoint y(piece.start.size());
        for (std::size_t a = 0; a < y.size(); ++a) y[a] = piece.start[a] + fr * (piece.end[a] - piece.start[a]);
        const GroundTruth t = sample.truth_at(y);
        if (t.closest_status != GroundTruth::Closest::Unique) {
          tally.skip("flow point on the medial axis");
          continue;
        }
        tally.record(relative_distance(t) / probe.delta, Ival(1), [&, y] { return witness(y, &t); });
      }
    }
  }
  v.measured["sphere_points"] = sim.points.size() - sim.original;
  v.measured["lines"] = lines;
  v.measured["pieces"] = pieces;
  v.measured["lines_stopped_before_a_critical_point"] = unfinished;
  // breakpoints on faces of codimension ≥ 2 (Assumption 2.17), reported by the tracer
  v.measured["lines_with_degeneracies"] = degenerate_lines;
  v.measured["first_degeneracy"] = first_degeneracy;
  finish_verdict(v, tally, sample);
  return v;
}

Check corollary_6_6() {
  Check c;
  c.id = "cor-6.6";
  c.reference = "Corollary 6.6";
  c.lines = "7434-7467";
  c.statement = "ε ≤ 1/10, 9ε² < δ ≤ 3/10 − 2ε ⇒ no flow line of φ_Q1 leaves Σ_δ (Σ_δ is flow-tight)";
  c.measures = "exact flow lines of h_Q1 (Q1 from P ∪ sphere) from x ∈ ∂Σ_{δ_x}, δ_x certified in range; "
               "s(y)/(δ_x f(ŷ)) ≤ 1 at 6 exact points of every piece";
  c.run = [c](SampleContext& s) { return run_corollary_6_6(c, s); };
  return c;
}

}  // namespace flowcert::checks
