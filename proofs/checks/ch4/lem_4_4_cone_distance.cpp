// Lemma 4.4 (thesis.txt lines 4688-4690): "Let x be a point on O_p or M_p. Then
// ‖x − x̂‖ ≤ 3ε²f(x̂) when ε ≤ 0.05." (O_p = cone(p, n⁺_p, θ, f(p) cos θ), M_p likewise with n⁻_p,
// θ = θ(ε) = π/2 − 1.1ε, lines 4630-4637.)
//
// Measured at points of every cone: x = p + t(cos θ·(±n_p) + sin θ·u), u a unit tangent at p̂
// (both in the plane, 4 in R³), t ∈ {¼, ½, ¾, 1}·r, r = f(p) cos θ — enclosures of genuine cone
// points (θ, n_p, u, f(p) certified at p̂; the apex is the sample point p, P ⊂ Σ up to
// rounding). Ground truth is taken at a rational z next to x (the enclosure's midpoint,
// e = sup‖x − z‖ ≈ 2⁻⁶⁰) and carried to x rigorously: s is 1-Lipschitz, so s(x) ∈ s(z) ± e; f is
// 1-Lipschitz and ‖x̂ − ẑ‖ ≤ s(x) + e + s(z) ≤ 2s(z) + 2e, so f(x̂) ∈ f(ẑ) ± (2s(z) + 2e). The
// value s(x)/(3ε²f(x̂)) must be ≤ 1; ε = the certified ε of P.
#include "flowcert/proofs/checks/chapter4_local.h"

namespace flowcert::checks {

static Verdict run_lemma_4_4(const Check& check, SampleContext& sample) {
  Verdict v;
  if (!start_cone_verdict(v, check, sample)) return v;
  v.quantity = "max s(x)/(3ε²f(x̂)) over points x of the cones O_p, M_p";
  const Rational eps = sample.epsilon_rational();
  const Ival theta = cone_angle(eps), cos_theta = cos(theta), sin_theta = sin(theta);
  const Ival bound_factor = Ival(3) * Ival(eps) * Ival(eps);
  const int n = sample.points().dimension();
  InstanceTally tally(Bound::AtMost);
  for (std::uint32_t i = 0; i < sample.points().size(); ++i) {
    const SiteId p(i);
    const SiteTruth& t = sample.site_truth(p);
    const Ival reach = t.truth.feature_size * cos_theta;
    const std::vector<Ival> apex = to_ival(sample.points().exact_point(p));
    for (int sign : {+1, -1}) {
      const auto normal = signed_normal(t.normal, sign);
      for (const auto& u : tangent_directions(t.normal, n == 2 ? 2 : 4)) {
        std::vector<Ival> direction(n);
        for (int k = 0; k < n; ++k) direction[k] = cos_theta * normal[k] + sin_theta * u[k];
        for (int quarter = 1; quarter <= 4; ++quarter) {
          const std::vector<Ival> x = along(apex, reach * Ival(quarter) / Ival(4), direction);
          const std::vector<Rational> z = surfaces::midpoint(x);
          const GroundTruth g = sample.truth_at(z);
          const Ival e = surfaces::distance(x, z);
          const Ival s = g.distance + surfaces::ival(-1, 1) * e;
          const Ival f = g.feature_size + surfaces::ival(-1, 1) * (Ival(2) * g.distance + Ival(2) * e);
          tally.record(s / (bound_factor * f), Ival(1), [&] {
            return nlohmann::json{{"x", point_json(x)}, {"p", site_witness(sample, p)},
                                  {"cone", sign > 0 ? "O_p (n+)" : "M_p (n-)"}, {"t_over_r", quarter / 4.0},
                                  {"s", interval_json(s)}, {"f_hat", interval_json(f)},
                                  {"three_eps2_f", interval_json(bound_factor * f)}};
          });
        }
      }
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_4_4() {
  Check c;
  c.id = "lem-4.4";
  c.reference = "Lemma 4.4";
  c.lines = "4688-4690";
  c.statement = "ε ≤ 0.05, x on O_p or M_p (θ = π/2 − 1.1ε, r = f(p) cos θ) ⇒ ‖x − x̂‖ ≤ 3ε²f(x̂)";
  c.measures = "certified points of every cone (t = ¼..1 of the reach, 2 (R²) or 4 (R³) tangent directions), ground truth carried from a rational neighbour";
  c.run = [c](SampleContext& s) { return run_lemma_4_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
