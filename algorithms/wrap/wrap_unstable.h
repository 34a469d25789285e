// Unstable manifolds of h_Q on Del P, exactly, by a forward sweep through the Delaunay simplices
// (thesis Prop. 2.19, lines 3074-3078: Um(c) = φ_Q(V_Q(c)), closed; Sec. 6.1: Vor Q = Del P), in
// R² and R³. Q = the Voronoi vertices of P weighted by their squared circumradius; no
// triangulation of Q is built (wrap_flow_trace.h says why).
//
// The flow on Del P (wrap_flow.h): a point of rel int H moves on the ray from the driver
// z(H*) of H's driver face H* ⊇ H — inside H when H is tangential (H* = H), into rel int H* at once
// when H is equivocal. A critical point c = z(σ) of a centred σ has V_Q(c) = σ (the Voronoi face
// of Q dual to c is the Delaunay simplex itself). The sweep follows the closed convex sets the
// flow carries:
//   an item (H, A): A a convex polytope in the closed simplex H, whose relative interior lies in
//   rel int H (else the item is moved to the face of H spanned by A). Its points move by H's
//   rule: they go to σ = H* (A lifted to σ's barycentric coordinates β), where they move away
//   from d = z(σ). The ray d + s(a − d), s ≥ 1, leaves σ through the facet G_j opposite vertex j
//   where β_j first vanishes; it can only be a facet with β_j(d) > 0. The points of A whose rays
//   leave through G_j are A_j = A ∩ {β_j(d) β_i(a) − β_j(a) β_i(d) ≥ 0, i ≠ j} (the exit point
//   then has every coordinate ≥ 0), and the exit set is the projective image
//   X_j = {(β_j(d) a − β_j(a) d) / (β_j(d) − β_j(a)) : a ∈ A_j}, a convex polytope in G_j (the map
//   is projective and A_j avoids its horizon). If d ∈ A (A holds the critical point z(σ)), the
//   rays are those through the facets of A that miss d. The swept piece conv(A ∪ ⋃ X_j) (the
//   union of the segments [a, exit(a)]) is emitted, and each X_j of the largest dimension among
//   them is a new item (G_j, X_j).
//   The root of Um(c): the piece σ itself, and an item (F, F) for each facet F of σ.
// Boundaries are not followed separately: the flow is continuous (Thm 2.11), so the flow of a
// limit of points is the limit of their flows, and Um, being closed, is the closure of the flow of
// the relative interiors (the exit sets of lower dimension lie in the closure of the others).
// What the flow carries onto a face is joined before the face is swept on: faces are swept in a
// topological order of the precedence ≺ (acyclic; WrapFlow), and the full-dimensional sets every
// predecessor left on a face are one union (intervals on an edge, an exact polygon set on a
// triangle: triangle_union.h), of which the part not swept yet goes on as convex pieces (a
// vertical decomposition); lower-dimensional sets (a flow line's segment across a triangle) go on
// one by one, unless inside one swept before (the flow of a subset is a subset of the flow). A
// driver face σ whose entry facets (those the rays from z(σ) cross into σ) all flow into σ and are
// covered whole is swept whole, and a set driven into a simplex swept whole adds nothing (the flow
// is a function). h increases along the flow, so the sweep ends; a work limit guards it and is
// reported. Every coordinate is an exact rational and every decision a sign of one; pieces in
// faces are pruned to their exact extreme points (a planar convex hull in barycentric
// coordinates), the swept pieces of tetrahedra keep the points they are the hull of.
// A zero coordinate of a driver that decides an exit or an entry (Assumption 2.17: the flow of a
// simplex runs on a face of it) is reported, and the sweep goes on with WrapFlow's stated choice.
//
// Cost: without the joins (WrapUnstableOptions::merge_unions = false, kept for the tests' cross-
// check) the exit sets fragment in space — a tetrahedron entered through two facets splits its
// exit facets along the images of the entry edges, the fragments multiply downstream with
// coordinates of thousands of bits, and E of a 1509-point sphere sample passed 40 000 sets in
// 5 minutes without ending. Joined, the same sweep ends after 32 739 sets in about 4 s CPU
// (20 346 pieces).

#pragma once

#include "flowcert/algorithms/wrap/wrap_flow.h"
#include "flowcert/kernel/power_kernel.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flowcert {

/// A closed convex piece of an unstable manifold: the convex hull of `points` (exact; its
/// extreme points, except for the 3D pieces of tetrahedra, whose hull may leave some out),
/// inside the closed Delaunay simplex `carrier` (the driver face whose flow swept it).
struct WrapUnstablePiece {
  WrapSimplexId carrier;
  std::vector<ExactPoint> points;
  std::vector<std::vector<Rational>> coordinates;  ///< the points' barycentric coordinates in the carrier
  bool holds_driver = false;                       ///< z(carrier) lies in the piece (its rays start inside it)
};

struct WrapUnstableOptions {
  std::size_t max_items = 100000;  ///< sets carried onto faces per sweep before it gives up (reported)
  /// Join the full-dimensional sets carried onto a face before sweeping it on (the default); off,
  /// every convex set is swept on its own, as it arrived (slower, fragmenting; the tests compare
  /// the two).
  bool merge_unions = true;
};

