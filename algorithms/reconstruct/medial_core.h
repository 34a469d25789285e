// The medial-axis core (thesis Ch. 5, line 6084): C_P = ⋃ Um(c) over the inner medial axis
// critical points c, and its extension C_P ∪ φ_P(W) by the flow closure of a set W of Voronoi
// faces (Thm 5.4; W filtered by Dey–Zhao-style conditions, Sec. 5.4). medial_core_2: planar
// unweighted sites; medial_core_3: the core in R³ (its extension: algorithms/reconstruct/medial_core_3.h).
//
// In the plane Um(maximum) = {c} and Um(saddle z(l)) is the two exact flow lines leaving z(l)
// along V(l) (algorithms/complex/flow_complex_2.h). The flow on a Voronoi edge V(l) is tangential and
// moves away from the midpoint of l, so the flow closure of the closed edge is the edge and the
// flow lines of its two Voronoi vertices. An unbounded branch is kept up to its last breakpoint:
// a ray deformation retracts onto its start, so the homotopy type is unchanged (reported).
#pragma once

#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

#include <optional>
#include <string>
#include <vector>

namespace flowcert {

/// Dey–Zhao-style filter of Voronoi edges V(pq) with Voronoi vertices v: the angle condition
/// max_v ∠pvq > angle, the ratio condition ‖p − q‖ / max_v ‖v − p‖ > ratio. An edge is selected
/// when it meets any condition given (Dey and Zhao select a facet meeting either). Unbounded
/// Voronoi edges are never selected, nor edges with a Voronoi vertex that flows to no inner
/// critical point (points of the reduced shape S_{2ε²} flow into C_P: Thm 5.4's proof).
struct CoreExtension {
  std::optional<Rational> ratio;
  /// The angle θ as a certified enclosure [lo, hi] of cos θ (exact rationals): cos∠pvq is
  /// rational (‖v − p‖ = ‖v − q‖), so ∠pvq > θ is decided unless cos∠pvq ∈ [lo, hi).
  std::optional<std::pair<Rational, Rational>> angle_cosine;
  /// W given as points (Thm 5.4 allows any W ⊂ S_{2ε²}): their exact flow lines are added as
  /// they are, without the filter above.
  std::vector<ExactPoint> points;
};

struct MedialCore {
  std::vector<std::vector<ExactPoint>> polylines;  ///< Um of the saddles, each from z(l)
  std::vector<ExactPoint> points;                  ///< Um of the maxima
  std::vector<std::array<ExactPoint, 2>> extension_edges;  ///< W: the selected closed Voronoi edges
  std::vector<std::vector<ExactPoint>> extension_lines;    ///< φ of W's Voronoi vertices and points
  std::size_t truncated_rays = 0;      ///< unbounded branches kept up to their last breakpoint
  std::size_t undecided_filters = 0;   ///< edges whose angle condition the enclosure did not decide (not selected)
  std::size_t outside_filters = 0;     ///< selected edges left out: a Voronoi vertex flows to no inner critical point
  std::vector<std::string> degeneracies;
  topology::SimplicialComplex complex;  ///< the union as a 1-complex with exact vertices
};

/// C_P for the cells of `fc` flagged in `inner` (∞ must be false; sites are not supported:
/// they lie on Σ, never on the medial axis). `extension` empty: the core alone.
MedialCore medial_core_2(const Kernel& kernel, const DelaunayComplex& complex, const FlowComplex2& fc,
                         const std::vector<bool>& inner, const std::optional<CoreExtension>& extension = std::nullopt);

/// The core in R³ (unweighted): C_P = ⋃ Um(c) over the inner critical points' unstable manifolds
/// `inner` (Outflow's, algorithms/manifolds/unstable_manifold_3.h: a maximum's is the point, a 2-saddle's
/// its two exact flow lines, a 1-saddle's a polygonal surface), as the refined simplicial complex
/// of algorithms/complex/unstable_flow_complex.h. The extension in R³ (W as points and/or filtered
/// Voronoi facets): algorithms/reconstruct/medial_core_3.h.
struct MedialCore3 {
  topology::SimplicialComplex complex;
  std::size_t maxima = 0, saddles_2 = 0, saddles_1 = 0;
  bool clipped = false;                  ///< an unbounded piece was cut by the union's exact box
  std::size_t incomplete = 0;            ///< manifolds Outflow stopped at its work limit
  std::vector<std::string> notes;
};
MedialCore3 medial_core_3(const std::vector<UnstableManifold3>& inner);

}  // namespace flowcert
