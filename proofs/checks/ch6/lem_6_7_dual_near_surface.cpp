// Lemma 6.7 (thesis.txt lines 7479-7554): "Let P1 be an ε-sample of the surface Σ1 for ε ≤ 1/10.
// For a simplex τ in Del P1, if the face of Vor P1 dual to τ intersects Σλ for λ ≤ 1/2, then the
// simplex τ is contained entirely in Σδ for δ ≥ 5/2 ε²."
//
// Measured on the sample itself (the statement is about any ε-sample of a surface). The premise is
// certified from points of the dual face V(τ): its vertices are the circumcentres of the Delaunay
// cells containing τ, so
//   (a) a cell τ whose circumcentre c has s(c)/f(ĉ) ≤ 1/2 certainly (V(τ) = {c} ⊂ Σ_{1/2}), and
//   (b) a facet τ whose two cells' circumcentres lie certainly on opposite sides of Σ (the segment
//       V(τ) crosses Σ ⊂ Σ_λ for every λ), or a hull facet whose one cell's circumcentre lies in S
//       (V(τ) is a ray from it to infinity, outside the bounded S)
// are instances; their faces are subsets of them and are covered. Cells are drawn at random (at
// most 1500; facets are those of the drawn cells). The conclusion, τ ⊂ Σ_{5ε²/2}, is measured at
// exact rational points u of τ (the barycentre and three random interior points of τ, and the
// midpoints of its edges): s(u)/((5/2)ε² f(û)) ≤ 1, certified. Probes on the medial axis are
// skipped. The text's final inequality fails for λ > 0.352 (docs/errata.md, lem-6.7), so witnesses
// record the premise's λ. `tamper_lemma_6_7_simplex` lets tests replace τ (a counterexample).
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <algorithm>
#include <map>
#include <set>

namespace flowcert::checks {

namespace {
std::function<Simplex(const Simplex&)>& simplex_doctor() {
  static std::function<Simplex(const Simplex&)> d;
  return d;
}
}  // namespace

void testing::tamper_lemma_6_7_simplex(std::function<Simplex(const Simplex&)> doctor) { simplex_doctor() = std::move(doctor); }

static Verdict run_lemma_6_7(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 10), "1/10"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "max s(u)/((5/2)ε² f(û)) over points u of simplices whose dual Voronoi face meets Σ_{1/2}";
  v.bound = 1;
  InstanceTally tally(Bound::AtMost);
  const PointSet& points = sample.points();
  const Kernel& kernel = sample.kernel();
  const DelaunayComplex& complex = sample.complex();
  const int n = points.dimension();
  const Rational e = sample.epsilon_rational();
  const Ival bound_factor = Ival(Rational(5, 2)) * Ival(e) * Ival(e);
  const Ival half(Rational(1, 2));
  SampleRandom random(sample.options().seed * 4099 + 7);

  std::vector<std::uint32_t> cells(complex.finite_cells().size());
  for (std::uint32_t i = 0; i < cells.size(); ++i) cells[i] = i;
  const std::size_t budget = std::min<std::size_t>(cells.size(), 1500);
  for (std::size_t k = 0; k < budget; ++k) std::swap(cells[k], cells[k + random.next() % (cells.size() - k)]);
  cells.resize(budget);

  std::map<std::uint32_t, GroundTruth> centre_truth;  // by cell
  auto truth_of_centre = [&](std::uint32_t ci) -> const GroundTruth& {
    auto it = centre_truth.find(ci);
    if (it == centre_truth.end())
      it = centre_truth.emplace(ci, sample.truth_at(kernel.weighted_circumcenter(cell_simplex(complex, ci)))).first;
    return it->second;
  };
  std::size_t instances_a = 0, instances_b = 0, probes = 0;
  std::set<Simplex> measured;
  auto measure = [&](const Simplex& tau_in, const std::string& premise, const Ival& lambda) {
    const Simplex tau = simplex_doctor() ? simplex_doctor()(tau_in) : tau_in;
    if (!measured.insert(tau).second) return;
    std::vector<ExactPoint> us{point_in_simplex(points, tau, nullptr)};
    for (int r = 0; r < 3; ++r) us.push_back(point_in_simplex(points, tau, &random));
    for (int i = 0; i < tau.size(); ++i)
      for (int j = i + 1; j < tau.size(); ++j)
        if (tau.size() > 2) us.push_back(point_in_simplex(points, Simplex{tau[i], tau[j]}, nullptr));
    for (const ExactPoint& u : us) {
      const GroundTruth t = sample.truth_at(u);
      ++probes;
      if (t.closest_status != GroundTruth::Closest::Unique) {
        tally.skip("probe on the medial axis");
        continue;
      }
      tally.record(t.distance / (bound_factor * t.feature_size), Ival(1), [&, u] {
        return nlohmann::json{{"tau", site_list(tau)}, {"premise", premise}, {"lambda", interval_json(lambda)},
                              {"u", point_json(u)}, {"s", interval_json(t.distance)},
                              {"f", interval_json(t.feature_size)}};
      });
    }
  };

  for (std::uint32_t ci : cells) {
    const Simplex cell = cell_simplex(complex, ci);
    const GroundTruth& tc = truth_of_centre(ci);
    if (tc.closest_status == GroundTruth::Closest::Unique) {
      const Ival lambda = relative_distance(tc);
      const auto in = compare(lambda, Bound::AtMost, half);
      if (in && *in) {
        ++instances_a;
        measure(cell, "circumcentre of the cell in Σ_{1/2}", lambda);
      }
    }
    for (int k = 0; k <= n; ++k) {
      const Simplex facet = facet_opposite(cell, k);
      const auto cj = neighbour_cell(complex, ci, facet);
      bool crosses = false;
      if (cj) {
        const GroundTruth& to = truth_of_centre(*cj);
        crosses = (tc.side == CGAL::ON_NEGATIVE_SIDE && to.side == CGAL::ON_POSITIVE_SIDE) ||
                  (tc.side == CGAL::ON_POSITIVE_SIDE && to.side == CGAL::ON_NEGATIVE_SIDE);
      } else {
        // A hull facet: V(τ) is a ray from c to infinity, which lies outside the bounded S.
        crosses = tc.side == CGAL::ON_NEGATIVE_SIDE;
      }
      if (!crosses) continue;
      ++instances_b;
      measure(facet, cj ? "dual Voronoi edge crosses Σ" : "dual Voronoi ray (hull facet) leaves S", Ival(0));
    }
  }
  v.measured["cells_drawn"] = budget;
  v.measured["cells_with_circumcentre_in_sigma_half"] = instances_a;
  v.measured["facets_whose_dual_crosses_sigma"] = instances_b;
  v.measured["probes"] = probes;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_7() {
  Check c;
  c.id = "lem-6.7";
  c.reference = "Lemma 6.7";
  c.lines = "7479-7554";
  c.statement = "ε ≤ 1/10, τ ∈ Del P1 whose dual Voronoi face meets Σ_λ, λ ≤ 1/2 ⇒ τ ⊂ Σ_δ for δ ≥ (5/2)ε²";
  c.measures = "cells with circumcentre certified in Σ_{1/2} and facets whose dual edge crosses Σ (up to 1500 random "
               "cells); s(u)/((5/2)ε²f(û)) ≤ 1 at the barycentre, 3 random points and the edge midpoints of τ";
  c.run = [c](SampleContext& s) { return run_lemma_6_7(c, s); };
  return c;
}

}  // namespace flowcert::checks
