// Shared by the Chapter 4 and 5 checks (thesis.txt lines 4464-6970): Reconstruct's S̃ and the
// medial-axis core C_P on the sample, built from the certified ground-truth classes (the
// statements are about the inner medial axis critical points themselves; Separate, the algorithm,
// is compared with them in `measured`). Planar unweighted samples (the flow complex is planar so far).
#pragma once

#include "flowcert/algorithms/reconstruct/medial_core.h"
#include "flowcert/algorithms/reconstruct/reconstruct.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/proofs/checks/flow_complex_common.h"

#include <map>
#include <optional>

namespace flowcert::checks {

/// Cells of sample.flow_complex() that are inner medial axis critical points by ground truth;
/// nullopt when some class is undecided (then S̃ and C_P are not determined). ∞ is false.
inline std::optional<std::vector<bool>> inner_by_truth(SampleContext& sample) {
  const auto& truth = sample.critical_truth();  // one per critical point, in the cells' order
  std::vector<bool> inner(truth.size() + 1, false);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].kind == CriticalClass::Undecided) return std::nullopt;
    inner[i] = truth[i].kind == CriticalClass::InnerMedial;
  }
  return inner;
}

inline Hypothesis classes_decided(SampleContext& sample) {
  std::size_t undecided = 0;
  for (const CriticalTruth& t : sample.critical_truth()) undecided += t.kind == CriticalClass::Undecided;
  return {"inner medial axis critical points determined", "every critical point's class decided by its enclosures",
          std::to_string(undecided) + " undecided", undecided == 0};
}

/// The hypotheses of the Chapter 4/5 statements measured here: a certified ε-sample with
/// ε ≤ 0.14, P ⊂ Σ, general position, a planar unweighted flow complex (or, `spatial_too`,
/// unweighted in R² or R³), classes decided.
/// Returns false (verdict finished as hypothesis-unmet) when the sample cannot be measured.
inline Hypothesis core_implemented(SampleContext& sample) {
  return {"core implemented for P", "unweighted points in R² or R³",
          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted"),
          !sample.points().weighted()};
}

/// `spatial_too`: the statement is measured in R³ as well (the core: union of Outflow's unstable
/// manifolds, algorithms/reconstruct/medial_core.h), not only on the planar flow complex.
inline bool chapter45_hypotheses(Verdict& v, SampleContext& sample, bool spatial_too = false) {
  v.hypotheses = {sample.has_surface(), spatial_too ? core_implemented(sample) : flow_complex_implemented(sample)};
  if (!sample.surface() || !v.hypotheses.back().met) {
    InstanceTally none(Bound::AtMost);
    finish_verdict(v, none, sample);
    if (!sample.surface()) v.detail = "needs a surface";
    return false;
  }
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(14, 100), "0.14"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.hypotheses.push_back(classes_decided(sample));
  if (!v.hypotheses.back().met) {
    InstanceTally none(Bound::AtMost);
    finish_verdict(v, none, sample);
    return false;
  }
  return true;
}

/// Compares the Betti numbers of a complex over every field computed with those of S: one
/// instance per field (homotopy equivalent spaces have equal Betti numbers over every field).
inline void tally_betti(InstanceTally& tally, const topology::TopologySummary& computed, const surfaces::Betti& expected,
                        const std::string& what) {
  for (const topology::FieldBetti& f : computed.betti) {
    std::vector<int> b = f.values;
    b.resize(std::max<std::size_t>(b.size(), 3), 0);
    const bool equal = b[0] == expected[0] && b[1] == expected[1] && b[2] == expected[2] &&
                       std::all_of(b.begin() + 3, b.end(), [](int x) { return x == 0; });
    tally.record_decided(equal, equal ? 0 : 1, [&, f] {
      return nlohmann::json{{"complex", what}, {"field", "Z/" + std::to_string(f.prime)}, {"betti", f.values},
                            {"betti_of_S", expected}, {"f_vector", computed.f_vector},
                            {"euler_characteristic", computed.euler_characteristic}};
    });
  }
}

inline nlohmann::json betti_measured(const topology::TopologySummary& t) {
  nlohmann::json j{{"f_vector", t.f_vector}, {"euler_characteristic", t.euler_characteristic}};
  for (const auto& f : t.betti) j["Z/" + std::to_string(f.prime)] = f.values;
  return j;
}

/// S̃ from the ground-truth inner cells and the sample's (tamperable) stable manifolds.
inline Reconstruction sample_reconstruction(SampleContext& sample, const std::vector<bool>& inner) {
  return reconstruct_2(sample.kernel(), sample.flow_complex(), inner,
                       [&](const Simplex& s) -> const StableManifold2& { return sample.stable_manifold(s); });
}

/// Cell of sample.flow_complex() by critical simplex.
inline std::map<Simplex, std::size_t> cells_by_simplex(const FlowComplex2& fc) {
  std::map<Simplex, std::size_t> out;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) out[fc.cells[i].simplex] = i;
  return out;
}

/// The cell whose stable manifold holds x: where the exact flow line from x ends (nullopt: ∞ or
/// the piece limit).
inline std::optional<std::size_t> flow_destination(SampleContext& sample, const std::map<Simplex, std::size_t>& cells,
                                                   const ExactPoint& x) {
  const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x);
  if (line.end != FlowEnd::CriticalPoint) return std::nullopt;
  const auto it = cells.find(line.critical);
  if (it == cells.end()) return std::nullopt;
  return it->second;
}

}  // namespace flowcert::checks
