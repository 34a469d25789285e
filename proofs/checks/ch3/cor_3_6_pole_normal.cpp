// Corollary 3.6 (thesis.txt lines 3847-3850): "For any point p of an ε-sampling P of a surface
// Σ, the acute angle between the normal to surface at p, n_p, and either of ν⁺_p and ν⁻_p is at
// most 2 arcsin(ε/(1 − ε))."
//
// Measured at every sample point: the certified acute angles between the normal line at p̂ and
// the pole vectors (exact for bounded cells; for unbounded cells ν⁺ is the average of the unit
// directions of the unbounded Voronoi edges, as the thesis defines it).
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_corollary_3_6(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1), "1 (an ε-sample)", true);
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "max acute ∠(n_p, ν±_p), degrees";
  if (!require_arcsin_defined(v, sample)) return v;
  const Ival eps = Ival(sample.epsilon_rational());
  const Ival bound = Ival(2) * asin(eps / (Ival(1) - eps)) * Ival(180) / certified::pi();
  InstanceTally tally(Bound::AtMost);
  for (std::uint32_t i = 0; i < sample.points().size(); ++i) {
    const SiteId p(i);
    const Poles& poles = sample.poles(p);
    const SiteTruth& st = sample.site_truth(p);
    nlohmann::json w{{"p", i}, {"p_point", point_json(sample.points().exact_point(p))},
                     {"voronoi_cell", poles.bounded ? "bounded" : "unbounded"}};
    w["pole"] = "positive";
    tally.record(line_angle_degrees(st.normal, poles.positive), bound, w);
    if (!poles.negative_pole) {
      tally.skip("no negative pole");
      continue;
    }
    w["pole"] = "negative";
    tally.record(line_angle_degrees(st.normal, poles.negative), bound, w);
  }
  finish_verdict(v, tally, sample);
  v.bound = surfaces::lower_double(bound);
  return v;
}

Check corollary_3_6() {
  Check c;
  c.id = "cor-3.6";
  c.reference = "Corollary 3.6";
  c.lines = "3847-3850";
  c.statement = "acute ∠(n_p, ν⁺_p), ∠(n_p, ν⁻_p) ≤ 2 arcsin(ε/(1−ε)) for every p ∈ P";
  c.measures = "both pole vectors of every sample point against the normal at p̂";
  c.run = [c](SampleContext& s) { return run_corollary_3_6(c, s); };
  return c;
}

}  // namespace flowcert::checks
