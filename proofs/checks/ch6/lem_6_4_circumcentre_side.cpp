// Lemma 6.4 (thesis.txt lines 7330-7369): "Let P1 be an ε-sample of the surface Σ1 with ε < 1/3.
// Let x be a point on the boundary of Σ_δ for δ > 9ε². Finally, let τ be a Delaunay n-simplex in
// Del P1 containing x and let B = B(c, R) be the ball enclosed by the circumsphere of τ. Then c and
// x are on the same side of Σ."
//
// Measured on the sample itself (no sphere added: the statement is about any ε-sample): for up to
// 200 random sample points p, the rational points x = p ± k·ε²f(p)·n_p (k = 12, 20; n_p the
// normal rounded to doubles) lie on ∂Σ_{δ_x} with δ_x = s(x)/f(x̂) certified; instances need
// 9ε² < δ_x < 1 certainly. τ is a Delaunay cell of the star of p containing x (exact barycentric
// signs; x in no such cell is skipped), c its exact circumcentre; the instance holds iff the
// ground-truth sides of c and x agree (c on Σ counts as a violation). `tamper_lemma_6_4_centre`
// lets tests replace c (a constructed counterexample).
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {



static Verdict run_lemma_6_4(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  Hypothesis eps = sample.epsilon_at_most(Rational(1, 3), "1/3", true);
  v.hypotheses.push_back(eps);
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "probes x on ∂Σ_δ (9ε² < δ < 1) whose Delaunay cell's circumcentre is on the other side of Σ (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  const Rational e = sample.epsilon_rational();
  const Ival nine_eps2 = Ival(9) * Ival(e) * Ival(e);
  const double eps2 = e.get_d() * e.get_d();
  for (const NormalProbe& probe : normal_probes(sample, sample.options().seed * 6151 + 5, 200,
                                                {12 * eps2, -12 * eps2, 20 * eps2, -20 * eps2}, false)) {
    if (!probe_applies(probe, tally, nine_eps2, Ival(1), false, "(9ε², 1)", true, "x in no cell of the star of p"))
      continue;
    const ExactPoint& x = probe.x;
    const GroundTruth& tx = probe.truth;
    const ExactPoint c = probe_circumcentre(sample, probe, "lem-6.4");
    const GroundTruth tc = sample.truth_at(c);
    const bool same = tc.side == tx.side;
    tally.record_decided(same, same ? 0 : 1, [&, c] {
      return nlohmann::json{{"site", probe.site.value()}, {"x", point_json(x)}, {"delta_x", interval_json(probe.delta)},
                            {"tau", site_list(*probe.cell)}, {"circumcentre", point_json(c)},
                            {"side_x", tx.side == CGAL::ON_NEGATIVE_SIDE ? "inside" : "outside"},
                            {"side_c", tc.side == CGAL::ON_NEGATIVE_SIDE ? "inside"
                                                                        : (tc.side == CGAL::ON_POSITIVE_SIDE ? "outside" : "on Σ")}};
    });
  }
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_4() {
  Check c;
  c.id = "lem-6.4";
  c.reference = "Lemma 6.4";
  c.lines = "7330-7369";
  c.statement = "ε < 1/3, x ∈ ∂Σ_δ with δ > 9ε², τ a Delaunay n-simplex containing x, c its circumcentre ⇒ c and x "
                "on the same side of Σ";
  c.measures = "points x = p ± kε²f(p)n_p (k = 12, 20) with δ_x certified in (9ε², 1); the Delaunay cell of p's star "
               "holding x (exact); ground-truth sides of its circumcentre and of x";
  c.run = [c](SampleContext& s) { return run_lemma_6_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
