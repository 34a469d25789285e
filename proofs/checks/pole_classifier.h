// The pole-angle classifier of thesis Sec. 3.2 as an algorithm: labels every critical point of
// h_P surface or medial-axis from the sample alone (no ground truth). Rule (Corollaries 3.9 and
// 3.11, ε ≤ 1/5): for p ∈ A_P(c), c is a surface critical point iff ∠(c − p, ν⁺_p) and
// ∠(c − p, ν⁻_p) both exceed 70°; minima are surface critical points. (Theorem 3.12 as printed
// swaps the two classes: docs/errata.md.) Angles are certified; an angle that its enclosure
// cannot separate from 70° gives `undecided`.
#pragma once

#include "flowcert/proofs/checks/sample_context.h"

namespace flowcert::checks {

enum class PoleLabel { Surface, Medial, Undecided };
std::string to_string(PoleLabel label);

struct PoleClassification {
  std::vector<PoleLabel> labels;  ///< one per sample.critical_points()
  std::vector<Ival> angle_positive, angle_negative;  ///< for p = the first vertex (empty for minima)
};

PoleClassification classify_by_poles(SampleContext& sample);

}  // namespace flowcert::checks
