// Corollary 5.11 (thesis.txt lines 6775-6806): "Let x be a point in the (n − 1)-skeleton of
// Vor P such that ‖x − x̌‖ ≤ 2√ε/(1 − 2√ε) ρ(x), then for every point y on the flow path φ_P(x),
// there is a medial axis point within distance 2√ε/(1 − 2√ε) ρ(x) (ρ(y)/ρ(x))^ξ from y, where
// ξ = 1 + O(√ε)." (ρ(x) = √h_P(x) = dist(x, P), line 6283.)
//
// The statement leaves ξ as 1 + O(√ε); its proof (lines 6820-6830) fixes it through Theorem
// 5.10 as ξ = (1 + 4ε²(1 − 2√ε)²/(2√ε)²)/(1 − √ε) = (1 + ε(1 − 2√ε)²)/(1 − √ε), and that explicit
// ξ is what is measured (a finite sample cannot test an O(·)). κ = 2√ε/(1 − 2√ε) needs ε < 1/4.
// Instances: along every traced exact probe line, every breakpoint x with |A_P(x)| ≥ 2 (the
// (n − 1)-skeleton) whose m(x) = ‖x − x̌‖ is certainly ≤ κρ(x) starts a path; the points y are the
// breakpoints and piece midpoints from x on. The paths are quadratic in a line's length, so at most
// 12 start points per line are used, spread evenly over the qualifying breakpoints (counted). The value dist(y, M)/(κρ(x)(ρ(y)/ρ(x))^ξ) must be
// ≤ 1 (dist(y, M) certified by the surface, M = inner ∪ outer medial axis; ρ exact under √).
// ε = the certified ε of P.
#include "flowcert/proofs/checks/chapter5_flow_points.h"

namespace flowcert::checks {

static Verdict run_corollary_5_11(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(q(1, 4), "1/4 (2√ε < 1)", true));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.quantity = "max dist(y, M)/(κρ(x)(ρ(y)/ρ(x))^ξ) over flow paths from skeleton points x with m(x) ≤ κρ(x)";
  const Ival eps(sample.epsilon_rational());
  const Ival root = sqrt(eps);
  if (!v.hypotheses[1].met) {
    finish_verdict(v, InstanceTally(Bound::AtMost), sample);
    return v;
  }
  const Ival kappa = Ival(2) * root / (Ival(1) - Ival(2) * root);
  const Ival xi = (Ival(1) + eps * sqr(Ival(1) - Ival(2) * root)) / (Ival(1) - root);
  v.measured["xi"] = interval_json(xi);
  v.measured["kappa"] = interval_json(kappa);
  InstanceTally tally(Bound::AtMost);
  std::size_t paths = 0, qualifying = 0;
  const auto& lines = sample.probe_lines();
  for (std::size_t li = 0; li < lines.size(); ++li) {
    struct OnPath {
      ExactPoint y;
      std::size_t index;  ///< position among line_points()
      Ival rho, medial;
      std::size_t sites;
    };
    std::vector<OnPath> path;
    const std::vector<ExactPoint> points = line_points(lines[li]);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const GeneralizedGradient g = sample.gradient(points[k]);
      path.push_back({points[k], k, sqrt(Ival(g.h)), sample.surface()->medial_distance(points[k]), g.closest_sites.size()});
    }
    std::vector<std::pair<std::size_t, Ival>> starts;  // qualifying x: index on the path, m(x)
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (path[i].sites < 2) continue;
      const GroundTruth t = sample.truth_at(path[i].y);
      if (t.centre_at_infinity || t.centre.empty()) continue;  // x̌ at infinity or x ∈ Σ: ‖x − x̌‖ undefined
      const Ival m = t.closest_status == GroundTruth::Closest::OnMedialAxis ? Ival(0) : t.m;
      if (compare(m, Bound::AtMost, kappa * path[i].rho) == std::optional<bool>(true)) starts.emplace_back(i, m);
    }
    qualifying += starts.size();
    const std::size_t keep = std::min<std::size_t>(starts.size(), 12);
    for (std::size_t k = 0; k < keep; ++k) {
      const std::size_t i = starts[k * starts.size() / keep].first;
      const Ival& m = starts[k * starts.size() / keep].second;
      ++paths;
      for (std::size_t j = i; j < path.size(); ++j) {
        const Ival bound = kappa * path[i].rho * exp(xi * log(path[j].rho / path[i].rho));
        tally.record(path[j].medial / bound, Ival(1), [&] {
          return nlohmann::json{{"flow_line", li},           {"x", point_json(path[i].y)},
                                {"x_point_on_line", path[i].index},  {"m_x", interval_json(m)},
                                {"rho_x", interval_json(path[i].rho)}, {"y", point_json(path[j].y)},
                                {"y_point_on_line", path[j].index},  {"rho_y", interval_json(path[j].rho)},
                                {"dist_y_M", interval_json(path[j].medial)}, {"bound", interval_json(bound)}};
        });
      }
    }
  }
  v.measured["paths"] = paths;
  v.measured["qualifying_start_points"] = qualifying;
  v.bound = 1;
  finish_verdict(v, tally, sample);
  return v;
}

Check corollary_5_11() {
  Check c;
  c.id = "cor-5.11";
  c.reference = "Corollary 5.11";
  c.lines = "6775-6806";
  c.statement = "x in the (n−1)-skeleton of Vor P, ‖x − x̌‖ ≤ κρ(x), κ = 2√ε/(1 − 2√ε) ⇒ every y on φ_P(x) is within "
                "κρ(x)(ρ(y)/ρ(x))^ξ of M, ξ = 1 + O(√ε) (the proof's ξ = (1 + ε(1 − 2√ε)²)/(1 − √ε))";
  c.measures = "traced exact probe lines: from every skeleton breakpoint meeting the hypothesis, all later breakpoints and midpoints";
  c.run = [c](SampleContext& s) { return run_corollary_5_11(c, s); };
  return c;
}

}  // namespace flowcert::checks
