// Proposition 2.14 (thesis.txt lines 2887-2889): "Let Q be a set of (possibly weighted) points
// in Rⁿ. For any critical point c of h_Q, the algorithm Inflow, when run with parameters
// P = {c} and V = V_Q(c), returns the closure of Sm(c)."
//
// Measured for the implemented case — unweighted sites in the plane (algorithms/
// stable_manifold_2.h) — by checking Inflow's output against the exact flow tracer, both ways:
// (a) the centroid of every triangle Inflow returns for a maximum c flows to c; (b) every random
// probe whose traced flow line ends at a maximum c lies in Inflow's cl Sm(c).
#include "algorithms/stable_manifold_2.h"
#include "proofs/checks/chapter2_common.h"

#include <map>

namespace flowcert::checks {

static Verdict run_proposition_2_14(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  const bool planar = sample.points().dimension() == 2 && !sample.points().weighted();
  v.hypotheses.push_back({"Inflow implemented for Q", "unweighted points in R² (3D and weighted: issue [flow])",
                          std::to_string(sample.points().dimension()) + "D" +
                              (sample.points().weighted() ? ", weighted" : ", unweighted"),
                          planar});
  v.quantity = "points whose flow disagrees with Inflow's cl Sm(c) (must be 0)";
  InstanceTally inside(Bound::AtMost), outside(Bound::AtMost);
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
  for (std::size_t i = 0; i < probes.size() && i < 300; ++i) {
    const FlowLine line = trace_flow(k, del, probes[i].x);
    if (line.end != FlowEnd::CriticalPoint || line.critical.dimension() != 2) continue;
    const auto sm = manifolds.find(line.critical);
    if (sm == manifolds.end()) continue;  // a maximum whose manifold was not computed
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
  c.measures = "planar unweighted maxima: Inflow's triangles flow to c; probes flowing to c lie in them";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_14(c, s); };
  return c;
}

}  // namespace flowcert::checks
