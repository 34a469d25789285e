// Chapter 4 and 5 checks (Thm 4.23, Lemmas 5.1, 5.2, Thms 5.3, 5.4): hold on certified ellipse
// samples, say `violated` on constructed counterexamples (doctored Betti numbers of S, doctored
// local feature size), `hypothesis-unmet` for sparse and 3D samples; Lemma 5.2 as stated is
// violated at every inner medial axis critical point (docs/errata.md) and holds once they are gone.
// The checks on local structures (Lemmas 4.2-4.4, 4.8-4.10, Cor. 4.7, Lemma 5.6, Cor. 5.11) hold
// on the ellipse samples (ε ≤ 0.1, 0.05) and a sparse torus sample and say `violated` on doctored
// f, normals' field, medial distance and patch triangles.
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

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

/// More traced flow lines (Lemma 5.6, Cor. 5.11 measure along them).
std::unique_ptr<SampleContext> traced_sample_of(std::shared_ptr<const surfaces::Surface> surface, double eps) {
  SampleOptions o = options();
  o.traced_lines = 30;
  return SampleContext::sample_surface(std::move(surface), eps, 0, o);
}

std::shared_ptr<const surfaces::Surface> ellipse() { return surfaces::make_surface("ellipse:a=2,b=1"); }

std::shared_ptr<const surfaces::Surface> doctored(test::Doctoring d) {
  return std::make_shared<test::DoctoredSurface>(ellipse(), d);
}

/// The ellipse with dist(z, M) reported ten times too large (Cor. 5.11's ground truth).
class FarMedialAxis : public test::DoctoredSurface {
 public:
  FarMedialAxis() : DoctoredSurface(ellipse(), test::Doctoring{}) {}
  surfaces::Ival medial_distance(const std::vector<Rational>& z) const override {
    return DoctoredSurface::medial_distance(z) * surfaces::Ival(10);
  }
};

}  // namespace

TEST_CASE("Chapter 4/5 checks hold on certified ellipse samples — Lemma 5.2 as stated does not", "[checks][chapter45]") {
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
  SampleDoctor::tamper_critical_points(*s, kept);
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
  SampleDoctor::tamper_critical_points(*s, kept);
  const Verdict v = run("lem-5.2", *s);
  CHECK(v.status == Status::Holds);
  CHECK(v.measured["inner_critical_points_in_cl_S_2eps2"] == 0);
  CHECK(v.measured["probes_in_cl_S_2eps2"].get<int>() > 0);
}

TEST_CASE("Thms 5.3 and 4.23 in R³: the core and S̃ of a torus sample have the solid torus's Betti numbers — violated for a claimed ball",
          "[checks][chapter45][3d]") {
  // certified ε ≈ 0.14 ≤ 0.14: the hypothesis holds; S is a solid torus (Betti 1 1 0)
  auto s = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.15);
  const Verdict v = run("thm-5.3", *s);
  INFO(v.detail);
  REQUIRE(v.status == Status::Holds);
  CHECK(v.measured["core"]["Z/2"] == nlohmann::json::array({1, 1}));
  const Verdict tilde = run("thm-4.23", *s);
  INFO(tilde.detail);
  CHECK(tilde.status == Status::Holds);
  CHECK(tilde.measured["S_tilde"]["Z/2"] == nlohmann::json::array({1, 1}));
  CHECK(tilde.measured["S_eps2_in_S_tilde"]["instances"].get<int>() >= 10);  // probes deep in S flow to inner points
  CHECK(tilde.measured["probes_in_S_tilde"].get<int>() >= 10);
  test::Doctoring d;
  d.inner_shape_betti = surfaces::Betti{1, 0, 0};
  auto ball = sample_of(std::make_shared<test::DoctoredSurface>(surfaces::make_surface("torus:R=2,r=0.7"), d), 0.15);
  for (const char* id : {"thm-5.3", "thm-4.23"}) {
    const Verdict doctored = run(id, *ball);
    CHECK(doctored.status == Status::Violated);
    CHECK(doctored.witness["betti_of_S"] == nlohmann::json::array({1, 0, 0}));
  }
  // without its inner maxima S̃ is the inner saddles' sheets: the probes deep in S flow elsewhere
  std::vector<CriticalPoint> kept;
  const auto truth = s->critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (!(s->critical_points()[i].index == 3 && truth[i].kind == CriticalClass::InnerMedial)) kept.push_back(s->critical_points()[i]);
  REQUIRE(kept.size() < truth.size());
  SampleDoctor::tamper_critical_points(*s, kept);
  const Verdict dropped = run("thm-4.23", *s);
  CHECK(dropped.status == Status::Violated);
  CHECK(dropped.measured["S_eps2_in_S_tilde"]["instances_violated"].get<int>() > 0);
}

