// Algorithm Reconstruct (thesis Fig. 4.1, line 4502): S̃ = ⋃ Sm(c) over the inner medial axis
// critical points c, Σ̃ = ∂S̃.
//
// The combinatorial part is dimension-free and works on the incidence poset of the stable flow
// complex (Prop. 2.20: the boundary of a stable manifold is a union of stable manifolds):
//   Sm(c) ⊂ cl S̃   iff  c is selected or c < c′ for a selected c′;
//   Sm(c) ⊂ int S̃  iff  c is selected and every c′ > c is selected (its open star lies in S̃);
//   Sm(c) ⊂ Σ̃      iff  the first holds and the second does not.
// A cell meeting cl Sm(c′) lies in it (the cell-complex structure), so these are all-or-nothing.
//
// The geometric part turns the cells into simplicial complexes with exact vertices: each cell
// contributes pieces (simplices whose union is cl Sm(c)); a simplex of the union belongs to the
// cell of least index whose pieces contain it (a cell of higher index meets cl Sm(c) only in its
// boundary, Lemma 2.15). Then
//   volume   = cl S̃, the closure of the selected cells' pieces;
//   surface  = Σ̃, the closure of the boundary cells' pieces;
//   open_volume_model = the order complex Δ(A) of the simplices A of `volume` whose relative
//     interior lies in S̃ (the union of the open simplices of any set A of simplices deformation
//     retracts onto Δ(A) ⊂ sd K: kill the barycentric weights of simplices outside A; the top
//     simplex of every chain keeps its weight, so the point stays in its open simplex). Its
//     homology is that of S̃ itself, which need not be closed.
#pragma once

#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <string>
#include <vector>

namespace flowcert {

/// Where each cell of a flow complex lies with respect to S̃ (one entry per cell).
struct ReconstructCells {
  std::vector<bool> selected;     ///< Sm(c) ⊂ S̃ (the inner medial axis critical points)
  std::vector<bool> in_closure;   ///< Sm(c) ⊂ cl S̃
  std::vector<bool> on_boundary;  ///< Sm(c) ⊂ Σ̃ = ∂S̃
};

/// The rule above on the poset `incidences` of `cell_count` cells (∞ included; it must not be
/// selected). Throws std::invalid_argument on a size mismatch or an out-of-range incidence.
ReconstructCells reconstruct_cells(std::size_t cell_count, const std::vector<Incidence>& incidences,
                                   const std::vector<bool>& selected, std::size_t infinity);

/// cl Sm(c) as simplices with exact vertices (points, segments, triangles, tetrahedra).
using CellPieces = std::vector<std::vector<ExactPoint>>;

struct Reconstruction {
  ReconstructCells cells;
  topology::SimplicialComplex volume;             ///< cl S̃
  topology::SimplicialComplex surface;            ///< Σ̃
  topology::SimplicialComplex open_volume_model;  ///< Δ(A) ≃ S̃
  /// false in R³: the maxima's cones are not triangulated yet (the volume complexes are empty).
  bool volume_computed = true;
  /// Simplices of the union claimed by two cells of the same least index (the pieces do not form
  /// a cell complex there: a general-position failure or a wrong stable manifold).
  std::vector<std::string> inconsistencies;
};

/// Builds the three complexes from the cells' pieces (`pieces[i]` for cell i; empty for ∞ and
/// for cells outside cl S̃). `with_volume` false: only Σ̃ (the pieces of the boundary cells).
/// `lower_cells_given` false: the poset lists no incidences of the cells below the 2-saddles
/// (algorithms/complex/saddle_poset_3.h), so a lower-dimensional simplex shared by two cells of one index
/// is their common boundary, not an inconsistency; only top-dimensional ones are reported.
Reconstruction reconstruct_from_pieces(const std::vector<int>& cell_index, const std::vector<Incidence>& incidences,
                                       const std::vector<bool>& selected, std::size_t infinity,
                                       const std::vector<CellPieces>& pieces, bool with_volume = true,
                                       bool lower_cells_given = true);

/// Pieces of the planar stable manifolds: a site; the two halves of a Gabriel edge at its
/// midpoint; Inflow's triangles of a maximum (they meet the saddles' halves edge to edge).
std::vector<CellPieces> stable_manifold_pieces_2(const Kernel& kernel, const FlowComplex2& fc,
                                                const StableManifoldSource& manifold);

/// Reconstruct in the plane: `selected[i]` marks the inner medial axis critical points (∞ false).
Reconstruction reconstruct_2(const Kernel& kernel, const FlowComplex2& fc, const std::vector<bool>& selected,
                             const StableManifoldSource& manifold);

/// Reconstruct in R³ (unweighted sites): Σ̃ from the pieces of the boundary cells — sites, halves
/// of Gabriel edges, the 2-saddles' patch triangles (Sec. 2.4.1; a polygon piece is fanned from its
/// first vertex). Only the boundary cells' stable manifolds are asked for. The maxima's cones are
/// not triangulated: `volume_computed` is false.
/// `lower_cells_given`: as for reconstruct_from_pieces (false for the saddle poset).
Reconstruction reconstruct_3(const FlowComplex& fc, const std::vector<bool>& selected,
                             const StableManifold3Source& manifold, bool lower_cells_given = true);

/// Whether a complex is a closed 1-manifold: it has edges, no triangles, and every vertex lies in
/// exactly two edges (a disjoint union of closed polygons; the plane's Σ̃ should be one).
bool is_closed_curve(const topology::SimplicialComplex& complex);

}  // namespace flowcert
