// Corollary 4.7 (thesis.txt lines 4787-4799): "Let ε < 1/2. For every x ∈ Σ_ξ with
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
// class) and p ∈ A_P(c) against 1.12εf(p) (measured.surface_critical_points), and the 1.23ε
// bound on the cone neighbourhood Σ^O_M (measured.cone_neighbourhood; cone_envelope.h): on the
// certified normal fibres of lem-4.5, rational probes x ≈ y ± t·λ*(y)·n(y), t ∈ {1/2, 15/16}, both
// sides, located certainly strictly inside Σ^O_M (x's own ground truth and first hit: −λ*_M(x̂) <
// s(x) < λ*_O(x̂)); for every p ∈ A_P(x) (exact nearest sites) ‖x − p‖/(1.23εf(p)) ≤ 1 (exact
// squared distance). Probes not certainly inside are skipped and counted. ε = the certified ε of P.
#include "flowcert/proofs/checks/cone_envelope.h"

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
  if (eps_q <= q(1, 20)) {
    InstanceTally neighbourhood(Bound::AtMost);
    const ConeEnvelope& envelope = sample_cone_envelope(sample);
    const Ival bound_factor = Ival(q(123, 100)) * eps;
    for (const EnvelopeFibre& e : sample_envelope_fibres(sample).fibres)
      for (int side : {+1, -1}) {
        const FirstHit& h = side > 0 ? e.outer : e.inner;
        if (h.kind != FirstHit::Kind::Hit) {
          neighbourhood.skip("no certain first hit on the fibre");
          continue;
        }
        for (const Rational& t : {q(1, 2), q(15, 16)}) {
          const ExactPoint x = surfaces::midpoint(along(e.fibre.y, Ival(side) * Ival(t) * h.lambda, e.fibre.normal));
          const EnvelopePosition at = envelope.locate(x);
          if (at.kind != EnvelopePosition::Kind::Within) {
            neighbourhood.skip("probe not certainly inside Σ^O_M");
            continue;
          }
          for (SiteId p : sample.gradient(x).closest_sites) {
            const Ival distance = sqrt(Ival(squared_length(minus(x, sample.points().exact_point(p)))));
            const Ival bound = bound_factor * sample.site_truth(p).truth.feature_size;
            neighbourhood.record(distance / bound, Ival(1), [&] {
              return nlohmann::json{{"x", point_json(x)},         {"t", to_exact_string(t)},
                                    {"side", side},               {"s", interval_json(at.truth.distance)},
                                    {"lambda_star", interval_json(h.lambda)}, {"p", site_witness(sample, p)},
                                    {"distance", interval_json(distance)},    {"bound_1_23_eps_f", interval_json(bound)}};
            });
          }
        }
      }
    neighbourhood.finish_secondary(v, "cone_neighbourhood", "max ‖x − p‖/(1.23εf(p)) over probes x inside Σ^O_M, p ∈ A_P(x)");
  } else {
    v.measured["cone_neighbourhood"] = "not applicable: the particular bounds need ε ≤ 0.05";
  }
  return v;
}

Check corollary_4_7() {
  Check c;
  c.id = "cor-4.7";
  c.reference = "Corollary 4.7";
  c.lines = "4787-4799";
  c.statement = "ε < 1/2, x ∈ Σ_ξ, 0 ≤ ξ < (1 − ε)/2, p ∈ A_P(x) ⇒ ‖x − p‖ ≤ (ε + ξ)/(1 − ε − 2ξ) f(p); "
                "ε ≤ 0.05, x ∈ Σ^O_M ⇒ ‖x − p‖ ≤ 1.23εf(p); ε ≤ 0.05, c a surface critical point ⇒ ‖c − p‖ ≤ 1.12εf(p)";
  c.measures = "probes, probes near ∂S_δ and critical points with their own ξ = s/f(x̂); the 1.12ε bound at surface critical points and the 1.23ε bound at probes inside Σ^O_M (certified fibres) when ε ≤ 0.05";
  c.run = [c](SampleContext& s) { return run_corollary_4_7(c, s); };
  return c;
}

}  // namespace flowcert::checks
