// Unstable manifolds of h_Q in the plane by exact forward sweeps — Outflow in R² — for weighted
// or unweighted sites (thesis Prop. 2.19, lines 3074-3078: Um(c) = φ_Q(V_Q(c)), closed).
//
// The flow inside a power cell V(q) is radial away from q (A_Q(x) = {q}). On a power edge V(qs)
// the driver is the point of the segment qs nearest to z(qs), where the power bisector crosses the
// line qs (the midpoint when unweighted):
//   z(qs) ∈ rel int qs  tangential: the edge's points move along it away from z(qs);
//   z(qs) beyond s      transversal into V(s): points of V(qs) move by x − s ... into V(s);
//   z(qs) beyond q      transversal into V(q).
// Um of a site p (p ∈ int V(p)): the cell V(p); each tangential edge flows to its Voronoi vertices;
// each transversal edge e into V(s) sweeps the region {s + t(y − s) : y ∈ e, t ≥ 1} ∩ V(s), whose
// exits are treated the same way, recursively (h increases along the flow, so it ends; a budget
// guards it); every Voronoi vertex reached is traced exactly (algorithms/flow/flow.h). Unweighted, no
// edge is transversal and Um(p) = V(p) ∪ the flow lines of its vertices (flow_complex_2.h).
// Um of a saddle z(l): the two halves of V(l) from z(l) and the flow lines of their ends. Um of a
// maximum: the point. Unbounded parts are cut by an exact box holding every site and Voronoi
// vertex with a margin (`unbounded` says so; the flow beyond the box never returns to it).
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/kernel/power_kernel.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flowcert {

/// An exact flow line as a polyline: points[0] is its start; `ray` the direction of an unbounded
/// last piece.
struct PlanarFlowPath {
  std::vector<ExactPoint> points;
  std::optional<ExactPoint> ray;
  FlowEnd end = FlowEnd::PieceLimit;
  Simplex critical;  ///< FlowEnd::CriticalPoint
};

struct PlanarUnstableManifold {
  Simplex critical;
  ExactPoint location;
  std::vector<std::vector<ExactPoint>> regions;       ///< convex polygons (index 0), within the box
  std::vector<std::array<ExactPoint, 2>> segments;    ///< pieces of Voronoi edges flowed along
  std::vector<PlanarFlowPath> lines;                  ///< the flow lines of the Voronoi vertices reached
  std::size_t transversal_sweeps = 0;                 ///< regions entered across transversal edges
  bool unbounded = false;                             ///< reaches beyond the box (∞ ∈ cl Um(c))
  std::vector<std::string> degeneracies;
};

class PlanarOutflow {
 public:
  /// Planar sites (weighted or not); throws std::invalid_argument otherwise.
  PlanarOutflow(const Kernel& kernel, const DelaunayComplex& complex);
  /// Um(c) of the critical simplex `critical` (a site inside its power cell, a saddle's edge, or a
  /// maximum's triangle). Throws std::invalid_argument for a site outside its cell or a simplex
  /// of the wrong size, std::runtime_error when more than 10⁵ regions are swept.
  PlanarUnstableManifold manifold(const Simplex& critical) const;
  /// The exact box: [lo, hi]² per axis.
  const std::array<Rational, 2>& box_lo() const { return lo_; }
  const std::array<Rational, 2>& box_hi() const { return hi_; }

 private:
  struct Sweep;
  const Kernel& kernel_;
  const DelaunayComplex& complex_;
  std::array<Rational, 2> lo_, hi_;
};

/// Whether the exact point x lies in Um (closed: regions, segments, flow-line pieces, the point).
bool planar_unstable_contains(const PlanarUnstableManifold& manifold, const ExactPoint& x);

}  // namespace flowcert
