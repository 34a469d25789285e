// Corollary 2.22 (thesis.txt lines 3154-3157): "Let c be a critical point of the distance function
// h_Q induced by a set of (possibly weighted) points Q. Then there exists a constant r_c > 0 such
// that every point x in the open ball B(c, r_c) is either on the unstable manifold Um(c) of c, or
// if x ∈ Um(c′) for some c′ ≠ c, then ind c′ < ind c."
//
// Encoded exactly as stated, pair by pair, for unweighted sites in R³ on Outflow's manifolds
// (SampleContext::unstable_manifold_3, tamperable). The statement fails for c iff some c′ ≠ c with
// ind c′ ≥ ind c has points of Um(c′) ∖ Um(c) in every ball around c. Um(c′) is a finite union of
// closed convex pieces, so:
//   c ∉ Um(c′)  → the pair holds (dist(c, Um(c′)) > 0 is a valid r for it);
//   c ∈ Um(c′)  → the germ of Um(c′) at c is compared with the germ of Um(c) along the directions
//                 of the pieces of Um(c′) through c (exact tangent-cone tests): a direction u with
//                 c + λu ∈ Um(c′) ∖ Um(c) for all small λ > 0 violates the statement (exact
//                 witness); if none of the tested directions escapes, the pair is undecided (the
//                 directions tested do not prove the germ inclusion).
// Candidates c for each examined c′: the critical simplices holding the dual Delaunay simplex of a
// piece of Um(c′) (a critical point z(σ) lies on V(τ) only if τ ⊆ σ), the ends of its traced
// lines, and, for a site c′, its Delaunay neighbours.
#include "flowcert/proofs/checks/unstable_common.h"

#include <map>
#include <set>

namespace flowcert::checks {

static Verdict run_corollary_2_22(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.hypotheses.push_back(unstable_manifolds_implemented(sample));
  v.quantity = "pairs (c, c′), ind c′ ≥ ind c, c′ ≠ c, with Um(c′) ∖ Um(c) in every ball about c (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (!unstable_supported(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const auto& critical = sample.critical_points();
  std::map<Simplex, std::size_t> id;
  std::map<Simplex, std::vector<std::size_t>> by_face;  // Delaunay pair or triangle → critical cofaces
  for (std::size_t i = 0; i < critical.size(); ++i) {
    id[critical[i].simplex] = i;
    const std::vector<SiteId> s = critical[i].simplex.vertices();
    for (std::size_t a = 0; a < s.size(); ++a)
      for (std::size_t b = a + 1; b < s.size(); ++b) {
        by_face[Simplex{s[a], s[b]}].push_back(i);
        for (std::size_t c = b + 1; c < s.size(); ++c) by_face[Simplex{s[a], s[b], s[c]}].push_back(i);
      }
  }
  std::size_t pairs = 0, inside = 0;
  for (std::size_t j : examined_critical_points(sample, sample.options().traced_lines)) {
    const CriticalPoint& cp = critical[j];
    const UnstableManifold3& um = sample.unstable_manifold(cp.simplex);
    std::set<std::size_t> candidates;
    auto add_face = [&](const Simplex& face) {
      const auto it = by_face.find(face);
      if (it != by_face.end()) candidates.insert(it->second.begin(), it->second.end());
    };
    for (const UnstablePolygon& p : um.polygons) add_face(p.face);
    for (const UnstablePolygon& p : um.cell_facets) add_face(p.face);
    for (const UnstableSegment& s : um.segments) add_face(s.face);
    for (const UnstableBranch& b : um.flow_lines) {
      for (const FlowPiece& piece : b.line.pieces)
        if (piece.voronoi_face.size() >= 2) add_face(Simplex(std::vector<SiteId>(piece.voronoi_face.begin(),
                                                                                 piece.voronoi_face.begin() + std::min<std::size_t>(3, piece.voronoi_face.size()))));
      if (b.line.end == FlowEnd::CriticalPoint) {
        const auto it = id.find(b.line.critical);
        if (it != id.end()) candidates.insert(it->second);
      }
    }
    if (cp.index == 0) {
      const auto link = sample.complex().link({cp.simplex[0]});
      if (link)
        for (SiteId q : *link) {
          const auto it = id.find(Simplex{q});
          if (it != id.end()) candidates.insert(it->second);
        }
    }
    for (std::size_t i : candidates) {
      const CriticalPoint& c = critical[i];
      if (i == j || c.index > cp.index) continue;
      ++pairs;
      if (!unstable_manifold_contains(sample.kernel(), um, c.location)) {
        tally.record_decided(true, 0, nlohmann::json{});
        continue;
      }
      ++inside;
      const UnstableManifold3& own = sample.unstable_manifold(c.simplex);
      std::optional<ExactPoint> escape;
      for (const ExactPoint& u : unstable_manifold_directions_at(um, c.location))
        if (!unstable_manifold_germ_contains(sample.kernel(), own, c.location, u)) {
          escape = u;
          break;
        }
      auto witness = [&] {
        nlohmann::json w{{"c", critical_witness(sample, i)},
                         {"c_prime", critical_witness(sample, j)},
                         {"c_in_Um_c_prime", true}};
        if (escape) w["direction_of_Um_c_prime_not_in_Um_c"] = point_json(*escape);
        return w;
      };
      if (escape) {
        tally.record_decided(false, 1, witness);
      } else {
        // undecided: the tested directions do not prove the germ inclusion
        tally.record(Ival(Rational(-1), Rational(1)), Ival(0), witness());
      }
    }
  }
  v.measured["pairs_tested"] = pairs;
  v.measured["pairs_with_c_in_Um_c_prime"] = inside;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check corollary_2_22() {
  Check c;
  c.id = "cor-2.22";
  c.reference = "Corollary 2.22";
  c.lines = "3154-3157";
  c.statement = "there is r_c > 0 such that every x ∈ B(c, r_c) is on Um(c), or x ∈ Um(c′), c′ ≠ c, only if ind c′ < ind c";
  c.measures = "unweighted, 2D and 3D: for each c′ examined and each candidate c with ind c ≤ ind c′: c ∉ Um(c′) (exact), else the "
               "germs of Um(c′) and Um(c) at c compared by exact tangent-cone tests";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_corollary_2_22(c, s); };
  return c;
}

}  // namespace flowcert::checks
