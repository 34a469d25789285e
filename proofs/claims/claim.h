// A numeric claim of the thesis, as the prover sees it: a conjunction of components
// g(x) ≥ 0 (or > 0) over a box with exact rational bounds (proofs/claims/, issue [claims]).
//
// Each component has one or more *forms*. The first is the thesis's expression as written; the
// others are rewritings documented at the claim (e.g. the vanishing power of ε divided out, a
// monotone bound). A form marked `equivalent` has the same sign as the thesis's expression on the
// whole stated domain, so a point where it is certainly negative refutes the claim; a form that is
// only `sufficient` (g_form ≥ 0 implies the claim) can prove boxes but never refute.
#pragma once

#include "flowcert/kernel/certified/ad.h"

#include <functional>
#include <string>
#include <vector>

namespace flowcert::claims {

// The claims are stated in certified interval arithmetic (kernel/certified/): its names, unqualified.
using namespace flowcert::certified;


/// A closed box: one exact rational interval per variable.
struct Box {
  std::vector<Rational> lo, hi;
  std::size_t dimension() const { return lo.size(); }
  bool operator==(const Box& other) const { return lo == other.lo && hi == other.hi; }
};

enum class Relation { NonNegative, Positive };  ///< g ≥ 0 or g > 0

struct Form {
  std::string name;        ///< "as-stated", "eps-factored", ...
  std::string expression;  ///< the formula, in text, as encoded
  bool equivalent = true;  ///< may refute (see the file comment)
  std::function<Ival(const std::vector<Ival>&)> eval;
  std::function<Ad(const std::vector<Ad>&)> eval_ad;
};

/// Builds a form from one generic lambda `[](const auto& x) { ... }` used for both number types.
template <class F>
Form make_form(std::string name, std::string expression, bool equivalent, F f) {
  Form form;
  form.name = std::move(name);
  form.expression = std::move(expression);
  form.equivalent = equivalent;
  form.eval = [f](const std::vector<Ival>& x) { return Ival(f(x)); };
  form.eval_ad = [f](const std::vector<Ad>& x) { return Ad(f(x)); };
  return form;
}

struct Component {
  std::string name;  ///< e.g. "arccos argument <= 1"
  Relation relation = Relation::NonNegative;
  std::vector<Form> forms;  ///< forms[0] is the thesis's expression
};

/// Which bound of the domain the "largest valid sub-domain" search moves for a refuted claim
/// (the statement's own form, e.g. the largest ε bound).
struct ShrinkSpec {
  std::size_t variable = 0;
  bool upper = true;  ///< move the upper bound down (else the lower bound up)
};

struct Claim {
  std::string id;         ///< "thm-3.3-disc", "lem-3.17-angle", ...
  std::string reference;  ///< "Theorem 3.3"
  std::string lines;      ///< thesis.txt line ranges, "3614-3700" or "4834-4846, 4939-4941"
  /// Words of the thesis, one inside each range of `lines` that cites a step of a proof rather
  /// than the statement's heading (tests/proofs/test_thesis_citations.cpp checks both).
  std::vector<std::string> quotes;
  std::string statement;  ///< the inequality as the thesis states it
  std::string domain_text;  ///< the statement's domain, in its own words and variables
  std::vector<std::string> variables;  ///< names of the encoded variables
  std::string substitution;  ///< how encoded variables map to the thesis's (may be empty)
  Box domain;               ///< closed box of encoded variables covering the statement's domain
  std::vector<Component> components;
  ShrinkSpec shrink;
  /// Empty for a statement as the thesis prints it. For a corrected statement: the id of the
  /// printed claim it repairs (the claim is listed and proved beside it) ...
  std::string corrects = {};
  /// ... and the correction written out: what changed in the statement or its proof, and why.
  std::string correction = {};
};

}  // namespace flowcert::claims
