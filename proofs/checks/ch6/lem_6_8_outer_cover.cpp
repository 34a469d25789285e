// Lemma 6.8 (thesis.txt lines 7556-7574): "Let λ < 1/2 and let D be the subcomplex of Del P1
// consisting of all n-simplices whose circumcenters are contained in S*_λ, along with all proper
// faces of such simplices. Then |D| covers conv P1 ∩ S*_δ for δ > 9ε²."
//
// S*_λ = S* ∖ Σ_λ (outside S ∪ Σ, s ≥ λf). The statement is for every λ < 1/2, so a point x is
// covered for all of them iff a cell holding x has its circumcentre c outside S with
// s(c)/f(ĉ) ≥ 1/2. Measured on the sample itself (P1 = P; the statement states no ε bound, the
// proof uses Lemmas 6.4 and 6.7, whose ε ≤ 1/10 is taken as a hypothesis): the rational points
// x = p + k·f(p)·n_p (outward, k ∈ {12ε², 1/20, 1/10, 1/5, 2/5}) at up to 120 random sample
// points p (80 in space), instances when x is certainly outside S with δ_x = s(x)/f(x̂) > 9ε² and x lies in a Delaunay
// cell (exact signs; searched in p's 2-ring) with x in its interior (x on a face could be covered
// by a neighbour). x outside conv P is located in Del P1 (P1 = P ∪ the sphere of Sec. 6.2, the
// statement's conv P1) and measured as the secondary family `in_del_p1` (P0's ε-sampling is not
// certified). Holds iff c is outside S with
// s(c)/f(ĉ) ≥ 1/2, certified; `lambda_eps` records the weaker λ = ε of Lemma 6.9. On a convex
// surface the outside of S misses conv P: only `in_del_p1` has instances there.
// `tamper_lemma_6_8_centre` lets tests replace c (a constructed counterexample).
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {



static Verdict run_lemma_6_8(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 10), "1/10 (Lemmas 6.4, 6.7, which the proof uses)"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "min s(c)/f(ĉ) (c outside S) over circumcentres of cells holding x ∈ conv P ∩ S*_δ, δ > 9ε²";
  v.bound = 0.5;
  InstanceTally tally(Bound::AtLeast), weak(Bound::AtLeast), extension(Bound::AtLeast);
  if (beyond_measuring_budget(v, sample, 5000)) {  // below the hypotheses only small samples: decided
    finish_verdict(v, tally, sample);
    return v;
  }
  const ExtendedComplex& p1 = extended_complex(sample);
  const std::size_t sites = sample.points().dimension() == 3 ? 80 : 120;
  const Rational e = sample.epsilon_rational();
  const double eps2 = e.get_d() * e.get_d();
  const Ival nine_eps2 = Ival(9) * Ival(e) * Ival(e);
  for (const NormalProbe& probe :
       normal_probes(sample, sample.options().seed * 5003 + 19, sites, {12 * eps2, 0.05, 0.1, 0.2, 0.4}, true, &p1)) {
    if (!probe.skip.empty()) {
      tally.skip(probe.skip);
      continue;
    }
    const auto far = compare(probe.delta, Bound::Above, nine_eps2);
    if (probe.truth.side != CGAL::ON_POSITIVE_SIDE || !far || !*far) {
      tally.skip("x not certainly in S*_δ for a δ > 9ε²");
      continue;
    }
    if (!probe.cell) {
      tally.skip("x in no cell of the 2-ring of p, in Del P or Del P1");
      continue;
    }
    const Kernel& kernel = probe.in_extension ? p1.kernel() : sample.kernel();
    if (kernel.barycentric_signs(*probe.cell, probe.x).any_zero()) {
      tally.skip("x on a face of its cell");
      continue;
    }
    const ExactPoint& x = probe.x;
    const ExactPoint c = probe_circumcentre(sample, probe, "lem-6.8", &p1);
    InstanceTally& family = probe.in_extension ? extension : tally;
    const GroundTruth tc = sample.truth_at(c);
    auto witness = [&, c] {
      return nlohmann::json{{"site", probe.site.value()}, {"x", point_json(x)}, {"delta_x", interval_json(probe.delta)},
                            {"tau", site_list(*probe.cell)}, {"circumcentre", point_json(c)},
                            {"side_c", tc.side == CGAL::ON_POSITIVE_SIDE ? "outside" : "inside or on Σ"},
                            {"s_over_f_c", interval_json(relative_distance(tc))}};
    };
    if (tc.side != CGAL::ON_POSITIVE_SIDE) {
      family.record_decided(false, -1, witness);
      if (!probe.in_extension) weak.record_decided(false, -1, witness);
      continue;
    }
    family.record(relative_distance(tc), Ival(Rational(1, 2)), witness);
    if (!probe.in_extension) weak.record(relative_distance(tc), Ival(e), witness);
  }
  finish_verdict(v, tally, sample);
  weak.finish_secondary(v, "lambda_eps", "s(c)/f(ĉ) ≥ ε (c ∈ S*_ε, the D of Lemma 6.9)");
  extension.finish_secondary(v, "in_del_p1", "s(c)/f(ĉ) ≥ 1/2 for x outside conv P, in a cell of Del P1 (P0 the Sec. 6.2 "
                                             "sphere, its ε-sampling not certified)");
  return v;
}

Check lemma_6_8() {
  Check c;
  c.id = "lem-6.8";
  c.reference = "Lemma 6.8";
  c.lines = "7556-7574";
  c.statement = "λ < 1/2, D = the cells of Del P1 with circumcentre in S*_λ and their faces ⇒ |D| ⊇ conv P1 ∩ S*_δ for "
                "δ > 9ε²";
  c.measures = "x = p + kf(p)n_p outside S with δ_x > 9ε², in a Delaunay cell (exact); its circumcentre must be outside S "
               "with s(c)/f(ĉ) ≥ 1/2 (every λ < 1/2), certified; λ = ε as a secondary family";
  c.run = [c](SampleContext& s) { return run_lemma_6_8(c, s); };
  return c;
}

}  // namespace flowcert::checks
