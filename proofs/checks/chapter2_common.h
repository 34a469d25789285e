// Shared by the Chapter 2 checks (thesis.txt lines 1924-3410): statements about h_Q, v_Q and the
// flow φ_Q of any finite point set, measured on the sample's own points with no ground truth.
#pragma once

#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/checks/check.h"

namespace flowcert::checks {

/// ‖a‖² for an exact vector.
inline Rational squared_length(const ExactPoint& a) {
  Rational s = 0;
  for (const Rational& c : a) s += c * c;
  return s;
}
inline ExactPoint minus(const ExactPoint& a, const ExactPoint& b) {
  ExactPoint d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}
inline Rational inner(const ExactPoint& a, const ExactPoint& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

/// Verdict with the hypotheses every Chapter 2 statement shares: a finite point set (any), in
/// general position where critical points are involved.
inline Verdict chapter2_verdict(const Check& check, SampleContext& sample, bool needs_general_position) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = {{"finite point set Q", "at least n + 1 affinely independent points",
                   std::to_string(sample.points().size()) + " points", true}};
  if (needs_general_position) v.hypotheses.push_back(sample.general_position());
  return v;
}

/// Flow lines traced from the first options().traced_lines probe points (exact pieces).
inline const std::vector<FlowLine>& traced_probe_lines(SampleContext& sample) { return sample.probe_lines(); }

}  // namespace flowcert::checks
