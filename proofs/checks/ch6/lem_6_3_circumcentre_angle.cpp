// Lemma 6.3 (thesis.txt lines 7252-7328): "Consider an ε-sample of the surface Σ1 with ε ≤ 1/10.
// For a 0 < δ < 1, let x be a point on the boundary of Σδ, i.e. ‖x − x̂‖/f(x̂) = δ with x̂ ∈ Σ. Let
// τ be a Delaunay n-simplex in Del P1 that contains x and let c be the circumcenter of τ. If c is
// in the same side of Σ as x, then for the angle α = ∠(c − x, x − x̂), cos α ≥ 1 − δ − 6ε."
//
// Measured on the sample itself (as lem-6.4: the statement is about any ε-sample of a surface):
// for up to 200 random sample points p (80 in space), the rational points x = p ± k·f(p)·n_p for
// k ∈ {ε²/2, 3ε², 12ε², 1/20, 1/5} (n_p rounded to doubles) lie on ∂Σ_{δ_x}, δ_x = s(x)/f(x̂)
// certified; instances need 0 < δ_x < 1 certainly. τ is a Delaunay cell holding x (exact
// barycentric signs; searched in p's star and the stars of its vertices, x in none is skipped),
// c its exact circumcentre; x outside conv P (no such cell of Del P) is located the same way in
// Del P1, P1 = P ∪ P0 the sphere of Sec. 6.2 (`ExtendedComplex`; the statement's own Del P1), and
// measured as the secondary family `in_del_p1` (P0's ε-sampling of the sphere is not certified, so
// it is kept apart from the certified primary family); instances whose c is not certainly on x's
// side are skipped (the statement's premise). The instance holds iff cos α ≥ 1 − δ_x − 6ε, cos α = ⟨c − x, x − x̂⟩/
// (‖c − x‖‖x − x̂‖) an MPFI enclosure over the enclosure of x̂. The proof's minimisation is
// refuted (docs/errata.md, lem-6.3-min): this check measures the statement itself.
// `tamper_lemma_6_3_centre` lets tests replace c (a constructed counterexample).
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {



static Verdict run_lemma_6_3(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 10), "1/10"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "min cos α − (1 − δ − 6ε) over x ∈ ∂Σ_δ (0 < δ < 1) whose cell's circumcentre c is on x's side";
  v.bound = 0;
  InstanceTally tally(Bound::AtLeast), extension(Bound::AtLeast);
  if (beyond_measuring_budget(v, sample, 5000)) {  // below the hypotheses only small samples: decided
    finish_verdict(v, tally, sample);
    return v;
  }
  const ExtendedComplex& p1 = extended_complex(sample);
  // In space the 2-ring searches and the ground truth cost more: 80 sites instead of 200.
  const std::size_t sites = sample.points().dimension() == 3 ? 80 : 200;
  const Rational e = sample.epsilon_rational();
  const double eps2 = e.get_d() * e.get_d();
  std::vector<double> offsets;
  for (double k : {eps2 / 2, 3 * eps2, 12 * eps2, 0.05, 0.2}) {
    offsets.push_back(k);
    offsets.push_back(-k);
  }
  std::size_t other_side = 0;
  for (const NormalProbe& probe : normal_probes(sample, sample.options().seed * 7103 + 11, sites, offsets, true, &p1)) {
    if (!probe_applies(probe, tally, Ival(0), Ival(1), false, "(0, 1)", true,
                       "x in no cell of the 2-ring of p, in Del P or Del P1"))
      continue;
    InstanceTally& family = probe.in_extension ? extension : tally;
    const ExactPoint& x = probe.x;
    const GroundTruth& tx = probe.truth;
    const ExactPoint c = probe_circumcentre(sample, probe, "lem-6.3", &p1);
    const GroundTruth tc = sample.truth_at(c);
    if (tc.side != tx.side) {
      ++other_side;
      family.skip("c not on x's side of Σ (premise)");
      continue;
    }
    const std::vector<Ival> xi = to_ival(x);
    const std::vector<Ival> u = difference(to_ival(c), xi), w = difference(xi, tx.closest);
    const Ival cos_alpha = dot(u, w) / (sqrt(squared_norm(u)) * sqrt(squared_norm(w)));
    const Ival bound = Ival(1) - probe.delta - Ival(6) * Ival(e);
    family.record(cos_alpha - bound, Ival(0), [&, c] {
      return nlohmann::json{{"site", probe.site.value()}, {"x", point_json(x)}, {"delta_x", interval_json(probe.delta)},
                            {"tau", site_list(*probe.cell)}, {"circumcentre", point_json(c)},
                            {"cos_alpha", interval_json(cos_alpha)}, {"bound", interval_json(bound)}};
    });
  }
  v.measured["circumcentre_on_the_other_side"] = other_side;
  finish_verdict(v, tally, sample);
  extension.finish_secondary(v, "in_del_p1", "cos α − (1 − δ − 6ε) ≥ 0 for x outside conv P, in a cell of Del P1 (P0 the "
                                             "Sec. 6.2 sphere, its ε-sampling not certified)");
  return v;
}

Check lemma_6_3() {
  Check c;
  c.id = "lem-6.3";
  c.reference = "Lemma 6.3";
  c.lines = "7252-7328";
  c.statement = "ε ≤ 1/10, x ∈ ∂Σ_δ (0 < δ < 1), τ ∋ x a Delaunay n-simplex with circumcentre c on x's side of Σ ⇒ "
                "cos ∠(c − x, x − x̂) ≥ 1 − δ − 6ε";
  c.measures = "x = p ± kf(p)n_p (k = ε²/2, 3ε², 12ε², 1/20, 1/5), δ_x certified in (0, 1); the Delaunay cell holding x "
               "(exact); cos α as an MPFI enclosure against 1 − δ_x − 6ε";
  c.run = [c](SampleContext& s) { return run_lemma_6_3(c, s); };
  return c;
}

}  // namespace flowcert::checks
