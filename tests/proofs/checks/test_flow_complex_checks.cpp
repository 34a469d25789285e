// Flow-complex checks (Prop. 2.20 (2), Lemma 2.21): hold on random planar points and on a
// certified ellipse sample, say `violated` when Inflow's output is tampered with, and
// `hypothesis-unmet` in 3D and for weighted sites (not implemented there); Sec. 3.4's separation
// of inner and outer medial axis critical points and Lemma 3.20 on an ellipse sample.
#include "flowcert/algorithms/reconstruct/medial_separation.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/medial_poset.h"
#include "flowcert/proofs/checks/pole_classifier.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 100;
  o.boundary_probes = 50;
  o.traced_lines = 10;
  o.seed = 7;
  return o;
}

Status status_of(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  const Verdict v = c->run(sample);
  UNSCOPED_INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " (" << v.detail << ")");
  return v.status;
}

std::unique_ptr<SampleContext> ellipse_sample() {
  return SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), 0.1, 0, options());
}

std::vector<Simplex> maxima(SampleContext& s) {
  std::vector<Simplex> list;
  for (const CriticalPoint& c : s.critical_points())
    if (c.index == 2) list.push_back(c.simplex);
  return list;
}

}  // namespace

TEST_CASE("Prop. 2.20 and Lemma 2.21 hold on random planar points and an ellipse sample", "[checks][poset]") {
  for (std::uint64_t seed : {3u, 4u}) {
    std::cout << "flow complex checks: random_cube_points(200, 2, " << seed << ")\n";
    auto s = SampleContext::from_points("random square", random_cube_points(200, 2, seed), nullptr, options());
    CHECK(status_of("prop-2.20", *s) == Status::Holds);
    CHECK(status_of("lem-2.21", *s) == Status::Holds);
  }
  auto e = ellipse_sample();
  CHECK(status_of("prop-2.20", *e) == Status::Holds);
  CHECK(status_of("lem-2.21", *e) == Status::Holds);
}

TEST_CASE("Prop. 2.20 and Lemma 2.21 say violated when Inflow's output is swapped between maxima",
          "[checks][poset][violated]") {
  auto s = ellipse_sample();
  const std::vector<Simplex> max = maxima(*s);
  REQUIRE(max.size() >= 2);
  StableManifold2 other = s->stable_manifold(max[1]);
  other.critical = max[0];
  SampleDoctor::tamper_stable_manifold(*s, max[0], other);  // now max[1] ∈ "cl Sm(max[0])": two maxima incident
  CHECK(status_of("prop-2.20", *s) == Status::Violated);
  CHECK(status_of("lem-2.21", *s) == Status::Violated);
}

TEST_CASE("Lemma 2.21 says violated when a maximum's triangles at one saddle are dropped", "[checks][poset][violated]") {
  auto s = SampleContext::from_points("random square", random_cube_points(200, 2, 3), nullptr, options());
  const FlowComplex2 fc = sample_flow_complex(*s);
  // a saddle below a finite maximum
  std::optional<Incidence> chosen;
  for (const Incidence& i : fc.incidences)
    if (fc.cells[i.face.value()].index == 1 && !fc.cells[i.coface.value()].at_infinity) chosen = i;
  REQUIRE(chosen.has_value());
  const ExactPoint& saddle = fc.cells[chosen->face.value()].location;
  const Simplex& max = fc.cells[chosen->coface.value()].simplex;
  StableManifold2 doctored = s->stable_manifold(max);
  const std::size_t before = doctored.triangles.size();
  doctored.triangles.erase(std::remove_if(doctored.triangles.begin(), doctored.triangles.end(),
                                          [&](const std::array<ExactPoint, 3>& t) {
                                            return t[0] == saddle || t[1] == saddle || t[2] == saddle;
                                          }),
                           doctored.triangles.end());
  REQUIRE(doctored.triangles.size() + 2 == before);
  REQUIRE_FALSE(stable_manifold_contains(doctored, saddle));
  SampleDoctor::tamper_stable_manifold(*s, max, doctored);
  CHECK(status_of("lem-2.21", *s) == Status::Violated);
  CHECK(status_of("prop-2.20", *s) == Status::Holds);  // the doctored poset still respects the index
}

