// The part of the 3D stable flow complex's incidence poset that Separate (thesis Sec. 3.4) and
// Reconstruct (Fig. 4.1) read, computed without any maximum's stable manifold — the expensive
// part of the whole complex (docs/flow.md: Inflow of a maximum spans dozens of Voronoi cells).
//
//   • a 2-saddle's cofaces: the ends of the two flow lines leaving it along its Voronoi edge,
//     traced exactly (traced_saddle_ends_3; the maxima, or ∞, whose closures hold it);
//   • a 1-saddle's cofaces, for the 1-saddles asked for: the critical points c′ ≠ c in its
//     unstable manifold computed by Outflow, ∞ when Um(c) is unbounded — Lemma 2.21
//     (thesis.txt lines 3147-3148): Sm(c) < Sm(c′) iff c′ ∈ Um(c).
// Sites and the 1-saddles not asked for get no incidences: they are surface critical points
// (Separate removes them before taking components) and only add lower-dimensional pieces to Σ̃
// that its 2-saddles' patch triangles already bound. Unweighted sites in R³.
#pragma once

#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

#include <functional>
#include <string>
#include <vector>

namespace flowcert {

using UnstableManifold3Source = std::function<const UnstableManifold3&(const Simplex&)>;

struct SaddlePoset3 {
  FlowComplex3 complex;  ///< cells as flow_cells_3 lists them (∞ last); incidences as above
  /// Cells whose cofaces are not complete: Outflow stopped at its work limit on the 1-saddle.
  std::vector<std::size_t> incomplete;
};

/// One line of text for a general-position event, as FlowComplex::degeneracies lists them.
std::string describe_degeneracy(const Degeneracy& event);

/// `one_saddle_cofaces[i]`: list the cofaces of cell i (an index-1 cell of `critical`). Throws
/// std::invalid_argument for sites that are not unweighted 3D or a size mismatch.
SaddlePoset3 saddle_poset_3(const Kernel& kernel, const DelaunayComplex& complex, const std::vector<Simplex>& critical,
                            const std::vector<bool>& one_saddle_cofaces, const UnstableManifold3Source& unstable);

}  // namespace flowcert
