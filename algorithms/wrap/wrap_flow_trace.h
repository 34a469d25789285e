// Exact flow lines of h_Q traced on Del P itself, Q = the Voronoi vertices of P weighted by their
// squared circumradius (thesis Sec. 6.1: Vor Q = Del P), from the drivers WrapFlow computes.
//
// No triangulation of Q is built. That matters because Q is degenerate at every site of P (all
// cells of a site's star have equal power there): an exact regular triangulation of Q evaluates
// nearly every power test in mpq, and took more than 10 CPU minutes at 6500 sites of P. Here:
//   - a point x in the relative interior of a Delaunay simplex τ of P has A_Q(x) = the vertices of
//     the Voronoi polytope V(τ), and its driver is d_Q(τ) = z(τ*) (wrap_flow.h);
//   - τ tangential (τ* = τ): x moves on the ray from d = z(τ) through x, inside aff τ;
//   - τ equivocal (τ* ≠ τ): x enters rel int τ* at once, and moves on the ray from z(τ*) through x
//     inside τ* (Prop. 2.4; the entry is verified: every vertex of τ* outside τ has a negative
//     barycentric coordinate at z(τ*));
// in both cases the piece is d + s(x − d), 1 ≤ s ≤ s*, where s* is the first zero of a
// barycentric coordinate along the ray (exact rationals), and the line goes on from that face.
// Δt = ½ ln s* (Lemma 2.6), enclosed with directed rounding; h_Q(y) = ‖y − z(σ)‖² − R²(σ) for y in
// the closed simplex σ holding the piece (the power of y for every circumsphere of a cell ⊇ σ).
// The line ends at a critical point: a site (the maxima of h_Q), or z(σ) for a centred σ. A
// breakpoint where two or more barycentric coordinates vanish at once lies on a face of lower
// dimension (Assumption 2.17 for the line's stable manifold); it is reported in `degeneracies`
// and the line goes on from that face, which is what the flow does.
//
// The result is a FlowLine (algorithms/flow/flow.h) in Del P's labels: `voronoi_face` of a piece is
// the vertex set of the Delaunay simplex of P whose relative interior holds the piece's interior
// (that simplex is the piece's Voronoi face of Q), `driver_face` is τ* as a simplex of P, and
// `critical` the simplex of P whose z is the end.
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/wrap/wrap_flow.h"
#include "flowcert/kernel/power_kernel.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace flowcert {

/// The barycentric coordinates of x ∈ aff s in the simplex s, exact rationals (in s's vertex
/// order). Throws std::invalid_argument for a flat simplex.
std::vector<Rational> barycentric_coordinates(const PointSet& sites, const Simplex& s, const ExactPoint& x);

/// A Delaunay simplex of P whose closure holds x, found by a visibility walk over the cells
/// (exact barycentric signs), and the face of it whose relative interior holds x; nullopt when
/// x lies outside conv P.
std::optional<WrapSimplexId> locate_in_delaunay(const Kernel& kernel, const DelaunayComplex& complex, const WrapFlow& flow,
                                                const ExactPoint& x);

/// The flow line of h_Q from the exact point x (in conv P: outside it the flow of Q's point at
/// infinity is not modelled; std::invalid_argument), at most `max_pieces` pieces (FlowEnd::PieceLimit
/// when reached). `kernel` and `complex` are those `flow` was built from. Throws std::logic_error
/// if WrapFlow's types contradict the geometry (a transversal simplex whose flow does not enter its
/// driver face).
FlowLine trace_wrap_flow(const Kernel& kernel, const DelaunayComplex& complex, const WrapFlow& flow, const ExactPoint& x,
                         std::size_t max_pieces = 100000);

}  // namespace flowcert
