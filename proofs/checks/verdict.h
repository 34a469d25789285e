// Verdicts of theorem checks (DESIGN.md "Verdicts"; issue [ch3-checks]).
//
// A check never returns a bare bool: it returns a Verdict naming the thesis statement, the
// hypotheses it needed with their measured values, the worst measured value against the bound,
// and one of five statuses. `InstanceTally` turns per-instance certified comparisons (one per
// critical point, probe point, sample point, ...) into a verdict: any certain counterexample
// makes it `violated` (with that witness); otherwise any instance whose enclosure straddles the
// bound makes it `inconclusive`; otherwise it `holds`.
#pragma once

#include "flowcert/kernel/certified/interval.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flowcert::checks {

using certified::Ival;

enum class Status { Holds, Violated, HypothesisUnmet, Degenerate, Inconclusive };
std::string to_string(Status status);

/// What a hypothesis is about: a general-position assumption (Assumptions 1.3, 2.2, 2.17, or the
/// flow's ties of Sec. 6.1), whose failure alone makes a verdict `degenerate`, or any other premise.
enum class HypothesisKind { Premise, GeneralPosition };

struct Hypothesis {
  std::string name;      ///< "ε ≤ 1/5"
  std::string required;  ///< "epsilon_upper <= 0.2"
  std::string actual;    ///< "0.0948"
  bool met = false;
  HypothesisKind kind = HypothesisKind::Premise;
};

/// Which side of the bound a measured value must lie on.
enum class Bound { AtMost, Below, AtLeast, Above };  ///< ≤, <, ≥, >

struct Verdict {
  std::string id;         ///< "thm-3.3"
  std::string reference;  ///< "Theorem 3.3"
  std::string statement;  ///< the conclusion as the thesis states it
  std::string sample;     ///< what it ran on
  std::vector<Hypothesis> hypotheses;
  std::string quantity;   ///< what `worst` measures
  Bound direction = Bound::AtMost;
  std::optional<double> worst;  ///< worst measured value (outward-rounded end of its enclosure)
  std::optional<double> bound;  ///< the bound it is compared with (nearest double)
  Status status = Status::Holds;
  std::string detail;            ///< one line: why this status
  nlohmann::json measured = nlohmann::json::object();
  nlohmann::json witness;        ///< null unless violated / inconclusive
  bool hypotheses_met() const;
  /// bound − worst for upper bounds, worst − bound for lower bounds (positive = room left),
  /// computed exactly and rounded down to a double.
  std::optional<double> margin() const;
};

nlohmann::json to_json(const Verdict& verdict);

/// A verdict's numbers as FlowCert prints them (text tables, CSV, HTML), `digits` significant
/// digits: `worst` rounded outward (up when it is held against an upper bound, down against a
/// lower one), `margin` rounded down (never more room than certified), `bound` rounded towards the
/// strict side (down for an upper bound, up for a lower one); "-" when absent.
std::string worst_text(const Verdict& verdict, int digits = 4);
std::string bound_text(const Verdict& verdict, int digits = 4);
std::string margin_text(const Verdict& verdict, int digits = 4);

/// A witness built only when it is kept (the worst, first violated or first undecided instance).
using Witness = std::function<nlohmann::json()>;

/// Accumulates per-instance certified comparisons `value ⋈ bound` into one verdict.
class InstanceTally {
 public:
  explicit InstanceTally(Bound direction) : direction_(direction) {}
  /// Compares value with bound (both certified enclosures); witness is kept for the worst
  /// instance and for the first violated / undecided one. Returns the decided answer, if any.
  std::optional<bool> record(const Ival& value, const Ival& bound, const Witness& witness);
  std::optional<bool> record(const Ival& value, const Ival& bound, const nlohmann::json& witness) {
    return record(value, bound, Witness([&witness] { return witness; }));
  }
  /// Records an instance decided elsewhere (exact predicate).
  void record_decided(bool holds, double value, const Witness& witness);
  void record_decided(bool holds, double value, const nlohmann::json& witness) {
    record_decided(holds, value, Witness([&witness] { return witness; }));
  }
  /// An instance the statement does not apply to (its premise fails), counted per reason.
  void skip(const std::string& reason, std::size_t count = 1);

  std::size_t instances() const { return holds_ + violated_ + undecided_; }
  std::size_t violated() const { return violated_; }
  std::size_t undecided() const { return undecided_; }
  /// Fills status, worst, bound, detail, witness and measured counts of `verdict` (whose
  /// hypotheses must already be set: unmet hypotheses give `hypothesis-unmet`).
  void finish(Verdict& verdict) const;
  /// Adds this family of instances to an already finished verdict as measured[name]; a
  /// violation escalates it to `violated`, an undecided instance a `holds` to `inconclusive`.
  void finish_secondary(Verdict& verdict, const std::string& name, const std::string& quantity) const;
  std::optional<double> worst() const { return worst_; }

 private:
  bool worse(double a, double b) const;
  Bound direction_;
  std::size_t holds_ = 0, violated_ = 0, undecided_ = 0;
  std::optional<double> worst_, worst_bound_;
  nlohmann::json worst_witness_, violation_witness_, undecided_witness_;
  nlohmann::json skipped_ = nlohmann::json::object();
};

/// Certified comparisons of enclosures: true / false when decided, nullopt when they overlap.
std::optional<bool> compare(const Ival& value, Bound direction, const Ival& bound);

}  // namespace flowcert::checks
