#include "proofs/checks/check.h"
#include "proofs/checks/cone_envelope.h"
#include "proofs/checks/reconstruction_guarantees.h"
#include "proofs/checks/wrap_common.h"

namespace flowcert::checks {

const std::vector<Check>& registry() {
  static const std::vector<Check> checks{
      proposition_2_1(), theorem_2_3(), lemma_2_6(), lemma_2_7(), lemma_2_8(), corollary_2_10(),
      theorem_2_11(), proposition_2_14(), lemma_2_15(), lemma_2_18(), proposition_2_19(), proposition_2_20(),
      lemma_2_21(), corollary_2_22(),
      lemma_3_1(),     lemma_3_2_part1(), lemma_3_2_part2(), lemma_3_2_part3(), theorem_3_3(),
      corollary_3_4(), lemma_3_5(),       corollary_3_6(),   lemma_3_7(),       lemma_3_8(),
      corollary_3_9(), lemma_3_10(),      corollary_3_11(),  theorem_3_12(),    lemma_3_16(),
      lemma_3_17(),     lemma_3_20(),      lemma_3_21(),
      theorem_4_1(),    lemma_4_2(),       lemma_4_3(),       lemma_4_4(),       lemma_4_5(),       theorem_4_6(),     corollary_4_7(),   lemma_4_8(),
      lemma_4_9(),      lemma_4_10(),      theorem_4_19(),    theorem_4_23(),    lemma_5_1(),       lemma_5_2(),
      theorem_5_3(),    theorem_5_4(),     lemma_5_6(),       corollary_5_11(),
      proposition_6_1(), proposition_6_2(), lemma_6_3(),        lemma_6_4(),       corollary_6_6(),
      lemma_6_7(),       lemma_6_8(),       lemma_6_9(),       lemma_6_10(),
      theorem_6_11(),    lemma_6_13(),      lemma_6_14(),      theorem_6_15()};
  return checks;
}

const Check* find_check(const std::string& id) {
  for (const Check& c : registry())
    if (c.id == id) return &c;
  return nullptr;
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
  for (const Hypothesis& h : verdict.hypotheses) {
    if (h.met || h.name.rfind("general position", 0) != 0) continue;
    bool others_met = true;
    for (const Hypothesis& o : verdict.hypotheses)
      if (&o != &h && !o.met) others_met = false;
    if (!others_met) break;
    verdict.status = Status::Degenerate;
    nlohmann::json list = nlohmann::json::array();
    const auto& degeneracies = sample.analysis().degeneracies;
    for (std::size_t i = 0; i < degeneracies.size() && i < 10; ++i) {
      nlohmann::json sites = nlohmann::json::array();  // a cospherical group may exceed n + 1 sites
      for (SiteId s : degeneracies[i].simplex) sites.push_back(s.value());
      list.push_back({{"assumption", degeneracies[i].assumption}, {"simplex", sites}, {"detail", degeneracies[i].detail}});
    }
    verdict.witness = {{"degeneracies", degeneracies.size()}, {"first", list}};
    verdict.detail = "general position fails (" + std::to_string(degeneracies.size()) +
                     " degeneracies): the statement assumes it";
    break;
  }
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
