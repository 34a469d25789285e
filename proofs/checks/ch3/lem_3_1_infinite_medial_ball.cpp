// Lemma 3.1 (thesis.txt lines 3463-3469): "Let x be a point in Rⁿ ∖ (Σ ∪ M) with µ(x) = ∞.
// Then, x is not a critical point of h_P and the angle between the vectors x̌ − x and v_P(x) is
// strictly less than π/2."
//
// Measured: (a) no critical point of h_P has µ = ∞ (exact critical points, certified ground
// truth), minima excluded: they are the sample points, on Σ; one no farther from Σ than the
// farthest sample point (P is on Σ up to rounding) is undecided; (b) at random probe points with µ(x) = ∞ — x̌ at infinity on the ray from x̂ through x,
// so x̌ − x points along x − x̂ — the certified ∠(x − x̂, v_P(x)) with v_P(x) exact, < 90°.
#include "flowcert/proofs/checks/check.h"

#include <optional>

namespace flowcert::checks {

static Verdict run_lemma_3_1(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "angle(x̌ − x, v_P(x)) in degrees at probe points with µ(x) = ∞";
  InstanceTally probes(Bound::Below);
  for (std::size_t i = 0; i < sample.probes().size(); ++i) {
    const Probe& p = sample.probes()[i];
    if (!p.truth.centre_at_infinity) {
      probes.skip("µ(x) finite");
      continue;
    }
    if (p.truth.closest_status != GroundTruth::Closest::Unique || p.truth.side == CGAL::ON_ORIENTED_BOUNDARY) {
      probes.skip("x ∈ Σ ∪ M");
      continue;
    }
    nlohmann::json w{{"probe", i}, {"x", point_json(p.x)}, {"v_P", point_json(p.gradient.vector)}};
    if (p.gradient.critical()) {
      probes.record_decided(false, 180, w);  // a critical point: the first conclusion fails
      continue;
    }
    const auto outward = difference(to_ival(p.x), p.truth.closest);
    probes.record(angle_degrees(outward, to_ival(p.gradient.vector)), Ival(90), w);
  }
  InstanceTally critical(Bound::AtMost);
  // max over p of the certified upper end of s(p), computed only if a critical point needs it
  // (the sites' ground truth is otherwise not needed here)
  std::optional<Rational> sample_distance_from_sigma;
  const auto distance_from_sigma = [&]() -> const Rational& {
    if (!sample_distance_from_sigma) {
      sample_distance_from_sigma = Rational(0);
      for (std::uint32_t p = 0; p < sample.points().size(); ++p)
        sample_distance_from_sigma = std::max(*sample_distance_from_sigma, sample.site_truth(SiteId(p)).truth.distance.upper());
    }
    return *sample_distance_from_sigma;
  };
  const auto& truth = sample.critical_truth();
  const auto& points = sample.critical_points();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    // minima are the sample points, on Σ by hypothesis (off it by rounding only): x ∉ Σ excludes them
    if (points[i].index == 0 || !truth[i].truth.centre_at_infinity) continue;
    // P is on Σ only up to rounding: a critical point no farther from Σ than the farthest sample
    // point — the midpoint of two sample points 10⁻¹⁵ apart, both just outside (fuzz_theorem_check)
    // — may lie on or inside Σ for the exact sample the doubles stand for: undecided.
    const std::optional<bool> beyond_rounding =
        compare(truth[i].truth.distance, Bound::Above, Ival(distance_from_sigma()));
    if (beyond_rounding != std::optional<bool>(true)) {
      // a count of 0 or 1 violations: an enclosure straddling the bound
      critical.record(Ival(Rational(0), Rational(1)), Ival(Rational(1, 2)), [&] {
        nlohmann::json w = critical_witness(sample, i);
        w["within_rounding_of_sigma"] = true;
        return w;
      });
      continue;
    }
    critical.record_decided(false, 1, [&] { return critical_witness(sample, i); });
  }
  v.bound = 90;
  finish_verdict(v, probes, sample);
  critical.finish_secondary(v, "critical_points_with_infinite_mu", "critical points with µ(c) = ∞ (must be none)");
  return v;
}

Check lemma_3_1() {
  Check c;
  c.id = "lem-3.1";
  c.reference = "Lemma 3.1";
  c.lines = "3463-3469";
  c.statement = "x ∈ Rⁿ∖(Σ∪M), µ(x) = ∞ ⇒ x is not critical and ∠(x̌ − x, v_P(x)) < π/2";
  c.measures = "critical points with µ = ∞ (none allowed); ∠(x − x̂, v_P(x)) < 90° at random probes with µ = ∞";
  c.run = [c](SampleContext& s) { return run_lemma_3_1(c, s); };
  return c;
}

}  // namespace flowcert::checks
