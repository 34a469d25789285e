// The extended medial-axis core in R³ (thesis Thm 5.4, lines 6241-6243; Sec. 5.2.2, 5.4):
// C_P ∪ φ_P(W) for W given as exact points and/or as the closed bounded Voronoi facets V(pq)
// selected by the Dey–Zhao-style filter of CoreExtension (algorithms/reconstruct/medial_core.h; the ratio
// and angle conditions read the facet's Voronoi vertices, as on planar Voronoi edges).
//
//   - A point x of W adds its exact flow line (algorithms/flow/flow.h), whole: once the line enters
//     C_P it stays in it (C_P is flow-closed), so the union equals the union with the line cut
//     at its entry point. The entry point is a breakpoint of the line (inside a facet the flow is
//     radial from the facet's midpoint, as are the sides of the core's pieces there, so the line
//     enters a piece of C_P through a Voronoi edge or at a Voronoi vertex, or lands on a facet
//     from a 3-cell): the refinement (algorithms/complex/unstable_flow_complex.h) makes every breakpoint
//     a vertex, splitting the core's segments at it and, for a point strictly inside one of its
//     polygons, cutting the polygon through it.
//   - A selected facet adds φ(V(pq)) (algorithms/manifolds/facet_flow_closure_3.h). It is kept only when
//     its closure is bounded, complete and holds no critical point other than inner ones (the
//     points of S_{2ε²} flow into C_P, Thm 5.4's proof via Lemma 5.2): the 3D counterpart of the
//     planar rule "both Voronoi vertices flow to inner critical points".
//   - Unbounded facets are never selected.
// Overlapping pieces (a facet's closure overlapping Um of a 1-saddle, lines merging) are
// identified by the refinement: equal cells once, segments split at each other's vertices.
#pragma once

#include "flowcert/algorithms/manifolds/facet_flow_closure_3.h"
#include "flowcert/algorithms/reconstruct/medial_core.h"

#include <string>
#include <vector>

namespace flowcert {

struct ExtendedCore3 {
  MedialCore3 core;                    ///< counts of the inner manifolds; `complex` is the whole union
  std::size_t points = 0;              ///< W's points, each with its flow line
  std::size_t lines_unbounded = 0;     ///< of those, lines going to infinity (cut by the union's box)
  std::size_t lines_at_piece_limit = 0;  ///< lines the tracer stopped at its piece limit (incomplete)
  std::size_t facets_bounded = 0;      ///< bounded Voronoi facets the filter read
  std::size_t facets_selected = 0;     ///< facets whose closure was added
  std::size_t undecided_filters = 0;   ///< facets whose angle condition the enclosure did not decide (not selected)
  std::size_t outside_filters = 0;     ///< selected facets left out: their closure holds an outer critical point or ∞
  std::size_t incomplete_facets = 0;   ///< selected facets left out: Outflow stopped at its work limit
  std::vector<Simplex> selected;       ///< the Delaunay edges pq of the facets added
  std::vector<std::string> degeneracies;
};

/// C_P ∪ φ_P(W) in R³ (unweighted): `inner` the inner critical points' unstable manifolds (as for
/// medial_core_3), `critical` all critical simplices (decides which critical points a facet's
/// closure holds: those not of `inner` are outer). `extension.points` are exact 3D points;
/// ratio/angle_cosine select facets. Throws std::invalid_argument for non-3D points.
ExtendedCore3 medial_core_3(VoronoiGeometry3& geometry, const std::vector<UnstableManifold3>& inner,
                            const std::vector<Simplex>& critical, const CoreExtension& extension,
                            const UnstableOptions& options = {});

}  // namespace flowcert
