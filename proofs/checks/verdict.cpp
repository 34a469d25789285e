#include "flowcert/proofs/checks/verdict_from_json.h"

#include "flowcert/io/decimal.h"
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <mpfr.h>

#include <cmath>

namespace flowcert::checks {

using surfaces::lower_double;
using surfaces::upper_double;

std::string to_string(Status status) {
  switch (status) {
    case Status::Holds: return "holds";
    case Status::Violated: return "violated";
    case Status::HypothesisUnmet: return "hypothesis-unmet";
    case Status::Degenerate: return "degenerate";
    case Status::Inconclusive: return "inconclusive";
  }
  return "?";
}

static const char* relation_text(Bound b) {
  switch (b) {
    case Bound::AtMost: return "<=";
    case Bound::Below: return "<";
    case Bound::AtLeast: return ">=";
    case Bound::Above: return ">";
  }
  return "?";
}

bool Verdict::hypotheses_met() const {
  for (const Hypothesis& h : hypotheses)
    if (!h.met) return false;
  return true;
}

namespace {

bool is_upper(Bound direction) { return direction == Bound::AtMost || direction == Bound::Below; }

/// The exact room between worst and bound (both finite doubles).
std::optional<Rational> exact_margin(const Verdict& v) {
  if (!v.worst || !v.bound || !std::isfinite(*v.worst) || !std::isfinite(*v.bound)) return std::nullopt;
  const Rational worst(*v.worst), bound(*v.bound);
  return is_upper(v.direction) ? bound - worst : worst - bound;
}

double double_below(const Rational& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDD);
  const double d = mpfr_get_d(x, MPFR_RNDD);
  mpfr_clear(x);
  return d;
}

}  // namespace

std::optional<double> Verdict::margin() const {
  if (!worst || !bound) return std::nullopt;
  if (const auto exact = exact_margin(*this)) return double_below(*exact);
  return is_upper(direction) ? *bound - *worst : *worst - *bound;  // an infinite end: no rounding
}

std::string worst_text(const Verdict& v, int digits) {
  if (!v.worst) return "-";
  return rounded_decimal(*v.worst, digits, is_upper(v.direction) ? Rounding::Up : Rounding::Down);
}

std::string bound_text(const Verdict& v, int digits) {
  if (!v.bound) return "-";
  return rounded_decimal(*v.bound, digits, is_upper(v.direction) ? Rounding::Down : Rounding::Up);
}

std::string margin_text(const Verdict& v, int digits) {
  if (const auto exact = exact_margin(v)) return rounded_decimal(*exact, digits, Rounding::Down);
  const auto m = v.margin();
  return m ? shortest_decimal(*m) : "-";
}

nlohmann::json to_json(const Verdict& v) {
  nlohmann::json j;
  j["id"] = v.id;
  j["reference"] = v.reference;
  j["statement"] = v.statement;
  j["sample"] = v.sample;
  j["hypotheses"] = nlohmann::json::array();
  for (const Hypothesis& h : v.hypotheses)
    j["hypotheses"].push_back({{"name", h.name}, {"required", h.required}, {"actual", h.actual}, {"met", h.met}});
  j["quantity"] = v.quantity;
  j["relation"] = relation_text(v.direction);
  j["worst"] = v.worst ? nlohmann::json(*v.worst) : nlohmann::json();
  j["bound"] = v.bound ? nlohmann::json(*v.bound) : nlohmann::json();
  const auto margin = v.margin();
  j["margin"] = margin ? nlohmann::json(*margin) : nlohmann::json();
  j["status"] = to_string(v.status);
  j["detail"] = v.detail;
  j["measured"] = v.measured;
  j["witness"] = v.witness;
  return j;
}

namespace {

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": missing \"" + key + "\"");
  return j[key];
}

std::string text_field(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json& v = field(j, key, where);
  if (!v.is_string()) throw InputError(where + ": \"" + key + "\" must be a string");
  return v.get<std::string>();
}

/// null (absent) or a number.
std::optional<double> number_field(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json& v = field(j, key, where);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) throw InputError(where + ": \"" + key + "\" must be a number or null");
  return v.get<double>();
}

}  // namespace

Verdict verdict_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": a verdict must be a JSON object");
  Verdict v;
  v.id = text_field(j, "id", where);
  v.reference = text_field(j, "reference", where);
  v.statement = text_field(j, "statement", where);
  v.sample = text_field(j, "sample", where);
  v.quantity = text_field(j, "quantity", where);
  v.detail = text_field(j, "detail", where);
  const std::string status = text_field(j, "status", where);
  bool known = false;
  for (Status s : {Status::Holds, Status::Violated, Status::HypothesisUnmet, Status::Degenerate, Status::Inconclusive})
    if (to_string(s) == status) v.status = s, known = true;
  if (!known) throw InputError(where + ": unknown status \"" + status + "\"");
  const std::string relation = text_field(j, "relation", where);
  known = false;
  for (Bound b : {Bound::AtMost, Bound::Below, Bound::AtLeast, Bound::Above})
    if (relation_text(b) == relation) v.direction = b, known = true;
  if (!known) throw InputError(where + ": unknown relation \"" + relation + "\"");
  v.worst = number_field(j, "worst", where);
  v.bound = number_field(j, "bound", where);
  const nlohmann::json& hypotheses = field(j, "hypotheses", where);
  if (!hypotheses.is_array()) throw InputError(where + ": \"hypotheses\" must be an array");
  for (const nlohmann::json& h : hypotheses) {
    const nlohmann::json& met = field(h, "met", where);
    if (!met.is_boolean()) throw InputError(where + ": a hypothesis's \"met\" must be true or false");
    v.hypotheses.push_back({text_field(h, "name", where), text_field(h, "required", where),
                            text_field(h, "actual", where), met.get<bool>()});
  }
  if (j.contains("measured")) v.measured = j["measured"];
  if (j.contains("witness")) v.witness = j["witness"];
  return v;
}

