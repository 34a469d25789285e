// Theorem checks (issue [ch3-checks]): each check holds on certified samples where the thesis
// claims it, says `violated` on a constructed counterexample (tampered critical points or a
// doctored ground truth), `hypothesis-unmet` on a sample too sparse or off Σ, and `degenerate`
// on cocircular input.
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/suite.h"
#include "flowcert/proofs/checks/verdict_from_json.h"
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/pole_classifier.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <set>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;
using flowcert::test::Doctoring;

namespace {

SampleOptions test_options() {
  SampleOptions o;
  o.probes = 300;
  o.boundary_probes = 120;
  o.traced_lines = 15;
  o.seed = 7;
  return o;
}

std::shared_ptr<const Surface> ellipse() { return surfaces::make_surface("ellipse:a=2,b=1"); }

std::unique_ptr<SampleContext> sample_of(std::shared_ptr<const Surface> s, double eps) {
  return SampleContext::sample_surface(std::move(s), eps, 0, test_options());
}

Verdict run(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  Verdict v = c->run(sample);
  INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " - " << v.detail);
  return v;
}

Status status_of(const std::string& id, SampleContext& sample) {
  const Verdict v = run(id, sample);
  UNSCOPED_INFO(id << ": " << to_string(v.status) << " (" << v.detail << ")");
  return v.status;
}

ExactPoint exact(const std::vector<double>& x) { return ExactPoint(x.begin(), x.end()); }

double mid(const Ival& x) { return 0.5 * surfaces::lower_double(x) + 0.5 * surfaces::upper_double(x); }

/// Sample point 0's outward normal and f, as doubles (for constructing tampered points).
struct Frame {
  std::vector<double> p, n;
  double f;
};
Frame frame(SampleContext& s, SiteId p) {
  const SiteTruth& t = s.site_truth(p);
  Frame fr;
  for (int a = 0; a < s.points().dimension(); ++a) {
    fr.p.push_back(s.points().approx(p, a));
    fr.n.push_back(mid(t.normal[a]));
  }
  fr.f = mid(t.truth.feature_size);
  return fr;
}

SiteId farthest_site(SampleContext& s, SiteId from) {
  SiteId best = from;
  double d = -1;
  for (std::uint32_t i = 0; i < s.points().size(); ++i) {
    double e = 0;
    for (int a = 0; a < s.points().dimension(); ++a)
      e += std::pow(s.points().approx(SiteId(i), a) - s.points().approx(from, a), 2);
    if (e > d) d = e, best = SiteId(i);
  }
  return best;
}

/// The real critical points plus one tampered critical point.
void add_tampered(SampleContext& s, const ExactPoint& location, std::vector<SiteId> sites) {
  std::vector<CriticalPoint> list = s.critical_points();
  CriticalPoint c;
  c.simplex = Simplex(sites);
  c.index = c.simplex.dimension();
  c.location = location;
  list.push_back(c);
  SampleDoctor::tamper_critical_points(s, std::move(list));
}

std::unique_ptr<SampleContext> doctored(const Doctoring& d, double eps = 0.1) {
  return sample_of(std::make_shared<test::DoctoredSurface>(ellipse(), d), eps);
}

}  // namespace

TEST_CASE("the registry lists every check once, with thesis ids", "[checks]") {
  std::set<std::string> ids;
  for (const Check& c : registry()) {
    REQUIRE(ids.insert(c.id).second);
    REQUIRE((c.id.rfind("lem-", 0) == 0 || c.id.rfind("thm-", 0) == 0 || c.id.rfind("cor-", 0) == 0 ||
             c.id.rfind("prop-", 0) == 0));
    REQUIRE(!c.statement.empty());
    REQUIRE(find_check(c.id) == &c);
  }
  for (const char* id : {"prop-2.1", "thm-2.3", "lem-2.6", "lem-2.7", "lem-2.8", "cor-2.10", "thm-2.11", "prop-2.14",
                         "lem-3.1", "lem-3.2-1", "thm-3.3", "cor-3.4", "lem-3.5", "cor-3.6", "lem-3.7", "lem-3.8",
                         "cor-3.9", "lem-3.10", "cor-3.11", "thm-3.12", "lem-3.16", "lem-3.17", "thm-4.1", "thm-4.19"})
    REQUIRE(ids.count(id) == 1);
  REQUIRE(find_check("thm-9.9") == nullptr);
}

