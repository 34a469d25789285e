// Lemma 4.9 (thesis.txt lines 4848-4865, citing [2]): "For points p, q, r ∈ Σ, let p be a vertex
// of the triangle pqr with the largest angle and let r be its circumradius. If r = λf(p), then
// the acute angle between the normal to pqr and the normal to surface at p is at most β(λ) where
//   β(λ) = arcsin(λ) + arcsin((2/√3) sin(2 arcsin λ)) ≤ 4λ,  for λ ≤ 1/4."
//
// Read with "for λ ≤ 1/4" governing the statement (β is undefined for larger λ once
// (2/√3) sin(2 arcsin λ) > 1). Measured on every Delaunay triangle of a sample in R³ whose λ is
// certainly ≤ 1/4, at the surface points p̂, q̂, r̂: the certified acute angle ∠(n_pqr, n_p)
// against β(λ) (primary), and β(λ) ≤ 4λ at the same λ (measured.beta_at_most_4_lambda).
// Triangles with λ > 1/4 are skipped (counted); the vertex with the largest angle is the one
// opposite the certainly longest edge (a tie its enclosures cannot break is skipped).
#include "flowcert/proofs/checks/chapter4_local.h"

namespace flowcert::checks {

static std::vector<Ival> cross(const std::vector<Ival>& a, const std::vector<Ival>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// β(λ) of Lemma 4.9, radians (throws IntervalDomainError outside its domain).
static Ival beta(const Ival& lambda) {
  return asin(lambda) + asin(Ival(2) / sqrt(Ival(3)) * sin(Ival(2) * asin(lambda)));
}

static Verdict run_lemma_4_9(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  const bool spatial = sample.points().dimension() == 3;
  v.hypotheses.push_back({"Σ a surface in R³", "a triangle pqr has a normal in R³ only",
                          "R" + std::to_string(sample.points().dimension()), spatial});
  if (!spatial) {
    finish_verdict(v, InstanceTally(Bound::AtMost), sample);
    return v;
  }
  v.quantity = "max ∠(n_pqr, n_p) − β(λ) over Delaunay triangles with λ = R/f(p) ≤ 1/4, degrees (≤ 0)";
  const Ival to_degrees = Ival(180) / pi();
  InstanceTally tally(Bound::AtMost), four_lambda(Bound::AtMost);
  std::size_t measured = 0;
  for (const Simplex& t : delaunay_faces(sample, 2)) {
    // untagged: β(λ) is transcendental, so exact operands (exact samples) could decide nothing
    std::vector<Ival> vertex[3];
    const std::vector<Ival>* x[3];
    for (int i = 0; i < 3; ++i) x[i] = &(vertex[i] = untagged(on_surface(sample, t[i])));
    // squared length of the edge opposite vertex i
    Ival opposite[3];
    for (int i = 0; i < 3; ++i) opposite[i] = squared_norm(difference(*x[(i + 1) % 3], *x[(i + 2) % 3]));
    int largest = -1;
    for (int i = 0; i < 3 && largest < 0; ++i) {
      bool longest = true;
      for (int j = 0; j < 3; ++j)
        if (j != i && compare(opposite[i], Bound::Above, opposite[j]) != std::optional<bool>(true)) longest = false;
      if (longest) largest = i;
    }
    if (largest < 0) {
      tally.skip("largest angle vertex undecided");
      continue;
    }
    const SiteId p = t[largest];
    const auto a = difference(*x[(largest + 1) % 3], *x[largest]);
    const auto b = difference(*x[(largest + 2) % 3], *x[largest]);
    const auto normal = cross(a, b);
    // circumradius R = ‖a‖‖b‖‖a − b‖ / (2‖a × b‖)
    const Ival radius = sqrt(squared_norm(a) * squared_norm(b) * opposite[largest]) / (Ival(2) * sqrt(squared_norm(normal)));
    const Ival lambda = radius / untagged(sample.site_truth(p).truth.feature_size);
    const std::optional<bool> small = compare(lambda, Bound::AtMost, Ival(Rational(1, 4)));
    if (small != std::optional<bool>(true)) {
      tally.skip(small ? "λ > 1/4" : "λ vs 1/4 undecided");
      continue;
    }
    ++measured;
    const Ival angle = line_angle_degrees(normal, untagged(sample.site_truth(p).normal));
    const Ival bound = beta(lambda) * to_degrees;
    const Witness w = [&] {
      nlohmann::json j{{"triangle", site_list(t)}, {"p", site_witness(sample, p)}};
      j["lambda"] = interval_json(lambda);
      j["angle_degrees"] = interval_json(angle);
      j["beta_degrees"] = interval_json(bound);
      return j;
    };
    tally.record(angle - bound, Ival(0), w);
    four_lambda.record(bound - Ival(4) * lambda * to_degrees, Ival(0), w);
  }
  v.measured["triangles_with_lambda_at_most_quarter"] = measured;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  four_lambda.finish_secondary(v, "beta_at_most_4_lambda", "max β(λ) − 4λ, degrees (≤ 0)");
  return v;
}

Check lemma_4_9() {
  Check c;
  c.id = "lem-4.9";
  c.reference = "Lemma 4.9";
  c.lines = "4848-4865";
  c.statement = "p, q, r ∈ Σ, p the largest-angle vertex, R = λf(p), λ ≤ 1/4 ⇒ ∠(n_pqr, n_p) ≤ β(λ) ≤ 4λ";
  c.measures = "R³: every Delaunay triangle with λ ≤ 1/4 at p̂, q̂, r̂ ∈ Σ: certified acute angle vs β(λ), and β(λ) ≤ 4λ";
  c.run = [c](SampleContext& s) { return run_lemma_4_9(c, s); };
  return c;
}

}  // namespace flowcert::checks