std::optional<bool> compare(const Ival& value, Bound direction, const Ival& bound) {
  if (value.is_nan() || bound.is_nan()) return std::nullopt;
  const double vlo = lower_double(value), vhi = upper_double(value);
  const double blo = lower_double(bound), bhi = upper_double(bound);
  switch (direction) {
    case Bound::AtMost:
      if (vhi <= blo) return true;
      if (vlo > bhi) return false;
      break;
    case Bound::Below:
      if (vhi < blo) return true;
      if (vlo >= bhi) return false;
      break;
    case Bound::AtLeast:
      if (vlo >= bhi) return true;
      if (vhi < blo) return false;
      break;
    case Bound::Above:
      if (vlo > bhi) return true;
      if (vhi <= blo) return false;
      break;
  }
  return std::nullopt;
}

bool InstanceTally::worse(double a, double b) const {
  const bool upper = direction_ == Bound::AtMost || direction_ == Bound::Below;
  return upper ? a > b : a < b;
}

std::optional<bool> InstanceTally::record(const Ival& value, const Ival& bound, const Witness& witness) {
  const std::optional<bool> decided = compare(value, direction_, bound);
  const bool upper = direction_ == Bound::AtMost || direction_ == Bound::Below;
  // the pessimistic end of the enclosure is the reported worst
  const double v = upper ? upper_double(value) : lower_double(value);
  if (!worst_ || worse(v, *worst_)) {
    worst_ = v;
    worst_bound_ = upper ? lower_double(bound) : upper_double(bound);
    worst_witness_ = witness();
  }
  if (!decided) {
    ++undecided_;
    if (undecided_witness_.is_null()) undecided_witness_ = witness();
  } else if (*decided) {
    ++holds_;
  } else {
    ++violated_;
    if (violation_witness_.is_null()) violation_witness_ = witness();
  }
  return decided;
}

void InstanceTally::record_decided(bool holds, double value, const Witness& witness) {
  if (!worst_ || worse(value, *worst_)) {
    worst_ = value;
    worst_witness_ = witness();
  }
  if (holds) {
    ++holds_;
  } else {
    ++violated_;
    if (violation_witness_.is_null()) violation_witness_ = witness();
  }
}

void InstanceTally::skip(const std::string& reason, std::size_t count) {
  if (count == 0) return;
  skipped_[reason] = skipped_.value(reason, std::size_t(0)) + count;
}

void InstanceTally::finish(Verdict& verdict) const {
  verdict.direction = direction_;
  verdict.worst = worst_;
  if (worst_bound_ && !verdict.bound) verdict.bound = worst_bound_;
  verdict.measured["instances"] = instances();
  verdict.measured["instances_violated"] = violated_;
  verdict.measured["instances_undecided"] = undecided_;
  if (!skipped_.empty()) verdict.measured["not_applicable"] = skipped_;
  if (!worst_witness_.is_null()) verdict.measured["worst_instance"] = worst_witness_;
  if (!verdict.hypotheses_met()) {
    verdict.status = Status::HypothesisUnmet;
    std::string unmet;
    for (const Hypothesis& h : verdict.hypotheses)
      if (!h.met) unmet += (unmet.empty() ? "" : "; ") + h.name + " (actual " + h.actual + ")";
    verdict.detail = "hypothesis unmet: " + unmet;
    return;
  }
  if (violated_ > 0) {
    verdict.status = Status::Violated;
    verdict.witness = violation_witness_;
    verdict.detail = std::to_string(violated_) + " of " + std::to_string(instances()) +
                     " instances violate the bound";
  } else if (undecided_ > 0) {
    verdict.status = Status::Inconclusive;
    verdict.witness = undecided_witness_;
    verdict.detail = std::to_string(undecided_) + " of " + std::to_string(instances()) +
                     " instances not decided by their enclosures";
  } else {
    verdict.status = Status::Holds;
    verdict.detail = instances() == 0 ? "no instance: the statement's premise met nowhere (vacuous)"
                                      : std::to_string(instances()) + " instances, all certified";
  }
}

void InstanceTally::finish_secondary(Verdict& verdict, const std::string& name,
                                     const std::string& quantity) const {
  nlohmann::json j{{"quantity", quantity},
                   {"relation", relation_text(direction_)},
                   {"instances", instances()},
                   {"instances_violated", violated_},
                   {"instances_undecided", undecided_}};
  j["worst"] = worst_ ? nlohmann::json(*worst_) : nlohmann::json();
  j["bound"] = worst_bound_ ? nlohmann::json(*worst_bound_) : nlohmann::json();
  if (!skipped_.empty()) j["not_applicable"] = skipped_;
  if (!worst_witness_.is_null()) j["worst_instance"] = worst_witness_;
  verdict.measured[name] = j;
  if (verdict.status == Status::HypothesisUnmet || verdict.status == Status::Degenerate) return;
  if (violated_ > 0 && verdict.status != Status::Violated) {
    verdict.status = Status::Violated;
    verdict.witness = violation_witness_;
    verdict.detail = name + ": " + std::to_string(violated_) + " of " + std::to_string(instances()) +
                     " instances violate the bound";
  } else if (undecided_ > 0 && verdict.status == Status::Holds) {
    verdict.status = Status::Inconclusive;
    verdict.witness = undecided_witness_;
    verdict.detail = name + ": " + std::to_string(undecided_) + " instances not decided by their enclosures";
  } else if (verdict.status == Status::Holds) {
    verdict.detail += "; " + name + ": " + std::to_string(instances()) + " instances, all certified";
  }
}

}  // namespace flowcert::checks