TEST_CASE("certified comparisons decide only what the enclosures decide", "[checks][verdict]") {
  REQUIRE(compare(Ival(1), Bound::AtMost, Ival(1)) == std::optional<bool>(true));
  REQUIRE(compare(Ival(1), Bound::Below, Ival(1)) == std::optional<bool>(false));
  REQUIRE(compare(Ival(2), Bound::AtLeast, Ival(3)) == std::optional<bool>(false));
  REQUIRE(!compare(Ival(Rational(0), Rational(2)), Bound::AtMost, Ival(1)).has_value());
  InstanceTally t(Bound::AtMost);
  t.record(Ival(Rational(0), Rational(2)), Ival(1), nlohmann::json("undecided"));
  Verdict v;
  t.finish(v);
  REQUIRE(v.status == Status::Inconclusive);
  t.record(Ival(3), Ival(1), nlohmann::json("counterexample"));
  t.finish(v);
  REQUIRE(v.status == Status::Violated);
  REQUIRE(v.witness == nlohmann::json("counterexample"));
  REQUIRE(*v.worst >= 3);
  v.hypotheses.push_back({"ε ≤ 1/5", "", "0.3", false});
  t.finish(v);
  REQUIRE(v.status == Status::HypothesisUnmet);
}

TEST_CASE("a verdict read back from its JSON is the verdict, margin recomputed", "[checks][verdict]") {
  for (Bound direction : {Bound::AtMost, Bound::Below, Bound::AtLeast, Bound::Above})
    for (Status status : {Status::Holds, Status::Violated, Status::HypothesisUnmet, Status::Degenerate,
                          Status::Inconclusive}) {
      Verdict v;
      v.id = "thm-3.3", v.reference = "Theorem 3.3", v.statement = "s(c) <= eps^2 f(c^)";
      v.sample = "ellipse:a=2,b=1 eps<=0.2 seed 1", v.quantity = "max s/f", v.detail = "why";
      v.hypotheses = {{"ε ≤ 1/5", "epsilon_upper <= 0.2", "0.19", true}, {"P ⊂ Σ", "exact", "no", false}};
      v.direction = direction, v.status = status;
      v.worst = 0.1, v.bound = 0.3;
      v.measured = {{"sample", {{"epsilon_upper", 0.19}}}};
      v.witness = {{"critical_point", 4}};
      nlohmann::json j = to_json(v);
      j["margin"] = 99;  // not read: recomputed from worst and bound
      const Verdict back = verdict_from_json(nlohmann::json::parse(j.dump()), "test");
      REQUIRE(to_json(back) == to_json(v));
      REQUIRE(back.margin() == v.margin());
    }
  Verdict absent;
  absent.id = absent.reference = absent.statement = absent.sample = "x";
  const Verdict back = verdict_from_json(to_json(absent), "test");
  REQUIRE(!back.worst);
  REQUIRE(!back.margin());
  nlohmann::json bad = to_json(absent);
  bad["status"] = "fine";
  REQUIRE_THROWS_AS(verdict_from_json(bad, "test"), InputError);
  bad = to_json(absent);
  bad["worst"] = "0.1";
  REQUIRE_THROWS_AS(verdict_from_json(bad, "test"), InputError);
  bad.erase("worst");
  REQUIRE_THROWS_AS(verdict_from_json(bad, "test"), InputError);
}

