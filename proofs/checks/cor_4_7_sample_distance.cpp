// Corollary 4.7 (thesis.txt lines 4787-4797): "Let ε < 1/2. For every x ∈ Σ_ξ with
// 0 ≤ ξ < (1 − ε)/2, i.e., for every x satisfying ‖x − x̂‖ ≤ ξf(x̂), and for every p ∈ A_P(x),
//   ‖x − p‖ ≤ (ε + ξ)/(1 − ε − 2ξ) f(p).
// In particular, when ε ≤ 0.05, for every point x ∈ Σ^O_M, and every p ∈ A_P(x),
// ‖x − p‖ ≤ 1.23εf(p), and for every surface critical point c, and every p ∈ A_P(c),
// ‖c − p‖ ≤ 1.12εf(p)."
//
// General part: at the random probes, the probes near ∂S_δ and every critical point, with ξ its
// own ξ_x = s(x)/f(x̂) (the bound increases with ξ, so this is the strongest instance), when
// ξ_x < (1 − ε)/2 certainly; p ∈ A_P(x) exact, ‖x − p‖ from the exact squared distance.
// Particular part, only when ε ≤ 0.05: every surface critical point (ground truth, Cor. 3.4's
// class) and p ∈ A_P(c) against 1.12εf(p) (measured.surface_critical_points). The cone
// neighbourhood Σ^O_M is not built (it needs the envelope of all cones), so the 1.23ε claim is not
// measured. ε = the certified ε of P.
#include "proofs/checks/chapter4_local.h"

namespace flowcert::checks {

static Verdict run_corollary_4_7(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(q(1, 2), "1/2", true));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.quantity = "max ‖x − p‖(1 − ε − 2ξ)/((ε + ξ)f(p)) over x ∈ Σ_ξ, p ∈ A_P(x)";
  const Rational eps_q = sample.epsilon_rational();
  const Ival eps(eps_q);
  const Ival xi_limit = (Ival(1) - eps) / Ival(2);
  InstanceTally tally(Bound::AtMost), particular(Bound::AtMost);
  auto measure = [&](const ExactPoint& x, const GroundTruth& truth, const std::vector<SiteId>& closest,
                     const Witness& about) {
    const Ival xi = truth.distance / truth.feature_size;
    const std::optional<bool> in_range = compare(xi, Bound::Below, xi_limit);
    if (in_range != std::optional<bool>(true)) {
      tally.skip(in_range ? "ξ_x ≥ (1 − ε)/2" : "ξ_x vs (1 − ε)/2 undecided");
      return;
    }
    const Ival factor = (eps + xi) / (Ival(1) - eps - Ival(2) * xi);
    for (SiteId p : closest) {
      const Ival distance = sqrt(Ival(squared_length(minus(x, sample.points().exact_point(p)))));
      const Ival f = sample.site_truth(p).truth.feature_size;
      tally.record(distance / (factor * f), Ival(1), [&] {
        nlohmann::json w = about();
        w["p"] = site_witness(sample, p);
        w["xi"] = interval_json(xi);
        w["distance"] = interval_json(distance);
        w["bound"] = interval_json(factor * f);
        return w;
      });
    }
  };
  for (const Probe& pr : sample.probes())
    measure(pr.x, pr.truth, pr.gradient.closest_sites, [&] { return nlohmann::json{{"x", point_json(pr.x)}}; });
  for (const BoundaryProbe& pr : sample.boundary_probes())
    measure(pr.x, pr.truth, pr.gradient.closest_sites, [&] { return nlohmann::json{{"x", point_json(pr.x)}, {"near", "∂S_δ"}}; });
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci)
    measure(critical[ci].location, truth[ci].truth, critical[ci].simplex.vertices(),
            [&, ci] { return critical_witness(sample, ci); });
  v.bound = 1;
  finish_verdict(v, tally, sample);
  if (eps_q <= q(1, 20)) {
    for (std::size_t ci = 0; ci < critical.size(); ++ci) {
      if (truth[ci].kind != CriticalClass::Surface) {
        if (truth[ci].kind == CriticalClass::Undecided) particular.skip("class undecided");
        continue;
      }
      for (SiteId p : critical[ci].simplex) {
        const Ival distance = sqrt(Ival(squared_length(minus(critical[ci].location, sample.points().exact_point(p)))));
        const Ival bound = Ival(q(112, 100)) * eps * sample.site_truth(p).truth.feature_size;
        particular.record(distance / bound, Ival(1), [&, ci] {
          nlohmann::json w = critical_witness(sample, ci);
          w["p"] = site_witness(sample, p);
          return w;
        });
      }
    }
    particular.finish_secondary(v, "surface_critical_points", "max ‖c − p‖/(1.12εf(p)) over surface critical c, p ∈ A_P(c)");
  } else {
    v.measured["surface_critical_points"] = "not applicable: the particular bounds need ε ≤ 0.05";
  }
  v.measured["cone_neighbourhood"] = "not measured: Σ^O_M (the 1.23ε bound) needs the envelope of all cones";
  return v;
}

Check corollary_4_7() {
  Check c;
  c.id = "cor-4.7";
  c.reference = "Corollary 4.7";
  c.lines = "4787-4797";
  c.statement = "ε < 1/2, x ∈ Σ_ξ, 0 ≤ ξ < (1 − ε)/2, p ∈ A_P(x) ⇒ ‖x − p‖ ≤ (ε + ξ)/(1 − ε − 2ξ) f(p); "
                "ε ≤ 0.05, c a surface critical point ⇒ ‖c − p‖ ≤ 1.12εf(p)";
  c.measures = "probes, probes near ∂S_δ and critical points with their own ξ = s/f(x̂); the 1.12ε bound at surface critical points when ε ≤ 0.05";
  c.run = [c](SampleContext& s) { return run_corollary_4_7(c, s); };
  return c;
}

}  // namespace flowcert::checks
