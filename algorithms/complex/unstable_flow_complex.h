// The unstable flow complex as the refinement of thesis Sec. 2.4.2 (lines 3178-3205), for
// unweighted sites in R³, and unions of unstable manifolds as simplicial complexes.
//
// "x ∼u y iff x is contained in the unstable manifolds of exactly the same set of critical
// points as y"; the cells of Ufc_P are the connected components of the classes. Unweighted, the
// 2-skeleton of Ufc_P refines that of Vor P: each Voronoi facet is subdivided along the flow
// orbits crossing it. Here the refinement is computed for any family of unstable manifolds
// (algorithms/manifolds/unstable_manifold_3.h): in every Voronoi facet the arrangement of the lines of all
// polygon sides and in-facet flow lines splits the pieces into convex cells; cells, Voronoi-edge
// segments and flow-line segments are subdivided at every vertex lying on them (so that
// neighbouring cells share whole edges), and each cell is triangulated as a star from its exact
// centroid. Each simplex is labelled with the set of manifolds holding it (its ∼u class within
// the family). Unbounded pieces are cut by an exact box [−B, B]³ holding every finite vertex in
// its interior (the union deformation-retracts onto its part in the box: outside it every
// piece is a union of rays). 3D pieces (Um of a site: its cell V_p) are not triangulated.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

#include <cstdint>
#include <string>
#include <vector>

namespace flowcert {

struct UnstableUnion {
  topology::SimplicialComplex complex;  ///< with exact vertex positions
  /// Per top simplex added (triangles of the refined cells, then 1D segments, then points): its
  /// vertices' positions and the manifolds (indices into the input) holding it.
  struct Labelled {
    std::vector<ExactPoint> simplex;
    std::vector<std::uint32_t> manifolds;
  };
  std::vector<Labelled> simplices;
  std::size_t refined_cells = 0;  ///< convex 2D pieces of the refinement (before triangulation)
  /// The 2-cells of the refined complex: maximal connected unions of convex pieces with one
  /// signature, glued across sides whose points have that signature too (indices into
  /// `simplices` of their triangles, and the signature).
  struct Cell2 {
    std::vector<std::size_t> triangles;
    std::vector<std::uint32_t> manifolds;
  };
  std::vector<Cell2> cells;
  bool clipped = false;           ///< some piece was unbounded: the box [−box, box]³ cut it
  Rational box;
  std::vector<std::string> notes;
};

/// ∪ Um(c) over `manifolds` (index ≥ 1, 3D) as a simplicial complex refined as above. Throws
/// std::invalid_argument for an index-0 manifold (its 3-cell is not triangulated).
UnstableUnion union_of_unstable_manifolds(const std::vector<UnstableManifold3>& manifolds);

}  // namespace flowcert
