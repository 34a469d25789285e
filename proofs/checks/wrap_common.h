// Shared by the Chapter 6 checks (Wrap): the flow of h_Q on the sample's Delaunay complex, the
// outer medial-axis critical simplices that Separate would give (here from the certified ground
// truth of the surface: in space the flow-complex poset of Sec. 3.4 is not available yet, so the
// classification is an input; docs/wrap.md), and the modified Wrap's output.
#pragma once

#include "algorithms/topology/topology_summary.h"
#include "algorithms/wrap.h"
#include "proofs/checks/check.h"

#include <functional>
#include <map>
#include <memory>

namespace flowcert::checks {

struct WrapRun {
  std::unique_ptr<WrapFlow> flow;
  std::vector<WrapSimplexId> outer;     ///< Δ* ∖ {ω}: critical simplices with class OuterMedial
  std::size_t undecided = 0;            ///< critical points whose class the enclosures leave open
  std::map<std::string, std::size_t> classes;
  WrapResult result;                    ///< modified Wrap
  topology::TopologySummary topology;   ///< of I (closure of the kept simplices)
};

/// Runs modified Wrap on the sample (needs a surface for the classification), then the doctor
/// installed by tamper_wrap, if any.
WrapRun run_modified_wrap(SampleContext& sample);

/// Tests: a doctored Wrap output (e.g. simplices put back into O), so that a check can be shown to
/// say `violated` on a constructed counterexample. Empty function = no tampering.
void tamper_wrap(std::function<void(WrapRun&)> doctor);

/// Outer medial-axis critical simplices of `flow` by ground truth: the centred simplices whose
/// critical point has CriticalClass::OuterMedial. `undecided` counts those left Undecided.
std::vector<WrapSimplexId> outer_by_ground_truth(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided,
                                                 std::map<std::string, std::size_t>* classes = nullptr);

/// Tests: prop-6.2 takes B as the circumball of doctor(τ) instead of τ's (a constructed
/// counterexample). Empty function = no tampering.
void tamper_prop_6_2_ball(std::function<Simplex(const Simplex&)> doctor);

/// Tests: lem-6.4 uses doctor(c, x, x̂) as the circumcentre (a constructed counterexample; x̂ is
/// the midpoint of the closest point's enclosure).
void tamper_lemma_6_4_centre(std::function<ExactPoint(const ExactPoint& c, const ExactPoint& x, const ExactPoint& xhat)> doctor);

/// The Chapter 6 checks beyond Chapter 3 (declared here, not in check.h, to keep the shared
/// header stable; registry.cpp includes this file).
Check lemma_6_4();

/// Hypothesis "n = 3" (the Chapter 6 guarantees are proven in R³ only, Sec. 6.4).
Hypothesis in_space(SampleContext& sample);

/// The squared distance bound ratio: s(y)/f(ŷ) as an enclosure (y ∉ M).
Ival relative_distance(const GroundTruth& t);

}  // namespace flowcert::checks
