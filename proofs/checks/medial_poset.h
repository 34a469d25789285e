// The incidence poset that Lemmas 3.20 and 3.21 read, in R² and R³ (issue [3d-checks], item 2).
//
// R²: the flow complex from Inflow's stable manifolds (algorithms/complex/
// flow_complex_2.h). R³, unweighted: the saddle poset (algorithms/complex/saddle_poset_3.h) with
// every 2-saddle's cofaces (its two flow lines traced exactly to maxima or ∞) and every
// non-surface 1-saddle's (by ground truth; the critical points in its exact Outflow unstable
// manifold, Lemma 2.21: c < c′ iff c′ ∈ Um(c)). The cofaces of every critical point that is not a
// surface one are therefore complete, which is all either lemma needs: Lemma 3.20's conclusion
// holds for surface critical points whatever lies above them, and Lemma 3.21's conclusion asks
// for a *medial* common face. Surface 1-saddles have no cofaces listed, so in R³ they never
// witness Lemma 3.21's hypothesis (fewer instances, none wrong).
#pragma once

#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/reconstruction_guarantees.h"

#include <set>

namespace flowcert::checks {

struct MedialPoset {
  const FlowComplex* complex = nullptr;  ///< null: not available for these sites
  std::set<std::uint32_t> incomplete;    ///< cells whose cofaces Outflow's work limit cut short
};

inline Hypothesis medial_poset_available(SampleContext& sample) {
  // the lemmas are about h_P of a sample: unweighted sites
  const int n = sample.points().dimension();
  return {"incidence poset of h_P implemented", "unweighted sites in R² (Inflow) or R³ (saddle poset)",
          std::to_string(n) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted"),
          !sample.points().weighted()};
}

inline MedialPoset medial_poset(SampleContext& sample) {
  MedialPoset out;
  if (sample.points().dimension() == 2) {
    out.complex = &sample_flow_complex(sample);
  } else if (!sample.points().weighted()) {
    const SaddlePoset3& poset = sample_saddle_poset_3(sample);
    out.complex = &poset.complex;
    for (std::size_t i : poset.incomplete) out.incomplete.insert(static_cast<std::uint32_t>(i));
  }
  return out;
}

}  // namespace flowcert::checks
