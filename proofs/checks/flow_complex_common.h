// Shared by the flow-complex checks (Prop. 2.20, Lemma 2.21): the sample's stable flow complex,
// built from the sample's (tamperable) stable manifolds: planar sites (weighted or not), and R³.
#pragma once

#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

inline bool planar_unweighted(SampleContext& sample) {
  return sample.points().dimension() == 2 && !sample.points().weighted();
}

inline Hypothesis flow_complex_implemented(SampleContext& sample) {
  return {"flow complex implemented for Q", "points in R², weighted or not (Inflow and Outflow, flow_complex_2.h)",
          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted"),
          sample.points().dimension() == 2};
}

/// Sites in R³ up to which the checks build the whole 3D stable flow complex: Inflow in R³ is
/// exact but its cost grows as ≈ N^1.65 on surface samples (a maximum's stable manifold spans
/// more cones as the sample gets denser; docs/flow.md: 3000 torus points take 223 s), so a larger
/// 3D sample gets `hypothesis-unmet` naming this budget, not a guess.
constexpr std::size_t kSpatialFlowComplexBudget = 400;

/// The stable flow complex (Prop. 2.20) is built for all planar sites and for sites in R³
/// within the budget above.
inline bool stable_complex_available(SampleContext& sample) {
  return sample.points().dimension() == 2 ||
         (sample.points().dimension() == 3 && sample.points().size() <= kSpatialFlowComplexBudget);
}

inline Hypothesis stable_complex_implemented(SampleContext& sample) {
  return {"stable flow complex implemented for Q",
          "any points in R², any points in R³ up to " + std::to_string(kSpatialFlowComplexBudget) +
              " sites (the 3D complex's cost, docs/flow.md)",
          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted") +
              ", " + std::to_string(sample.points().size()) + " sites",
          stable_complex_available(sample)};
}

/// Sfc of the sample with its poset, from SampleContext::stable_manifold (Inflow unless tampered),
/// built once per sample and shared by the four flow-complex checks.
inline const FlowComplex& sample_flow_complex(SampleContext& sample) { return sample.flow_complex(); }

inline nlohmann::json cell_json(const FlowComplex2& fc, CriticalId id) {
  const FlowCell& c = fc.cells[id.value()];
  if (c.at_infinity) return {{"id", id.value()}, {"index", c.index}, {"at_infinity", true}};
  return {{"id", id.value()}, {"index", c.index}, {"sites", site_list(c.simplex)}, {"location", point_json(c.location)}};
}

}  // namespace flowcert::checks
