#include "flowcert/apps/check_document.h"

#include "flowcert/io/input_error.h"
#include "flowcert/proofs/checks/suite.h"

#include <ostream>

namespace flowcert::app {

using checks::Verdict;

nlohmann::json check_document(const std::string& suite, double seconds, const std::vector<Verdict>& verdicts,
                              std::size_t triangulations_built) {
  nlohmann::json doc{{"suite", suite}, {"seconds", seconds}, {"verdicts", nlohmann::json::array()}};
  for (const Verdict& v : verdicts) doc["verdicts"].push_back(to_json(v));
  doc["status_counts"] = checks::status_counts(verdicts);
  // The one-triangulation pipeline, measured: site sets triangulated in this run (the sample's,
  // and P1 = P ∪ P0 or the weighted dual sites where a Chapter 6 check needs them).
  doc["triangulations_built"] = triangulations_built;
  return doc;
}

void print_check_summary(std::ostream& out, const std::vector<Verdict>& verdicts, double seconds) {
  checks::print_verdict_table(out, verdicts);
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.1f", seconds);
  out << "\n" << verdicts.size() << " verdicts in " << elapsed << " s:";
  for (const auto& [status, count] : checks::status_counts(verdicts)) out << " " << count << " " << status;
  out << "\n";
  for (const Verdict& v : verdicts)
    if (v.status == checks::Status::Violated || v.status == checks::Status::Inconclusive ||
        v.status == checks::Status::Degenerate)
      out << "  " << v.id << " [" << v.sample << "]: " << to_string(v.status) << " - " << v.detail << "\n";
}

namespace {

checks::Status status_from_text(const std::string& s, const std::string& where) {
  using checks::Status;
  for (Status status : {Status::Holds, Status::Violated, Status::HypothesisUnmet, Status::Degenerate, Status::Inconclusive})
    if (to_string(status) == s) return status;
  throw InputError(where + ": unknown status '" + s + "'");
}

checks::Bound bound_from_text(const std::string& s, const std::string& where) {
  using checks::Bound;
  if (s == "<=") return Bound::AtMost;
  if (s == "<") return Bound::Below;
  if (s == ">=") return Bound::AtLeast;
  if (s == ">") return Bound::Above;
  throw InputError(where + ": unknown relation '" + s + "'");
}

std::optional<double> optional_number(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

}  // namespace

Verdict verdict_from_json(const nlohmann::json& j, const std::string& where) {
  try {
    Verdict v;
    v.id = j.at("id").get<std::string>();
    v.reference = j.at("reference").get<std::string>();
    v.statement = j.at("statement").get<std::string>();
    v.sample = j.at("sample").get<std::string>();
    for (const nlohmann::json& h : j.at("hypotheses"))
      v.hypotheses.push_back({h.at("name").get<std::string>(), h.at("required").get<std::string>(),
                              h.at("actual").get<std::string>(), h.at("met").get<bool>()});
    v.quantity = j.at("quantity").get<std::string>();
    v.direction = bound_from_text(j.at("relation").get<std::string>(), where);
    v.worst = optional_number(j.at("worst"));
    v.bound = optional_number(j.at("bound"));
    v.status = status_from_text(j.at("status").get<std::string>(), where);
    v.detail = j.at("detail").get<std::string>();
    v.measured = j.at("measured");
    v.witness = j.at("witness");
    return v;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not a verdict (" + e.what() + ")");
  }
}

}  // namespace flowcert::app
