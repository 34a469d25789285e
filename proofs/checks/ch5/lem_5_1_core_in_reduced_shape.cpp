// Lemma 5.1 (thesis.txt line 6161): "If ε ≤ 0.14 and ε² ≤ δ ≤ 10ε² then C_P ⊂ S_δ."
//
// S_δ shrinks as δ grows, so the strongest instance is δ = 10ε²: every point x of C_P must lie in
// S with s(x) > 10ε² f(x̂). Measured on exact points of the core (algorithms/reconstruct/medial_core.h): its
// vertices and the points at 1/4, 1/2 and 3/4 of each of its edges, with certified s and f.
// Finitely many points: evidence for the inclusion, a counterexample when one is outside.
#include "flowcert/proofs/checks/chapter45_common.h"

namespace flowcert::checks {

static Verdict run_lemma_5_1(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample)) return v;
  const MedialCore core = medial_core_2(sample.kernel(), sample.complex(), sample.flow_complex(), *inner_by_truth(sample));
  const topology::SimplicialComplex& k = core.complex;
  std::vector<ExactPoint> points;
  for (std::size_t i = 0; i < k.vertex_count(); ++i) points.push_back(k.position(topology::VertexId(static_cast<std::uint32_t>(i))));
  for (std::size_t e = 0; e < k.count(1); ++e) {
    const ExactPoint& a = k.position(k.simplex(1, e)[0]);
    const ExactPoint& b = k.position(k.simplex(1, e)[1]);
    for (int q = 1; q <= 3; ++q) {
      ExactPoint x(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) x[i] = (q * a[i] + (4 - q) * b[i]) / 4;
      points.push_back(x);
    }
  }
  const Ival eps2 = rational_ival(sample.epsilon_rational() * sample.epsilon_rational());
  v.quantity = "min over points of C_P of s(x)/(ε² f(x̂)) (x ∈ S_δ for every δ ≤ 10ε² iff > 10)";
  InstanceTally tally(Bound::Above);
  for (const ExactPoint& x : points) {
    const GroundTruth t = sample.truth_at(x);
    auto witness = [&] {
      return nlohmann::json{{"x", point_json(x)}, {"inside_S", t.side == CGAL::ON_NEGATIVE_SIDE},
                            {"s", interval_json(t.distance)}, {"f", interval_json(t.feature_size)}};
    };
    if (t.side != CGAL::ON_NEGATIVE_SIDE) {
      tally.record_decided(false, 0, witness);
      continue;
    }
    tally.record(t.distance / (eps2 * t.feature_size), Ival(10), witness);
  }
  v.measured["core_points"] = points.size();
  v.measured["core_vertices"] = k.vertex_count();
  v.bound = 10;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_5_1() {
  Check c;
  c.id = "lem-5.1";
  c.reference = "Lemma 5.1";
  c.lines = "6161";
  c.statement = "ε ≤ 0.14 and ε² ≤ δ ≤ 10ε² ⇒ C_P ⊂ S_δ";
  c.measures = "planar unweighted: s/(ε² f) > 10 at the exact vertices and quarter points of the core's edges";
  c.run = [c](SampleContext& s) { return run_lemma_5_1(c, s); };
  return c;
}

}  // namespace flowcert::checks
