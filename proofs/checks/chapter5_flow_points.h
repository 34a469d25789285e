// Shared by Lemma 5.6 and Corollary 5.11 (thesis.txt lines 6318-6830): rational points on the
// exact flow lines of the sample, where the driving angle θ_P(x) = ∠(−v_P(x), p − x) is positive
// (x on a Voronoi face of dimension < n: the pieces after the first one).
#pragma once

#include "proofs/checks/chapter2_common.h"

namespace flowcert::checks {

using claims::q;

/// The rational points of a bounded flow piece used as instances: its start, its midpoint and
/// its end (the piece is the segment from start to end; start and end are its breakpoints).
inline std::vector<ExactPoint> piece_points(const FlowPiece& piece) {
  if (piece.end.empty()) return {piece.start};
  ExactPoint middle(piece.start.size());
  for (std::size_t i = 0; i < middle.size(); ++i) middle[i] = (piece.start[i] + piece.end[i]) / 2;
  return {piece.start, middle, piece.end};
}

/// cos θ_P(x) for a non-critical x with A_P(x) ∋ p: ⟨d − x, p − x⟩/(‖d − x‖‖p − x‖) (−v = 2(d − x)).
inline Ival driving_cosine(const GeneralizedGradient& g, const ExactPoint& x, const ExactPoint& p) {
  const ExactPoint to_driver = minus(g.driver, x), to_site = minus(p, x);
  return Ival(inner(to_driver, to_site)) / sqrt(Ival(squared_length(to_driver) * squared_length(to_site)));
}

}  // namespace flowcert::checks
