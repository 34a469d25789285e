// Corollary 3.11 (thesis.txt lines 4006-4057): "Let c be a medial axis critical point and let
// p ∈ A_P(c) be a sample point. If ε ≤ 1/5 then the angle between the vector c − p and exactly
// one of the vectors ν⁻_p and ν⁺_p is less than 60 degrees."
//
// "Exactly one" is measured as two bounds: the smaller of the two angles is < 60° and the
// larger is ≥ 60°, at every medial-axis critical point and p ∈ A_P(c) with both poles.
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_corollary_3_11(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1, 5), "1/5");
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "max over medial c, p ∈ A_P(c) of min(∠(c − p, ν⁺), ∠(c − p, ν⁻)), degrees (< 60)";
  InstanceTally smaller(Bound::Below), larger(Bound::AtLeast);
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (!is_medial(truth[ci].kind)) {
      if (truth[ci].kind == CriticalClass::Undecided) smaller.skip("class undecided");
      continue;
    }
    for (SiteId p : critical[ci].simplex) {
      const PoleAngles a = pole_angles(sample, critical[ci], p);
      if (!a.negative) {
        smaller.skip("no negative pole");
        continue;
      }
      const Witness w = [&] { return pole_witness(sample, ci, p); };
      smaller.record(surfaces::ival_min(a.positive, *a.negative), Ival(60), w);
      larger.record(surfaces::ival_max(a.positive, *a.negative), Ival(60), w);
    }
  }
  v.bound = 60;
  finish_verdict(v, smaller, sample);
  larger.finish_secondary(v, "other_angle", "min of the larger angle (≥ 60: only one angle below 60°)");
  return v;
}

Check corollary_3_11() {
  Check c;
  c.id = "cor-3.11";
  c.reference = "Corollary 3.11";
  c.lines = "4006-4057";
  c.statement = "ε ≤ 1/5, c a medial axis critical point, p ∈ A_P(c) ⇒ exactly one of ∠(c − p, ν±_p) < 60°";
  c.measures = "the smaller angle < 60° and the larger ≥ 60° at every medial-axis critical point";
  c.run = [c](SampleContext& s) { return run_corollary_3_11(c, s); };
  return c;
}

}  // namespace flowcert::checks
