// Lemma 5.6 (thesis.txt lines 6318-6323): "Let x be a point with driving angle 0 < θ ≤ π/2.
//   min{‖x − x̂‖, ‖x − x̌‖} ≤ 2ε/(1 − cos θ) · µ(x)."
// (θ_P(x) = ∠(−v_P(x), p − x) for p ∈ A_P(x); π/2 at a critical point, 0 inside a Voronoi cell,
// lines 6307-6312.)
//
// Measured at every critical point (θ = π/2) and at the starts, midpoints and ends of the exact
// flow pieces of the sample's traced probe lines (A_P(x) exact, cos θ certified from exact
// rationals); points with θ = 0 (|A_P(x)| = 1, or −v_P(x) along p − x) are outside the statement.
// The value min{s(x), m(x)}·(1 − cos θ)/(2εµ(x)) must be ≤ 1; points with µ(x) = ∞ (x̌ at
// infinity: the bound is infinite) or on Σ are skipped. ε = the certified ε of P; the statement
// names no bound on ε.
#include "flowcert/proofs/checks/chapter5_flow_points.h"

namespace flowcert::checks {

static Verdict run_lemma_5_6(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.quantity = "max min{‖x − x̂‖, ‖x − x̌‖}(1 − cos θ)/(2εµ(x)) over points with driving angle θ > 0";
  const Ival two_eps = Ival(2) * Ival(sample.epsilon_rational());
  InstanceTally tally(Bound::AtMost);
  // `known`: the ground truth of a critical point (θ = π/2 by definition: no gradient is
  // evaluated there), else null
  auto measure = [&](const ExactPoint& x, const GroundTruth* known, const Witness& about) {
    GeneralizedGradient g;
    Ival cosine(0);
    if (!known) g = sample.gradient(x);
    if (!known && !g.critical()) {
      if (g.closest_sites.size() < 2) return tally.skip("driving angle 0 (interior of a Voronoi cell)");
      cosine = driving_cosine(g, x, sample.points().exact_point(g.closest_sites[0]));
      if (compare(cosine, Bound::Below, Ival(1)) != std::optional<bool>(true)) return tally.skip("driving angle 0 or undecided");
      if (compare(cosine, Bound::AtLeast, Ival(0)) != std::optional<bool>(true)) return tally.skip("driving angle > π/2 or undecided");
    }
    const GroundTruth t = known ? *known : sample.truth_at(x);
    if (t.side == CGAL::ON_ORIENTED_BOUNDARY) return tally.skip("x on Σ");
    if (t.centre_at_infinity) return tally.skip("µ(x) = ∞");
    const Ival nearest = t.closest_status == GroundTruth::Closest::OnMedialAxis ? Ival(0) : surfaces::ival_min(t.distance, t.m);
    const Ival value = nearest * (Ival(1) - cosine) / (two_eps * t.mu);
    tally.record(value, Ival(1), [&] {
      nlohmann::json w = about();
      w["x"] = point_json(x);
      w["cos_theta"] = interval_json(cosine);
      w["s"] = interval_json(t.distance);
      w["m"] = interval_json(t.m);
      w["mu"] = interval_json(t.mu);
      if (!known) w["closest_sites"] = site_list(Simplex(g.closest_sites));
      return w;
    });
  };
  const auto& critical = sample.critical_points();
  for (std::size_t ci = 0; ci < critical.size(); ++ci)
    if (critical[ci].index > 0) measure(critical[ci].location, &sample.critical_truth()[ci].truth, [&, ci] { return critical_witness(sample, ci); });
  const auto& lines = sample.probe_lines();
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::vector<ExactPoint> points = line_points(lines[li]);
    for (std::size_t k = 0; k < points.size(); ++k)
      measure(points[k], nullptr, [li, k] { return nlohmann::json{{"flow_line", li}, {"point_on_line", k}}; });
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_5_6() {
  Check c;
  c.id = "lem-5.6";
  c.reference = "Lemma 5.6";
  c.lines = "6318-6323";
  c.statement = "x with driving angle 0 < θ ≤ π/2 ⇒ min{‖x − x̂‖, ‖x − x̌‖} ≤ 2ε/(1 − cos θ) · µ(x)";
  c.measures = "critical points (θ = π/2) and the breakpoints and midpoints of the traced exact flow lines with θ > 0";
  c.run = [c](SampleContext& s) { return run_lemma_5_6(c, s); };
  return c;
}

}  // namespace flowcert::checks