TEST_CASE("every check holds on a certified ellipse sample, except the refuted statements", "[checks]") {
  auto s = sample_of(ellipse(), 0.1);
  REQUIRE(s->epsilon()->upper <= 0.1);
  for (const Check& c : registry()) {
    const Verdict v = c.run(*s);
    INFO(c.id << ": " << to_string(v.status) << " - " << v.detail);
    if (c.id == "thm-6.11" || c.id == "thm-6.15" || c.id == "lem-2.18" || c.id == "lem-6.9" || c.id == "lem-6.10" ||
        c.id == "lem-6.14" ||  // R³ only (test_wrap_surfaces.cpp, test_wrap_chapter6_checks.cpp, test_stable_3_checks.cpp,
        c.id == "lem-4.9" || c.id == "lem-4.10" ||  // test_chapter45_checks.cpp)
        c.id == "thm-4.1" || c.id == "thm-4.19" ||  // R³, and ε < 0.01 (test_reconstruction_checks.cpp)
        c.id == "lem-4.3" || c.id == "lem-4.4" ||   // ε ≤ 0.05 (test_chapter45_checks.cpp,
        c.id == "lem-4.5" || c.id == "thm-4.6") {  // test_cone_envelope_checks.cpp)
      REQUIRE(v.status == Status::HypothesisUnmet);
      continue;
    }
    REQUIRE(v.hypotheses_met());
    if (c.id == "lem-3.2-2" || c.id == "thm-3.12" || c.id == "thm-2.11" || c.id == "lem-5.2")
      REQUIRE(v.status == Status::Violated);  // docs/errata.md
    else
      REQUIRE(v.status == Status::Holds);
  }
  // the readings errata.md proposes hold on the same sample
  const Verdict part2 = run("lem-3.2-2", *s);
  REQUIRE(part2.measured["proof_reading"]["worst"].get<double>() <= 1);
  const Verdict classification = run("thm-3.12", *s);
  REQUIRE(classification.measured["surface_reading"]["instances"].get<std::size_t>() > 0);
  REQUIRE(classification.measured["surface_reading"]["violations"].get<std::size_t>() == 0);
}

TEST_CASE("separation and classification checks hold on a torus sample", "[checks][3d]") {
  auto s = sample_of(surfaces::make_surface("torus:R=2,r=0.7"), 0.2);
  for (const char* id : {"thm-3.3", "cor-3.4", "lem-3.7", "cor-3.9", "lem-3.10", "cor-3.11", "lem-3.16", "lem-3.17"})
    CHECK(status_of(id, *s) == (std::string(id) == "lem-3.17" ? Status::HypothesisUnmet : Status::Holds));
  const Verdict v = run("cor-3.4", *s);
  REQUIRE(v.measured["classes"]["surface"].get<std::size_t>() > 0);
  REQUIRE(v.measured["classes"]["inner-medial"].get<std::size_t>() > 0);
  REQUIRE(v.measured["classes"]["outer-medial"].get<std::size_t>() > 0);
  // the pole classifier agrees with the ground truth on every critical point
  const PoleClassification pc = classify_by_poles(*s);
  const auto& truth = s->critical_truth();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].kind == CriticalClass::Surface) REQUIRE(pc.labels[i] == PoleLabel::Surface);
    if (is_medial(truth[i].kind)) REQUIRE(pc.labels[i] == PoleLabel::Medial);
  }
}

TEST_CASE("separation checks say violated at a tampered critical point inside the band", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  const Frame fr = frame(*s, SiteId(0));
  // halfway between the surface and the medial axis: s = f/2, well inside ε²f ≤ s ≤ µ − 2ε²f
  add_tampered(*s, exact({fr.p[0] - 0.5 * fr.f * fr.n[0], fr.p[1] - 0.5 * fr.f * fr.n[1]}), {SiteId(0), SiteId(1)});
  REQUIRE(status_of("thm-3.3", *s) == Status::Violated);
  const Verdict v = run("cor-3.4", *s);
  REQUIRE(v.status == Status::Violated);
  REQUIRE(v.witness["critical_point"].get<std::size_t>() == s->critical_points().size() - 1);
}

TEST_CASE("Lemma 3.1 says violated at a tampered critical point with µ = ∞", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  add_tampered(*s, exact({10, 10}), {SiteId(0), SiteId(1)});
  REQUIRE(status_of("lem-3.1", *s) == Status::Violated);
}

TEST_CASE("Lemma 3.2 (1), (3) say violated when A_P(x) holds a far site", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  const Frame fr = frame(*s, SiteId(0));
  add_tampered(*s, exact({fr.p[0] - 0.05 * fr.f * fr.n[0], fr.p[1] - 0.05 * fr.f * fr.n[1]}),
               {SiteId(0), farthest_site(*s, SiteId(0))});
  REQUIRE(status_of("lem-3.2-1", *s) == Status::Violated);
  REQUIRE(status_of("lem-3.2-3", *s) == Status::Violated);
}

TEST_CASE("Lemma 3.5 says violated at a point of V_p along the tangent", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  const Frame fr = frame(*s, SiteId(0));
  add_tampered(*s, exact({fr.p[0] - 0.5 * fr.f * fr.n[1], fr.p[1] + 0.5 * fr.f * fr.n[0]}), {SiteId(0), SiteId(1)});
  REQUIRE(status_of("lem-3.5", *s) == Status::Violated);
}

