// trace_flow (algorithms/flow/flow.h) started from a point whose closest sites include a known one.
// Kept out of flow.h so that adding it does not rebuild everything flow.h reaches; fold it into
// flow.h when convenient.
#pragma once

#include "flowcert/algorithms/flow/flow.h"

namespace flowcert {

/// As trace_flow, for an x with `closest_site` ∈ A_Q(x) (exactly: no site strictly closer), e.g.
/// a Voronoi vertex and a vertex of its Delaunay cell. A_Q(x) is completed through the
/// triangulation's 1-rings, exactly as at every breakpoint, instead of by comparing all sites:
/// O(local) instead of O(|Q|) at the start. A wrong `closest_site` gives a wrong line.
FlowLine trace_flow_from_site(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                              SiteId closest_site, std::size_t max_pieces = 100000);

}  // namespace flowcert
