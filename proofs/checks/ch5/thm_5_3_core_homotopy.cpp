// Theorem 5.3 (thesis.txt lines 6223-6226): "Let ε ≤ 0.14 and let P be an ε-sample of a smooth
// surface Σ in Rⁿ that encloses a bounded shape S. Then, the shape S, its medial axis M(S), and
// the inner medial axis core C_P induced by P consisting of the the union of unstable manifolds of
// inner medial axis critical points of h_P, are all homotopy equivalent."
//
// Measured: C_P (algorithms/reconstruct/medial_core.h: in R² exact polylines, in R³ the refined union of
// Outflow's unstable manifolds) from the ground-truth inner medial axis critical points, its
// Betti numbers over Z/2 and Z/3 against those of S (the necessary condition of a homotopy
// equivalence; M(S) ≃ S is Theorem 1.11, not re-measured).
#include "flowcert/proofs/checks/chapter45_common.h"

namespace flowcert::checks {

static Verdict run_theorem_5_3(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample, true)) return v;
  const std::vector<bool> inner = *inner_by_truth(sample);
  v.quantity = "fields over which the Betti numbers of C_P differ from those of S (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (sample.points().dimension() == 3) {
    std::vector<UnstableManifold3> manifolds;
    for (std::size_t i = 0; i + 1 < inner.size(); ++i)
      if (inner[i]) manifolds.push_back(sample.unstable_manifold(sample.critical_points()[i].simplex));
    const MedialCore3 core = medial_core_3(manifolds);
    const topology::TopologySummary t = topology::summarize(core.complex);
    if (core.incomplete) {
      tally.skip("Outflow stopped at its work limit on an inner critical point: C_P not determined");
    } else {
      tally_betti(tally, t, sample.surface()->betti_inner_shape(), "C_P");
    }
    v.measured["core"] = betti_measured(t);
    v.measured["inner_maxima"] = core.maxima;
    v.measured["inner_2_saddles"] = core.saddles_2;
    v.measured["inner_1_saddles"] = core.saddles_1;
    v.measured["clipped_by_box"] = core.clipped;
  } else {
    const MedialCore core = medial_core_2(sample.kernel(), sample.complex(), sample.flow_complex(), inner);
    const topology::TopologySummary t = topology::summarize(core.complex);
    tally_betti(tally, t, sample.surface()->betti_inner_shape(), "C_P");
    v.measured["core"] = betti_measured(t);
    v.measured["inner_maxima"] = core.points.size();
    v.measured["saddle_flow_lines"] = core.polylines.size();
    v.measured["truncated_rays"] = core.truncated_rays;
  }
  v.measured["betti_of_S"] = sample.surface()->betti_inner_shape();
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check theorem_5_3() {
  Check c;
  c.id = "thm-5.3";
  c.reference = "Theorem 5.3";
  c.lines = "6223-6226";
  c.statement = "ε ≤ 0.14: S, M(S) and the core C_P = ⋃ Um(c) over inner medial axis critical points are homotopy equivalent";
  c.measures = "unweighted, R² and R³: Betti numbers (Z/2, Z/3) of the exact core vs those of S";
  c.run = [c](SampleContext& s) { return run_theorem_5_3(c, s); };
  return c;
}

}  // namespace flowcert::checks
