#include "flowcert/proofs/checks/check.h"

#include <algorithm>
#include <stdexcept>

namespace flowcert::checks {

std::vector<Check> generated_check_table();  // check_table.cpp, generated from ch*/ (CMakeLists.txt)

namespace {

/// The numbers of a check id in order: "lem-3.2-1" -> {3, 2, 1}, "thm-4.19" -> {4, 19}.
std::vector<int> thesis_number(const std::string& id) {
  std::vector<int> numbers;
  int current = -1;
  for (char ch : id) {
    if (ch >= '0' && ch <= '9') {
      current = (current < 0 ? 0 : current * 10) + (ch - '0');
    } else if (current >= 0) {
      numbers.push_back(current);
      current = -1;
    }
  }
  if (current >= 0) numbers.push_back(current);
  return numbers;
}

}  // namespace

const std::vector<Check>& registry() {
  static const std::vector<Check> checks = [] {
    std::vector<Check> table = generated_check_table();
    std::stable_sort(table.begin(), table.end(), [](const Check& a, const Check& b) {
      return thesis_number(a.id) < thesis_number(b.id);
    });
    for (std::size_t i = 1; i < table.size(); ++i)
      if (table[i].id == table[i - 1].id) throw std::logic_error("two checks with the id " + table[i].id);
    return table;
  }();
  return checks;
}

const Check* find_check(const std::string& id) {
  for (const Check& c : registry())
    if (c.id == id) return &c;
  return nullptr;
}

Check corrected_check(const Check& printed, std::string reference, std::string statement,
                      std::function<Verdict(const Check&, SampleContext&)> run, std::string measures) {
  Check c = printed;
  c.id = printed.id + "-corrected";
  c.reference = std::move(reference);
  c.statement = std::move(statement);
  if (!measures.empty()) c.measures = std::move(measures);
  c.run = [c, run = std::move(run)](SampleContext& s) { return run(c, s); };
  return c;
}

Verdict start_verdict(const Check& check, SampleContext& sample) {
  Verdict v;
  v.id = check.id;
  v.reference = check.reference;
  v.statement = check.statement;
  v.sample = sample.label();
  nlohmann::json about{{"points", sample.points().size()}};
  if (sample.epsilon()) {
    about["epsilon_upper"] = sample.epsilon()->upper;
    about["epsilon_lower"] = sample.epsilon()->lower;
  }
  if (sample.spacing()) {
    about["delta_lower"] = sample.spacing()->delta_lower;
    about["offset_upper"] = sample.spacing()->offset_upper;
  }
  v.measured["sample"] = about;
  return v;
}

bool missing_surface(Verdict& v, SampleContext& sample) {
  v.hypotheses = {sample.has_surface()};
  if (sample.surface()) return false;
  v.status = Status::HypothesisUnmet;
  v.detail = "needs a surface (--surface SPEC) for its ground truth";
  return true;
}

nlohmann::json site_list(const Simplex& sigma) {
  nlohmann::json a = nlohmann::json::array();
  for (SiteId s : sigma) a.push_back(s.value());
  return a;
}

void finish_verdict(Verdict& verdict, const InstanceTally& tally, SampleContext& sample) {
  tally.finish(verdict);
  // Degenerate when every unmet hypothesis is a general-position one (one or several: prop-6.1
  // has h_P's and h_P1's; with only the first counted, two failing gave hypothesis-unmet —
  // fuzz_theorem_check).
  std::string failing;
  for (const Hypothesis& h : verdict.hypotheses) {
    if (h.met) continue;
    if (h.kind != HypothesisKind::GeneralPosition) return;
    failing += (failing.empty() ? "" : "; ") + h.name + " (" + h.actual + ")";
  }
  if (failing.empty()) return;
  verdict.status = Status::Degenerate;
  nlohmann::json list = nlohmann::json::array();
  const auto& degeneracies = sample.analysis().degeneracies;
  for (std::size_t i = 0; i < degeneracies.size() && i < 10; ++i) {
    nlohmann::json sites = nlohmann::json::array();  // a cospherical group may exceed n + 1 sites
    for (SiteId s : degeneracies[i].simplex) sites.push_back(s.value());
    list.push_back({{"assumption", to_string(degeneracies[i].assumption)}, {"simplex", sites}, {"detail", degeneracies[i].detail}});
  }
  verdict.witness = {{"degeneracies", degeneracies.size()}, {"first", list}};
  verdict.detail = "general position fails: " + failing + "; the statement assumes it";
}

nlohmann::json critical_witness(SampleContext& sample, std::size_t i) {
  const CriticalPoint& c = sample.critical_points()[i];
  nlohmann::json w{{"critical_point", i},
                   {"index", c.index},
                   {"sites", site_list(c.simplex)},
                   {"location", point_json(c.location)}};
  if (sample.surface()) {
    const CriticalTruth& t = sample.critical_truth()[i];
    w["class"] = to_string(t.kind);
    w["s"] = interval_json(t.truth.distance);
    w["f_hat"] = interval_json(t.truth.feature_size);
    if (!t.truth.centre_at_infinity && !t.truth.centre.empty()) {
      w["m"] = interval_json(t.truth.m);
      w["mu"] = interval_json(t.truth.mu);
    } else {
      w["mu"] = t.truth.centre_at_infinity ? "infinity" : "undefined (on Σ)";
    }
  }
  return w;
}

}  // namespace flowcert::checks
