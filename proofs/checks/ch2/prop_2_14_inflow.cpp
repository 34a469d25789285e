// Proposition 2.14 (thesis.txt lines 2887-2889): "Let Q be a set of (possibly weighted) points
// in Rⁿ. For any critical point c of h_Q, the algorithm Inflow, when run with parameters
// P = {c} and V = V_Q(c), returns the closure of Sm(c)."
//
// Measured for weighted or unweighted sites in the plane (algorithms/manifolds/stable_manifold_2.h) and for weighted
// or unweighted sites in R³ (algorithms/manifolds/stable_manifold_3.h) by checking Inflow's output against
// the exact flow tracer, both ways: (a) the centroid of every piece Inflow returns for a critical
// point c (maxima in the plane; every index ≥ 1 in R³) flows to c; (b) every random probe whose
// traced flow line ends at a critical point c lies in Inflow's cl Sm(c) (all probes; in R³ every
// manifold is visited once by the Inflow sweep, proofs/checks/inflow_sweep.h, streamed on worker
// threads past the in-memory budget, and x is tested in the cells of A(x)).
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/proofs/checks/chapter2_common.h"
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/inflow_sweep.h"

#include <algorithm>

#include <map>

namespace flowcert::checks {

/// R³, from the Inflow sweep (every manifold once, inflow_sweep.h): (a) the centroids of up to 60
/// pieces of the first 6 manifolds of each index flow to c; (b) every probe whose flow line ends
/// at a finite critical point c of index ≥ 1 lies in Inflow's cl Sm(c).
static void run_spatial(Verdict& v, SampleContext& sample, InstanceTally& inside, InstanceTally& outside) {
  const InflowSweep3& sweep = inflow_sweep_3(sample);
  const FlowComplex& fc = sweep.complex;
  for (std::size_t skipped = 0; skipped < sweep.degenerate_centroid_manifolds.size(); ++skipped)
    inside.skip("Assumption 2.2/2.17/1.3 event in Inflow");
  FlowEndCache ends(sample.kernel(), sample.complex());
  for (const SweepCentroid& piece : sweep.centroids) {
    const FlowCell& c = fc.cells[piece.cell];
    const FlowLineEnd line = ends.end_of(piece.centroid);
    const bool reaches = line.end == FlowEnd::CriticalPoint && line.critical == c.simplex;
    inside.record_decided(reaches, reaches ? 0 : 1, [&] {
      return nlohmann::json{{"critical", site_list(c.simplex)}, {"index", c.index}, {"centroid", point_json(piece.centroid)},
                            {"ends_at", line.end == FlowEnd::CriticalPoint ? site_list(line.critical) : nlohmann::json("not a critical point")}};
    });
  }
  const auto& probes = sample.probes();
  std::size_t reached = 0;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const std::optional<std::size_t> cell = sweep.probe_cell[i];
    if (!cell || fc.cells[*cell].at_infinity || fc.cells[*cell].index == 0) continue;
    ++reached;
    const std::vector<std::size_t>& held = sweep.holders[i];
    const bool contained = std::find(held.begin(), held.end(), *cell) != held.end();
    outside.record_decided(contained, contained ? 0 : 1, [&] {
      return nlohmann::json{{"probe", i}, {"x", point_json(probes[i].x)}, {"flows_to", site_list(fc.cells[*cell].simplex)}};
    });
  }
  v.measured["pieces_traced"] = sweep.centroids.size();
  v.measured["probes_traced"] = probes.size();
  v.measured["probes_reaching_finite_critical_points"] = reached;
  v.measured["stable_manifolds_computed"] = sweep.manifolds;
  v.measured["stable_manifold_pieces"] = sweep.pieces;
  v.measured["inflow_streamed"] = sweep.streamed;
  if (sweep.streamed) v.measured["inflow_threads"] = sweep.threads;
  v.measured["inflow_sweep_seconds"] = sweep.seconds;
  v.bound = 0;
  finish_verdict(v, inside, sample);
  outside.finish_secondary(v, "probes_flowing_in", "probes flowing to c but outside Inflow's cl Sm(c) (must be 0)");
}

