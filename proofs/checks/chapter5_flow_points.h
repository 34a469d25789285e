// Shared by Lemma 5.6 and Corollary 5.11 (thesis.txt lines 6318-6830): rational points on the
// exact flow lines of the sample, where the driving angle θ_P(x) = ∠(−v_P(x), p − x) is positive
// (x on a Voronoi face of dimension < n: the pieces after the first one).
#pragma once

#include "flowcert/proofs/checks/chapter2_common.h"

namespace flowcert::checks {

using certified::q;

/// The rational points of a flow line used as instances, in flow order: every piece's start
/// (a breakpoint) and midpoint, and the last piece's end; an unbounded piece gives its start only.
inline std::vector<ExactPoint> line_points(const FlowLine& line) {
  std::vector<ExactPoint> out;
  for (const FlowPiece& piece : line.pieces) {
    out.push_back(piece.start);
    if (piece.end.empty()) break;
    ExactPoint middle(piece.start.size());
    for (std::size_t i = 0; i < middle.size(); ++i) middle[i] = (piece.start[i] + piece.end[i]) / 2;
    out.push_back(std::move(middle));
  }
  if (!line.pieces.empty() && !line.pieces.back().end.empty()) out.push_back(line.pieces.back().end);
  return out;
}

/// cos θ_P(x) for a non-critical x with A_P(x) ∋ p: ⟨d − x, p − x⟩/(‖d − x‖‖p − x‖) (−v = 2(d − x)).
inline Ival driving_cosine(const GeneralizedGradient& g, const ExactPoint& x, const ExactPoint& p) {
  const ExactPoint to_driver = minus(g.driver, x), to_site = minus(p, x);
  return Ival(inner(to_driver, to_site)) / sqrt(Ival(squared_length(to_driver) * squared_length(to_site)));
}

}  // namespace flowcert::checks