TEST_CASE("Lemma 3.7 says violated at the centre of the ball with diameter p p-", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  const SiteId p(0);
  REQUIRE(s->poles(p).negative_pole.has_value());
  ExactPoint c = s->points().exact_point(p);
  for (std::size_t a = 0; a < c.size(); ++a) c[a] = (c[a] + (*s->poles(p).negative_pole)[a]) / 2;
  add_tampered(*s, c, {p, SiteId(1)});
  REQUIRE(status_of("lem-3.7", *s) == Status::Violated);
}

TEST_CASE("Lemma 3.8 says violated at a surface critical point far from p", "[checks][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  const SiteId far = farthest_site(*s, SiteId(0));
  add_tampered(*s, s->points().exact_point(far), {SiteId(0), far});
  REQUIRE(status_of("lem-3.8", *s) == Status::Violated);
}

TEST_CASE("pole and boundary checks say violated on doctored ground truth", "[checks][violated]") {
  Doctoring normals;
  normals.swap_normal_axes = true;
  REQUIRE(status_of("cor-3.6", *doctored(normals)) == Status::Violated);

  Doctoring everything_surface;  // f × 1000: medial-axis critical points pass as surface ones
  everything_surface.feature_scale = 1000;
  REQUIRE(status_of("cor-3.9", *doctored(everything_surface)) == Status::Violated);

  Doctoring double_f;  // f × 2: medial-axis critical points are closer than (1 − 2ε²)f to p
  double_f.feature_scale = 2;
  REQUIRE(status_of("lem-3.10", *doctored(double_f)) == Status::Violated);

  Doctoring everything_medial;  // f / 10 and m = 0: surface critical points pass as medial ones
  everything_medial.feature_scale = Rational(1, 10);
  everything_medial.zero_medial_distance = true;
  REQUIRE(status_of("cor-3.11", *doctored(everything_medial)) == Status::Violated);

  Doctoring reflected;  // x̌ reflected through x: v_P points away from it
  reflected.reflect_centre = true;
  REQUIRE(status_of("lem-3.16", *doctored(reflected)) == Status::Violated);

  Doctoring growing;  // f grows with depth: S_δ shrinks inward and flow lines leave it
  growing.feature_growth = 100;
  REQUIRE(status_of("lem-3.17", *doctored(growing)) == Status::Violated);
}

TEST_CASE("a sample too sparse for a hypothesis gives hypothesis-unmet, not violated", "[checks][hypotheses]") {
  auto s = sample_of(ellipse(), 0.45);
  REQUIRE(s->epsilon()->upper > 0.2);
  for (const char* id : {"cor-3.9", "cor-3.11", "thm-3.12", "lem-3.17"}) {
    const Verdict v = run(id, *s);
    INFO(id << ": " << v.detail);
    REQUIRE(v.status == Status::HypothesisUnmet);
    REQUIRE(!v.hypotheses_met());
  }
  // the separation theorem only needs ε < 1/√3
  REQUIRE(status_of("thm-3.3", *s) == Status::Holds);
}

TEST_CASE("points off the surface fail the P ⊂ Σ hypothesis — no surface, no ground truth", "[checks][hypotheses]") {
  auto real = sample_of(ellipse(), 0.1);
  PointSet noisy(2, false, ArithmeticMode::DoubleInput);
  for (std::uint32_t i = 0; i < real->points().size(); ++i) {
    const Frame fr = frame(*real, SiteId(i));
    const double out = (i % 2 ? 1 : -1) * 1e-3 * fr.f;
    noisy.add_double({fr.p[0] + out * fr.n[0], fr.p[1] + out * fr.n[1]}, 0);
  }
  auto s = SampleContext::from_points("noisy ellipse", noisy, ellipse(), test_options());
  REQUIRE(status_of("thm-3.3", *s) == Status::HypothesisUnmet);
  REQUIRE(status_of("cor-3.4", *s) == Status::HypothesisUnmet);

  auto bare = SampleContext::from_points("no surface", real->points(), nullptr, test_options());
  REQUIRE(status_of("lem-3.7", *bare) == Status::Holds);  // needs no ground truth
  REQUIRE(status_of("thm-3.3", *bare) == Status::HypothesisUnmet);
}

