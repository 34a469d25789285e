// Shared by the flow-complex checks (Prop. 2.20, Lemma 2.21): the sample's stable flow complex,
// built from the sample's (tamperable) stable manifolds, planar unweighted sites only.
#pragma once

#include "algorithms/flow_complex_2.h"
#include "proofs/checks/chapter2_common.h"

namespace flowcert::checks {

inline bool planar_unweighted(SampleContext& sample) {
  return sample.points().dimension() == 2 && !sample.points().weighted();
}

inline Hypothesis flow_complex_implemented(SampleContext& sample) {
  return {"flow complex implemented for Q", "unweighted points in R² (3D and weighted: not implemented yet, issue [flow])",
          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted"),
          planar_unweighted(sample)};
}

inline std::vector<Simplex> critical_simplices(SampleContext& sample) {
  std::vector<Simplex> list;
  for (const CriticalPoint& c : sample.critical_points()) list.push_back(c.simplex);
  return list;
}

/// Sfc of the sample with its poset, from SampleContext::stable_manifold (Inflow unless tampered).
inline FlowComplex2 sample_flow_complex(SampleContext& sample) {
  return stable_flow_complex_2(sample.kernel(), sample.complex(), critical_simplices(sample),
                               [&sample](const Simplex& s) -> const StableManifold2& { return sample.stable_manifold(s); });
}

inline nlohmann::json cell_json(const FlowComplex2& fc, CriticalId id) {
  const FlowCell& c = fc.cells[id.value()];
  if (c.at_infinity) return {{"id", id.value()}, {"index", c.index}, {"at_infinity", true}};
  return {{"id", id.value()}, {"index", c.index}, {"sites", site_list(c.simplex)}, {"location", point_json(c.location)}};
}

}  // namespace flowcert::checks
