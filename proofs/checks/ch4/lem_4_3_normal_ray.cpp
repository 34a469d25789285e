// Lemma 4.3 (thesis.txt lines 4638-4641): "For any point x ∈ V_p ∩ Σ, the ray shot in direction
// n⁺_x (n⁻_x) hits O_p (M_p) provided that ε ≤ 0.05." (O_p = cone(p, n⁺_p, θ, f(p) cos θ),
// θ = π/2 − 1.1ε, lines 4630-4637.)
//
// Measured at a grid of certified points x = X(u) of Σ (parameter grid; X(u) an enclosure) whose
// nearest sample point p is certain (x ∈ int V_p). The ray y(s) = x + s·m, m = ±n_x, meets the
// infinite double cone {⟨y − p, n⟩² = cos²θ‖y − p‖²} (n = ±n_p) where A s² + B s + C = 0,
//   A = ⟨m, n⟩² − cos²θ, B = 2⟨w, n⟩⟨m, n⟩ − 2cos²θ⟨w, m⟩, C = ⟨w, n⟩² − cos²θ‖w‖², w = x − p;
// with A > 0 and C < 0 (x outside the solid double cone: certified) there is exactly one root
// s₊ > 0. The ray hits O_p iff y(s₊) is on the upper nappe (⟨y − p, n⟩ > 0) and ‖y − p‖ ≤ f(p) cos θ:
// the value ‖y(s₊) − p‖/(f(p) cos θ) must be ≤ 1 (lower nappe: a miss). Points with A, C not
// certainly signed are skipped (counted). The apex is the sample point p (P ⊂ Σ up to rounding),
// n_p and f(p) are taken at p̂; ε = the certified ε of P.
#include "flowcert/proofs/checks/chapter4_local.h"

namespace flowcert::checks {

namespace {

/// The certainly nearest site to x (nullopt: a tie the enclosures do not break). Sites farther
/// than the double minimum by a margin far above the doubles' rounding error are dropped first.
std::optional<SiteId> nearest_site(SampleContext& sample, const std::vector<Ival>& x) {
  const PointSet& points = sample.points();
  const int n = points.dimension();
  std::vector<double> d2(points.size());
  double best = INFINITY;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    double s = 0;
    for (int k = 0; k < n; ++k) s += std::pow(points.approx(SiteId(i), k) - mid(x[k]), 2);
    d2[i] = s, best = std::min(best, s);
  }
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (d2[i] <= best * (1 + 1e-6) + 1e-12) candidates.push_back(i);
  for (std::uint32_t c : candidates) {
    const Ival dc = squared_norm(difference(x, to_ival(points.exact_point(SiteId(c)))));
    bool nearest = true;
    for (std::uint32_t o : candidates)
      if (o != c && compare(dc, Bound::Below, squared_norm(difference(x, to_ival(points.exact_point(SiteId(o)))))) !=
                        std::optional<bool>(true))
        nearest = false;
    if (nearest) return SiteId(c);
  }
  return std::nullopt;
}

}  // namespace

static Verdict run_lemma_4_3(const Check& check, SampleContext& sample) {
  Verdict v;
  if (!start_cone_verdict(v, check, sample)) return v;
  v.quantity = "max ‖y − p‖/(f(p) cos θ) where the ray from x ∈ V_p ∩ Σ along ±n_x meets the cone's nappe";
  const Surface& surface = *sample.surface();
  const Ival cos_theta = cos(cone_angle(sample.epsilon_rational())), c2 = sqr(cos_theta);
  const int n = surface.dimension();
  InstanceTally tally(Bound::AtMost);
  for (const std::vector<Ival>& x : surface_grid(surface, n == 2 ? 4000 : 5000)) {
    const std::optional<SiteId> p = nearest_site(sample, x);
    if (!p) {
      tally.skip("nearest sample point undecided");
      continue;
    }
    const SiteTruth& t = sample.site_truth(*p);
    const auto w = difference(x, to_ival(sample.points().exact_point(*p)));
    const Ival reach = t.truth.feature_size * cos_theta;
    const std::vector<Ival> normal_x = surface_normal(surface, x);
    for (int sign : {+1, -1}) {
      const auto m = signed_normal(normal_x, sign), axis = signed_normal(t.normal, sign);
      const LineConeQuadratic quadratic = line_cone_quadratic(w, m, axis, c2);
      const Ival &A = quadratic.A, &B = quadratic.B, &C = quadratic.C;
      if (compare(A, Bound::Above, Ival(0)) != std::optional<bool>(true) ||
          compare(C, Bound::Below, Ival(0)) != std::optional<bool>(true)) {
        tally.skip("A > 0, C < 0 not certain");
        continue;
      }
      const Ival root = (Ival(0) - B + sqrt(sqr(B) - Ival(4) * A * C)) / (Ival(2) * A);
      const auto y_p = along(w, root, m);  // y − p
      const Witness witness = [&] {
        return nlohmann::json{{"x", point_json(x)},      {"p", site_witness(sample, *p)},
                              {"cone", sign > 0 ? "O_p (n+)" : "M_p (n-)"}, {"s", interval_json(root)},
                              {"y", point_json(along(x, root, m))}, {"distance_y_p", interval_json(sqrt(squared_norm(y_p)))},
                              {"reach", interval_json(reach)}};
      };
      const std::optional<bool> upper = compare(dot(y_p, axis), Bound::Above, Ival(0));
      if (upper == std::optional<bool>(false)) {
        tally.record_decided(false, 1e9, witness);  // the ray meets only the opposite nappe (value shown as 1e9)
        continue;
      }
      if (!upper) {
        tally.skip("nappe undecided");
        continue;
      }
      tally.record(sqrt(squared_norm(y_p)) / reach, Ival(1), witness);
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_4_3() {
  Check c;
  c.id = "lem-4.3";
  c.reference = "Lemma 4.3";
  c.lines = "4638-4641";
  c.statement = "ε ≤ 0.05, x ∈ V_p ∩ Σ ⇒ the ray from x along n⁺_x (n⁻_x) hits O_p (M_p)";
  c.measures = "a certified parameter grid of Σ, x in the certain V_p: the ray's cone intersection, exact quadratic in enclosures";
  c.run = [c](SampleContext& s) { return run_lemma_4_3(c, s); };
  return c;
}

}  // namespace flowcert::checks