TEST_CASE("cocircular input gives degenerate, with the offending simplices", "[checks][degenerate]") {
  PointSet circle = surfaces::exact_circle_points(Rational(1), 24, 3);
  auto s = SampleContext::from_points("exact circle", circle, surfaces::make_surface("circle:r=1"), test_options());
  REQUIRE(!s->analysis().general_position());
  // prop-6.1 has two general-position hypotheses (h_P's and h_P1's), both failing here: still
  // degenerate (fuzz_theorem_check found it hypothesis-unmet)
  for (const char* id : {"thm-3.3", "lem-3.7", "prop-6.1"}) {
    const Verdict v = run(id, *s);
    REQUIRE(v.status == Status::Degenerate);
    REQUIRE(v.witness["degeneracies"].get<std::size_t>() > 0);
    REQUIRE(!v.witness["first"][0]["simplex"].empty());
  }
}

TEST_CASE("Lemma 3.5 and Corollary 3.6 need eps <= 1/2 for their arcsin bound", "[checks][hostile]") {
  // Four points of the unit circle: certified ε(P) > 1/2, where arcsin(ε/(1−ε)) is undefined
  // (fuzz_theorem_check found the check throwing an interval domain error here).
  PointSet sparse(2, false, ArithmeticMode::DoubleInput);
  for (const auto& p : std::vector<std::vector<double>>{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}) sparse.add_double(p, 0.0);
  auto s = SampleContext::from_points("four circle points", sparse, surfaces::make_surface("circle:r=1"), test_options());
  REQUIRE(s->epsilon_rational() > Rational(1, 2));
  for (const char* id : {"lem-3.5", "cor-3.6"}) {
    INFO(id);
    const Verdict v = run(id, *s);
    REQUIRE(v.status == Status::HypothesisUnmet);
    REQUIRE(!v.hypotheses.empty());
    REQUIRE(v.hypotheses.back().name.find("1/2") != std::string::npos);
    REQUIRE(!v.hypotheses.back().met);
  }
}

TEST_CASE("Lemma 3.1: a saddle no farther from Sigma than the sample's rounding is undecided, not a violation",
          "[checks][ch3]") {
  // Two ellipse points 2e-9 apart, pushed 2e-13 and 1e-13 outward (P ⊂ Σ up to 2^-40): the saddle
  // at their midpoint lies outside S (µ = ∞), 1.5e-13 from Σ — closer than the farthest sample
  // point, so the exact sample these doubles stand for may have it on Σ (fuzz_theorem_check
  // found lem-3.1 "violated" by such a pair).
  const auto on_ellipse = [](double t, double push) {
    const double x = 2 * std::cos(t), y = std::sin(t), nx = x / 4, ny = y, norm = std::hypot(nx, ny);
    return std::vector<double>{x + push * nx / norm, y + push * ny / norm};
  };
  PointSet points(2, false, ArithmeticMode::DoubleInput);
  for (const auto& p : {on_ellipse(1.0, 2e-13), on_ellipse(1.0 + 1e-9, 1e-13), on_ellipse(3.0, 0), on_ellipse(4.5, 0)})
    points.add_double(p, 0.0);
  auto s = SampleContext::from_points("a close pair just outside", points, ellipse(), test_options());
  const Verdict v = run("lem-3.1", *s);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.status != Status::Violated);
  REQUIRE(v.measured["critical_points_with_infinite_mu"]["instances_undecided"].get<int>() >= 1);
}

TEST_CASE("a check whose certified arithmetic leaves its domain is inconclusive, not a crash", "[checks][hostile]") {
  Check throwing = *find_check("thm-3.3");
  throwing.run = [](SampleContext&) -> Verdict { throw certified::IntervalDomainError("asin of an interval leaving [-1, 1]"); };
  auto s = SampleContext::from_points("eight circle points", surfaces::exact_circle_points(Rational(1), 8, 3),
                                      surfaces::make_surface("circle:r=1"), test_options());
  const std::vector<Verdict> verdicts = run_checks(*s, {&throwing});
  REQUIRE(verdicts.size() == 1);
  REQUIRE(verdicts[0].status == Status::Inconclusive);
  REQUIRE(verdicts[0].detail.find("asin") != std::string::npos);
}

// ---- Chapter 2 ---------------------------------------------------------------------------------

namespace {

/// The kernel's field with one deliberate error, for the Chapter 2 counterexamples.
std::function<GeneralizedGradient(const ExactPoint&)> doctored_field(SampleContext& s,
                                                                     std::function<void(GeneralizedGradient&, const ExactPoint&)> edit) {
  return [&s, edit](const ExactPoint& x) {
    GeneralizedGradient g = s.kernel().generalized_gradient(x);
    edit(g, x);
    return g;
  };
}

}  // namespace

