// Lemma 3.2 (thesis.txt lines 3481-3612). For x ∈ Rⁿ ∖ (Σ ∪ M) with ‖x − x̂‖ = λf(x̂), B_µ the
// medial ball tangent at x̂ on x's side, B_f the ball of radius f(x̂) tangent at x̂ on the other
// side, µ₀ = µ(x)/f(x̂), L(x) = B(x, ℓ(ε,λ)f(x̂)) ∖ (B_µ ∪ B_f), ℓ(ε,λ) = √(λ² + ε²(1+λ)):
//   1. A_P(x) ⊂ L(x);
//   2. L(x) ⊂ B(x, r_µ₀(ε,λ)f(x̂)) ⊆ B(x, r(ε,λ)f(x̂)), r_µ₀ = ε√((1+λ)/(1−λ/µ₀)),
//      r = ε√((1+λ)/(1−λ));
//   3. L(x) lies in the cone with apex x, axis x̂ − x, half-angle ψ = arcsin(r(ε,λ)/ℓ(ε,λ)).
// Measured at every critical point of index ≥ 1 and at random probes (µ(x) < ∞, x ∉ Σ ∪ M), on
// the points a ∈ A_P(x) (exact), which lie in L(x) whenever part 1 holds. Bµ and B_f are taken
// open (they avoid Σ; their boundaries touch it at x̂). "a ∉ open B_µ" that an enclosure cannot
// decide is decided exactly where the surface can (Surface::medial_sphere_side): inside a torus,
// a sample point on the circle along which B_µ touches Σ lies on B_µ's sphere exactly, which only
// an exact sample (--exact) makes visible. Part 2 as stated centres the ball at x;
// the proof computes r as the distance from x̂ of the farthest point of L(x): that reading is
// reported as measured.proof_reading (docs/errata.md).
#include "flowcert/proofs/checks/check.h"

