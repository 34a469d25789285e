// The stable flow complex of unweighted sites in the plane with its incidence poset, and the
// unstable manifolds of its saddles and sites (thesis Sec. 2.4.2, Prop. 2.19, Prop. 2.20, Lemma 2.21).
// Planar sites, weighted or not (weighted Um by Outflow, unstable_manifold_2.h); R³: flow_complex_3.h.
//
// Sfc_P = {Sm(c) : c ∈ C_P}, C_P including the maximum at infinity. By Prop. 2.20 (1) the
// boundary of a stable manifold is a union of stable manifolds, so for finite c′
//     Sm(c) < Sm(c′)  iff  c ≠ c′ and c ∈ cl Sm(c′),
// an exact point-in-polytope test on Inflow's output (algorithms/manifolds/stable_manifold_2.h). The
// maximum at infinity has no Inflow output; its boundary is the uncovered rim: a saddle z(l) has
// two unstable directions along the Voronoi edge V(l), one to each side of the line of l, and
// Inflow of a maximum c reaching z(l) covers the side of l that c's triangles at z(l) lie on.
// A side no finite maximum covers flows to infinity, so Sm(l) < Sm(∞); a site is below ∞ iff
// it is an end of such a saddle's Sm, l's site or a bend's (the 0-cells of ∂Sm(∞): its 1-cells' ends).
//
// Lemma 2.21 gives the same poset from the other side, Sm(c) < Sm(c′) iff c′ ∈ Um(c), which
// `traced_incidences_2` computes with the exact tracer alone (algorithms/flow/flow.h):
//   Um(saddle z(l)) = the two flow lines leaving z(l) along V(l) (traced exactly);
//   Um(site p) = φ(V_p) (Prop. 2.19): V_p flows radially onto its boundary, its edges flow along
//     themselves away from their midpoints, so the critical points in Um(p) are p, the saddles
//     in V_p, the critical points the Voronoi vertices of V_p flow to, and ∞ if V_p is unbounded;
//   Um(maximum) = the point.
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/complex/flow_complex_types.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/kernel/ids.h"
#include "flowcert/kernel/power_kernel.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flowcert {

/// The planar stable flow complex (the shared type, algorithms/complex/flow_complex_types.h).
using FlowComplex2 = FlowComplex;

/// The critical points of `critical` (critical simplices of planar sites, any weights) followed by
/// the maximum at infinity, with exact locations.
std::vector<FlowCell> flow_cells_2(const Kernel& kernel, const std::vector<Simplex>& critical);

using StableManifoldSource = std::function<const StableManifold2&(const Simplex&)>;

/// The stable flow complex and its incidence poset from the stable manifolds `manifold` returns
/// (Inflow's by default). Throws std::invalid_argument for sites that are not planar.
FlowComplex2 stable_flow_complex_2(const Kernel& kernel, const DelaunayComplex& complex,
                                   const std::vector<Simplex>& critical, const StableManifoldSource& manifold);
FlowComplex2 stable_flow_complex_2(const Kernel& kernel, const DelaunayComplex& complex,
                                   const std::vector<Simplex>& critical);

/// One unstable flow line of a saddle: the exact polyline z(l) = points[0], ..., the last
/// breakpoint; `ray` is the direction of the final unbounded piece when the line goes to ∞.
struct UnstableBranch {
  std::vector<ExactPoint> points;
  std::optional<ExactPoint> ray;
  FlowLine line;  ///< the traced line, from a point of V(l) between z(l) and the first vertex
};

/// Um(c) for a saddle (two branches) or a maximum (no branch: Um(c) = {c}).
struct UnstableManifold2 {
  Simplex critical;
  ExactPoint location;
  std::vector<UnstableBranch> branches;
  std::vector<std::string> degeneracies;
};

/// Um of the saddle of the Gabriel edge `edge` of planar unweighted sites: the flow lines from
/// z(edge) in both directions of V(edge), traced exactly. Throws std::invalid_argument if `edge`
/// is no Gabriel edge of the triangulation.
UnstableManifold2 saddle_unstable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& edge);

/// Um(p) = φ(V_p) for a site p (Prop. 2.19). Every point of V_p flows radially onto ∂V_p and
/// a point of a Voronoi edge V(pq) flows along it away from the midpoint of pq, so
/// Um(p) = V_p ∪ ⋃ φ(v) over the Voronoi vertices v of V_p: the exact cell and the exact flow
/// lines of its vertices.
struct SiteUnstableManifold2 {
  SiteId site;
  std::vector<ExactPoint> cell;  ///< Voronoi vertices of V_p, counter-clockwise around p
  /// Unbounded V_p (p on the hull): the two rays, each (its Voronoi vertex, its direction).
  std::vector<std::pair<ExactPoint, ExactPoint>> rays;
  std::vector<UnstableBranch> flow_lines;  ///< from each vertex of `cell`, in the same order
};

/// Um(p) of site p of planar unweighted sites (see SiteUnstableManifold2).
SiteUnstableManifold2 site_unstable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, SiteId site);

/// The incidences c < c′ by Lemma 2.21, c′ ∈ Um(c): the exact tracer (weighted: Outflow); `cells` as
/// flow_cells_2 returns them. Degeneracies (a trace ending at no listed critical point, at the
/// piece limit) are appended to `degeneracies`.
std::vector<Incidence> traced_incidences_2(const Kernel& kernel, const DelaunayComplex& complex,
                                           const std::vector<FlowCell>& cells, std::vector<std::string>& degeneracies);

}  // namespace flowcert
