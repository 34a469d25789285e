// Lemma 3.21 (thesis.txt lines 4403-4411): "Let c₁ and c₂ be two inner medial axis critical
// points of the distance function h_P as defined in Lemma 3.20, such that
// cl Sm(c₁) ∩ cl Sm(c₂) ∩ S_{ε²} ≠ ∅. [...] Then there is an inner medial axis critical point c
// satisfying c < c₁ and c < c₂. The analogous claim with c₁ and c₂ being outer medial axis points
// for which the boundaries of Sm(c₁) and Sm(c₂) intersect in S*_{ε²} is also valid."
//
// Measured on the incidence poset of h_P (medial_poset.h: R² from Inflow, unweighted R³ the
// saddle poset), ground-truth classes (∞ counted outer, as in lem-3.20). For incomparable c₁, c₂ of one class,
// cl Sm(c₁) ∩ cl Sm(c₂) is the union of the common faces' closures (the cell-complex structure,
// Prop. 2.20), so the hypothesis is witnessed by exact points of it certified in S_{ε²} (inside,
// s ≥ ε²f; for outer pairs outside): the location of each common face and, for a saddle, the
// points at 1/4 and 3/4 of its Delaunay edge (in R³ the faces listed are 2-saddles and non-surface
// 1-saddles: surface 1-saddles witness nothing there). Pairs with such a witness are the instances; each
// holds iff some common face is a medial axis critical point of the same class. Pairs without a
// certified witness are skipped (the hypothesis is not shown, not refuted).
#include "flowcert/proofs/checks/medial_poset.h"

#include <map>
#include <set>

