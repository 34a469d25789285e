// Lemma 3.20 (thesis.txt lines 4394-4396): "Let c_i and c_o respectively be inner and outer
// medial axis critical points of the distance function h_P induced by an ε-sample P of a smooth
// surface Σ for ε ≤ 0.14. If a critical point c of h_P satisfies c < c_i and c < c_o, then c is
// a surface critical point."
//
// Measured on the incidence poset of h_P (medial_poset.h: in R² from Inflow's stable manifolds,
// in R³ the saddle poset, complete above every non-surface critical point), with the certified
// ground-truth classes of SampleContext::critical_truth(). The maximum at infinity counts as an outer medial axis critical
// point (Sec. 3.4: the outer component is "the one that contains the critical point at
// infinity"). Every c below an inner and an outer one is an instance; it holds iff c is a surface
// critical point. Critical points whose class the enclosures leave undecided are skipped.
#include "flowcert/proofs/checks/medial_poset.h"

#include <map>

namespace flowcert::checks {

static Verdict run_lemma_3_20(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = {sample.has_surface(), medial_poset_available(sample)};
  if (!sample.surface() || !v.hypotheses.back().met) {
    InstanceTally none(Bound::AtMost);
    finish_verdict(v, none, sample);
    if (!sample.surface()) v.detail = "needs a surface";
    return v;
  }
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(14, 100), "0.14"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "critical points below an inner and an outer medial axis critical point that are not surface ones (must be 0)";
  InstanceTally tally(Bound::AtMost);
  const MedialPoset poset = medial_poset(sample);
  const FlowComplex& fc = *poset.complex;
  const auto& truth = sample.critical_truth();
  auto kind = [&](CriticalId id) {
    return fc.cells[id.value()].at_infinity ? CriticalClass::OuterMedial : truth[id.value()].kind;
  };
  std::map<std::uint32_t, bool> below_inner, below_outer;
  for (const Incidence& i : fc.incidences) {
    const CriticalClass k = kind(i.coface);
    if (k == CriticalClass::InnerMedial) below_inner[i.face.value()] = true;
    if (k == CriticalClass::OuterMedial) below_outer[i.face.value()] = true;
  }
  std::size_t instances = 0;
  for (const auto& [face, inner] : below_inner) {
    if (!below_outer.count(face)) continue;
    ++instances;
    const CriticalClass k = truth[face].kind;
    if (poset.incomplete.count(face)) {
      tally.skip("cofaces cut short by Outflow's work limit");
      continue;
    }
    if (k == CriticalClass::Undecided) {
      tally.skip("class of c undecided by the enclosures");
      continue;
    }
    tally.record_decided(k == CriticalClass::Surface, k == CriticalClass::Surface ? 0 : 1, [&, face = face] {
      nlohmann::json w = critical_witness(sample, face);
      nlohmann::json above = nlohmann::json::array();
      for (const Incidence& i : fc.incidences)
        if (i.face.value() == face) above.push_back(cell_json(fc, i.coface));
      w["above"] = above;
      return w;
    });
  }
  std::map<std::string, std::size_t> classes;
  for (const CriticalTruth& t : truth) classes[to_string(t.kind)] += 1;
  v.measured["classes"] = classes;
  v.measured["below_inner_and_outer"] = instances;
  v.measured["poset"] = fc.dimension == 2 ? "flow complex (Inflow)" : "saddle poset (2-saddles traced, non-surface 1-saddles by Outflow)";
  v.measured["incidences"] = fc.incidences.size();
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_20() {
  Check c;
  c.id = "lem-3.20";
  c.reference = "Lemma 3.20";
  c.lines = "4394-4396";
  c.statement = "ε ≤ 0.14: c < c_i (inner medial) and c < c_o (outer medial) ⇒ c is a surface critical point";
  c.measures = "R² on the poset from Inflow, unweighted R³ on the saddle poset (∞ counted outer); ground-truth classes";
  c.run = [c](SampleContext& s) { return run_lemma_3_20(c, s); };
  return c;
}

}  // namespace flowcert::checks