namespace flowcert::checks {

namespace {

struct Site {
  ExactPoint x;
  std::vector<SiteId> closest;
  const GroundTruth* truth;
  Witness witness;
};

/// The points the lemma is measured at: critical points of index ≥ 1 and random probes.
std::vector<Site> lemma_points(SampleContext& sample, InstanceTally& tally) {
  std::vector<Site> out;
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  auto usable = [&](const GroundTruth& t) {
    if (t.centre_at_infinity) return tally.skip("µ(x) = ∞"), false;
    if (t.closest_status != GroundTruth::Closest::Unique || t.centre.empty()) return tally.skip("x ∈ Σ ∪ M"), false;
    return true;
  };
  for (std::size_t i = 0; i < critical.size(); ++i) {
    if (critical[i].index == 0 || !usable(truth[i].truth)) continue;
    out.push_back({critical[i].location, critical[i].simplex.vertices(), &truth[i].truth,
                   [&sample, i] { return critical_witness(sample, i); }});
  }
  const auto& probes = sample.probes();
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (!usable(probes[i].truth)) continue;
    out.push_back({probes[i].x, probes[i].gradient.closest_sites, &probes[i].truth,
                   [&probes, i] { return nlohmann::json{{"probe", i}, {"x", point_json(probes[i].x)}}; }});
  }
  return out;
}

bool exactly_on_surface(SampleContext& sample, SiteId a) {
  return sample.surface()->side(sample.points().exact_point(a)) == CGAL::ON_ORIENTED_BOUNDARY;
}

Verdict prepare(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = {sample.has_surface()};
  if (!sample.surface()) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  return v;
}

nlohmann::json with_site(const Witness& witness, SiteId a, SampleContext& sample) {
  nlohmann::json w = witness();
  w["a"] = a.value();
  w["a_point"] = point_json(sample.points().exact_point(a));
  return w;
}

Verdict run_part1(const Check& check, SampleContext& sample) {
  Verdict v = prepare(check, sample);
  if (!sample.surface()) return v.status = Status::HypothesisUnmet, v.detail = "needs a surface", v;
  v.quantity = "max ‖a − x‖/(ℓ(ε,λ)f(x̂)) over a ∈ A_P(x)";
  const Ival eps = Ival(sample.epsilon_rational());
  InstanceTally radius(Bound::AtMost), medial_ball(Bound::AtLeast), feature_ball(Bound::AtLeast);
  std::size_t medial_sphere_exact = 0;  // instances the enclosures left open, decided exactly
  for (const Site& x : lemma_points(sample, radius)) {
    const GroundTruth& t = *x.truth;
    const Ival& f = t.feature_size;
    const Ival& s = t.distance;
    const Ival ell_f = sqrt(s * s + eps * eps * f * (f + s));  // ℓ(ε,λ)f(x̂)
    const auto xi = to_ival(x.x);
    const auto outward = difference(xi, t.closest);  // x − x̂ = s·n toward x's side
    std::vector<Ival> centre_f;                        // centre of B_f: x̂ − f·(x − x̂)/s
    for (std::size_t a = 0; a < xi.size(); ++a) centre_f.push_back(t.closest[a] - f * outward[a] / s);
    for (SiteId a : x.closest) {
      const auto ai = to_ival(sample.points().exact_point(a));
      const Witness w = [&] { return with_site(x.witness, a, sample); };
      radius.record(sqrt(squared_norm(difference(ai, xi))) / ell_f, Ival(1), w);
      const Ival to_medial_sphere = sqrt(squared_norm(difference(ai, t.centre))) / t.mu;
      if (compare(to_medial_sphere, Bound::AtLeast, Ival(1))) {
        medial_ball.record(to_medial_sphere, Ival(1), w);
      } else if (const auto exact_side = exactly_on_surface(sample, a)
                                             ? sample.surface()->medial_sphere_side(x.x, sample.points().exact_point(a))
                                             : std::nullopt) {
        // a on (or off) the medial sphere, decided exactly where the enclosure could not; only
        // for a exactly on Σ (a double a step off Σ would be decided by its rounding)
        ++medial_sphere_exact;
        medial_ball.record_decided(*exact_side != CGAL::NEGATIVE, *exact_side == CGAL::ZERO ? 1.0 : surfaces::lower_double(to_medial_sphere), w);
      } else {
        medial_ball.record(to_medial_sphere, Ival(1), w);
      }
      feature_ball.record(sqrt(squared_norm(difference(ai, centre_f))) / f, Ival(1), w);
    }
  }
  v.bound = 1;
  finish_verdict(v, radius, sample);
  medial_ball.finish_secondary(v, "outside_medial_ball", "min ‖a − x̌‖/µ(x) (a ∉ open B_µ: ≥ 1)");
  v.measured["outside_medial_ball"]["decided_exactly"] = medial_sphere_exact;
  feature_ball.finish_secondary(v, "outside_feature_ball", "min ‖a − c_f‖/f(x̂) (a ∉ open B_f: ≥ 1)");
  return v;
}

/// Part 2's two readings over the same points, measured once per sample: the ball centred at x
/// (as printed) and at x̂ (as the proof computes r: the distance from x̂ of the farthest point of
/// L(x); docs/errata.md, lem-3.2-2), and the nested inclusion both share.
struct Part2Readings {
  InstanceTally at_x{Bound::AtMost}, at_x_hat{Bound::AtMost}, nested{Bound::AtMost};
};

Part2Readings measure_part2(SampleContext& sample) {
  Part2Readings m;
  InstanceTally skipped(Bound::AtMost);  // the points lemma_points leaves out, for both readings
  const std::vector<Site> points = lemma_points(sample, skipped);
  m.at_x = skipped;
  m.at_x_hat = skipped;
  const Ival eps = Ival(sample.epsilon_rational());
  for (const Site& x : points) {
    const GroundTruth& t = *x.truth;
    const Ival& f = t.feature_size;
    const Ival lambda = t.distance / f, mu0 = t.mu / f;
    const Ival r_mu0 = eps * sqrt((Ival(1) + lambda) / (Ival(1) - lambda / mu0));
    const auto xi = to_ival(x.x);
    for (SiteId a : x.closest) {
      const auto ai = to_ival(sample.points().exact_point(a));
      const Ival distance = sqrt(squared_norm(difference(ai, xi)));
      const Ival distance_x_hat = sqrt(squared_norm(difference(ai, t.closest)));
      const auto witness = [&] {
        nlohmann::json w = with_site(x.witness, a, sample);
        w["lambda"] = interval_json(lambda);
        w["f_hat"] = interval_json(f);
        w["distance_a_x"] = interval_json(distance);
        w["distance_a_x_hat"] = interval_json(distance_x_hat);
        w["r_mu0_f"] = interval_json(r_mu0 * f);
        return w;
      };
      m.at_x.record(distance / (r_mu0 * f), Ival(1), witness);
      m.at_x_hat.record(distance_x_hat / (r_mu0 * f), Ival(1), witness);
    }
    const auto below_one = compare(lambda, Bound::Below, Ival(1));
    if (!below_one || !*below_one) {
      m.nested.skip("λ ≥ 1: r(ε,λ) undefined");
      continue;
    }
    const Ival r = eps * sqrt((Ival(1) + lambda) / (Ival(1) - lambda));
    const Ival nested_ratio = r_mu0 / r;  // ≤ 1 ⟺ µ₀ ≥ 1 ⟺ µ(x) ≥ f(x̂)
    const auto excess = compare(nested_ratio, Bound::AtMost, Ival(1)) ? std::nullopt
                                                                      : sample.surface()->medial_radius_excess(x.x);
    if (excess) {  // µ(x) = f(x̂) (or not) decided exactly where the enclosures overlap
      m.nested.record_decided(*excess != CGAL::NEGATIVE, *excess == CGAL::ZERO ? 1.0 : surfaces::upper_double(nested_ratio),
                              x.witness);
    } else {
      m.nested.record(nested_ratio, Ival(1), x.witness);
    }
  }
  return m;
}

Verdict run_part2_reading(const Check& check, SampleContext& sample, bool centred_at_x_hat) {
  Verdict v = prepare(check, sample);
  if (!sample.surface()) return v.status = Status::HypothesisUnmet, v.detail = "needs a surface", v;
  v.quantity = centred_at_x_hat ? "max ‖a − x̂‖/(r_µ₀(ε,λ)f(x̂)) over a ∈ A_P(x) ⊂ L(x)"
                                : "max ‖a − x‖/(r_µ₀(ε,λ)f(x̂)) over a ∈ A_P(x) ⊂ L(x)";
  const Part2Readings& m = sample.shared_result<Part2Readings>("lem-3.2-2.readings", [&] { return measure_part2(sample); });
  v.bound = 1;
  finish_verdict(v, centred_at_x_hat ? m.at_x_hat : m.at_x, sample);
  m.nested.finish_secondary(v, "nested_balls", "r_µ₀(ε,λ)/r(ε,λ) (B(x, r_µ₀f) ⊆ B(x, rf): ≤ 1)");
  if (!centred_at_x_hat)
    v.measured["proof_reading"] = {
        {"quantity", "max ‖a − x̂‖/(r_µ₀(ε,λ)f(x̂)): the ball centred at x̂, as the proof computes r"},
        {"worst", m.at_x_hat.worst() ? nlohmann::json(*m.at_x_hat.worst()) : nlohmann::json()},
        {"instances_violated", m.at_x_hat.violated()},
        {"check", "lem-3.2-2-corrected"}};
  return v;
}

Verdict run_part2(const Check& check, SampleContext& sample) { return run_part2_reading(check, sample, false); }
Verdict run_part2_corrected(const Check& check, SampleContext& sample) {
  return run_part2_reading(check, sample, true);
}

Verdict run_part3(const Check& check, SampleContext& sample) {
  Verdict v = prepare(check, sample);
  if (!sample.surface()) return v.status = Status::HypothesisUnmet, v.detail = "needs a surface", v;
  v.quantity = "max over a ∈ A_P(x) of ∠(a − x, x̂ − x) − ψ(ε,λ), degrees";
  const Ival eps = Ival(sample.epsilon_rational());
  InstanceTally cone(Bound::AtMost);
  const Ival to_degrees = Ival(180) / certified::pi();
  for (const Site& x : lemma_points(sample, cone)) {
    const GroundTruth& t = *x.truth;
    const Ival& f = t.feature_size;
    const Ival lambda = t.distance / f;
    const auto below_one = compare(lambda, Bound::Below, Ival(1));
    if (!below_one || !*below_one) {
      cone.skip("λ ≥ 1: r(ε,λ) undefined");
      continue;
    }
    const Ival r = eps * sqrt((Ival(1) + lambda) / (Ival(1) - lambda));
    const Ival ell = sqrt(lambda * lambda + eps * eps * (Ival(1) + lambda));
    const auto in_domain = compare(r / ell, Bound::AtMost, Ival(1));
    if (!in_domain || !*in_domain) {
      cone.skip(in_domain ? "r > ℓ: arcsin(r/ℓ) undefined" : "r/ℓ not separated from 1");
      continue;
    }
    const Ival psi = asin(r / ell) * to_degrees;
    const auto xi = to_ival(x.x);
    const auto axis = difference(t.closest, xi);
    for (SiteId a : x.closest) {
      const auto ai = to_ival(sample.points().exact_point(a));
      cone.record(angle_degrees(difference(ai, xi), axis) - psi, Ival(0), [&] { return with_site(x.witness, a, sample); });
    }
  }
  v.bound = 0;
  finish_verdict(v, cone, sample);
  return v;
}

Check make(const std::string& part, const std::string& statement, const std::string& measures,
           Verdict (*run)(const Check&, SampleContext&)) {
  Check c;
  c.id = "lem-3.2-" + part;
  c.reference = "Lemma 3.2 (" + part + ")";
  c.lines = "3481-3612";
  c.statement = statement;
  c.measures = measures;
  c.run = [c, run](SampleContext& s) { return run(c, s); };
  return c;
}

}  // namespace

