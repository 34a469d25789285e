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

}  // namespace flowcert::app
