// Shared by the pole checks (thesis Sec. 3.2): the angles ∠(c − p, ν⁺_p) and ∠(c − p, ν⁻_p) for a
// critical point c and a sample point p ∈ A_P(c), certified.
#pragma once

#include "flowcert/proofs/checks/check.h"

namespace flowcert::checks {

struct PoleAngles {
  Ival positive;                 ///< ∠(c − p, ν⁺), degrees
  std::optional<Ival> negative;  ///< ∠(c − p, ν⁻), degrees (absent: p has no negative pole)
};

inline PoleAngles pole_angles(SampleContext& sample, const CriticalPoint& c, SiteId p) {
  const Poles& poles = sample.poles(p);
  const auto u = difference(to_ival(c.location), to_ival(sample.points().exact_point(p)));
  PoleAngles a{angle_degrees(u, poles.positive), std::nullopt};
  if (poles.negative_pole) a.negative = angle_degrees(u, poles.negative);
  return a;
}

/// Witness of (c, p): the critical point's witness plus p and its poles.
inline nlohmann::json pole_witness(SampleContext& sample, std::size_t critical, SiteId p) {
  nlohmann::json w = critical_witness(sample, critical);
  const Poles& poles = sample.poles(p);
  w["p"] = p.value();
  w["p_point"] = point_json(sample.points().exact_point(p));
  w["voronoi_cell"] = poles.bounded ? "bounded" : "unbounded";
  if (poles.positive_pole) w["positive_pole"] = point_json(*poles.positive_pole);
  w["positive_pole_vector"] = point_json(poles.positive);
  if (poles.negative_pole) w["negative_pole"] = point_json(*poles.negative_pole);
  return w;
}

/// Hypotheses of the pole statements: a surface sample with certified ε bound.
inline Verdict pole_verdict(const Check& check, SampleContext& sample, const Rational& eps_bound,
                            const std::string& bound_text, bool strict = false) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = sample.surface_sample_hypotheses(eps_bound, bound_text, strict);
  return v;
}

}  // namespace flowcert::checks

namespace flowcert::checks {
/// Replaces the ε hypothesis by ε ≤ 1/√3 (or <), decided exactly as 3ε² ≤ 1.
inline void require_eps_inverse_sqrt3(Verdict& v, SampleContext& sample, bool strict) {
  for (Hypothesis& h : v.hypotheses) {
    if (h.name.rfind("ε ", 0) != 0 || !sample.epsilon()) continue;
    const Rational e = sample.epsilon_rational();
    h.name = std::string("ε ") + (strict ? "< " : "≤ ") + "1/√3";
    h.required = std::string("certified epsilon_upper ") + (strict ? "< " : "<= ") + "1/√3";
    h.met = strict ? 3 * e * e < 1 : 3 * e * e <= 1;
  }
}
/// Adds the premise ε ≤ 1/2 that arcsin(ε/(1−ε)) in the bound of Lemma 3.5 and Corollary 3.6
/// needs to be defined (implicit in their statements). Returns false, with `v` hypothesis-unmet,
/// when the certified ε exceeds 1/2 (fuzz_theorem_check: asin of an interval beyond 1).
inline bool require_arcsin_defined(Verdict& v, SampleContext& sample) {
  Hypothesis defined{"ε ≤ 1/2 (arcsin(ε/(1−ε)) defined)", "certified epsilon_upper <= 1/2", "", false};
  for (const Hypothesis& h : v.hypotheses)
    if (h.name.rfind("ε ", 0) == 0) defined.actual = h.actual;
  defined.met = sample.epsilon_rational() <= Rational(1, 2);
  v.hypotheses.push_back(defined);
  if (defined.met) return true;
  v.status = Status::HypothesisUnmet;
  v.detail = "ε > 1/2: the bound's arcsin(ε/(1−ε)) is undefined";
  return false;
}
/// "needs a surface" verdict.
inline Verdict needs_surface(Verdict v) {
  v.status = Status::HypothesisUnmet;
  v.detail = "needs a surface (--surface SPEC)";
  return v;
}
}  // namespace flowcert::checks