Check lemma_3_2_part1() {
  return make("1", "x ∉ Σ∪M, s(x) = λf(x̂) ⇒ A_P(x) ⊂ L(x) = B(x, ℓ(ε,λ)f(x̂)) ∖ (B_µ ∪ B_f)",
              "‖a − x‖ ≤ ℓf, a ∉ B_µ, a ∉ B_f for a ∈ A_P(x) at critical points and random probes", run_part1);
}
Check lemma_3_2_part2() {
  return make("2", "L(x) ⊂ B(x, r_µ₀(ε,λ)f(x̂)) ⊆ B(x, r(ε,λ)f(x̂))",
              "‖a − x‖ ≤ r_µ₀f for a ∈ A_P(x) ⊂ L(x); r_µ₀ ≤ r", run_part2);
}
// The ball centred at x̂, as the proof computes r (docs/errata.md, lem-3.2-2).
Check lemma_3_2_part2_corrected() {
  return corrected_check(lemma_3_2_part2(), "Lemma 3.2 (2), corrected centre",
                         "L(x) ⊂ B(x̂, r_µ₀(ε,λ)f(x̂)) ⊆ B(x̂, r(ε,λ)f(x̂)) (the ball centred at x̂, as the proof computes r)",
                         run_part2_corrected, "‖a − x̂‖ ≤ r_µ₀f for a ∈ A_P(x) ⊂ L(x); r_µ₀ ≤ r");
}
Check lemma_3_2_part3() {
  return make("3", "L(x) lies in the cone with apex x, axis x̂ − x, half-angle ψ = arcsin(r(ε,λ)/ℓ(ε,λ))",
              "∠(a − x, x̂ − x) ≤ ψ for a ∈ A_P(x) ⊂ L(x)", run_part3);
}

}  // namespace flowcert::checks
