// Theorem 6.11 (thesis.txt lines 7969-7982): "For ε ≤ 0.03, the output I of the Wrap algorithm is
// contained in S ∪ Σ_{9ε²} and includes S_{9ε²} = S ∖ Σ_{9ε²}."
//
// Measured on the modified Wrap (as for thm-6.15): probe points y (the barycentre and one random
// interior point, exact rationals) of up to 3000 random Delaunay simplices of dimension ≥ 1. A
// probe of a kept simplex outside S, or of a removed simplex inside S, must satisfy
// s(y) ≤ 9ε² f(ŷ); the measured value is s(y)/(9ε² f(ŷ)) ≤ 1, certified. (Σ_δ is the set of
// points with s(y) < δ f(ŷ), thesis Sec. 1.6; the boundary case is counted as inside.) Probes on
// the medial axis are skipped.
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/wrap_common.h"

#include <algorithm>

namespace flowcert::checks {

static Verdict run_theorem_6_11(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  push_wrap_hypotheses(v, sample, Rational(3, 100), "0.03");
  v.quantity = "max s(y)/(9ε² f(ŷ)) over probes y of kept simplices outside S and removed simplices inside S";
  v.bound = 1;
  InstanceTally tally(Bound::AtMost);
  if (beyond_measuring_budget(v, sample, 50000)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  WrapRun run = run_modified_wrap(sample);
  push_flow_hypotheses(v, *run.flow, &run.undecided);
  const WrapFlow& flow = *run.flow;
  const Rational e = sample.epsilon_rational();
  const Ival nine_eps2 = Ival(9) * Ival(e) * Ival(e);
  const int n = flow.dimension();
  SampleRandom random(sample.options().seed * 7919 + 17);
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = flow.first(1); i < flow.size(); ++i) ids.push_back(i);
  const std::size_t budget = 3000;
  if (ids.size() > budget) {
    for (std::size_t k = 0; k < budget; ++k) std::swap(ids[k], ids[k + random.next() % (ids.size() - k)]);
    ids.resize(budget);
  }
  const PointSet& points = sample.points();
  std::size_t probes = 0;
  for (std::uint32_t i : ids) {
    const Simplex& s = flow.simplex(WrapSimplexId(i));
    const bool kept = !run.result.removed[i];
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<Rational> w;
      Rational total(0);
      for (int k = 0; k < s.size(); ++k) {
        w.emplace_back(variant == 0 ? 1L : static_cast<long>(1 + random.next() % 97));
        total += w.back();
      }
      ExactPoint y(static_cast<std::size_t>(n), Rational(0));
      for (int k = 0; k < s.size(); ++k)
        for (int a = 0; a < n; ++a) y[a] += w[k] / total * points.exact(s[k], a);
      const GroundTruth t = sample.truth_at(y);
      ++probes;
      if (t.closest_status != GroundTruth::Closest::Unique) {
        tally.skip("probe on the medial axis");
        continue;
      }
      const bool outside = t.side == CGAL::ON_POSITIVE_SIDE, inside = t.side == CGAL::ON_NEGATIVE_SIDE;
      if (!(kept && outside) && !(!kept && inside)) {
        tally.skip(kept ? "kept probe in S ∪ Σ" : "removed probe outside S");
        continue;
      }
      tally.record(t.distance / (nine_eps2 * t.feature_size), Ival(1), [&, y, kept] {
        return nlohmann::json{{"simplex", site_list(s)}, {"kept_in_I", kept}, {"y", point_json(y)},
                              {"side", kept ? "outside S" : "inside S"}, {"s", interval_json(t.distance)},
                              {"f", interval_json(t.feature_size)}};
      });
    }
  }
  v.measured["probes"] = probes;
  v.measured["I_is_subcomplex"] = run.result.closed;
  v.measured["kept_per_dimension"] = run.result.kept_per_dimension;
  finish_verdict(v, tally, sample);
  return v;
}

Check theorem_6_11() {
  Check c;
  c.id = "thm-6.11";
  c.reference = "Theorem 6.11";
  c.lines = "7969-7982";
  c.statement = "ε ≤ 0.03 ⇒ the output I of (modified) Wrap satisfies |I| ⊂ S ∪ Σ_{9ε²} and |I| ⊃ S ∖ Σ_{9ε²}";
  c.measures = "probes (barycentre + a random point) of up to 3000 Delaunay simplices: kept ones outside S and removed "
               "ones inside S have s(y)/(9ε² f(ŷ)) ≤ 1";
  c.run = [c](SampleContext& s) { return run_theorem_6_11(c, s); };
  return c;
}

}  // namespace flowcert::checks
