// Separate (thesis Fig. 4.1 line 2: "a combined version of the algorithms described in Chapter 3")
// from the sample alone, no ground truth: the pole-angle classifier of Sec. 3.2 labels each
// critical point surface or medial axis (Cor. 3.9 / 3.11 rule, docs/errata.md on Thm 3.12), then
// the incidence poset of the stable flow complex splits the medial axis ones into inner and outer
// (Sec. 3.4, Lemmas 3.20 and 3.21: the component containing ∞ is the outer one). Unweighted
// samples in R² and R³. In R² the poset is the whole stable flow complex's; in R³ it is the
// saddle poset (algorithms/complex/saddle_poset_3.h: 2-saddles' cofaces traced, the non-surface
// 1-saddles' by Outflow and Lemma 2.21), which holds every incidence between non-surface
// critical points and needs no maximum's stable manifold.
#pragma once

#include "flowcert/algorithms/reconstruct/medial_separation.h"
#include "flowcert/proofs/checks/pole_classifier.h"

namespace flowcert::checks {

struct Separation {
  /// The poset components were taken on: R², sample.flow_complex(); R³, the saddle poset. Its
  /// cells are the sample's critical points in order, ∞ last.
  FlowComplex poset;
  std::vector<MedialSide> side;  ///< per cell of `poset` (∞ last, Outer)
  PoleClassification poles;      ///< per finite cell
  std::size_t undecided = 0;     ///< pole labels the certified angles did not decide
  std::size_t incomplete = 0;    ///< R³: 1-saddles whose Outflow stopped at its work limit
  std::size_t components = 0;    ///< components of non-surface cells, ∞'s included
  std::vector<bool> inner() const;  ///< side == Inner, per cell
};

/// Throws std::invalid_argument for weighted samples. Undecided pole
/// labels are counted, not guessed: they are left medial (they are never surface critical points
/// of the decided rule) — callers that need a decision check `undecided == 0` (and, in R³,
/// `incomplete == 0`).
Separation separate(SampleContext& sample);

}  // namespace flowcert::checks