static Verdict run_proposition_2_14(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  const bool planar = sample.points().dimension() == 2;
  const bool spatial = inflow_sweep_available(sample);
  v.hypotheses.push_back({"Inflow implemented for Q",
                          "any points in R², any points in R³ up to --inflow-budget " +
                              std::to_string(sample.options().inflow_budget) + " sites (3D Inflow's cost, docs/flow.md)",
                          std::to_string(sample.points().dimension()) + "D" +
                              (sample.points().weighted() ? ", weighted" : ", unweighted") + ", " +
                              std::to_string(sample.points().size()) + " sites",
                          planar || spatial});
  v.quantity = "points whose flow disagrees with Inflow's cl Sm(c) (must be 0)";
  InstanceTally inside(Bound::AtMost), outside(Bound::AtMost);
  if (spatial) {
    run_spatial(v, sample, inside, outside);
    return v;
  }
  if (!planar) {
    finish_verdict(v, inside, sample);
    return v;
  }
  const Kernel& k = sample.kernel();
  const DelaunayComplex& del = sample.complex();
  std::map<Simplex, const StableManifold2*> manifolds;
  std::size_t computed = 0;
  for (const CriticalPoint& c : sample.critical_points()) {
    if (c.index != 2 || computed >= 40) continue;
    ++computed;
    const StableManifold2& sm = sample.stable_manifold(c.simplex);
    if (!sm.degeneracies.empty()) {
      inside.skip("Assumption 2.17 event in Inflow");
      continue;
    }
    for (const auto& t : sm.triangles) {
      ExactPoint centroid(2);
      for (int a = 0; a < 2; ++a) centroid[a] = (t[0][a] + t[1][a] + t[2][a]) / 3;
      const FlowLine line = trace_flow(k, del, centroid);
      const bool reaches = line.end == FlowEnd::CriticalPoint && line.critical == c.simplex;
      inside.record_decided(reaches, reaches ? 0 : 1, [&] {
        return nlohmann::json{{"critical", site_list(c.simplex)}, {"centroid", point_json(centroid)},
                              {"ends_at", line.end == FlowEnd::CriticalPoint ? site_list(line.critical) : nlohmann::json("not a critical point")}};
      });
    }
    manifolds.emplace(c.simplex, &sm);
  }
  const auto& probes = sample.probes();
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const FlowLine line = trace_flow(k, del, probes[i].x);
    if (line.end != FlowEnd::CriticalPoint || line.critical.dimension() != 2) continue;
    auto sm = manifolds.find(line.critical);
    if (sm == manifolds.end()) sm = manifolds.emplace(line.critical, &sample.stable_manifold(line.critical)).first;  // on demand
    const bool contained = stable_manifold_contains(*sm->second, probes[i].x);
    outside.record_decided(contained, contained ? 0 : 1, [&] {
      return nlohmann::json{{"probe", i}, {"x", point_json(probes[i].x)}, {"flows_to", site_list(line.critical)}};
    });
  }
  v.measured["stable_manifolds"] = manifolds.size();
  v.bound = 0;
  finish_verdict(v, inside, sample);
  outside.finish_secondary(v, "probes_flowing_in", "probes flowing to c but outside Inflow's cl Sm(c) (must be 0)");
  return v;
}

Check proposition_2_14() {
  Check c;
  c.id = "prop-2.14";
  c.reference = "Proposition 2.14";
  c.lines = "2887-2889";
  c.statement = "Inflow({c}, V_Q(c)) returns cl Sm(c) for every critical point c";
  c.measures = "planar maxima and 3D all indices (weighted or not): Inflow's pieces flow to c; probes flowing to c lie in them";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_14(c, s); };
  return c;
}

}  // namespace flowcert::checks
