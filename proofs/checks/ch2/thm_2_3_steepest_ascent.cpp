// Theorem 2.3 (thesis.txt lines 2068-2121, after [51]): "Let x ∈ Rⁿ with v_Q(x) ≠ 0 and
// v = v_Q(x)/‖v_Q(x)‖. Then there is ε₀ > 0 such that for any ε ≤ ε₀, h_Q(x + εv) > h_Q(x + εu)
// for any unit vector u ≠ v."
//
// Measured in its first-order form, exactly: the one-sided derivative of h_Q = min_q π_q at x in
// a direction u is D_u = min_{q ∈ A_Q(x)} 2⟨x − q̃, u⟩. The theorem holds at x iff D_v = ‖v_Q(x)‖
// (i.e. min_q 2⟨x − q̃, v_Q(x)⟩ = ‖v_Q(x)‖², exact) and D_u < ‖v_Q(x)‖ for every unit u ≠ v (a
// first-order gap makes h(x + εv) > h(x + εu) for small ε; D_u > D_v would refute it). Tested at
// the midpoints of traced flow pieces (points on Voronoi faces, |A_Q(x)| ≥ 2 for most) and random
// probes, against exact rational unit vectors u (Pythagorean / inverse stereographic).
#include "flowcert/proofs/checks/chapter2_common.h"

#include <random>

namespace flowcert::checks {

namespace {

ExactPoint rational_unit_vector(int n, std::mt19937_64& random) {
  std::uniform_int_distribution<int> coordinate(-64, 64);
  const Rational s(coordinate(random), 17), t(coordinate(random), 19);
  if (n == 2) {
    const Rational d = 1 + s * s;
    return {(1 - s * s) / d, 2 * s / d};
  }
  const Rational d = 1 + s * s + t * t;
  return {2 * s / d, 2 * t / d, (s * s + t * t - 1) / d};
}

Verdict run_theorem_2_3(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, false);
  v.quantity = "max over x, u of D_u h(x) / ‖v_Q(x)‖ (< 1 for u ≠ v); D_v h(x) = ‖v_Q(x)‖ exactly";
  const PointSet& Q = sample.points();
  const int n = Q.dimension();
  std::mt19937_64 random(sample.options().seed * 31 + 3);
  InstanceTally gap(Bound::Below), ascent(Bound::AtMost);
  auto measure = [&](const ExactPoint& x, const char* origin) {
    const GeneralizedGradient g = sample.gradient(x);
    if (g.critical()) return gap.skip("v_Q(x) = 0");
    const Rational speed2 = squared_length(g.vector);
    auto derivative = [&](const ExactPoint& u) {  // min_q 2⟨x − q, u⟩
      std::optional<Rational> best;
      for (SiteId q : g.closest_sites) {
        const Rational d = 2 * inner(minus(x, Q.exact_point(q)), u);
        if (!best || d < *best) best = d;
      }
      return *best;
    };
    const bool steepest = derivative(g.vector) == speed2;
    ascent.record_decided(steepest, steepest ? 0 : 1, [&] {
      return nlohmann::json{{"origin", origin}, {"x", point_json(x)}, {"v_Q", point_json(g.vector)}};
    });
    for (int trial = 0; trial < 4; ++trial) {
      const ExactPoint u = rational_unit_vector(n, random);
      const Rational du = derivative(u);
      // D_u < ‖v‖ ⟺ D_u < 0 or D_u² < ‖v‖²; equality only for u = v/‖v‖
      const bool below = du < 0 || du * du < speed2;
      if (!below && du * du == speed2) {
        gap.skip("u = v/‖v‖");
        continue;
      }
      const double ratio = du.get_d() / std::sqrt(speed2.get_d());
      gap.record_decided(below, below ? std::min(ratio, 1.0) : std::max(ratio, 1.0), [&] {
        return nlohmann::json{{"origin", origin}, {"x", point_json(x)}, {"u", point_json(u)},
                              {"D_u", to_exact_string(du)}, {"speed_squared", to_exact_string(speed2)}};
      });
    }
  };
  for (const FlowLine& line : traced_probe_lines(sample))
    for (const FlowPiece& piece : line.pieces) {
      if (piece.end.empty()) continue;
      ExactPoint mid(piece.start.size());
      for (std::size_t a = 0; a < mid.size(); ++a) mid[a] = (piece.start[a] + piece.end[a]) / 2;
      measure(mid, "flow piece midpoint");
    }
  const auto& probes = sample.probes();
  for (std::size_t i = 0; i < probes.size() && i < 200; ++i) measure(probes[i].x, "random probe");
  v.bound = 1;
  finish_verdict(v, gap, sample);
  ascent.finish_secondary(v, "steepest_direction", "points where D_v h ≠ ‖v_Q‖ (must be 0)");
  return v;
}

}  // namespace

Check theorem_2_3() {
  Check c;
  c.id = "thm-2.3";
  c.reference = "Theorem 2.3";
  c.lines = "2068-2121";
  c.statement = "v_Q(x) ≠ 0, v = v_Q/‖v_Q‖ ⇒ h_Q(x + εv) > h_Q(x + εu) for unit u ≠ v and small ε";
  c.measures = "first-order form, exact: D_v h = ‖v_Q(x)‖ > D_u h at flow-piece midpoints and probes";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_theorem_2_3(c, s); };
  return c;
}

}  // namespace flowcert::checks