TEST_CASE("Thm 5.4 in R³: C_P ∪ φ_P(W) of a torus sample has the solid torus's Betti numbers — violated with a spurious loop in an inner Um",
          "[checks][chapter45][3d]") {
  // certified ε ≈ 0.14 ≤ 0.14; S is a solid torus (Betti 1 1 0, the surface's numbers)
  auto s = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.15);
  const Verdict core = run("thm-5.3", *s);
  const Verdict v = run("thm-5.4", *s);
  INFO(v.detail);
  REQUIRE(v.status == Status::Holds);
  CHECK(v.measured["extended_core"]["Z/2"] == nlohmann::json::array({1, 1}));
  CHECK(v.measured["W_points"].get<int>() > 0);
  CHECK(v.measured["W_points"].get<int>() <= v.measured["W_capped_at"].get<int>());
  CHECK(v.measured["voronoi_vertices_examined"].get<int>() >= v.measured["W_points"].get<int>());
  // W's lines add vertices to C_P (they start off the core)
  CHECK(v.measured["extended_core"]["f_vector"][0].get<int>() > core.measured["core"]["f_vector"][0].get<int>());
  // A doctored Outflow result: an inner maximum c whose Um also holds a small triangle loop
  // through c (three straight "flow" pieces c → c + (1/10)e₁ → c + (1/10)e₂ → c). The union
  // gains exactly that cycle — W's lines are trees hanging off C_P and cannot fill it — so
  // β₁ = 2 ≠ 1.
  const auto truth = s->critical_truth();
  std::optional<Simplex> maximum;
  for (std::size_t i = 0; i < truth.size() && !maximum; ++i)
    if (s->critical_points()[i].index == 3 && truth[i].kind == CriticalClass::InnerMedial) maximum = s->critical_points()[i].simplex;
  REQUIRE(maximum);
  UnstableManifold3 loop = s->unstable_manifold(*maximum);
  const ExactPoint c = loop.location;
  ExactPoint a = c, b = c;
  a[0] += Rational(1, 10);
  b[1] += Rational(1, 10);
  UnstableBranch branch;
  branch.points = {c, a, b, c};
  for (std::size_t i = 0; i + 1 < branch.points.size(); ++i) {
    FlowPiece piece;
    piece.start = branch.points[i];
    piece.end = branch.points[i + 1];
    branch.line.pieces.push_back(piece);
  }
  branch.line.end = FlowEnd::CriticalPoint;
  branch.line.critical = *maximum;
  loop.flow_lines.push_back(branch);
  SampleDoctor::tamper_unstable_manifold(*s, *maximum, loop);
  const Verdict doctored = run("thm-5.4", *s);
  CHECK(doctored.status == Status::Violated);
  CHECK(doctored.measured["extended_core"]["Z/2"] == nlohmann::json::array({1, 2}));
}

TEST_CASE("Chapter 4/5 checks say hypothesis-unmet on a sparse and on a 3D sample", "[checks][chapter45]") {
  auto sparse = sample_of(surfaces::make_surface("ellipse:a=2,b=1"), 0.3);
  auto torus = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.3);
  for (const char* id : {"thm-4.23", "lem-5.1", "lem-5.2", "thm-5.3", "thm-5.4"}) {
    CHECK(run(id, *sparse).status == Status::HypothesisUnmet);
    CHECK(run(id, *torus).status == Status::HypothesisUnmet);
  }
}

// ---- the checks on local structures: Lemmas 4.2-4.4, 4.8-4.10, Cor. 4.7, Lemma 5.6, Cor. 5.11 ----

TEST_CASE("Chapter 4/5 local checks on certified ellipse samples", "[checks][chapter45]") {
  auto coarse = sample_of(ellipse(), 0.1);
  for (const char* id : {"lem-4.2", "cor-4.7", "lem-4.8", "lem-5.6", "cor-5.11"}) CHECK(run(id, *coarse).status == Status::Holds);
  // ε ≤ 0.05 is not met at ε ≤ 0.1; Lemmas 4.9, 4.10 are statements in R³
  for (const char* id : {"lem-4.3", "lem-4.4", "lem-4.9", "lem-4.10"}) CHECK(run(id, *coarse).status == Status::HypothesisUnmet);
  auto fine = sample_of(ellipse(), 0.05);
  for (const char* id : {"lem-4.2", "lem-4.3", "lem-4.4", "cor-4.7", "lem-4.8", "lem-5.6", "cor-5.11"}) {
    const Verdict v = run(id, *fine);
    CHECK(v.status == Status::Holds);
    CHECK(v.measured["instances"].get<int>() > 0);
  }
  const Verdict cor = run("cor-4.7", *fine);
  CHECK(cor.measured["surface_critical_points"]["instances"].get<int>() > 0);  // the 1.12ε part ran
  auto sparse = sample_of(ellipse(), 0.4);  // runs, and says so: ε ≤ 0.05, ε < 1/4 unmet
  for (const char* id : {"lem-4.3", "lem-4.4", "cor-5.11"}) CHECK(run(id, *sparse).status == Status::HypothesisUnmet);
}

