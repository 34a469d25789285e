// Lemma 3.5 (thesis.txt lines 3833-3845, after Amenta–Bern [2]): "Let p be a sample point in an
// ε-sample P of a surface Σ. Let x be any point in V_p with ‖x − p‖ ≥ ξf(p) for ξ > 0. Then
// ∠(x − p, n_p) ≤ arcsin(ε/(1−ε)) + arcsin(ε/(ξ(1−ε)))."
//
// Measured at the points of V_p FlowCert has exactly: the poles p⁺, p⁻ (Voronoi vertices) and
// every critical point c with p ∈ A_P(c), with the largest admissible ξ = ‖x − p‖/f(p) (the
// bound decreases in ξ), when ε/(ξ(1−ε)) ≤ 1. n_p is the normal line (the angle is the acute
// angle to it: the statement does not orient n_p).
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_5(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1), "1 (an ε-sample)", true);
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "max ∠(x − p, n_p) − bound(ε, ξ), degrees, x ∈ V_p";
  if (!require_arcsin_defined(v, sample)) return v;
  const Ival eps = Ival(sample.epsilon_rational());
  const Ival to_degrees = Ival(180) / certified::pi();
  const Ival first = asin(eps / (Ival(1) - eps));
  InstanceTally tally(Bound::AtMost);
  auto measure = [&](SiteId p, const ExactPoint& x, const Witness& witness) {
    const SiteTruth& st = sample.site_truth(p);
    const auto u = difference(to_ival(x), to_ival(sample.points().exact_point(p)));
    const Ival xi = sqrt(squared_norm(u)) / st.truth.feature_size;
    const Ival arg = eps / (xi * (Ival(1) - eps));
    const auto ok = compare(arg, Bound::AtMost, Ival(1));
    if (!ok || !*ok) return tally.skip("ε/(ξ(1−ε)) > 1: arcsin undefined");
    const Ival bound = (first + asin(arg)) * to_degrees;
    tally.record(line_angle_degrees(u, st.normal) - bound, Ival(0), [&] {
      nlohmann::json w = witness();
      w["xi"] = interval_json(xi);
      return w;
    });
  };
  for (std::uint32_t i = 0; i < sample.points().size(); ++i) {
    const SiteId p(i);
    const Poles& poles = sample.poles(p);
    if (poles.positive_pole)
      measure(p, *poles.positive_pole, [i] { return nlohmann::json{{"p", i}, {"x", "positive pole"}}; });
    if (poles.negative_pole)
      measure(p, *poles.negative_pole, [i] { return nlohmann::json{{"p", i}, {"x", "negative pole"}}; });
  }
  const auto& critical = sample.critical_points();
  for (std::size_t c = 0; c < critical.size(); ++c) {
    if (critical[c].index == 0) continue;
    for (SiteId p : critical[c].simplex) {
      measure(p, critical[c].location, [&] {
        nlohmann::json w = critical_witness(sample, c);
        w["p"] = p.value();
        return w;
      });
    }
  }
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_5() {
  Check c;
  c.id = "lem-3.5";
  c.reference = "Lemma 3.5";
  c.lines = "3833-3845";
  c.statement = "x ∈ V_p, ‖x − p‖ ≥ ξf(p) ⇒ ∠(x − p, n_p) ≤ arcsin(ε/(1−ε)) + arcsin(ε/(ξ(1−ε)))";
  c.measures = "at the poles and at critical points in V_p, ξ = ‖x − p‖/f(p)";
  c.run = [c](SampleContext& s) { return run_lemma_3_5(c, s); };
  return c;
}

}  // namespace flowcert::checks
