// β₀ and β₁ of a finite union of closed convex sets in the plane, exactly, by the nerve.
//
// Nerve theorem (Borsuk; closed convex sets in Rⁿ, finitely many): the union is homotopy
// equivalent to the nerve, the simplicial complex with a simplex for every subfamily with a common
// point. Helly's theorem in R²: finitely many convex sets have a common point iff every three of
// them do, so the nerve is determined by its 2-skeleton — the pairs and triples that meet — and
// so are β₀ and β₁ (they depend on the 2-skeleton only). Each piece is given by its vertices: one
// point, a segment (two points) or a convex polygon (three or more, either orientation);
// intersections are Sutherland-Hodgman clips on exact rationals, so nothing is decided in floating
// point. β₂ and higher of the 2-skeleton say nothing about the union and are not reported.
#pragma once

#include "flowcert/kernel/point_set.h"

#include <cstddef>
#include <vector>

namespace flowcert::topology {

struct ConvexUnionBetti {
  std::vector<int> betti_z2;  ///< (β₀, β₁) over Z/2
  std::vector<int> betti_z3;  ///< (β₀, β₁) over Z/3
  std::size_t pieces = 0, meeting_pairs = 0, meeting_triples = 0;
};

/// The Betti numbers of the union of the closed convex pieces (planar, exact). Throws
/// std::invalid_argument for an empty piece, a point not in R², or a polygon whose vertices are
/// not in convex position.
ConvexUnionBetti convex_union_betti_2(const std::vector<std::vector<ExactPoint>>& pieces);

/// Whether finitely many closed convex planar pieces (given as above) have a common point, by
/// exact clipping. Throws like convex_union_betti_2.
bool convex_pieces_meet_2(const std::vector<std::vector<ExactPoint>>& pieces);

}  // namespace flowcert::topology