struct WrapUnstableResult {
  std::vector<WrapSimplexId> critical;  ///< the centred simplices whose Um were swept
  std::vector<WrapUnstablePiece> pieces;
  std::size_t items = 0;                ///< sets the flow carried onto faces
  bool work_limit = false;              ///< stopped at max_items: the union is incomplete
  std::vector<std::string> degeneracies;
};

/// The Betti numbers of a union of pieces (WrapUnstableSweep::union_betti).
struct WrapUnionBetti {
  std::vector<int> betti_z2, betti_z3;  ///< β₀ … β_{n−1} over Z/2 and Z/3 (n = 2, 3)
  std::size_t pieces = 0;               ///< pieces given
  std::size_t kept = 0;                 ///< cut pieces, after dropping duplicates, pieces inside a whole simplex piece and sites
  std::size_t corners = 0;              ///< Delaunay vertices in the union (one corner each)
  std::vector<std::size_t> nerve_simplices;  ///< edges, triangles (and tetrahedra in R³) of the nerve
  bool exceeded = false;                ///< the nerve outgrew its budget: no Betti numbers
};

/// The sweep over one WrapFlow; caches the drivers' barycentric coordinates.
class WrapUnstableSweep {
 public:
  /// `kernel` and `flow` must be those of the same unweighted sites (flow built from kernel).
  WrapUnstableSweep(const Kernel& kernel, const WrapFlow& flow);
  /// The union of Um(c) over the centred simplices `critical` (each must be centred:
  /// std::invalid_argument otherwise), as closed convex pieces; an item reached from several
  /// critical points is swept once.
  WrapUnstableResult unstable_union(const std::vector<WrapSimplexId>& critical, const WrapUnstableOptions& options = {});
  /// Um(c) alone.
  WrapUnstableResult unstable_manifold(WrapSimplexId critical, const WrapUnstableOptions& options = {}) {
    return unstable_union({critical}, options);
  }
  /// β of the union of `pieces` (from this sweep), exactly, by the nerve of a closed cover of it
  /// (Borsuk's nerve theorem: every nonempty intersection below is convex or star-shaped; the
  /// nerve's 3-skeleton decides β₀ … β₂).
  ///   - A piece inside another is dropped first (the union is kept): duplicates, and pieces whose
  ///     carrier is a face of the carrier of a piece that is the whole closed simplex.
  ///   - The cover: each piece P cut away from the Delaunay vertices, P ∩ {β_u ≤ 1 − t for every
  ///     vertex u of its carrier}, and for each Delaunay vertex v in the union its corner D_v, the
  ///     union of P ∩ {β_v ≥ 1 − t} over the pieces P holding v (star-shaped about v; corners of
  ///     distinct vertices are disjoint for t < 1/2). A piece P not holding a vertex u of its
  ///     carrier stays off u's corner for t small, so the cut pieces and the corners cover the
  ///     union; a piece that is a site lies in its corner. D_v ∩ P₁ ∩ … ∩ P_k is the convex
  ///     P₁ ∩ … ∩ P_k ∩ {β_v = 1 − t} (every P_i holds v).
  ///   - For every t > 0 small enough (finitely many families decide it) the nerve is then
  ///     combinatorial: cut pieces meet iff the pieces meet in more than one Delaunay vertex
  ///     (a common point that is no vertex, or two common vertices), and D_v with pieces holding v
  ///     iff the pieces meet near v in more than v — iff their radial projections from v onto the
  ///     face of their common carrier face opposite v meet. So no t is computed. Cutting at the
  ///     vertices matters because every piece at a site meets every other there: on a surface
  ///     sample the uncut nerve of E holds up to C(100, 4) quadruples at one site.
  ///   - Pieces in closed Delaunay simplices meet only in the common face F of their carriers,
  ///     where each is the hull of its points in F: F a site, an edge (intervals) or a triangle
  ///     (exact planar clipping) decides at once.
  ///   - Pieces swept in the same tetrahedron τ are unions of segments [a, exit(a)] on rays from
  ///     z(τ), which all end on ∂τ: unless they all hold z(τ), they meet iff they meet on an exit
  ///     facet of τ (each ray's exit point lies in every piece that holds a point of the ray).
  /// Gives up (exceeded) beyond `max_simplices` nerve simplices.
  WrapUnionBetti union_betti(const std::vector<WrapUnstablePiece>& pieces, std::size_t max_simplices = 4000000);
  /// Whether pieces of this sweep have a common point (exact; union_betti's nerve asks it of the
  /// uncut pieces, see there).
  bool pieces_meet(const std::vector<const WrapUnstablePiece*>& family);

 private:
  const std::vector<Rational>& driver_coordinates(WrapSimplexId face);
  const Kernel& kernel_;
  const WrapFlow& flow_;
  std::map<std::uint32_t, std::vector<Rational>> driver_coordinates_;
};


}  // namespace flowcert
