// The flow closure φ(V(pq)) of a closed bounded Voronoi facet in R³ (thesis Sec. 5.2.2, lines
// 6254-6258: when W is a sub-complex of Vor P, "computing the flow closure of all the points in
// W can be done in bulk by computing the flow closures of a whole face at a time").
//
// On rel int V(pq) the driver is the midpoint m of pq and the flow is radial from m (Lemma 2.6),
// so φ(V(pq)) = V(pq) ∪ Outflow(each side of V(pq)): exactly what algorithms/unstable_manifold_3
// computes for a 1-saddle's facet (Prop. 2.19), with the saddle test dropped. For a Gabriel edge
// it is Um(m).
#pragma once

#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

namespace flowcert {

/// φ(V(edge)) in the shape of an index-1 unstable manifold (critical = edge, location = a point
/// of rel int V(edge); `contains` holds edge only if it is in `critical_set`, i.e. a saddle).
/// Throws std::invalid_argument for sites that are not unweighted 3D, a non-Delaunay edge or an
/// unbounded facet.
UnstableManifold3 facet_flow_closure_3(VoronoiGeometry3& geometry, const Simplex& edge, const std::vector<Simplex>& critical_set,
                                       const UnstableOptions& options = {});

}  // namespace flowcert
