// Chapter 4 and 5 checks (Thm 4.23, Lemmas 5.1, 5.2, Thms 5.3, 5.4): hold on certified ellipse
// samples, say `violated` on constructed counterexamples (doctored Betti numbers of S, doctored
// local feature size), `hypothesis-unmet` for sparse and 3D samples; Lemma 5.2 as stated is
// violated at every inner medial axis critical point (docs/errata.md) and holds once they are gone.
#include "proofs/checks/chapter45_common.h"
#include "proofs/checks/check.h"
#include "proofs/surfaces/samplers.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 150;
  o.boundary_probes = 20;
  o.traced_lines = 5;
  o.seed = 11;
  return o;
}

Verdict run(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  const Verdict v = c->run(sample);
  UNSCOPED_INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " (" << v.detail << ")");
  return v;
}

std::unique_ptr<SampleContext> sample_of(std::shared_ptr<const surfaces::Surface> surface, double eps) {
  return SampleContext::sample_surface(std::move(surface), eps, 0, options());
}

}  // namespace

TEST_CASE("Chapter 4/5 checks hold on certified ellipse samples; Lemma 5.2 as stated does not", "[checks][chapter45]") {
  for (double eps : {0.1, 0.06}) {
    auto s = sample_of(surfaces::make_surface("ellipse:a=2,b=1"), eps);
    for (const char* id : {"thm-4.23", "lem-5.1", "thm-5.3", "thm-5.4"}) CHECK(run(id, *s).status == Status::Holds);
    const Verdict speed = run("lem-5.2", *s);
    REQUIRE(speed.status == Status::Violated);
    CHECK(speed.witness["speed"] == "0");  // an inner medial axis critical point: v_P = 0 exactly
    CHECK(speed.witness["class"] == "inner-medial");
    CHECK(speed.measured["observed_min_speed_off_the_core"].get<double>() > 0);
  }
}

TEST_CASE("Thms 4.23, 5.3, 5.4 say violated when S is claimed to be an annulus", "[checks][chapter45][violated]") {
  test::Doctoring d;
  d.inner_shape_betti = surfaces::Betti{1, 1, 0};
  auto s = sample_of(std::make_shared<test::DoctoredSurface>(surfaces::make_surface("ellipse:a=2,b=1"), d), 0.1);
  for (const char* id : {"thm-4.23", "thm-5.3", "thm-5.4"}) {
    const Verdict v = run(id, *s);
    CHECK(v.status == Status::Violated);
    CHECK(v.witness["betti_of_S"] == nlohmann::json::array({1, 1, 0}));
  }
}

TEST_CASE("Thm 4.23's inclusion says violated when the inner maxima are dropped", "[checks][chapter45][violated]") {
  // Without its maxima S̃ is a few Delaunay edges: the probes of S_{ε²} flow elsewhere.
  auto s = sample_of(surfaces::make_surface("ellipse:a=2,b=1"), 0.1);
  std::vector<CriticalPoint> kept;
  const auto truth = s->critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (!(s->critical_points()[i].index == 2 && truth[i].kind == CriticalClass::InnerMedial)) kept.push_back(s->critical_points()[i]);
  REQUIRE(kept.size() < truth.size());
  s->tamper_critical_points(kept);
  const Verdict tilde = run("thm-4.23", *s);
  CHECK(tilde.status == Status::Violated);
  CHECK(tilde.measured["S_eps2_in_S_tilde"]["instances_violated"].get<int>() > 0);
}

TEST_CASE("Lemma 5.1 says violated when f grows with the depth", "[checks][chapter45][violated]") {
  // f ← f·(1 + 50 s): unchanged on Σ (the sample's hypotheses hold), fifty times larger a unit
  // deep, so the core's s/(ε² f) falls below 10 while its points stay inner medial.
  test::Doctoring d;
  d.feature_growth = 50;
  auto grown = sample_of(std::make_shared<test::DoctoredSurface>(surfaces::make_surface("ellipse:a=2,b=1"), d), 0.1);
  const Verdict core = run("lem-5.1", *grown);
  CHECK(core.status == Status::Violated);
  REQUIRE(core.witness.is_object());
  CHECK(core.witness["inside_S"] == true);
}

TEST_CASE("Lemma 5.2 holds on probes once no inner medial axis critical point is left", "[checks][chapter45]") {
  auto s = sample_of(surfaces::make_surface("ellipse:a=2,b=1"), 0.1);
  std::vector<CriticalPoint> kept;
  for (const CriticalPoint& c : s->critical_points())
    if (c.index == 0) kept.push_back(c);  // the minima: no medial axis critical point remains
  s->tamper_critical_points(kept);
  const Verdict v = run("lem-5.2", *s);
  CHECK(v.status == Status::Holds);
  CHECK(v.measured["inner_critical_points_in_cl_S_2eps2"] == 0);
  CHECK(v.measured["probes_in_cl_S_2eps2"].get<int>() > 0);
}

TEST_CASE("Thm 5.3 in R³: the core of a torus sample has the solid torus's Betti numbers; violated for a claimed ball",
          "[checks][chapter45][3d]") {
  // certified ε ≈ 0.14 ≤ 0.14: the hypothesis holds; S is a solid torus (Betti 1 1 0)
  auto s = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.15);
  const Verdict v = run("thm-5.3", *s);
  INFO(v.detail);
  REQUIRE(v.status == Status::Holds);
  CHECK(v.measured["core"]["Z/2"] == nlohmann::json::array({1, 1}));
  test::Doctoring d;
  d.inner_shape_betti = surfaces::Betti{1, 0, 0};
  auto ball = sample_of(std::make_shared<test::DoctoredSurface>(surfaces::make_surface("torus:R=2,r=0.7"), d), 0.15);
  const Verdict doctored = run("thm-5.3", *ball);
  CHECK(doctored.status == Status::Violated);
  CHECK(doctored.witness["betti_of_S"] == nlohmann::json::array({1, 0, 0}));
}

TEST_CASE("Chapter 4/5 checks say hypothesis-unmet on a sparse and on a 3D sample", "[checks][chapter45]") {
  auto sparse = sample_of(surfaces::make_surface("ellipse:a=2,b=1"), 0.3);
  auto torus = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.3);
  for (const char* id : {"thm-4.23", "lem-5.1", "lem-5.2", "thm-5.3", "thm-5.4"}) {
    CHECK(run(id, *sparse).status == Status::HypothesisUnmet);
    CHECK(run(id, *torus).status == Status::HypothesisUnmet);
  }
}
