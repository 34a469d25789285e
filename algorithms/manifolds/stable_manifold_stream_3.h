// Every stable manifold of a list of critical points in R³, one at a time (Inflow, thesis
// Fig. 2.2, Prop. 2.14; algorithms/manifolds/stable_manifold_3.h), on worker threads.
//
// The whole stable flow complex of a dense surface sample does not fit in memory: a maximum's
// Sm spans more cones the denser the sample (docs/flow.md), so a 20k-point torus sample has
// tens of millions of exact cones. A check that needs each manifold once — the tiling of
// Prop. 2.20 (which maximum's closure holds each probe), Prop. 2.14 (each probe lies in the
// manifold of the critical point it flows to) — can instead visit the manifolds one by one and
// drop each after its visit: memory is one manifold per worker. The result is the same exact
// polytopes as stable_manifold_3; only the order of the visits depends on the scheduling.
#pragma once

#include "flowcert/algorithms/manifolds/stable_manifold_3.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace flowcert {

/// Called with the position of the critical simplex in the list and its Sm.
using StableManifoldVisitor = std::function<void(std::size_t position, const StableManifold3& manifold)>;

/// Computes Sm(c) for every simplex of `critical` (R³ sites, weighted or not) on `threads`
/// workers (0: the hardware's count), each with its own Kernel over `sites` (a Kernel keeps
/// filter statistics, so it is not shared), and calls `visit` for each (its pieces indexed by
/// cell, with their bounding planes, computed on the worker), the calls serialised by a lock so
/// that the visitor needs no locking of its own. An exception thrown by Inflow or by
/// the visitor stops the workers and is rethrown here. `progress`, when given, is called under
/// the same lock after each visit with the number done. `unlocked_visit`, when given, is called
/// first, in the worker and without the lock, for work that only reads the manifold and shared
/// read-only data and writes to storage of its own position (e.g. point location of fixed
/// probes): it runs on all workers at once.
void for_each_stable_manifold_3(const PointSet& sites, const DelaunayComplex& complex,
                                const std::vector<Simplex>& critical, unsigned threads,
                                const StableManifoldVisitor& visit,
                                const std::function<void(std::size_t done)>& progress = {},
                                const StableManifoldVisitor& unlocked_visit = {});

}  // namespace flowcert
