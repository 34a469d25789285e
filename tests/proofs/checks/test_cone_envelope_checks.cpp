// The cone-envelope checks (Sec. 4.1.1: Lemma 4.5, Theorem 4.6, Corollary 4.7's 1.23ε bound): they
// hold on a certified ellipse sample at ε ≤ 0.05, are hypothesis-unmet at ε > 0.05, and say
// `violated` on constructed counterexamples — a Σ̃ vertex pushed out past Σ_O, flow lines doctored
// to fall back across Σ_O, and f claimed ten times smaller (the cones' reach no longer covers the
// fibres and 3ε²f shrinks). The first-hit routine itself is tested against the geometry it
// encodes: the apex of a cone is on the fibre's line only for its own sample point, and λ* of a
// fibre is a point of some cone.
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/cone_envelope.h"
#include "flowcert/proofs/surfaces/rational_fibres.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "support/doctored_surface.h"

#include <catch2/catch.hpp>

#include <set>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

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

std::shared_ptr<const surfaces::Surface> ellipse() { return surfaces::make_surface("ellipse:a=2,b=1"); }

std::unique_ptr<SampleContext> sample_of(std::shared_ptr<const surfaces::Surface> surface, double eps) {
  return SampleContext::sample_surface(std::move(surface), eps, 0, options());
}

/// One sample shared by the tests that only read it (the envelope and Σ̃ are cached on it).
SampleContext& ellipse_005() {
  static std::unique_ptr<SampleContext> s = sample_of(ellipse(), 0.05);
  return *s;
}

}  // namespace

TEST_CASE("Lemma 4.5, Thm 4.6 and Cor. 4.7's cone part hold on the ellipse at ε ≤ 0.05", "[checks][cones]") {
  SampleContext& s = ellipse_005();
  REQUIRE(s.epsilon_rational() <= Rational(1, 20));
  const Verdict lem = run("lem-4.5", s);
  CHECK(lem.status == Status::Holds);
  CHECK(lem.measured["instances"].get<int>() == 2 * lem.measured["fibres"].get<int>());
  CHECK(lem.measured["flow_tight_outer"]["instances"].get<int>() > 0);
  CHECK(lem.measured["flow_tight_inner"]["instances"].get<int>() > 0);
  CHECK(lem.measured["lemma_4_4_route"]["instances_violated"].get<int>() == 0);
  // the proof's "bounded component" (docs/errata.md): lines from between Σ and Σ_O leave it
  CHECK(lem.measured["proof_component"]["lines_from_bounded_component"].get<int>() > 0);
  CHECK(lem.measured["proof_component"]["lines_leaving_it"].get<int>() > 0);
  const Verdict thm = run("thm-4.6", s);
  CHECK(thm.status == Status::Holds);
  CHECK(thm.measured["instances"].get<int>() > 0);
  CHECK(thm.measured["neighbourhood_in_tubular"]["instances"].get<int>() > 0);
  const Verdict cor = run("cor-4.7", s);
  CHECK(cor.status == Status::Holds);
  CHECK(cor.measured["cone_neighbourhood"]["instances"].get<int>() > 0);
  CHECK(cor.measured["cone_neighbourhood"]["instances_violated"].get<int>() == 0);
}

TEST_CASE("The first hit of a fibre is a point of a cone, and the fibre is certainly free of cones before it",
          "[checks][cones]") {
  SampleContext& s = ellipse_005();
  const ConeEnvelope& envelope = sample_cone_envelope(s);
  const Ival cos_theta = cos(cone_angle(s.epsilon_rational()));
  const auto& fibres = sample_envelope_fibres(s).fibres;
  REQUIRE(fibres.size() > 1000);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < fibres.size(); i += 97) {
    const EnvelopeFibre& e = fibres[i];
    REQUIRE(e.outer.kind == FirstHit::Kind::Hit);
    if (!e.outer.site) continue;
    // the hit point z = y + λ*n is on the cone of the reported site: ∠(n_p, z − p) = θ, ‖z − p‖ ≤ f(p) cos θ
    const SiteTruth& t = s.site_truth(*e.outer.site);
    const auto z_p = difference(along(e.fibre.y, e.outer.lambda, e.fibre.normal), to_ival(s.points().exact_point(*e.outer.site)));
    const Ival on_cone = sqr(dot(z_p, t.normal)) - sqr(cos_theta) * squared_norm(z_p);  // = 0 on the double cone
    CHECK(on_cone.contains(Rational(0)));
    CHECK(compare(dot(z_p, t.normal), Bound::Above, Ival(0)) == std::optional<bool>(true));  // the upper nappe
    CHECK(compare(squared_norm(z_p), Bound::AtMost, sqr(t.truth.feature_size * cos_theta)) == std::optional<bool>(true));
    // searching only up to half of λ* finds nothing
    const FirstHit before = envelope.first_hit_within(e.fibre, +1, (e.outer.lambda / Ival(2)).lower());
    CHECK(before.kind == FirstHit::Kind::None);
    ++checked;
  }
  CHECK(checked > 10);
}

