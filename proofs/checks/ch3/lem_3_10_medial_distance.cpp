// Lemma 3.10 (thesis.txt lines 3960-4004): "Let c be a medial axis critical point and let p be
// a sample point in A_P(c). Then for any ε < 1/√3, ‖c − p‖ ≥ (1 − 2ε²)f(p)."
//
// Measured at every medial-axis critical point (ground truth: m(c) ≤ 2ε²f(ĉ)) and p ∈ A_P(c);
// f(p) is the certified f at p̂ (samples are doubles within 2^-40·f of Σ).
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_10(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1), "1/√3", true);
  if (!sample.surface()) return needs_surface(v);
  require_eps_inverse_sqrt3(v, sample, true);
  v.quantity = "min ‖c − p‖ / ((1 − 2ε²)f(p))";
  const Ival eps(sample.epsilon_rational());
  const Ival factor = Ival(1) - Ival(2) * eps * eps;
  InstanceTally tally(Bound::AtLeast);
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (!is_medial(truth[ci].kind)) {
      if (truth[ci].kind == CriticalClass::Undecided) tally.skip("class undecided");
      continue;
    }
    for (SiteId p : critical[ci].simplex) {
      const auto u = difference(to_ival(critical[ci].location), to_ival(sample.points().exact_point(p)));
      const Witness w = [&] {
        nlohmann::json j = critical_witness(sample, ci);
        j["p"] = p.value();
        return j;
      };
      tally.record(sqrt(squared_norm(u)) / (factor * sample.site_truth(p).truth.feature_size), Ival(1), w);
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_10() {
  Check c;
  c.id = "lem-3.10";
  c.reference = "Lemma 3.10";
  c.lines = "3960-4004";
  c.statement = "c a medial axis critical point, p ∈ A_P(c), ε < 1/√3 ⇒ ‖c − p‖ ≥ (1 − 2ε²)f(p)";
  c.measures = "at every medial-axis critical point (ground truth) and p ∈ A_P(c)";
  c.run = [c](SampleContext& s) { return run_lemma_3_10(c, s); };
  return c;
}

}  // namespace flowcert::checks