TEST_CASE("Chapter 2 checks hold on planar and 3D samples, except the refuted modulus", "[checks][chapter2]") {
  for (const char* spec : {"ellipse:a=2,b=1", "torus:R=2,r=0.7"}) {
    auto s = sample_of(surfaces::make_surface(spec), 0.2);
    for (const char* id : {"prop-2.1", "thm-2.3", "lem-2.6", "lem-2.7", "lem-2.8", "cor-2.10"})
      CHECK(status_of(id, *s) == Status::Holds);
    // the proof of Theorem 2.11 claims e^t; points of one Voronoi cell separate like e^{2t}
    const Verdict v = run("thm-2.11", *s);
    CHECK(v.status == Status::Violated);
    CHECK(v.measured["doubled_exponent"]["instances_violated"].get<std::size_t>() == 0);
    // planar Inflow; in R³ within the budget (tests/proofs/checks/test_stable_3_checks.cpp), beyond it said so
    const bool within = s->points().dimension() == 2 || s->points().size() <= kSpatialFlowComplexBudget;
    CHECK(status_of("prop-2.14", *s) == (within ? Status::Holds : Status::HypothesisUnmet));
  }
}

TEST_CASE("Chapter 2 checks say violated on a doctored vector field", "[checks][chapter2][violated]") {
  auto s = sample_of(ellipse(), 0.2);
  auto expect_violated = [&](const char* id, std::function<void(GeneralizedGradient&, const ExactPoint&)> edit) {
    auto fresh = SampleContext::from_points("doctored field", s->points(), nullptr, test_options());
    SampleDoctor::tamper_gradient(*fresh, doctored_field(*fresh, edit));
    CHECK(status_of(id, *fresh) == Status::Violated);
  };
  // the driver drifts with x inside one Voronoi face
  expect_violated("prop-2.1", [](GeneralizedGradient& g, const ExactPoint& x) { g.driver[0] += x[0] / (1 << 30); });
  // v_Q rotated by 90°: no longer the steepest-ascent direction
  expect_violated("thm-2.3", [](GeneralizedGradient& g, const ExactPoint&) { g.vector = {-g.vector[1], g.vector[0]}; });
  // v_Q doubled: the flow formula misses the traced piece ends
  expect_violated("lem-2.6", [](GeneralizedGradient& g, const ExactPoint&) { for (auto& c : g.vector) c *= 2; });
  // v_Q tripled: 6-semi-Lipschitz in a Voronoi cell
  expect_violated("lem-2.7", [](GeneralizedGradient& g, const ExactPoint&) { for (auto& c : g.vector) c *= 3; });
  // v_Q × 100 exceeds 2(∆ + dist(x, Q))
  expect_violated("lem-2.8", [](GeneralizedGradient& g, const ExactPoint&) { for (auto& c : g.vector) c *= 100; });
  // h_Q shifted by a function of x: the energy identity fails
  expect_violated("cor-2.10", [](GeneralizedGradient& g, const ExactPoint& x) { g.h += x[0] * x[0] / 7; });
}

TEST_CASE("Proposition 2.14 says violated when Inflow's output is swapped between maxima", "[checks][chapter2][violated]") {
  auto s = sample_of(ellipse(), 0.1);
  std::vector<Simplex> maxima;
  for (const CriticalPoint& c : s->critical_points())
    if (c.index == 2) maxima.push_back(c.simplex);
  REQUIRE(maxima.size() >= 2);
  REQUIRE(status_of("prop-2.14", *s) == Status::Holds);
  StableManifold2 other = s->stable_manifold(maxima[1]);
  REQUIRE(!other.triangles.empty());
  other.critical = maxima[0];
  SampleDoctor::tamper_stable_manifold(*s, maxima[0], other);
  REQUIRE(status_of("prop-2.14", *s) == Status::Violated);
}