TEST_CASE("The cone-envelope checks are hypothesis-unmet at ε > 0.05", "[checks][cones]") {
  auto s = sample_of(ellipse(), 0.1);
  REQUIRE(s->epsilon_rational() > Rational(1, 20));
  CHECK(run("lem-4.5", *s).status == Status::HypothesisUnmet);
  CHECK(run("thm-4.6", *s).status == Status::HypothesisUnmet);
  const Verdict cor = run("cor-4.7", *s);
  CHECK(cor.measured["cone_neighbourhood"].is_string());
}

TEST_CASE("Thm 4.6 says violated for a Σ̃ vertex pushed out past Σ_O", "[checks][cones][violated]") {
  SampleContext& s = ellipse_005();
  const auto inner = inner_by_truth(s);
  REQUIRE(inner);
  const topology::SimplicialComplex sigma = sample_reconstruction(s, *inner).surface;
  REQUIRE(sigma.count(1) > 0);
  const ConeEnvelope& envelope = sample_cone_envelope(s);
  InstanceTally real(Bound::AtMost);
  judge_output_in_cone_neighbourhood(sigma, envelope, real);
  CHECK(real.violated() == 0);
  CHECK(real.instances() > 0);
  // the first vertex that is not a sample point (an edge midpoint of the curve), scaled by 1 + 1/100
  // from the ellipse's centre: about 0.01 outward, a hundred times λ* there
  std::set<ExactPoint> sites;
  for (std::uint32_t i = 0; i < s.points().size(); ++i) sites.insert(s.points().exact_point(SiteId(i)));
  std::optional<std::uint32_t> moved;
  for (std::uint32_t v = 0; v < sigma.vertex_count() && !moved; ++v)
    if (!sites.count(sigma.position(topology::VertexId(v)))) moved = v;
  REQUIRE(moved);
  topology::ComplexBuilder builder;
  auto position = [&](topology::VertexId v) {
    ExactPoint x = sigma.position(v);
    if (v.value() == *moved)
      for (Rational& c : x) c *= Rational(101, 100);
    return x;
  };
  for (std::size_t k = 0; k < sigma.count(1); ++k) {
    const auto e = sigma.simplex(1, k);
    builder.add_simplex(std::vector<ExactPoint>{position(e[0]), position(e[1])});
  }
  InstanceTally doctored(Bound::AtMost);
  judge_output_in_cone_neighbourhood(builder.build(), envelope, doctored);
  CHECK(doctored.violated() >= 1);
}

TEST_CASE("Lemma 4.5 says violated when the traced flow lines fall back across Σ_O", "[checks][cones][violated]") {
  SampleContext& s = ellipse_005();
  // every traced line gets a first piece from its probe to the ellipse's centre (inside S)
  tamper_lemma_4_5_line([](FlowLine& line, const ExactPoint& x) {
    FlowPiece back;
    back.start = x;
    back.end = ExactPoint(x.size(), Rational(0));
    back.driver = ExactPoint{2 * x[0], 2 * x[1]};
    line.pieces.insert(line.pieces.begin(), back);
  });
  const Verdict v = run("lem-4.5", s);
  tamper_lemma_4_5_line({});
  CHECK(v.status == Status::Violated);
  CHECK(v.measured["flow_tight_outer"]["instances_violated"].get<int>() > 0);
  CHECK(v.measured["flow_tight_inner"]["instances_violated"].get<int>() == 0);  // the centre is deep inside
  CHECK(run("lem-4.5", s).status == Status::Holds);  // restored
}

TEST_CASE("Lemma 4.5 and Thm 4.6 say violated when f is claimed ten times smaller", "[checks][cones][violated]") {
  // reach f cos θ ten times shorter: fibres between sample points miss every cone within the reach,
  // and 3ε²f is ten times smaller
  test::Doctoring d;
  d.feature_scale = Rational(1, 10);
  auto s = sample_of(std::make_shared<test::DoctoredSurface>(ellipse(), d), 0.05);
  const Verdict lem = run("lem-4.5", *s);
  CHECK(lem.status == Status::Violated);
  CHECK(lem.witness.contains("first_hit"));
  const Verdict thm = run("thm-4.6", *s);
  CHECK(thm.status == Status::Violated);
  CHECK(thm.measured["neighbourhood_in_tubular"]["instances_violated"].get<int>() > 0);
}

TEST_CASE("Cor. 4.7's cone part says violated when A_P(x) names a far sample point", "[checks][cones][violated]") {
  // (f claimed smaller does not break it: Σ^O_M shrinks with the cones.) A doctored field whose
  // closest sites are replaced by the sites N/2 further on in the sample's order
  auto s = sample_of(ellipse(), 0.05);
  const std::uint32_t n = s->points().size();
  SampleDoctor::tamper_gradient(*s, [&s, n](const ExactPoint& x) {
    GeneralizedGradient g = s->kernel().generalized_gradient(x);
    for (SiteId& p : g.closest_sites) p = SiteId((p.value() + n / 2) % n);
    return g;
  });
  const Verdict cor = run("cor-4.7", *s);
  CHECK(cor.status == Status::Violated);
  CHECK(cor.measured["cone_neighbourhood"]["instances_violated"].get<int>() > 0);
}

