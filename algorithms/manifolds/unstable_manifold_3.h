// Unstable manifolds of h_P for unweighted sites in R³ (thesis Sec. 2.4.1, Prop. 2.19, Lemma 2.21),
// as exact polytopes on the 2-skeleton of Vor P, by algorithm "Outflow" (the mirror of Inflow,
// Fig. 2.2): Um(c) = φ(V(c)), V(c) the lowest-dimensional Voronoi face holding c.
//
// The flow on the relative interior of a Voronoi face V(σ) moves radially away from its driver
// d(σ) (Prop. 2.1, Lemma 2.6), and for unweighted sites never enters a 3-cell. So:
//   - a Voronoi facet V(pq) (driver: the midpoint of pq, in its plane) carries every point
//     straight away from the midpoint to the far side of ∂V(pq);
//   - a Voronoi edge V(pqr) has driver d(pqr): the circumcenter z(pqr) ∈ aff V(pqr) when pqr is
//     acute (the flow is *tangential*: along the edge, away from z), else the midpoint of the
//     longest edge ab of pqr (the flow is *transversal*: it sweeps into the facet V(ab),
//     radially from that midpoint);
//   - a Voronoi vertex flows along one exact polyline (algorithms/flow/flow.h).
// Outflow(S) for a segment S of a Voronoi edge: emit S; tangential — extend S along the edge away
// from z to the edge's ends and trace the Voronoi vertices reached; transversal — the shadow of S
// from the facet's driver, clipped to the facet, is a convex polygon R (emitted); its sides on the
// far boundary of the facet are segments of Voronoi edges: Outflow each. Every Voronoi vertex on
// a piece is traced (its own flow may leave through a face no neighbouring piece enters). Then
//   Um(maximum)   = {c};
//   Um(2-saddle z(pqr)) = the two flow polylines leaving z along V(pqr), traced exactly;
//   Um(1-saddle m(pq))  = V(pq) ∪ Outflow(each edge of V(pq));
//   Um(site p)    = V_p ∪ Outflow(each edge of V_p)   (the cell: its facets, `cell_facets`).
// Pieces are exact convex polygons and segments whose vertices may be directions (unbounded
// pieces: a vertex followed by a direction). Events against general position (Assumptions 1.3,
// 2.2, 2.17: cospherical sites, right Delaunay triangles, a boundary flow line through a Voronoi
// vertex, degenerate shadows) are reported with the sites involved, never tie-broken silently.
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/kernel/power_kernel.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flowcert {

/// A point of the projective closure: a finite exact point, or a direction (a point at infinity).
struct HomPoint {
  ExactPoint x;
  bool finite = true;
  friend bool operator==(const HomPoint& a, const HomPoint& b) { return a.finite == b.finite && a.x == b.x; }
  friend bool operator<(const HomPoint& a, const HomPoint& b) {
    return a.finite != b.finite ? a.finite < b.finite : a.x < b.x;
  }
};

/// A convex polygon in the Voronoi facet V(face) (face = its dual Delaunay edge), vertices in
/// cyclic order; an unbounded polygon lists its two directions consecutively (the side between
/// them is at infinity).
struct UnstablePolygon {
  Simplex face;
  std::vector<HomPoint> vertices;
  bool unbounded() const;
};

/// A segment (a, b) of the Voronoi edge V(face) (face = its dual Delaunay triangle); b may be a
/// direction (a ray from a).
struct UnstableSegment {
  Simplex face;
  HomPoint a, b;
};

struct UnstableManifold3 {
  Simplex critical;     ///< σ with c = z(σ); index = dim σ
  int index = 0;
  ExactPoint location;
  std::vector<UnstablePolygon> cell_facets;  ///< index 0: the facets of V_p (the 3D piece V_p)
  std::vector<UnstablePolygon> polygons;     ///< 2D pieces (in Voronoi facets)
  std::vector<UnstableSegment> segments;     ///< 1D pieces on Voronoi edges
  std::vector<UnstableBranch> flow_lines;    ///< traced polylines (saddle branches, vertex orbits)
  std::vector<Simplex> contains;             ///< critical simplices c′ ∈ Um(c), c itself included
  bool contains_infinity = false;            ///< Um(c) is unbounded (the maximum at ∞ is in it)
  std::vector<Degeneracy> events;            ///< general-position events met
  bool piece_limit = false;                  ///< Outflow stopped at its work limit (result incomplete)

  /// Lineage, for witnesses (unstable_witness): Outflow's work items — a segment of a Voronoi
  /// edge, the item it was swept from (−1: a root, on ∂V(c)) and the facet driver that swept it —
  /// and, per piece, the item it came from.
  struct Step {
    HomPoint a, b;
    std::int64_t parent = -1;
    ExactPoint driver;  ///< of the sweep parent → this item
  };
  std::vector<Step> steps;
  std::vector<std::int64_t> polygon_step;             ///< −1: V(c) itself
  std::vector<ExactPoint> polygon_driver;             ///< the driver that swept the polygon
  std::vector<std::int64_t> segment_step;             ///< the item extended (tangential) or itself
  std::vector<std::int64_t> flow_line_step;           ///< −2: a saddle branch (seeded in V(c))
  std::vector<ExactPoint> flow_line_preimage;         ///< the point of that item flowing to the line's start
};

struct UnstableOptions {
  std::size_t max_work = 200000;  ///< Outflow work items per manifold before it gives up (reported)
};

/// Exact Voronoi geometry of unweighted sites in R³ read off the Delaunay complex (cached).
class VoronoiGeometry3 {
 public:
  VoronoiGeometry3(const Kernel& kernel, const DelaunayComplex& complex);
  /// V(pq) as a convex polygon, and, per side i (vertex i → i+1), the third site r of the Voronoi
  /// edge V(pqr) it lies on (SiteId() with `side_at_infinity` true for the side between two
  /// directions). Throws std::invalid_argument if pq is no Delaunay edge.
  struct Facet {
    UnstablePolygon polygon;
    std::vector<SiteId> side_site;
    std::vector<bool> side_at_infinity;
    std::vector<Degeneracy> events;  ///< coincident Voronoi vertices (Assumption 1.3)
  };
  const Facet& facet(const Simplex& edge);
  /// The ends of V(pqr) (the second a direction when the edge is a ray).
  std::pair<HomPoint, HomPoint> edge(const Simplex& triangle);
  const Kernel& kernel() const { return kernel_; }
  const DelaunayComplex& complex() const { return complex_; }

 private:
  const Kernel& kernel_;
  const DelaunayComplex& complex_;
  std::vector<std::optional<ExactPoint>> circumcenter_;  ///< per finite cell
  std::map<Simplex, Facet> facets_;
  const ExactPoint& circumcenter(std::uint32_t cell);
};

/// Um(c) for the critical simplex `critical` (dim 0..3) of unweighted sites in R³; `critical_set`
/// (all critical simplices, e.g. CriticalAnalysis::critical) decides UnstableManifold3::contains.
/// Throws std::invalid_argument for sites that are not unweighted 3D, or a simplex that is not
/// critical.
UnstableManifold3 unstable_manifold_3(VoronoiGeometry3& geometry, const Simplex& critical,
                                      const std::vector<Simplex>& critical_set, const UnstableOptions& options = {});

/// The planar unstable manifolds of algorithms/complex/flow_complex_2.h (saddle: its two flow lines; site:
/// V_p, its rays and its vertices' flow lines; maximum: the point) in the same shape, embedded at
/// z = 0, so that one set of exact containment tests serves both dimensions. `contains` holds the
/// critical points of `critical_set` found in it (flow-line ends; for a site, those on V_p).
UnstableManifold3 unstable_manifold_2_embedded(const Kernel& kernel, const DelaunayComplex& complex,
                                               const Simplex& critical, const std::vector<Simplex>& critical_set);

/// Closed containment of an exact point in a piece (the point is tested against the piece's
/// plane/line too).
bool piece_contains(const UnstablePolygon& polygon, const ExactPoint& x);
bool piece_contains(const UnstableSegment& segment, const ExactPoint& x);
/// x ∈ Um(c) (x in R³, or in R² for an embedded planar manifold): in a piece, a cell facet's cell (index 0: x ∈ V_p, decided by distances), or on a
/// traced polyline.
bool unstable_manifold_contains(const Kernel& kernel, const UnstableManifold3& um, const ExactPoint& x);

/// The germ of Um(c) at x along u: x + λu ∈ Um(c) for every sufficiently small λ > 0 (exact:
/// the tangent cones at x of the closed convex pieces holding x; u ≠ 0).
bool unstable_manifold_germ_contains(const Kernel& kernel, const UnstableManifold3& um, const ExactPoint& x,
                                     const ExactPoint& u);
/// The directions at x of the pieces of Um(c) holding x (finite vertices v ≠ x give v − x,
/// directions give themselves; a polygon also gives the direction to an interior point).
std::vector<ExactPoint> unstable_manifold_directions_at(const UnstableManifold3& um, const ExactPoint& x);

/// A point x in the relative interior of V(c) whose exact flow line, by Outflow's lineage, reaches
/// the critical point `target` (a simplex of um.contains), or goes to infinity (`target` empty);
/// nullopt when the lineage gives none. Points c + λ(x − c), λ ∈ (0, 1], flow through x (the flow
/// on rel int V(c) is radial from c, Lemma 2.6), so a witness shows c ∈ cl Sm(target).
std::optional<ExactPoint> unstable_witness(const Kernel& kernel, const UnstableManifold3& um, const Simplex& target);

/// The critical points (`critical`) followed by the maximum at infinity (index 3), exact locations.
std::vector<FlowCell> unstable_cells_3(const Kernel& kernel, const std::vector<Simplex>& critical);

/// The incidences c < c′ of the flow complex by Lemma 2.21, c′ ∈ Um(c), from the unstable side
/// (Outflow + the exact tracer): the 3D mirror of traced_incidences_2. `cells` as unstable_cells_3
/// returns them. Events are appended to `degeneracies`.
std::vector<Incidence> traced_incidences_3(const Kernel& kernel, const DelaunayComplex& complex,
                                           const std::vector<FlowCell>& cells, std::vector<std::string>& degeneracies);

}  // namespace flowcert
