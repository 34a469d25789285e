// The Chapter 4 and 5 checks on local structures (Lemmas 4.2-4.4, 4.8-4.10, Cor. 4.7, Lemma 5.6,
// Cor. 5.11): verdicts on certified ellipse samples (ε ≤ 0.1, 0.05) and a sparse torus sample,
// and `violated` on constructed counterexamples (doctored f, normals, field, medial distance,
// patch triangle).
#include "proofs/checks/check.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 150;
  o.boundary_probes = 20;
  o.traced_lines = 8;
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
  s->tamper_gradient([&s](const ExactPoint& x) {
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
  auto s = sample_of(ellipse(), 0.1);
  s->tamper_gradient([&s](const ExactPoint& x) {
    GeneralizedGradient g = s->kernel().generalized_gradient(x);
    const ExactPoint p = s->points().exact_point(g.closest_sites[0]);
    g.driver = {x[0] - (p[1] - x[1]), x[1] + (p[0] - x[0])};
    g.vector = {2 * (x[0] - g.driver[0]), 2 * (x[1] - g.driver[1])};
    return g;
  });
  CHECK(run("lem-5.6", *s).status == Status::Violated);
}

TEST_CASE("Cor. 5.11 says violated when dist(y, M) is reported ten times too large", "[checks][chapter45][violated]") {
  auto s = sample_of(std::make_shared<FarMedialAxis>(), 0.1);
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
    t->tamper_stable_manifold(t->critical_points()[i].simplex, sm);
    break;
  }
  const Verdict v = run("lem-4.10", *t);
  CHECK(v.status == Status::Violated);
  CHECK(v.measured["patch_structure"]["instances_violated"].get<int>() > 0);
}
