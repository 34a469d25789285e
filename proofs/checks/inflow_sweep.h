// Every stable manifold of a 3D sample visited once, for the checks of Inflow (Prop. 2.14,
// thesis.txt lines 2887-2889) and of the stable flow complex (Prop. 2.20, lines 3137-3145).
//
// Within the in-memory budget (kSpatialFlowComplexBudget, flow_complex_common.h) and unless
// options().stream_inflow, the sweep reads the sample's cached — tamperable — manifolds and its
// flow complex. Past it, up to options().inflow_budget sites, the manifolds are computed on
// options().threads workers and dropped after their visit (algorithms/manifolds/stable_manifold_stream_3.h),
// which keeps a 20k-point torus sample's tens of millions of exact cones out of memory. Either
// way the sweep keeps, exactly:
//   • the stable flow complex with its poset, ∞ included (StableComplexBuilder3);
//   • for every probe, the end of its exact flow line (FlowEndCache) and the finite critical
//     points of index ≥ 1 whose cl Sm holds it (exact point location in the cells of A(x));
//   • the centroids of up to 60 pieces of the first 6 manifolds of each index (list order), for
//     Prop. 2.14 (a) to trace.
#pragma once

#include "flowcert/algorithms/flow/flow_end_cache.h"
#include "flowcert/proofs/checks/sample_context.h"

#include <optional>
#include <string>
#include <vector>

namespace flowcert::checks {

struct SweepCentroid {
  std::size_t cell = 0;  ///< position in complex.cells
  ExactPoint centroid;
};

struct InflowSweep3 {
  FlowComplex complex;  ///< cells: the critical points in order, then ∞
  std::vector<FlowLineEnd> probe_ends;  ///< per probe of sample.probes()
  /// Per probe: the cell it flows to (∞ included); none when the trace hit the piece limit or
  /// ended at a critical point not in the list.
  std::vector<std::optional<std::size_t>> probe_cell;
  std::vector<std::vector<std::size_t>> holders;  ///< per probe: finite cells of index ≥ 1 whose closure holds it
  std::vector<SweepCentroid> centroids;
  std::vector<std::size_t> degenerate_centroid_manifolds;  ///< chosen manifolds skipped (Inflow events)
  bool streamed = false;
  unsigned threads = 1;
  std::size_t manifolds = 0, pieces = 0;
  double seconds = 0;  ///< wall time of the sweep
};

/// The sample's sweep, computed once (SampleContext::shared_result; dropped after tampering).
const InflowSweep3& inflow_sweep_3(SampleContext& sample);

/// Whether the sweep can run on the sample: sites in R³, at most options().inflow_budget of them.
bool inflow_sweep_available(SampleContext& sample);
/// The hypothesis naming that budget (how to raise it: --inflow-budget).
Hypothesis inflow_sweep_implemented(SampleContext& sample);

}  // namespace flowcert::checks
