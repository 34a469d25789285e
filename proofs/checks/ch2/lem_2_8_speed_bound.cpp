// Lemma 2.8 (thesis.txt lines 2451-2453): "Let ∆ be an upper bound for the diameter of conv Q.
// Then for any point x, ‖v_Q(x)‖ ≤ 2(∆ + dist(x, Q̃))."
//
// Measured at random probes, with ∆ the bounding-box diagonal of Q (an upper bound of the
// diameter, as the statement allows) and dist(x, Q̃) the distance to the nearest site, certified.
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

static Verdict run_lemma_2_8(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "max ‖v_Q(x)‖ / (2(∆ + dist(x, Q̃)))";
  const PointSet& Q = sample.points();
  // ∆ = the exact bounding-box diagonal: an upper bound of diam conv Q, as the lemma allows
  // (the exact diameter would make the test sharper at O(m²) cost).
  const int n = Q.dimension();
  std::vector<Rational> lo(n), hi(n);
  for (std::uint32_t i = 0; i < Q.size(); ++i)
    for (int a = 0; a < n; ++a) {
      const Rational c = Q.exact(SiteId(i), a);
      if (i == 0 || c < lo[a]) lo[a] = c;
      if (i == 0 || c > hi[a]) hi[a] = c;
    }
  Rational diagonal2 = 0;
  for (int a = 0; a < n; ++a) diagonal2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
  const Ival delta = sqrt(rational_ival(diagonal2));
  InstanceTally tally(Bound::AtMost);
  const auto& probes = sample.probes();
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const GeneralizedGradient& g = probes[i].gradient;
    // unweighted: the power-nearest site is the nearest position; weighted: search all positions
    Rational nearest2 = squared_length(minus(probes[i].x, Q.exact_point(g.closest_sites.front())));
    if (Q.weighted())
      for (std::uint32_t q = 0; q < Q.size(); ++q)
        nearest2 = std::min(nearest2, squared_length(minus(probes[i].x, Q.exact_point(SiteId(q)))));
    const Ival bound = Ival(2) * (delta + sqrt(rational_ival(nearest2)));
    tally.record(sqrt(rational_ival(squared_length(g.vector))) / bound, Ival(1),
                 [&] { return nlohmann::json{{"probe", i}, {"x", point_json(probes[i].x)}}; });
  }
  v.measured["delta"] = interval_json(delta);
  v.measured["delta_is"] = "bounding-box diagonal (an upper bound of diam conv Q)";
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_2_8() {
  Check c;
  c.id = "lem-2.8";
  c.reference = "Lemma 2.8";
  c.lines = "2451-2453";
  c.statement = "∆ ≥ diam conv Q ⇒ ‖v_Q(x)‖ ≤ 2(∆ + dist(x, Q̃))";
  c.measures = "at random probes, ∆ = bounding-box diagonal";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_8(c, s); };
  return c;
}

}  // namespace flowcert::checks
