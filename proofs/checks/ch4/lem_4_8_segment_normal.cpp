// Lemma 4.8 (thesis.txt lines 4834-4846, citing [2]): "For any two points p, q ∈ Σ, the angle
// between segment pq and either of n⁺_p and n⁻_p is greater than π/2 − arcsin(‖p − q‖/(2f(p)))."
//
// Measured on every Delaunay edge of the sample, both ways (base p, then base q), at the surface
// points p̂, q̂ the double samples stand for. The angle to the nearer of n⁺_p, n⁻_p = −n⁺_p is the
// acute angle α between the line pq and the normal line, and
//   α > π/2 − arcsin(t), t = ‖p − q‖/(2f(p)) ≤ 1  ⟺  cos α < t  ⟺  2f(p)|⟨q − p, n_p⟩| < ‖q − p‖²,
// so the certified value is 2f(p)|⟨q − p, n_p⟩|/‖q − p‖², which must be < 1 (no transcendental
// function involved). Pairs with ‖p − q‖ > 2f(p) are outside the statement (arcsin undefined) and
// are skipped. No ε hypothesis: the statement has none. Any dimension (the proof of [2] is planar).
//
// Erratum (docs/errata.md, lem-4.8): the strict inequality fails whenever q lies on the sphere
// of a ball of radius f(p) tangent at p — the medial ball when µ = f. On a sphere every pair is
// such a case, on a torus every pair on a common meridian circle: the value is exactly 1 there,
// which exact samples (--exact) decide. `lem-4.8-corrected` is the non-strict bound "at least",
// as [2] states it and as Lemmas 4.9 and 4.10 use it.
#include "flowcert/proofs/checks/chapter4_local.h"

namespace flowcert::checks {

static Verdict run_lemma_4_8(const Check& check, SampleContext& sample, Bound direction) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = {sample.has_surface()};
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.quantity = direction == Bound::Below
                   ? "max 2f(p)|⟨q − p, n_p⟩|/‖q − p‖² over Delaunay edges pq (< 1 ⟺ the angle bound holds)"
                   : "max 2f(p)|⟨q − p, n_p⟩|/‖q − p‖² over Delaunay edges pq (≤ 1 ⟺ the non-strict bound holds)";
  InstanceTally tally(direction);
  std::optional<double> min_margin_degrees;
  for (const Simplex& e : delaunay_faces(sample, 1)) {
    for (int base = 0; base < 2; ++base) {
      const SiteId p = e[base], q = e[1 - base];
      // first in MPFI alone; then, where that leaves the comparison open, with the exact tags of
      // an exact sample's p̂, q̂, n_p and f(p) (rational there on spheres and on the tori's
      // rational points), which decide the equality cases
      std::vector<Ival> u;
      Ival length2, f, value;
      std::optional<bool> in_domain;
      for (bool exact : {false, true}) {
        const auto tag = [exact](const auto& x) { return exact ? x : untagged(x); };
        u = difference(tag(on_surface(sample, q)), tag(on_surface(sample, p)));
        length2 = squared_norm(u);
        f = tag(sample.site_truth(p).truth.feature_size);
        in_domain = compare(length2, Bound::AtMost, Ival(4) * f * f);
        if (in_domain != std::optional<bool>(true)) continue;
        value = Ival(2) * f * sqrt(sqr(dot(u, tag(sample.site_truth(p).normal)))) / length2;  // 2f|⟨u, n⟩|/‖u‖²
        if (compare(value, direction, Ival(1))) break;
      }
      if (in_domain != std::optional<bool>(true)) {
        tally.skip(in_domain ? "‖p − q‖ > 2f(p): arcsin undefined" : "‖p − q‖ vs 2f(p) undecided");
        continue;
      }
      tally.record(value, Ival(1), [&] {
        nlohmann::json w{{"p", site_witness(sample, p)}, {"q", site_witness(sample, q)}};
        w["angle_degrees"] = interval_json(line_angle_degrees(u, sample.site_truth(p).normal));
        const Ival bound = Ival(90) - asin(sqrt(length2) / (Ival(2) * f)) * Ival(180) / pi();
        w["bound_degrees"] = interval_json(bound);
        return w;
      });
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_4_8() {
  Check c;
  c.id = "lem-4.8";
  c.reference = "Lemma 4.8";
  c.lines = "4834-4846";
  c.statement = "p, q ∈ Σ ⇒ ∠(pq, n±_p) > π/2 − arcsin(‖p − q‖/(2f(p)))";
  c.measures = "every Delaunay edge pq of the sample, both ways, at p̂, q̂ ∈ Σ: 2f(p)|⟨q − p, n_p⟩|/‖q − p‖² < 1";
  c.run = [c](SampleContext& s) { return run_lemma_4_8(c, s, Bound::Below); };
  return c;
}

Check lemma_4_8_corrected() {
  return corrected_check(
      lemma_4_8(), "Lemma 4.8, non-strict (as [2] states it)",
      "p, q ∈ Σ ⇒ ∠(pq, n±_p) ≥ π/2 − arcsin(‖p − q‖/(2f(p))) (equality: q on the sphere of radius f(p) tangent at p)",
      [](const Check& c, SampleContext& s) { return run_lemma_4_8(c, s, Bound::AtMost); },
      "every Delaunay edge pq of the sample, both ways, at p̂, q̂ ∈ Σ: 2f(p)|⟨q − p, n_p⟩|/‖q − p‖² ≤ 1");
}

}  // namespace flowcert::checks
