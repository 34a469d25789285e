// Shorthands the claim registries (thesis_claims.cpp, corrected_claims.cpp) are written in.
// Internal to proofs/claims/ (an internal/ folder: not installed).
#pragma once

#include "flowcert/proofs/claims/claim.h"

#include <utility>
#include <vector>

namespace flowcert::claims::building {

inline Ival two_over_sqrt3() { return Ival(2) / sqrt(Ival(3)); }

/// β(λ) of Lemma 4.9 (lines 4848-4866): arcsin λ + arcsin((2/√3) sin(2 arcsin λ)).
/// The extraction prints "2√ / 3"; we read 2/√3 as in the cited source [2] (Amenta-Bern).
template <class T>
T beta(const T& x) {
  return asin(x) + asin(two_over_sqrt3() * sin(2 * asin(x)));
}
/// β(λ)/λ without the 0/0 at λ = 0: with a = arcsin λ and y = (2/√3) sin 2a,
/// arcsin(y)/λ = asinc(y)·(2/√3)·2·sinc(2a)·asinc(λ).
template <class T>
T beta_over_arg(const T& x) {
  const T a = asin(x);
  const T y = two_over_sqrt3() * sin(2 * a);
  return asinc(x) + asinc(y) * two_over_sqrt3() * 2 * sinc(2 * a) * asinc(x);
}

inline Box box(std::vector<std::pair<Rational, Rational>> sides) {
  Box b;
  for (auto& [lo, hi] : sides) {
    b.lo.push_back(lo);
    b.hi.push_back(hi);
  }
  return b;
}

inline Component component(std::string name, Relation relation, std::vector<Form> forms) {
  return Component{std::move(name), relation, std::move(forms)};
}

inline const Relation GE = Relation::NonNegative;
inline const Relation GT = Relation::Positive;

}  // namespace flowcert::claims::building
