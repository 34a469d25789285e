// Lemma 5.2 (thesis.txt lines 6171-6172): "For ε ≤ 0.14, if P is an ε-sample of Σ, then there is
// a constant ν > 0 such that ‖v_P(x)‖ ≥ ν for all x ∈ cl S_δ with 2ε² ≤ δ ≤ 10ε²."
//
// As stated the set is all of cl S_δ, which holds the inner medial axis critical points (Cor. 3.4
// puts them in S_{1−2ε²}, Lemma 5.1's proof), where v_P = 0: no ν > 0 exists. Measured as stated:
// the instances are the inner medial axis critical points certified in cl S_{2ε²} (the largest of
// the sets; v_P(c) = 0 exactly) and the random probes certified in cl S_{2ε²} (‖v_P‖ exact, > 0).
// The proof of Thm 5.3 needs the bound on cl S_δ ∖ C_P only (Thm 4.20's X ∖ Y); the observed
// minimum of ‖v_P‖ over probes there is reported in `measured` (docs/errata.md).
#include "flowcert/proofs/checks/chapter45_common.h"

namespace flowcert::checks {

static Verdict run_lemma_5_2(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample)) return v;
  const std::vector<bool> inner = *inner_by_truth(sample);
  const Ival two_eps2 = rational_ival(2 * sample.epsilon_rational() * sample.epsilon_rational());
  auto in_reduced = [&](const GroundTruth& t) {
    if (t.side != CGAL::ON_NEGATIVE_SIDE) return std::optional<bool>(false);
    return compare(t.distance, Bound::AtLeast, two_eps2 * t.feature_size);
  };
  v.quantity = "min ‖v_P(x)‖ over points of cl S_{2ε²} (some ν > 0 bounds it below iff > 0)";
  InstanceTally tally(Bound::Above);
  const FlowComplex2& fc = sample.flow_complex();
  std::size_t critical_in = 0;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    if (!inner[i] || in_reduced(sample.critical_truth()[i].truth) != std::optional<bool>(true)) continue;
    ++critical_in;
    const GeneralizedGradient g = sample.gradient(fc.cells[i].location);
    const Rational speed2 = squared_length(g.vector);
    tally.record_decided(speed2 > 0, 0, [&, i] {
      nlohmann::json w = critical_witness(sample, i);
      w["speed"] = to_exact_string(speed2);
      return w;
    });
  }
  std::optional<double> observed_min;
  std::size_t probes_in = 0;
  for (const Probe& p : sample.probes()) {
    if (in_reduced(p.truth) != std::optional<bool>(true)) continue;
    ++probes_in;
    const Rational speed2 = squared_length(sample.gradient(p.x).vector);
    const Ival speed = sqrt(rational_ival(speed2));
    tally.record(speed, Ival(0), [&] { return nlohmann::json{{"x", point_json(p.x)}, {"speed", interval_json(speed)}}; });
    if (speed2 > 0 && (!observed_min || speed.enclosure_lower().get_d() < *observed_min))
      observed_min = speed.enclosure_lower().get_d();
  }
  v.measured["inner_critical_points_in_cl_S_2eps2"] = critical_in;
  v.measured["probes_in_cl_S_2eps2"] = probes_in;
  if (observed_min) v.measured["observed_min_speed_off_the_core"] = *observed_min;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

// Lemma 5.2 on cl S_δ ∖ C_P, what Theorem 5.3's proof uses (Theorem 4.20 with X = cl S_δ,
// Y = C_P; docs/errata.md, lem-5.2). "∃ ν > 0 with ‖v_P‖ ≥ ν" is not decidable by finitely many
// points; what is: no point of cl S_{2ε²} off the core is a zero of v_P. Instances: the probes
// certified in cl S_{2ε²} (exact ‖v_P‖); a probe with v_P = 0 is skipped only if it is an inner
// medial axis critical point (the core holds those). The minimum speed is reported.
static Verdict run_lemma_5_2_off_core(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (!chapter45_hypotheses(v, sample)) return v;
  const std::vector<bool> inner = *inner_by_truth(sample);
  const Ival two_eps2 = rational_ival(2 * sample.epsilon_rational() * sample.epsilon_rational());
  v.quantity = "min ‖v_P(x)‖ over probes of cl S_{2ε²} ∖ C_P (> 0 at every one)";
  InstanceTally tally(Bound::Above);
  const FlowComplex2& fc = sample.flow_complex();
  std::optional<double> observed_min;
  for (const Probe& p : sample.probes()) {
    if (p.truth.side != CGAL::ON_NEGATIVE_SIDE) continue;
    if (compare(p.truth.distance, Bound::AtLeast, two_eps2 * p.truth.feature_size) != std::optional<bool>(true)) continue;
    const Rational speed2 = squared_length(sample.gradient(p.x).vector);
    if (speed2 == 0) {
      bool on_core = false;
      for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) on_core = on_core || (inner[i] && fc.cells[i].location == p.x);
      if (on_core) {
        tally.skip("an inner medial axis critical point (on C_P)");
        continue;
      }
    }
    const Ival speed = sqrt(rational_ival(speed2));
    tally.record_decided(speed2 > 0, speed.enclosure_lower().get_d(),
                         [&] { return nlohmann::json{{"x", point_json(p.x)}, {"speed", interval_json(speed)}}; });
    if (!observed_min || speed.enclosure_lower().get_d() < *observed_min) observed_min = speed.enclosure_lower().get_d();
  }
  if (observed_min) v.measured["observed_min_speed"] = *observed_min;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_5_2() {
  Check c;
  c.id = "lem-5.2";
  c.reference = "Lemma 5.2";
  c.lines = "6171-6172";
  c.statement = "ε ≤ 0.14: ∃ ν > 0 with ‖v_P(x)‖ ≥ ν for all x ∈ cl S_δ, 2ε² ≤ δ ≤ 10ε²";
  c.measures = "planar unweighted: exact ‖v_P‖ at the inner medial axis critical points and probes certified in cl S_{2ε²}";
  c.run = [c](SampleContext& s) { return run_lemma_5_2(c, s); };
  return c;
}

Check lemma_5_2_corrected() {
  return corrected_check(lemma_5_2(), "Lemma 5.2 (on cl S_δ ∖ C_P, as Theorem 5.3 uses it)",
                         "ε ≤ 0.14: ∃ ν > 0 with ‖v_P(x)‖ ≥ ν for all x ∈ cl S_δ ∖ C_P, 2ε² ≤ δ ≤ 10ε²",
                         run_lemma_5_2_off_core,
                         "planar unweighted: exact ‖v_P‖ > 0 at the probes certified in cl S_{2ε²} off the core (the "
                         "infimum itself is not decidable by finitely many points)");
}

}  // namespace flowcert::checks
