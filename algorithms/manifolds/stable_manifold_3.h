// Stable manifolds of h_Q in R³ by algorithm Inflow (thesis Fig. 2.2, line 2870; Prop. 2.14;
// the index-2 walkthrough, lines 2891-2970), weighted or unweighted sites, as exact polytopes.
//
// Inflow(P, V), P a convex polytope in the Voronoi (power) face V = V(σ): for every proper
// coface V′ = V(τ) (τ a proper face of σ) whose driver d′ = d(τ) lies in aff V′ (τ centred:
// only then can points of V′ flow into P through V′), the piece Q = conv(P ∪ {d′}) ∩ V′ joins
// cl Sm(c) if it is more than P; then, for V″ = V′ and for every proper face V″ = V(ρ) of V′
// (ρ ⊋ τ, V″ not a face of V) with S ∩ rel int V″ ≠ ∅, S = rel int conv(P ∪ {d′}), Inflow
// recurses on (Q ∩ V″, V″). Exact and combinatorial:
//   • V(τ) = aff V(τ) ∩ {x : π_a(x) ≤ π_s(x), s ∈ link τ} (a ∈ τ): Q is conv(P ∪ {d′}) clipped by
//     the bisector (radical) halfspaces of the link sites, Sutherland-Hodgman on exact rationals;
//   • Q ∩ V(ρ) is a face of Q: the vertices v of Q whose tight set T(v) = {s ∈ link τ : π_a(v) =
//     π_s(v)} contains ρ ∖ τ. Its centroid g is in rel int(Q ∩ V(ρ)), so S ∩ rel int V(ρ) ≠ ∅ iff
//     g ∈ S and T(g) = ρ ∖ τ (Rockafellar, Thm 6.5) — no epsilon, no sampling.
// Recursion ends at critical drivers (d′ ∈ rel int V′: d′ is a critical point of lower index on
// ∂Sm(c), Lemma 2.15's proof; they are recorded in `boundary_drivers`) and at cells (no cofaces).
//
// Output, exact rational vertices throughout: index 0 the site; index 1 the two segments of the
// Gabriel edge (unweighted; weighted, whatever Inflow returns); index 2 a fan of patch triangles
// in Voronoi cells, each with exactly one vertex in P when the sites are unweighted (Sec. 2.4.1;
// verified, violations are reported in `patch_violations`); index 3 a union of cones
// conv(polygon ∪ {apex}) in the apex's Voronoi cell (unweighted: apex = the site; weighted, when
// the site lies outside its own power cell, the cone is clipped by the cell and stored by its
// boundary facets). Every top-dimensional piece lies in one Voronoi cell V(p); pieces are indexed
// by p so that a point test only looks at the cells of A_Q(x).
//
// General position is detected and reported, never tie-broken: Assumption 2.17 (an index-k
// stable manifold meeting a Voronoi face of dimension ≤ n − k − 1, e.g. a 2-saddle's Sm through a
// Voronoi vertex), Assumption 2.2 (a driver on the relative boundary of its Voronoi face, a driver
// in aff P), Assumption 1.3 (more than n + 1 sites tight at a vertex). Inflow is run through them
// (Prop. 2.14 needs no 2.17); the events carry the sites involved.
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/filtered_geometry_3.h"
#include "flowcert/kernel/power_kernel.h"

#include <optional>
#include <string>
#include <vector>

namespace flowcert {

/// One piece of cl Sm(c): a convex polytope of dimension 0..3 in the Voronoi face V(face).
struct StablePiece3 {
  int dimension = 0;
  Simplex face;  ///< the Voronoi face V(face) holding the piece (a cell V(p) for top pieces)
  /// dimension ≤ 2: the vertices in cyclic order (a point, a segment, a convex polygon).
  /// dimension 3 cone: the base polygon (on a facet of the cell), with `apex`.
  std::vector<ExactPoint> polygon;
  std::optional<ExactPoint> apex;  ///< dimension 3: the cone's apex (the site, unweighted)
  /// dimension 3: the boundary facets (cycles), always filled (a cone: base + side triangles).
  std::vector<std::vector<ExactPoint>> facets;
  /// dimension 3: all vertices.
  std::vector<ExactPoint> vertices;
  /// Filled by `index_pieces`: the piece's bounding planes, oriented so that it is where their
  /// values are ≤ 0 (dimension 2: the support plane first, whose value must be 0). A piece
  /// edited after indexing must be re-indexed (piece_contains recomputes them when empty).
  std::vector<FilteredPlane3> containment;
};

struct StableManifold3 {
  Simplex critical;
  int index = 0;
  ExactPoint location;  ///< c = z(critical)
  /// The top-dimensional pieces (dimension = index); cl Sm(c) is their union.
  std::vector<StablePiece3> pieces;
  std::size_t lower_pieces = 0;  ///< lower-dimensional pieces Inflow met (contained in the closure)
  /// Critical drivers Inflow reached (d′ ∈ rel int V′): critical points on ∂Sm(c), by simplex.
  std::vector<Simplex> boundary_drivers;
  std::vector<Degeneracy> degeneracies;  ///< Assumption 2.17 / 2.2 / 1.3 events, with sites
  std::vector<std::string> patch_violations;  ///< index 2, unweighted: a patch triangle not with one vertex in P
  /// (site, piece index) sorted by site: the pieces in each Voronoi cell.
  std::vector<std::pair<SiteId, std::uint32_t>> by_cell;
  bool general_position() const { return degeneracies.empty(); }
};

struct InflowOptions {
  /// Store each piece's bounding planes (`StablePiece3::containment`) for point location;
  /// without them a query computes the planes of the pieces it looks at (the right choice when
  /// no point location follows, as in bench_stable).
  bool containment_planes = true;
};

/// Sm(c) for the critical simplex `critical` of 3D sites (weighted or not). Throws
/// std::invalid_argument if `critical` is no critical simplex (z(σ) ∉ σ ∩ V(σ)) or no simplex of
/// the triangulation.
StableManifold3 stable_manifold_3(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& critical,
                                  const InflowOptions& options = {});

/// Whether the exact point x lies in cl Sm (exact point-in-polytope over the pieces).
bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x);
/// The same, looking only at the pieces in the cells of `closest` (A_Q(x), which every piece
/// holding x belongs to): the local point location.
bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x, const std::vector<SiteId>& closest);
/// Whether x lies in the closed piece.
bool piece_contains(const StablePiece3& piece, const ExactPoint& x);

/// Rebuilds `by_cell` from `pieces` (after editing the pieces, e.g. in tests), and the pieces'
/// bounding planes when `containment_planes`.
void index_pieces(StableManifold3& manifold, bool containment_planes = true);

/// Verifies the index-2 structure of Sec. 2.4.1 on the sites of `kernel`: every piece is a
/// triangle in a cell V(p) with exactly one vertex in P (that vertex p). Returns the violations.
std::vector<std::string> verify_patch_triangles(const Kernel& kernel, const StableManifold3& manifold);

/// A point of the relative interior of the piece (the centroid of its vertices), exact.
ExactPoint piece_centroid(const StablePiece3& piece);

}  // namespace flowcert