TEST_CASE("Chapter 2 checks hold on weighted random sites — Chapter 3 ones need unweighted samples", "[checks][chapter2][weighted]") {
  for (int n : {2, 3}) {
    const std::uint64_t seed = 11 + n;
    INFO("dimension " << n << ", seed " << seed);
    auto s = SampleContext::from_points("weighted cube", random_cube_points(300, n, seed, 0.05), nullptr, test_options());
    REQUIRE(s->points().weighted());
    for (const char* id : {"prop-2.1", "thm-2.3", "lem-2.6", "lem-2.7", "lem-2.8", "cor-2.10"})
      CHECK(status_of(id, *s) == Status::Holds);
    CHECK(status_of("prop-2.14", *s) == Status::Holds);  // Inflow: weighted or not, planar and 3D
    CHECK(status_of("lem-3.7", *s) == Status::HypothesisUnmet);    // Chapter 3: unweighted P
  }
}

TEST_CASE("Chapter 2 checks report degenerate on a cocircular grid", "[checks][chapter2][degenerate]") {
  auto s = SampleContext::from_points("grid", integer_grid_points(6), nullptr, test_options());
  REQUIRE(!s->analysis().general_position());
  const Verdict v = run("prop-2.1", *s);
  REQUIRE(v.status == Status::Degenerate);
  REQUIRE(v.witness["first"][0]["assumption"] == "1.3");
  // statements without critical points still run on degenerate input
  REQUIRE(status_of("lem-2.7", *s) == Status::Holds);
}

// ---- Corrected statements (docs/errata.md): each encoded beside the printed one -----------------

TEST_CASE("corrected statements hold where the printed ones are violated", "[checks][corrected]") {
  auto s = sample_of(ellipse(), 0.1);
  for (const char* id : {"thm-2.11", "lem-3.2-2", "thm-3.12", "lem-5.2"}) {
    const std::string corrected = std::string(id) + "-corrected";
    const Check* printed_check = find_check(id);
    const Check* corrected_check = find_check(corrected);
    REQUIRE(corrected_check != nullptr);
    // listed right after the printed statement
    REQUIRE(corrected_check == printed_check + 1);
    REQUIRE(corrected_check->lines == printed_check->lines);
    CHECK(status_of(id, *s) == Status::Violated);
    const Verdict v = run(corrected, *s);
    CHECK(v.status == Status::Holds);
    CHECK(v.hypotheses_met());
  }
  // the exact same-piece shortcut is what decides Theorem 2.11's equality cases
  const Verdict modulus = run("thm-2.11-corrected", *s);
  CHECK(modulus.worst.value() == 1);
}

TEST_CASE("corrected statements say violated on constructed counterexamples", "[checks][corrected][violated]") {
  SECTION("Theorem 3.12, classes swapped: surface critical points passed off as medial") {
    Doctoring everything_medial;
    everything_medial.feature_scale = Rational(1, 10);
    everything_medial.zero_medial_distance = true;
    REQUIRE(status_of("thm-3.12-corrected", *doctored(everything_medial)) == Status::Violated);
  }
  SECTION("Lemma 3.2 (2) centred at x-hat: f shrunk tenfold shrinks the ball") {
    Doctoring small_f;
    small_f.feature_scale = Rational(1, 10);
    REQUIRE(status_of("lem-3.2-2-corrected", *doctored(small_f)) == Status::Violated);
  }
  SECTION("Theorem 2.11 with e^{2t}: the second line of each pair pushed off twice as far") {
    auto s = sample_of(ellipse(), 0.1);
    tamper_theorem_2_11_line([](FlowLine& line) {
      if (line.pieces.empty()) return;
      FlowPiece& first = line.pieces[0];
      for (std::size_t a = 0; a < first.start.size(); ++a)
        first.start[a] = first.driver[a] + 2 * (first.start[a] - first.driver[a]);
    });
    const Status doctored_status = status_of("thm-2.11-corrected", *s);
    tamper_theorem_2_11_line({});
    REQUIRE(doctored_status == Status::Violated);
    auto clean = sample_of(ellipse(), 0.1);
    REQUIRE(status_of("thm-2.11-corrected", *clean) == Status::Holds);
  }
  SECTION("Lemma 5.2 off the core: a zero of v_P at probes off the core") {
    auto s = sample_of(ellipse(), 0.1);
    auto fresh = SampleContext::from_points("doctored field", s->points(), ellipse(), test_options());
    SampleDoctor::tamper_gradient(*fresh, [&fresh](const ExactPoint& x) {
      GeneralizedGradient g = fresh->kernel().generalized_gradient(x);
      for (auto& c : g.vector) c = 0;
      return g;
    });
    REQUIRE(status_of("lem-5.2-corrected", *fresh) == Status::Violated);
  }
}
