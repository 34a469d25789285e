// Lemma 2.18 (thesis.txt lines 3045-3047): "Let x be a point on the boundary of Sm(c) for a
// critical point c of the squared distance function h_Q induced by a set Q of (possibly
// weighted) points in Rⁿ. If x ∈ Sm(c′) for a critical point c′ other than the maximum at
// infinity, then c′ ∈ ∂Sm(c)."
//
// Measured on Inflow's stable manifolds in R³ (weighted or not): exact points x on the boundary
// pieces of cl Sm(c) — the centroids of the facets of its top-dimensional pieces (a cone's side
// triangles and base, a patch triangle's edges, a segment's ends) — are traced exactly. A trace
// ending at c′ ≠ c means x ∈ Sm(c′), hence x ∉ Sm(c) and x ∈ cl Sm(c) ∖ Sm(c) = ∂Sm(c); then
// c′ must lie in cl Sm(c) (exact point-in-polytope test; c′ ≠ c, so c′ ∈ ∂Sm(c)). Traces ending
// at c (x is inside Sm(c)) or at ∞ are not instances.
#include "flowcert/proofs/checks/flow_complex_common.h"

#include <map>

namespace flowcert::checks {

namespace {

/// Exact points on the relative boundary of a piece: the centroids of its facets.
std::vector<ExactPoint> boundary_points(const StablePiece3& piece) {
  std::vector<ExactPoint> out;
  auto centroid = [](const std::vector<ExactPoint>& pts) {
    ExactPoint g{0, 0, 0};
    for (const ExactPoint& p : pts)
      for (int a = 0; a < 3; ++a) g[a] += p[a];
    for (int a = 0; a < 3; ++a) g[a] /= Rational(static_cast<long>(pts.size()));
    return g;
  };
  if (piece.dimension == 3) {
    for (const auto& f : piece.facets) out.push_back(centroid(f));
  } else if (piece.dimension >= 1) {
    const auto& c = piece.polygon;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (piece.dimension == 1 && i == 1) {
        out.push_back(c[1]);
        break;
      }
      out.push_back(piece.dimension == 1 ? c[0] : centroid({c[i], c[(i + 1) % c.size()]}));
    }
  }
  return out;
}

}  // namespace

static Verdict run_lemma_2_18(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  const bool spatial = sample.points().dimension() == 3;
  v.hypotheses.push_back({"stable manifolds with boundary pieces for Q", "points in R³ (planar: not implemented)",
                          std::to_string(sample.points().dimension()) + "D", spatial});
  v.quantity = "boundary points of Sm(c) flowing to a finite c′ ∉ ∂Sm(c) (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (!spatial) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const Kernel& k = sample.kernel();
  const DelaunayComplex& del = sample.complex();
  std::map<int, std::size_t> computed;
  std::size_t traced = 0;
  for (const CriticalPoint& c : sample.critical_points()) {
    if (c.index == 0 || computed[c.index] >= 4) continue;
    ++computed[c.index];
    const StableManifold3& sm = sample.stable_manifold_3(c.simplex);
    std::size_t used = 0;
    for (const StablePiece3& piece : sm.pieces) {
      if (++used > 6) break;
      for (const ExactPoint& x : boundary_points(piece)) {
        const FlowLine line = trace_flow(k, del, x);
        ++traced;
        if (line.end == FlowEnd::Infinity) continue;
        if (line.end != FlowEnd::CriticalPoint) {
          tally.skip("trace reached the piece limit");
          continue;
        }
        if (line.critical == c.simplex) continue;  // x ∈ Sm(c): not a boundary point
        const ExactPoint target = line.critical.dimension() == 0 ? k.sites().exact_point(line.critical[0])
                                                                 : k.weighted_circumcenter(line.critical);
        const bool on_boundary = stable_manifold_contains(sm, target, line.critical.vertices());
        tally.record_decided(on_boundary, on_boundary ? 0 : 1, [&] {
          return nlohmann::json{{"critical", site_list(c.simplex)}, {"index", c.index}, {"x", point_json(x)},
                                {"x_flows_to", site_list(line.critical)}, {"c_prime", point_json(target)}};
        });
      }
    }
  }
  v.measured["boundary_points_traced"] = traced;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_2_18() {
  Check c;
  c.id = "lem-2.18";
  c.reference = "Lemma 2.18";
  c.lines = "3045-3047";
  c.statement = "x ∈ ∂Sm(c) and x ∈ Sm(c′), c′ finite ⇒ c′ ∈ ∂Sm(c)";
  c.measures = "3D: facet centroids of Inflow's pieces, traced exactly; the critical point reached lies in cl Sm(c)";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_18(c, s); };
  return c;
}

}  // namespace flowcert::checks
