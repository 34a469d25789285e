// Checks on exact samples (issue [3d-checks], item 6): P ⊂ Σ holds exactly, the torus's
// medial-sphere equality cases of Lemma 3.2 (1) are decided, and the equality cases of Lemma 4.8
// refute its strict inequality (docs/errata.md, lem-4.8) while the non-strict reading holds.
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/sample_context.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 200;
  o.boundary_probes = 40;
  o.traced_lines = 5;
  o.seed = 5;
  return o;
}

Verdict run(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  Verdict v = c->run(sample);
  INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " - " << v.detail);
  return v;
}

const Hypothesis& hypothesis_named(const Verdict& v, const std::string& prefix) {
  for (const Hypothesis& h : v.hypotheses)
    if (h.name.rfind(prefix, 0) == 0) return h;
  FAIL("no hypothesis " << prefix);
  return v.hypotheses.front();
}

/// The rationals of `points` rounded to their nearest doubles (what a double sample would hold).
PointSet rounded_copy(const PointSet& points) {
  PointSet out(points.dimension(), false, ArithmeticMode::DoubleInput);
  for (const surfaces::SamplePoint& p : surfaces::rounded_points(points))
    out.add_double(std::vector<double>(p.begin(), p.begin() + points.dimension()), 0);
  return out;
}

}  // namespace

TEST_CASE("an exact torus sample meets P ⊂ Σ exactly and decides Lemma 3.2 (1)'s medial-sphere cases",
          "[checks][exact]") {
  const std::shared_ptr<const Surface> torus = surfaces::make_surface("torus:R=2,r=0.7");
  auto exact = SampleContext::sample_surface(torus, 0.2, 0, options(), true);
  REQUIRE(exact->points().mode() == ArithmeticMode::ExactRational);
  REQUIRE(exact->label().find("exact") != std::string::npos);
  REQUIRE(exact->epsilon()->upper <= 0.2);
  const Verdict v = run("lem-3.2-1", *exact);
  const Hypothesis& on_surface = hypothesis_named(v, "P ⊂ Σ");
  REQUIRE(on_surface.met);
  REQUIRE(on_surface.name == "P ⊂ Σ (exact rationals)");
  REQUIRE(v.status == Status::Holds);
  // sample points on the circle where a medial ball touches Σ: on its sphere, decided exactly
  REQUIRE(v.measured.at("outside_medial_ball").at("decided_exactly").get<std::size_t>() > 0);
  REQUIRE(v.measured.at("outside_medial_ball").at("instances_undecided").get<std::size_t>() == 0);

  // The same points rounded to doubles: P ⊂ Σ only up to rounding, and the equality cases are
  // left to the enclosures (never decided by the rounding)
  auto rounded = SampleContext::from_points("rounded", rounded_copy(exact->points()), torus, options());
  const Verdict w = run("lem-3.2-1", *rounded);
  REQUIRE(hypothesis_named(w, "P ⊂ Σ").name == "P ⊂ Σ (up to rounding to doubles)");
  REQUIRE(w.measured.at("outside_medial_ball").at("decided_exactly").get<std::size_t>() == 0);
  REQUIRE(w.status != Status::Violated);

  // a point file of the same rationals (--exact-input) is certified the same way
  auto again = SampleContext::from_points("again", exact->points(), torus, options());
  REQUIRE(hypothesis_named(run("lem-3.2-1", *again), "P ⊂ Σ").name == "P ⊂ Σ (exact rationals)");
  REQUIRE(again->epsilon()->lower == exact->epsilon()->lower);
  REQUIRE(again->spacing()->delta_lower == exact->spacing()->delta_lower);
}

TEST_CASE("Lemma 4.8's strict inequality is refuted by exact points of a sphere, the non-strict one holds",
          "[checks][exact][errata]") {
  const std::shared_ptr<const Surface> sphere = surfaces::make_surface("sphere:r=1");
  // every pair of points of a sphere is an equality case: f(p) = 1 and the medial ball is the ball
  auto sample = SampleContext::from_points("exact sphere", surfaces::exact_sphere_points(1, 300, 3), sphere, options());
  const Verdict strict = run("lem-4.8", *sample);
  REQUIRE(strict.status == Status::Violated);
  REQUIRE(strict.measured.at("instances_violated").get<std::size_t>() ==
          strict.measured.at("instances").get<std::size_t>());
  REQUIRE(strict.witness.contains("p"));
  REQUIRE(strict.witness.contains("q"));
  const Verdict corrected = run("lem-4.8-corrected", *sample);
  REQUIRE(corrected.status == Status::Holds);
  REQUIRE(corrected.worst);
  REQUIRE(*corrected.worst == 1);

  // the corrected check can fail: f claimed twice its value puts q inside the claimed ball
  test::Doctoring doubled;
  doubled.feature_scale = 2;
  auto doctored = SampleContext::from_points(
      "exact sphere, f doctored", surfaces::exact_sphere_points(1, 300, 3),
      std::make_shared<test::DoctoredSurface>(sphere, doubled), options());
  REQUIRE(run("lem-4.8-corrected", *doctored).status == Status::Violated);
}

TEST_CASE("Lemma 4.8 on an exact torus sample: pairs on a common meridian are its equality cases",
          "[checks][exact][errata]") {
  auto sample = SampleContext::sample_surface(surfaces::make_surface("torus:R=2,r=0.7"), 0.3, 0, options(), true);
  const Verdict strict = run("lem-4.8", *sample);
  REQUIRE(strict.status == Status::Violated);
  // the witness pair lies in one meridian half-plane (p₁q₂ = p₂q₁, same side of the axis), where
  // the circle of radius r = f through p and q is the medial ball's: the value is exactly 1
  std::vector<Rational> p, q;
  for (const auto& c : strict.witness.at("p").at("point")) p.emplace_back(c.get<std::string>());
  for (const auto& c : strict.witness.at("q").at("point")) q.emplace_back(c.get<std::string>());
  for (Rational& c : p) c.canonicalize();
  for (Rational& c : q) c.canonicalize();
  REQUIRE(p[0] * q[1] == p[1] * q[0]);
  REQUIRE(sgn(p[0] * q[0] + p[1] * q[1]) > 0);
  const Verdict corrected = run("lem-4.8-corrected", *sample);
  REQUIRE(corrected.status == Status::Holds);
  REQUIRE(*corrected.worst == 1);
}