TEST_CASE("Lemma 4.5 and Cor. 4.7's cone part hold on a sphere sample at ε ≤ 0.05 (R³)", "[checks][cones][3d]") {
  SampleOptions o = options();
  o.traced_lines = 4;
  auto s = SampleContext::sample_surface(surfaces::make_surface("sphere:r=1"), 0.05, 0, o);
  REQUIRE(s->epsilon_rational() <= Rational(1, 20));
  const Verdict lem = run("lem-4.5", *s);
  CHECK(lem.status == Status::Holds);
  CHECK(lem.measured["fibres"].get<int>() > 1000);
  CHECK(lem.measured["flow_tight_outer"]["instances"].get<int>() > 0);
  CHECK(lem.measured["flow_tight_inner"]["instances"].get<int>() > 0);
  const Verdict cor = run("cor-4.7", *s);
  CHECK(cor.measured["cone_neighbourhood"]["instances"].get<int>() > 0);
  CHECK(cor.measured["cone_neighbourhood"]["instances_violated"].get<int>() == 0);
}

TEST_CASE("On an exact circle sample the first hit agrees with the wedges solved as 2×2 linear systems", "[checks][cones]") {
  // 200 exact rational points of the unit circle, evenly spread (P ⊂ Σ exactly, f ≡ 1, n_p = p). In the plane a
  // cone is a wedge: the two segments p + t(cos θ·a ± sin θ·a⊥), 0 ≤ t ≤ cos θ, a = ±n_p. The fibre
  // y + λm (m = ±y) meets one where λm − t d = p − y: Cramer's rule, independent of the quadratic
  // the routine solves. Both enclose the same first hit, so the enclosures must overlap.
  PointSet circle(2, false, ArithmeticMode::ExactRational);
  for (int k = 0; k < 200; ++k) {  // rational points within 2⁻¹⁶ of the angles 2πk/200 + 0.013
    const auto p = surfaces::rational_unit_circle_point(0.013 + k * 0.031415926535897934);
    circle.add_exact({p[0], p[1]}, Rational(0));
  }
  auto s = SampleContext::from_points("exact circle", circle, surfaces::make_surface("circle:r=1"), options());
  REQUIRE(s->epsilon_rational() <= Rational(1, 20));
  const ConeEnvelope envelope(*s);
  const Ival theta = cone_angle(s->epsilon_rational()), c = cos(theta), sn = sin(theta);
  std::size_t compared = 0;
  for (int k = 0; k < 60; ++k) {
    const auto u = surfaces::rational_unit_circle_point(0.1 + k * 0.1047);
    const std::vector<Ival> y{Ival(u[0]), Ival(u[1])};
    const Fibre fibre = envelope.fibre_at(y);
    for (int side : {+1, -1}) {
      const FirstHit hit = envelope.first_hit(fibre, side);
      REQUIRE(hit.kind == FirstHit::Kind::Hit);
      std::optional<Rational> lo, hi;
      const std::vector<Ival> m{Ival(side) * y[0], Ival(side) * y[1]};
      for (std::uint32_t i = 0; i < s->points().size(); ++i) {
        const ExactPoint& p = s->points().exact_point(SiteId(i));
        const std::vector<Ival> a{Ival(side) * Ival(p[0]), Ival(side) * Ival(p[1])};
        for (int turn : {+1, -1}) {
          const std::vector<Ival> d{c * a[0] - Ival(turn) * sn * a[1], c * a[1] + Ival(turn) * sn * a[0]};
          const Ival r0 = Ival(p[0]) - y[0], r1 = Ival(p[1]) - y[1];
          const Ival det = m[0] * (Ival(0) - d[1]) + d[0] * m[1];
          if (det.contains(Rational(0))) continue;  // parallel (far sites only)
          const Ival lambda = (r0 * (Ival(0) - d[1]) + d[0] * r1) / det, t = (m[0] * r1 - m[1] * r0) / det;
          if (compare(lambda, Bound::Above, Ival(0)) != std::optional<bool>(true) ||
              compare(t, Bound::AtLeast, Ival(0)) != std::optional<bool>(true) ||
              compare(t, Bound::AtMost, c) != std::optional<bool>(true))
            continue;  // behind y, or off the segment (the near sites are all decided)
          if (!lo || lambda.lower() < *lo) lo = lambda.lower();
          if (!hi || lambda.upper() < *hi) hi = lambda.upper();
        }
      }
      REQUIRE(lo);
      CHECK(!(hit.lambda.upper() < *lo || *hi < hit.lambda.lower()));
      ++compared;
    }
  }
  CHECK(compared == 120);
}