namespace flowcert::checks {

static Verdict run_lemma_3_21(const Check& check, SampleContext& sample) {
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
  v.quantity = "pairs of same-side medial critical points meeting in the reduced shape with no common face of their class (must be 0)";
  InstanceTally tally(Bound::AtMost);
  const MedialPoset poset = medial_poset(sample);
  const FlowComplex& fc = *poset.complex;
  const auto& truth = sample.critical_truth();
  auto kind = [&](std::uint32_t id) {
    return fc.cells[id].at_infinity ? CriticalClass::OuterMedial : truth[id].kind;
  };
  std::map<std::uint32_t, std::set<std::uint32_t>> faces;  // c′ → {c : c < c′}
  for (const Incidence& i : fc.incidences) faces[i.coface.value()].insert(i.face.value());
  const Ival eps2 = rational_ival(sample.epsilon_rational() * sample.epsilon_rational());
  std::map<std::uint32_t, std::optional<CGAL::Oriented_side>> reduced;  // face → side of S_{ε²} / S*_{ε²} it certainly meets
  auto certified_side = [&](std::uint32_t face) -> std::optional<CGAL::Oriented_side> {
    const auto it = reduced.find(face);
    if (it != reduced.end()) return it->second;
    const FlowCell& c = fc.cells[face];
    std::vector<ExactPoint> witnesses{c.location};
    if (c.index == 1) {
      const ExactPoint p = sample.points().exact_point(c.simplex[0]), q = sample.points().exact_point(c.simplex[1]);
      for (int k : {1, 3}) {
        ExactPoint y;
        for (std::size_t a = 0; a < p.size(); ++a) y.push_back((k * p[a] + (4 - k) * q[a]) / 4);
        witnesses.push_back(std::move(y));
      }
    }
    std::optional<CGAL::Oriented_side> side;
    for (const ExactPoint& x : witnesses) {
      const GroundTruth t = sample.truth_at(x);
      if (t.side == CGAL::ON_ORIENTED_BOUNDARY) continue;
      if (compare(t.distance, Bound::AtLeast, eps2 * t.feature_size) == std::optional<bool>(true)) side = t.side;
      if (side) break;
    }
    return reduced[face] = side;
  };
  std::size_t inner_pairs = 0, outer_pairs = 0;
  // Only pairs with a common face can meet (the closures are unions of their faces' closures):
  // the candidates come from each face's medial cofaces; every other same-class pair is counted
  // as disjoint, or as comparable (a pair c₁ < c₂ is an incidence of the poset).
  std::map<std::uint32_t, std::vector<std::uint32_t>> medial_cofaces;  // face → its medial cofaces
  std::map<CriticalClass, std::size_t> per_class;
  for (std::uint32_t a = 0; a < fc.cells.size(); ++a)
    if (is_medial(kind(a))) ++per_class[kind(a)];
  std::size_t comparable = 0;
  for (const Incidence& i : fc.incidences) {
    const CriticalClass k = kind(i.coface.value());
    if (!is_medial(k)) continue;
    medial_cofaces[i.face.value()].push_back(i.coface.value());
    if (kind(i.face.value()) == k) ++comparable;
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> candidates;
  for (const auto& [face, above] : medial_cofaces)
    for (std::size_t x = 0; x < above.size(); ++x)
      for (std::size_t y = x + 1; y < above.size(); ++y)
        if (kind(above[x]) == kind(above[y]))
          candidates.insert({std::min(above[x], above[y]), std::max(above[x], above[y])});
  std::size_t same_class_pairs = 0, incomparable_candidates = 0;
  for (const auto& [k, count] : per_class) same_class_pairs += count * (count - 1) / 2;
  for (const auto& [a, b] : candidates) {
    const CriticalClass ka = kind(a);
    if (fc.less(CriticalId(a), CriticalId(b)) || fc.less(CriticalId(b), CriticalId(a))) continue;
    ++incomparable_candidates;
    const CGAL::Oriented_side wanted = ka == CriticalClass::InnerMedial ? CGAL::ON_NEGATIVE_SIDE : CGAL::ON_POSITIVE_SIDE;
    std::vector<std::uint32_t> common;
    for (std::uint32_t f : faces[a])
      if (faces[b].count(f)) common.push_back(f);
    bool witnessed = false;
    for (std::uint32_t f : common)
      if (certified_side(f) == std::optional<CGAL::Oriented_side>(wanted)) witnessed = true;
    if (!witnessed) {
      tally.skip(common.empty() ? "closures disjoint" : "no point of the common boundary certified in the reduced shape");
      continue;
    }
    ++(ka == CriticalClass::InnerMedial ? inner_pairs : outer_pairs);
    bool found = false;
    for (std::uint32_t f : common) found = found || kind(f) == ka;
    if (!found && !poset.incomplete.empty()) {  // a face whose cofaces were cut short might be the one
      tally.skip("no common face of the class among complete cofaces (Outflow's work limit)");
      continue;
    }
    tally.record_decided(found, found ? 0 : 1, [&] {
      nlohmann::json list = nlohmann::json::array();
      for (std::uint32_t f : common) {
        nlohmann::json face = cell_json(fc, CriticalId(f));
        face["class"] = to_string(kind(f));
        list.push_back(face);
      }
      return nlohmann::json{{"c1", cell_json(fc, CriticalId(a))}, {"c2", cell_json(fc, CriticalId(b))},
                            {"class", to_string(ka)}, {"common_faces", list}};
    });
  }
  tally.skip("closures disjoint", same_class_pairs - comparable - incomparable_candidates);
  v.measured["inner_pairs"] = inner_pairs;
  v.measured["outer_pairs"] = outer_pairs;
  v.measured["poset"] = fc.dimension == 2 ? "flow complex (Inflow)" : "saddle poset (2-saddles traced, non-surface 1-saddles by Outflow)";
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_21() {
  Check c;
  c.id = "lem-3.21";
  c.reference = "Lemma 3.21";
  c.lines = "4403-4411";
  c.statement = "inner (outer) medial c₁, c₂ with cl Sm(c₁) ∩ cl Sm(c₂) meeting S_{ε²} (S*_{ε²}) have an inner (outer) medial c < c₁, c₂";
  c.measures = "R² Inflow poset, unweighted R³ saddle poset; ground-truth classes; pairs with a common-face point certified in the reduced shape";
  c.run = [c](SampleContext& s) { return run_lemma_3_21(c, s); };
  return c;
}

}  // namespace flowcert::checks