TEST_CASE("flow-complex checks on weighted planar sites: prop-2.14, prop-2.20, lem-2.21 hold, violated when doctored", "[checks][poset]") {
  auto cube = SampleContext::from_points("random cube", random_cube_points(40, 3, 1), nullptr, options());
  CHECK(status_of("prop-2.20", *cube) == Status::Holds);  // the 3D stable flow complex is built
  CHECK(status_of("lem-2.21", *cube) == Status::Holds);   // 3D: Outflow against radial witnesses
  auto weighted = SampleContext::from_points("weighted square", random_cube_points(40, 2, 1, 0.01), nullptr, options());
  // weighted planar Inflow (algorithms/manifolds/stable_manifold_2.h) and Outflow (unstable_manifold_2.h):
  // the tiling, the index order and the two sides of Lemma 2.21 agree; swapping a maximum's
  // manifold for another's breaks prop-2.14 and Lemma 2.21
  CHECK(status_of("prop-2.20", *weighted) == Status::Holds);
  CHECK(status_of("lem-2.21", *weighted) == Status::Holds);
  CHECK(status_of("prop-2.14", *weighted) == Status::Holds);
  std::vector<Simplex> maxima;
  for (const CriticalPoint& c : weighted->critical_points())
    if (c.index == 2) maxima.push_back(c.simplex);
  REQUIRE(maxima.size() >= 2);
  StableManifold2 other = weighted->stable_manifold(maxima[1]);
  other.critical = maxima[0];
  SampleDoctor::tamper_stable_manifold(*weighted, maxima[0], other);
  CHECK(status_of("prop-2.14", *weighted) == Status::Violated);
  CHECK(status_of("lem-2.21", *weighted) == Status::Violated);
}

TEST_CASE("Sec. 3.4: the poset separates inner from outer medial axis critical points on an ellipse sample",
          "[checks][poset][separation]") {
  auto s = ellipse_sample();
  const FlowComplex2 fc = sample_flow_complex(*s);
  const auto& truth = s->critical_truth();
  const PoleClassification poles = classify_by_poles(*s);
  std::size_t inner = 0;
  // surface labels from the sample alone (the pole classifier) and from ground truth
  for (bool from_poles : {true, false}) {
    std::vector<bool> surface(fc.cells.size(), false);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (from_poles) REQUIRE(poles.labels[i] != PoleLabel::Undecided);
      surface[i] = from_poles ? poles.labels[i] == PoleLabel::Surface : truth[i].kind == CriticalClass::Surface;
    }
    const MedialSeparation sep = separate_medial_critical_points(fc, surface);
    REQUIRE(sep.side[fc.infinity().value()] == MedialSide::Outer);
    inner = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      INFO("critical point " << i << " of class " << to_string(truth[i].kind));
      REQUIRE(truth[i].kind != CriticalClass::Undecided);
      if (truth[i].kind == CriticalClass::InnerMedial) {
        REQUIRE(sep.side[i] == MedialSide::Inner);
        ++inner;
      }
      if (truth[i].kind == CriticalClass::OuterMedial) REQUIRE(sep.side[i] == MedialSide::Outer);
      if (truth[i].kind == CriticalClass::Surface) REQUIRE(sep.side[i] == MedialSide::Surface);
    }
    // Lemma 3.21: the inner medial axis critical points form one component (and ∞'s is the other)
    REQUIRE(sep.components == 2);
  }
  REQUIRE(inner > 0);
}

TEST_CASE("Lemma 3.20 holds on an ellipse sample and is violated when an inner saddle is exposed to infinity",
          "[checks][poset][violated]") {
  auto s = ellipse_sample();
  REQUIRE(status_of("lem-3.20", *s) == Status::Holds);
  // an inner medial axis saddle below a finite maximum: drop that maximum's triangles at the
  // saddle, so the side it covered looks uncovered, i.e. flowing to ∞ (outer)
  const FlowComplex2 fc = sample_flow_complex(*s);
  const auto& truth = s->critical_truth();
  std::optional<Incidence> chosen;
  for (const Incidence& i : fc.incidences)
    if (fc.cells[i.face.value()].index == 1 && truth[i.face.value()].kind == CriticalClass::InnerMedial &&
        !fc.cells[i.coface.value()].at_infinity)
      chosen = i;
  REQUIRE(chosen.has_value());
  const ExactPoint& saddle = fc.cells[chosen->face.value()].location;
  const Simplex& max = fc.cells[chosen->coface.value()].simplex;
  StableManifold2 doctored = s->stable_manifold(max);
  doctored.triangles.erase(std::remove_if(doctored.triangles.begin(), doctored.triangles.end(),
                                          [&](const std::array<ExactPoint, 3>& t) {
                                            return t[0] == saddle || t[1] == saddle || t[2] == saddle;
                                          }),
                           doctored.triangles.end());
  SampleDoctor::tamper_stable_manifold(*s, max, doctored);
  REQUIRE(status_of("lem-3.20", *s) == Status::Violated);
}

TEST_CASE("Lemma 3.20: hypothesis unmet without a surface", "[checks][poset]") {
  auto s = SampleContext::from_points("random square", random_cube_points(50, 2, 1), nullptr, options());
  REQUIRE(status_of("lem-3.20", *s) == Status::HypothesisUnmet);
}

