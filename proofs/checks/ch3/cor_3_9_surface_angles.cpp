// Corollary 3.9 (thesis.txt lines 3938-3955): "Let c be a surface critical point and let p be a
// sample point in A_P(c). If ε ≤ 1/5 then the angle between the vector c − p and each of the
// vectors ν⁻_p and ν⁺_p is at least 70 degrees."
//
// Measured at every surface critical point of index ≥ 1 (c = p for minima: no angle) and every
// p ∈ A_P(c): the certified angles to both pole vectors (ν⁻ only where p has a negative pole).
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_corollary_3_9(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1, 5), "1/5");
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "min over surface critical c, p ∈ A_P(c) of ∠(c − p, ν±_p), degrees";
  InstanceTally tally(Bound::AtLeast);
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (critical[ci].index == 0) continue;
    if (truth[ci].kind != CriticalClass::Surface) {
      if (truth[ci].kind == CriticalClass::Undecided) tally.skip("class undecided");
      continue;
    }
    for (SiteId p : critical[ci].simplex) {
      const PoleAngles a = pole_angles(sample, critical[ci], p);
      auto w = [&](const char* pole) {
        return Witness([&sample, ci, p, pole] {
          nlohmann::json j = pole_witness(sample, ci, p);
          j["pole"] = pole;
          return j;
        });
      };
      tally.record(a.positive, Ival(70), w("positive"));
      if (!a.negative) {
        tally.skip("no negative pole");
        continue;
      }
      tally.record(*a.negative, Ival(70), w("negative"));
    }
  }
  v.bound = 70;
  finish_verdict(v, tally, sample);
  return v;
}

Check corollary_3_9() {
  Check c;
  c.id = "cor-3.9";
  c.reference = "Corollary 3.9";
  c.lines = "3938-3955";
  c.statement = "ε ≤ 1/5, c a surface critical point, p ∈ A_P(c) ⇒ ∠(c − p, ν⁺_p), ∠(c − p, ν⁻_p) ≥ 70°";
  c.measures = "both angles at every surface critical point of index ≥ 1 and p ∈ A_P(c)";
  c.run = [c](SampleContext& s) { return run_corollary_3_9(c, s); };
  return c;
}

}  // namespace flowcert::checks
