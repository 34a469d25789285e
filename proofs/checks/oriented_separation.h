// Inner versus outer medial-axis critical points by consistently oriented pole normals — a rule
// OUTSIDE the thesis's guarantees, for samples (real scans) on which Separate's poset rule
// (Sec. 3.4, Lemmas 3.20/3.21) fails because the sample is too sparse somewhere: there the
// stable manifolds of misclassified critical points join the inner and the outer medial axis
// critical points into one component, and Reconstruct finds no inner component at all.
//
// The rule (in the spirit of Hoppe et al.'s normal orientation): the pole vector ν⁺_p of a hull
// point (unbounded V_p) points out of the sample; orientation spreads from the hull points along
// the Delaunay edges pq that are nearly tangent at both ends (∠(q − p, ν⁺ line) ≥ 60° at p and q),
// always across the edge whose two pole lines are most nearly parallel (a maximum spanning tree
// grown from the hull), so that n_q = ±ν⁺_q with ⟨n_q, n_p⟩ > 0. A medial critical point c (the
// pole classifier's label) with p ∈ A_P(c) is then outer if ⟨c − p, n_p⟩ > 0 and inner if < 0,
// the sign taken exactly for the (double) normal; ∞ is outer. Points where the sign is 0, or whose
// site the orientation never reached (an inner component of a nested Σ), stay undecided.
//
// The same labels name what joined the components under the poset rule: every incidence c < c′
// of the poset between two medial critical points on opposite sides.
#pragma once

#include "flowcert/proofs/checks/separate.h"

#include <array>
#include <optional>
#include <vector>

namespace flowcert::checks {

struct OrientedNormals {
  std::vector<std::optional<std::array<double, 3>>> outward;  ///< per site; absent: not reached
  std::size_t hull_sites = 0;  ///< the seeds
  std::size_t unreached = 0;
};
OrientedNormals orient_pole_normals(SampleContext& sample);

struct MedialJoin {
  std::size_t lower = 0, upper = 0;  ///< cells of the poset, lower < upper, on opposite sides
};

struct OrientedSeparation {
  std::vector<MedialSide> side;  ///< per cell of the separation's poset (Surface: the pole classifier's)
  std::vector<bool> undecided;   ///< per cell: a medial point whose side the orientation did not decide
  std::size_t undecided_count = 0;
  std::vector<MedialJoin> joins;  ///< incidences between an inner and an outer medial point (∞ outer)
  OrientedNormals normals;
  std::vector<bool> inner() const;  ///< side == Inner, per cell
};

/// Needs the Separation of `sample` (its poset and pole labels). Unweighted samples in R³.
OrientedSeparation separate_by_oriented_poles(SampleContext& sample, const Separation& separation);

}  // namespace flowcert::checks