TEST_CASE("Lemma 3.21 holds on an ellipse sample and is violated when an inner saddle is mislabelled surface",
          "[checks][poset][violated]") {
  auto s = ellipse_sample();
  const Check* check = find_check("lem-3.21");
  REQUIRE(check != nullptr);
  const Verdict v = check->run(*s);
  INFO(to_string(v.status) << " - " << v.detail);
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured["inner_pairs"].get<std::size_t>() > 0);
  // Relabel every inner medial saddle by moving its recorded location onto a sample point: the
  // ground truth then calls it a surface critical point, while the poset (from the simplices)
  // still has it as the common face of two inner maxima, inside S_{ε²}.
  std::vector<CriticalPoint> list = s->critical_points();
  const auto& truth = s->critical_truth();
  std::size_t relabelled = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].index == 1 && truth[i].kind == CriticalClass::InnerMedial) {
      list[i].location = s->points().exact_point(list[i].simplex[0]);
      ++relabelled;
    }
  REQUIRE(relabelled > 0);
  SampleDoctor::tamper_critical_points(*s, std::move(list));
  REQUIRE(status_of("lem-3.21", *s) == Status::Violated);
}

// ---- Lemmas 3.20 and 3.21 in R³ (issue [3d-checks], item 2) --------------------------------------

TEST_CASE("Lemmas 3.20 and 3.21 in R³ on the saddle poset: hold on a spheroid sample, violated when critical points "
          "are relabelled",
          "[checks][poset][violated][3d]") {
  const auto prolate = [] {
    return SampleContext::sample_surface(surfaces::make_surface("spheroid:a=1,c=1.5"), 0.14, 0, options());
  };
  auto s = prolate();
  const Check* lem_3_20 = find_check("lem-3.20");
  const Check* lem_3_21 = find_check("lem-3.21");
  const Verdict v = lem_3_20->run(*s);
  INFO(to_string(v.status) << " - " << v.detail);
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured.at("below_inner_and_outer").get<std::size_t>() > 0);
  REQUIRE(v.measured.at("poset").get<std::string>().find("saddle poset") == 0);
  const Verdict w = lem_3_21->run(*s);
  INFO(to_string(w.status) << " - " << w.detail);
  REQUIRE(w.status == Status::Holds);
  REQUIRE(w.measured.at("inner_pairs").get<std::size_t>() > 0);

  // A point of S certainly neither near Σ nor near M: on the equator's radius, halfway in
  // (s = 1/2 and m = 1/2 against ε²f ≤ 0.02 and 2ε²f ≤ 0.04).
  const ExactPoint neither{Rational(1, 2), Rational(0), Rational(0)};
  const MedialPoset poset = medial_poset(*s);
  const FlowComplex& fc = *poset.complex;
  const auto& truth = s->critical_truth();
  auto kind = [&](CriticalId id) {
    return fc.cells[id.value()].at_infinity ? CriticalClass::OuterMedial : truth[id.value()].kind;
  };
  // Lemma 3.20: a surface 2-saddle below an inner maximum and below ∞, moved to that point
  std::optional<std::size_t> exposed;
  for (const Incidence& a : fc.incidences)
    for (const Incidence& b : fc.incidences)
      if (a.face == b.face && fc.cells[a.face.value()].index == 2 && truth[a.face.value()].kind == CriticalClass::Surface &&
          kind(a.coface) == CriticalClass::InnerMedial && kind(b.coface) == CriticalClass::OuterMedial)
        exposed = a.face.value();
  REQUIRE(exposed.has_value());
  {
    auto t = prolate();
    std::vector<CriticalPoint> list = t->critical_points();
    list[*exposed].location = neither;
    SampleDoctor::tamper_critical_points(*t, std::move(list));
    REQUIRE(t->critical_truth()[*exposed].kind == CriticalClass::Neither);
    REQUIRE(status_of("lem-3.20", *t) == Status::Violated);
  }
  // Lemma 3.21: every inner medial saddle moved there: the pairs of inner maxima keep their
  // common faces (the poset comes from the simplices) but none is inner medial any more
  {
    auto t = prolate();
    std::vector<CriticalPoint> list = t->critical_points();
    std::size_t relabelled = 0;
    for (std::size_t i = 0; i < list.size(); ++i)
      if ((list[i].index == 1 || list[i].index == 2) && truth[i].kind == CriticalClass::InnerMedial) {
        list[i].location = neither;
        ++relabelled;
      }
    REQUIRE(relabelled > 0);
    SampleDoctor::tamper_critical_points(*t, std::move(list));
    REQUIRE(status_of("lem-3.21", *t) == Status::Violated);
  }
}
