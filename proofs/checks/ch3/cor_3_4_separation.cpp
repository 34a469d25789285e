// Corollary 3.4 (thesis.txt lines 3747-3756), the separation of critical points: "Let P be an
// ε-sample of a smooth surface Σ in Rⁿ for ε ≤ 1/√3. Then for every critical point c of h_P,
// either c ∈ Σ_{ε²}, i.e. s(c) = ‖c − ĉ‖ ≤ ε²f(ĉ), or m(c) = ‖c − č‖ ≤ 2ε²f(ĉ)."
//
// Measured at every exact critical point: min(s(c)/(ε²f(ĉ)), m(c)/(2ε²f(ĉ))) ≤ 1 (only the first
// ratio when µ(c) = ∞; m = 0 on M), plus how tight the bound is per class: the worst
// s(c)/(ε²f(ĉ)) over surface critical points and m(c)/(2ε²f(ĉ)) over medial-axis ones.
#include "flowcert/proofs/checks/check.h"

namespace flowcert::checks {

static Verdict run_corollary_3_4(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  Hypothesis eps = sample.epsilon_at_most(Rational(1), "1/√3");
  const Rational e = sample.epsilon_rational();
  eps.met = 3 * e * e <= 1;
  v.hypotheses.push_back(eps);
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "max over critical points c of min(s(c)/(ε²f(ĉ)), m(c)/(2ε²f(ĉ)))";
  InstanceTally tally(Bound::AtMost);
  double worst_surface = 0, worst_medial = 0;
  std::map<std::string, std::size_t> classes;
  const auto& truth = sample.critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const CriticalTruth& t = truth[i];
    classes[to_string(t.kind)] += 1;
    const bool medial_defined = !t.truth.centre_at_infinity &&
                                (!t.truth.centre.empty() || t.truth.closest_status == GroundTruth::Closest::OnMedialAxis);
    const Ival value = medial_defined ? surfaces::ival_min(t.surface_ratio, t.medial_ratio) : t.surface_ratio;
    tally.record(value, Ival(1), [&] { return critical_witness(sample, i); });
    if (t.kind == CriticalClass::Surface) worst_surface = std::max(worst_surface, surfaces::upper_double(t.surface_ratio));
    if (is_medial(t.kind)) worst_medial = std::max(worst_medial, surfaces::upper_double(t.medial_ratio));
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  v.measured["worst_surface_ratio"] = worst_surface;  // max s(c)/(ε²f(ĉ)) over surface critical points
  v.measured["worst_medial_ratio"] = worst_medial;    // max m(c)/(2ε²f(ĉ)) over medial-axis ones
  v.measured["classes"] = classes;
  return v;
}

Check corollary_3_4() {
  Check c;
  c.id = "cor-3.4";
  c.reference = "Corollary 3.4";
  c.lines = "3747-3756";
  c.statement = "ε ≤ 1/√3 ⇒ every critical point c has s(c) ≤ ε²f(ĉ) or m(c) ≤ 2ε²f(ĉ)";
  c.measures = "min(s/(ε²f), m/(2ε²f)) ≤ 1 at every exact critical point; worst ratio per class";
  c.run = [c](SampleContext& s) { return run_corollary_3_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
