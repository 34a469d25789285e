// Proposition 2.1 (thesis.txt lines 2027-2029): "Given a set Q of (possibly weighted) points in
// Rⁿ, let x and y be two points in the relative interior of the same face of Vor Q, i.e.
// V_Q(x) = V_Q(y). Then, d_Q(x) = d_Q(y)."
//
// Measured exactly on pairs whose Voronoi faces are recomputed from scratch and found equal
// (A_Q(x) = A_Q(y), affinely independent): (a) the points at 1/4 and 3/4 of every traced flow
// piece, (b) a critical point c of index k < n and points c + t·w with w orthogonal to its
// Delaunay simplex (inside rel int V(σ) when A_Q says so).
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

namespace {

/// Rational directions spanning the orthogonal complement of aff σ (σ an edge or, in R³, a
/// triangle), each of length comparable to the simplex.
std::vector<ExactPoint> normal_directions(const PointSet& points, const Simplex& sigma) {
  const int n = points.dimension();
  const ExactPoint a = points.exact_point(sigma[0]);
  std::vector<ExactPoint> out;
  if (sigma.dimension() == 1) {
    const ExactPoint u = minus(points.exact_point(sigma[1]), a);
    if (n == 2) return {{-u[1], u[0]}};
    int k = 0;  // the axis least aligned with u
    for (int i = 1; i < 3; ++i)
      if (abs(u[i]) < abs(u[k])) k = i;
    ExactPoint e(3, Rational(0));
    e[k] = 1;
    const ExactPoint w1{u[1] * e[2] - u[2] * e[1], u[2] * e[0] - u[0] * e[2], u[0] * e[1] - u[1] * e[0]};
    const ExactPoint w2{u[1] * w1[2] - u[2] * w1[1], u[2] * w1[0] - u[0] * w1[2], u[0] * w1[1] - u[1] * w1[0]};
    return {w1, w2};
  }
  if (sigma.dimension() == 2 && n == 3) {
    const ExactPoint u = minus(points.exact_point(sigma[1]), a), w = minus(points.exact_point(sigma[2]), a);
    return {{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
  }
  return out;
}

Verdict run_proposition_2_1(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.quantity = "pairs x, y with V_Q(x) = V_Q(y) and d_Q(x) ≠ d_Q(y) (must be 0)";
  InstanceTally tally(Bound::AtMost);
  auto compare_pair = [&](const ExactPoint& x, const ExactPoint& y, const char* origin) {
    const GeneralizedGradient gx = sample.gradient(x), gy = sample.gradient(y);
    if (gx.closest_sites != gy.closest_sites) return tally.skip("different Voronoi faces");
    if (!gx.affinely_independent) return tally.skip("A_Q(x) not affinely independent (degenerate)");
    const bool same = gx.driver == gy.driver;
    tally.record_decided(same, same ? 0 : 1, [&] {
      return nlohmann::json{{"origin", origin}, {"x", point_json(x)}, {"y", point_json(y)},
                            {"d_x", point_json(gx.driver)}, {"d_y", point_json(gy.driver)}};
    });
  };
  for (const FlowLine& line : traced_probe_lines(sample)) {
    for (const FlowPiece& piece : line.pieces) {
      if (piece.end.empty()) continue;
      ExactPoint quarter(piece.start.size()), three(piece.start.size());
      for (std::size_t a = 0; a < quarter.size(); ++a) {
        quarter[a] = (3 * piece.start[a] + piece.end[a]) / 4;
        three[a] = (piece.start[a] + 3 * piece.end[a]) / 4;
      }
      compare_pair(quarter, three, "flow piece");
    }
  }
  const auto& critical = sample.critical_points();
  const std::size_t step = std::max<std::size_t>(1, critical.size() / 400);
  for (std::size_t i = 0; i < critical.size(); i += step) {
    const CriticalPoint& c = critical[i];
    if (c.index == 0 || c.index == sample.points().dimension()) continue;
    for (const ExactPoint& w : normal_directions(sample.points(), c.simplex)) {
      const Rational scale = Rational(1, 1 << 12);
      ExactPoint y = c.location;
      for (std::size_t a = 0; a < y.size(); ++a) y[a] += scale * w[a];
      compare_pair(c.location, y, "critical point and its Voronoi face");
    }
  }
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

}  // namespace

Check proposition_2_1() {
  Check c;
  c.id = "prop-2.1";
  c.reference = "Proposition 2.1";
  c.lines = "2027-2029";
  c.statement = "V_Q(x) = V_Q(y) ⇒ d_Q(x) = d_Q(y)";
  c.measures = "exact drivers at pairs of points of one Voronoi face (flow pieces, faces of critical points)";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_1(c, s); };
  return c;
}

}  // namespace flowcert::checks