TEST_CASE("Chapter 4 local checks on a sparse torus sample", "[checks][chapter45][3d]") {
  auto torus = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.3);
  for (const char* id : {"lem-4.2", "lem-4.8", "lem-4.9", "lem-4.10"}) {
    const Verdict v = run(id, *torus);
    CHECK(v.status == Status::Holds);
    CHECK(v.measured["instances"].get<int>() > 0);
  }
  for (const char* id : {"lem-4.3", "lem-4.4", "cor-5.11"}) CHECK(run(id, *torus).status == Status::HypothesisUnmet);
}

TEST_CASE("Lemmas 4.2, 4.8 say violated when f is claimed three times larger", "[checks][chapter45][violated]") {
  // The balls with diameter [p, p ± 3f n_p] reach past the medial axis and hold its critical
  // points; chords pq near the ellipse's vertices bend more than 3f allows.
  test::Doctoring d;
  d.feature_scale = 3;
  auto s = sample_of(doctored(d), 0.1);
  const Verdict cones = run("lem-4.2", *s);
  CHECK(cones.status == Status::Violated);
  CHECK(cones.witness.contains("cone"));  // a critical point inside a ball B±_p
  CHECK(run("lem-4.8", *s).status == Status::Violated);
}

TEST_CASE("Lemma 4.4 says violated when f is claimed four times larger", "[checks][chapter45][violated]") {
  test::Doctoring d;
  d.feature_scale = 4;
  auto s = sample_of(doctored(d), 0.05);
  const Verdict v = run("lem-4.4", *s);
  CHECK(v.status == Status::Violated);
  CHECK(v.witness.contains("three_eps2_f"));
}

TEST_CASE("Lemma 4.3 and Cor. 4.7 say violated when f is claimed ten times smaller", "[checks][chapter45][violated]") {
  // the cones' reach f cos θ shrinks below where the normal rays meet them; the bound ∝ f(p) too
  test::Doctoring d;
  d.feature_scale = Rational(1, 10);
  auto s = sample_of(doctored(d), 0.05);
  CHECK(run("lem-4.3", *s).status == Status::Violated);
  CHECK(run("cor-4.7", *s).status == Status::Violated);
}

TEST_CASE("Lemma 4.2's sink part says violated for a field with a constant drift", "[checks][chapter45][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  SampleDoctor::tamper_gradient(*s, [&s](const ExactPoint& x) {
    GeneralizedGradient g = s->kernel().generalized_gradient(x);
    g.vector[0] += 1;  // no longer tangential on the cones of V_p
    return g;
  });
  const Verdict v = run("lem-4.2", *s);
  CHECK(v.status == Status::Violated);
  CHECK(v.measured["sink"]["instances_violated"].get<int>() > 0);
}

TEST_CASE("Lemma 5.6 says violated for a field whose driving angle is always π/2", "[checks][chapter45][violated]") {
  // −v ⊥ p − x: cos θ = 0, so min{s, m} ≤ 2εµ fails between Σ and the medial axis
  auto s = traced_sample_of(ellipse(), 0.1);
  SampleDoctor::tamper_gradient(*s, [&s](const ExactPoint& x) {
    GeneralizedGradient g = s->kernel().generalized_gradient(x);
    const ExactPoint p = s->points().exact_point(g.closest_sites[0]);
    g.driver = {x[0] - (p[1] - x[1]), x[1] + (p[0] - x[0])};
    g.vector = {2 * (x[0] - g.driver[0]), 2 * (x[1] - g.driver[1])};
    return g;
  });
  CHECK(run("lem-5.6", *s).status == Status::Violated);
}

TEST_CASE("Cor. 5.11 says violated when dist(y, M) is reported ten times too large", "[checks][chapter45][violated]") {
  auto s = traced_sample_of(std::make_shared<FarMedialAxis>(), 0.1);
  const Verdict v = run("cor-5.11", *s);
  CHECK(v.status == Status::Violated);
  CHECK(v.witness.contains("dist_y_M"));
}

TEST_CASE("Lemmas 4.9, 4.10 say violated on a doctored torus sample", "[checks][chapter45][violated][3d]") {
  // f ×4: λ = R/f shrinks and with it β(λ); a patch triangle whose site vertex is moved no longer
  // has p as a vertex
  test::Doctoring d;
  d.feature_scale = 4;
  auto s = sample_of(std::make_shared<test::DoctoredSurface>(surfaces::make_surface("torus:R=2,r=0.7"), d), 0.3);
  CHECK(run("lem-4.9", *s).status == Status::Violated);
  auto t = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.3);
  const auto& truth = t->critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (t->critical_points()[i].index != 2 || truth[i].kind != CriticalClass::Surface) continue;
    StableManifold3 sm = t->stable_manifold_3(t->critical_points()[i].simplex);
    for (StablePiece3& piece : sm.pieces)
      if (piece.dimension == 2)
        for (ExactPoint& x : piece.polygon)
          if (x == t->points().exact_point(piece.face[0])) x[0] += Rational(1, 1 << 20);
    SampleDoctor::tamper_stable_manifold(*t, t->critical_points()[i].simplex, sm);
    break;
  }
  const Verdict v = run("lem-4.10", *t);
  CHECK(v.status == Status::Violated);
  CHECK(v.measured["patch_structure"]["instances_violated"].get<int>() > 0);
}
