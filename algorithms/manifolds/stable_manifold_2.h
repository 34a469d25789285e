// Stable manifolds of h_Q in the plane by algorithm Inflow (thesis Fig. 2.2, Prop. 2.14),
// weighted or unweighted sites, as exact polytopes.
//
// In R² the recursion of Inflow is a walk over Voronoi vertices. At a Voronoi vertex c = V(t)
// reached by the inflow, each Voronoi edge e = V(l) at c (l an edge of t) has the driver z(l),
// the midpoint of l, on its line. If z(l) lies strictly inside e, the segment from z(l) to c
// flows into c and z(l) is a saddle: the triangles (p, z(l), c), (q, z(l), c) over l = pq join
// Sm. If e reaches its other vertex c′ before z(l), all of e flows into c: the triangles
// (p, c′, c), (q, c′, c) join, and the walk continues at c′. Otherwise nothing flows into c
// through e. Cells contribute the segments from their sites, which these triangles contain.
// So Sm(maximum) is a union of triangles; Sm(saddle of l) is the Delaunay edge l; Sm(site) is
// the site.
// Weighted sites (power diagram, Vor Q dual to the regular triangulation): z(l) is where the power
// bisector of l crosses the line of l; it is the driver of e only when it lies in the segment l —
// otherwise the driver is the nearer end of l, off e's line, the flow on e is transversal and
// nothing flows into c along e. A site may lie outside its power cell: the triangles (p, ·, c)
// are clipped to V(p) (the radial flow from p crosses [·, c] exactly from the points of V(p) in
// the triangle), and Sm(saddle of l) is a polyline on each side: the part of l in V(p) ∪ V(q)
// and, where l leaves V(p) across an edge V(ps) transversal into V(p), the radial segment from s
// into that point, recursively (the transversal-edge cases were found by comparing with Outflow,
// algorithms/manifolds/unstable_manifold_2.h, through Lemma 2.21).
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"

#include <array>
#include <string>
#include <vector>

namespace flowcert {

struct StableManifold2 {
  Simplex critical;                                    ///< the critical simplex
  std::vector<std::array<ExactPoint, 3>> triangles;    ///< index 2: the closure is their union
  std::vector<std::array<ExactPoint, 2>> segments;     ///< index 1: the Delaunay edge
  std::vector<ExactPoint> points;                      ///< index 0: the site
  std::vector<std::string> degeneracies;               ///< Assumption 2.17-type events met
};

/// Sm(c) for the critical simplex `critical` (a site, a Gabriel edge, or a triangle containing
/// its circumcenter; weighted: z(σ) ∈ rel int σ ∩ V(σ)) of planar sites. Throws
/// std::invalid_argument otherwise (a simplex of no critical point, or not of the triangulation). A critical point on a relative
/// boundary (Assumption 2.2) or at a Voronoi vertex of four or more cocircular sites (Assumption
/// 1.3) is walked through and reported in `degeneracies`.
StableManifold2 stable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& critical);

/// Whether the exact point x lies in the closure of Sm (point in triangle / on segment / equal).
bool stable_manifold_contains(const StableManifold2& manifold, const ExactPoint& x);

}  // namespace flowcert
