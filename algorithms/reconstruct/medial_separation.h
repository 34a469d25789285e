// Inner versus outer medial-axis critical points from the incidence poset of the stable flow
// complex (thesis Sec. 3.4, lines 4427-4434): "First, we remove the vertices in the poset
// corresponding to surface critical points. This separates the inner and outer medial axis
// critical points by Lemma 3.20. By Lemma 3.21 the inner medial axis critical points form a
// connected component and so do the outer medial axis critical points. The component
// corresponding to the outer medial axis critical points can be detected as the one that
// contains the critical point at infinity."
//
// Components are those of the comparability graph (an edge per incidence c < c′) restricted to
// the critical points not labelled surface. Which points are surface ones is the caller's input
// (the pole classifier of Sec. 3.2, or ground truth). Purely combinatorial; the poset is only
// computed for planar unweighted sites so far (algorithms/complex/flow_complex_2.h).
#pragma once

#include "flowcert/algorithms/complex/flow_complex_2.h"

#include <vector>

namespace flowcert {

enum class MedialSide { Surface, Inner, Outer };

struct MedialSeparation {
  std::vector<MedialSide> side;      ///< one per cell of the flow complex (∞ is Outer)
  std::vector<std::size_t> component;  ///< component number per non-surface cell (0 = ∞'s)
  std::size_t components = 0;          ///< components of non-surface cells, ∞'s included
};

/// `surface[i]`: cell i is a surface critical point (size fc.cells.size(); ∞ must be false).
/// Throws std::invalid_argument on a size mismatch or a surface-labelled ∞.
MedialSeparation separate_medial_critical_points(const FlowComplex2& fc, const std::vector<bool>& surface);

}  // namespace flowcert
