// Lemma 3.8 (thesis.txt lines 3886-3934): "For a surface critical point c and a sample point
// p ∈ A_P(c), ‖c − p‖ ≤ ε(1 + ε)/(1 − ε(1 + 2ε)) · ‖p − p⁻‖."
//
// Surface critical points are those in Σ_{ε²} (the definition after Corollary 3.4, which needs
// ε < 1/√3), decided on certified ground truth. Measured at every surface critical point of
// index ≥ 1 and every p ∈ A_P(c) whose Voronoi cell has a negative pole.
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_8(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1), "1/√3", true);
  if (!sample.surface()) return needs_surface(v);
  require_eps_inverse_sqrt3(v, sample, true);
  const Rational e = sample.epsilon_rational();
  v.hypotheses.push_back({"ε(1 + 2ε) < 1", "the bound's denominator positive", std::to_string(e.get_d() * (1 + 2 * e.get_d())),
                          e * (1 + 2 * e) < 1});
  v.quantity = "max ‖c − p‖ / (ε(1+ε)/(1−ε(1+2ε)) · ‖p − p⁻‖)";
  const Ival eps(e);
  const Ival factor = eps * (Ival(1) + eps) / (Ival(1) - eps * (Ival(1) + Ival(2) * eps));
  InstanceTally tally(Bound::AtMost);
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (critical[ci].index == 0) continue;
    if (truth[ci].kind != CriticalClass::Surface) {
      if (truth[ci].kind == CriticalClass::Undecided) tally.skip("class undecided");
      continue;
    }
    for (SiteId p : critical[ci].simplex) {
      const Poles& poles = sample.poles(p);
      if (!poles.negative_pole) {
        tally.skip("no negative pole");
        continue;
      }
      const auto u = difference(to_ival(critical[ci].location), to_ival(sample.points().exact_point(p)));
      tally.record(sqrt(squared_norm(u)) / (factor * sqrt(squared_norm(poles.negative))), Ival(1),
                   pole_witness(sample, ci, p));
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_8() {
  Check c;
  c.id = "lem-3.8";
  c.reference = "Lemma 3.8";
  c.lines = "3886-3934";
  c.statement = "c a surface critical point, p ∈ A_P(c) ⇒ ‖c − p‖ ≤ ε(1+ε)/(1−ε(1+2ε)) · ‖p − p⁻‖";
  c.measures = "at every surface critical point of index ≥ 1 (ground truth), every p ∈ A_P(c)";
  c.run = [c](SampleContext& s) { return run_lemma_3_8(c, s); };
  return c;
}

}  // namespace flowcert::checks
