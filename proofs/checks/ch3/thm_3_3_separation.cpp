// Theorem 3.3 (thesis.txt lines 3614-3745): "Let ε < 1/√3 and let x be a point in
// Rⁿ ∖ (Σ ∪ M) with µ(x) < ∞. If ε²f(x̂) ≤ s(x) ≤ µ(x) − 2ε²f(x̂), then x is not a critical
// point. Furthermore, then ∠(x̌ − x, v_P(x)) < π/2."
//
// Measured: (a) at every exact critical point c with µ(c) < ∞, c ∉ Σ ∪ M, that c lies outside
// the band, i.e. min(s(c)/(ε²f(ĉ)), m(c)/(2ε²f(ĉ))) < 1 (m = µ − s on the segment ĉč); the worst
// value is how tight the band is; (b) at random probes inside the band, ∠(x̌ − x, v_P(x)) < 90°.
// ε is the certified epsilon_upper of the sample.
#include "flowcert/proofs/checks/check.h"

namespace flowcert::checks {

static Verdict run_theorem_3_3(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  Hypothesis eps = sample.epsilon_at_most(Rational(1), "1/√3", true);
  const Rational e = sample.epsilon_rational();
  eps.met = 3 * e * e < 1;
  v.hypotheses.push_back(eps);
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "max over critical points c (µ(c) < ∞) of min(s(c)/(ε²f(ĉ)), m(c)/(2ε²f(ĉ)))";
  InstanceTally critical(Bound::Below);
  const auto& truth = sample.critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const CriticalTruth& t = truth[i];
    if (t.truth.centre_at_infinity) {
      critical.skip("µ(c) = ∞ (Lemma 3.1)");
      continue;
    }
    if (t.truth.closest_status != GroundTruth::Closest::Unique || t.truth.centre.empty()) {
      critical.skip("c ∈ Σ ∪ M");
      continue;
    }
    critical.record(surfaces::ival_min(t.surface_ratio, t.medial_ratio), Ival(1), [&] { return critical_witness(sample, i); });
  }
  v.bound = 1;
  finish_verdict(v, critical, sample);

  const Ival eps2 = Ival(e) * Ival(e);
  InstanceTally probes(Bound::Below);
  for (std::size_t i = 0; i < sample.probes().size(); ++i) {
    const Probe& p = sample.probes()[i];
    if (p.truth.centre_at_infinity || p.truth.centre.empty() ||
        p.truth.closest_status != GroundTruth::Closest::Unique) {
      probes.skip("µ(x) = ∞ or x ∈ Σ ∪ M");
      continue;
    }
    const Ival& f = p.truth.feature_size;
    const auto low = compare(eps2 * f, Bound::AtMost, p.truth.distance);
    const auto high = compare(p.truth.distance, Bound::AtMost, p.truth.mu - Ival(2) * eps2 * f);
    if (!low || !high || !*low || !*high) {
      probes.skip("not certainly in the band ε²f ≤ s ≤ µ − 2ε²f");
      continue;
    }
    nlohmann::json w{{"probe", i}, {"x", point_json(p.x)}, {"v_P", point_json(p.gradient.vector)},
                     {"s", interval_json(p.truth.distance)}, {"mu", interval_json(p.truth.mu)}};
    if (p.gradient.critical()) {
      probes.record_decided(false, 180, w);
      continue;
    }
    const auto inward = difference(p.truth.centre, to_ival(p.x));
    probes.record(angle_degrees(inward, to_ival(p.gradient.vector)), Ival(90), w);
  }
  probes.finish_secondary(v, "probes_in_band", "∠(x̌ − x, v_P(x)) in degrees at random probes in the band (< 90)");
  return v;
}

Check theorem_3_3() {
  Check c;
  c.id = "thm-3.3";
  c.reference = "Theorem 3.3";
  c.lines = "3614-3745";
  c.statement = "ε < 1/√3, x ∉ Σ∪M, µ(x) < ∞, ε²f(x̂) ≤ s(x) ≤ µ(x) − 2ε²f(x̂) ⇒ x is not critical and ∠(x̌ − x, v_P(x)) < π/2";
  c.measures = "every critical point lies outside the band (worst min(s/(ε²f), m/(2ε²f)) < 1); "
               "∠(x̌ − x, v_P(x)) < 90° at random probes inside the band";
  c.run = [c](SampleContext& s) { return run_theorem_3_3(c, s); };
  return c;
}

}  // namespace flowcert::checks
