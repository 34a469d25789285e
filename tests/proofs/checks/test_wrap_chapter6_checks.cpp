// The Chapter 6 checks beyond Wrap's output (prop-6.1, lem-6.3, lem-6.7, lem-6.14): each holds
// (or is honestly refuted) on a certified sample and says `violated` on a constructed
// counterexample (a tamper hook, as for lem-6.4 in test_wrap_surfaces.cpp).
#include "flowcert/algorithms/wrap/wrap_unstable.h"
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "support/doctored_surface.h"
#include "support/wrap_checks.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

namespace {

SampleOptions options() { return flowcert::test::wrap_options(); }

Verdict run(const std::string& id, SampleContext& sample) { return flowcert::test::run_wrap_check(id, sample); }

std::unique_ptr<SampleContext> ellipse(double eps) {
  return SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), eps, 0, options());
}

}  // namespace

TEST_CASE("prop-6.1: surface critical points of h_Q and h_Q1 agree — violated when doctored", "[wrap]") {
  auto sample = ellipse(0.05);
  const Verdict v = run("prop-6.1", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured["critical_of_both"].get<std::size_t>() >= sample->points().size());
  REQUIRE(v.measured["critical_of_h_Q1_only"].get<std::size_t>() > 0);  // the sphere's and those between Σ and Σ0
  // h_Q1 loses P's critical edges: each is a surface critical point of h_Q only.
  tamper_prop_6_1_critical([](std::vector<Simplex>& critical) {
    critical.erase(std::remove_if(critical.begin(), critical.end(), [](const Simplex& s) { return s.dimension() == 1; }),
                   critical.end());
  });
  const Verdict doctored = run("prop-6.1", *sample);
  tamper_prop_6_1_critical({});
  REQUIRE(doctored.status == Status::Violated);
  REQUIRE(doctored.witness["critical_of"] == "h_Q only");
}

TEST_CASE("lem-6.3: cos ∠(c − x, x − x̂) ≥ 1 − δ − 6ε at ∂Σ_δ — violated when doctored", "[wrap]") {
  auto sample = ellipse(0.05);
  const Verdict v = run("lem-6.3", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.measured["instances"].get<std::size_t>() > 100);
  // Probes outside conv P (a convex curve) are instances of Del P1, with the sphere of Sec. 6.2.
  REQUIRE(v.measured["in_del_p1"]["instances"].get<std::size_t>() > 100);
  // Holds: errata lem-6.3-min and lem-6.3-final refute the proof's minimisation, not the statement;
  // on this sample (certified ε ≤ 0.041 < 1/10) every instance has cos α − (1 − δ − 6ε) ≥ 0.24
  // (docs/checks.md), far from the bound, so a violated verdict would be a regression.
  REQUIRE(v.status == Status::Holds);
  // The "circumcentre" moved to x + ρ(u + 3w), u = (x − x̂)/|x − x̂|, w ⊥ u: same side, cos α = 1/√10.
  tamper_lemma_6_3_centre([](const ExactPoint&, const ExactPoint& x, const ExactPoint& xhat) {
    const double u0 = Rational(x[0] - xhat[0]).get_d(), u1 = Rational(x[1] - xhat[1]).get_d();
    const double rho = 0.1;  // ρ = |x − x̂|/10 with u unnormalised
    ExactPoint c(x);
    c[0] += Rational(rho * (u0 - 3 * u1));
    c[1] += Rational(rho * (u1 + 3 * u0));
    return c;
  });
  const Verdict doctored = run("lem-6.3", *sample);
  tamper_lemma_6_3_centre({});
  REQUIRE(doctored.status == Status::Violated);
}

TEST_CASE("lem-6.7: simplices whose dual meets Σ_{1/2} lie in Σ_{5ε²/2} — violated when doctored", "[wrap]") {
  auto sample = ellipse(0.05);
  const Verdict v = run("lem-6.7", *sample);
  REQUIRE(v.hypotheses_met());
  // In the plane Voronoi vertices of a dense curve sample sit near the medial axis: the instances
  // are the edges whose dual crosses Σ.
  REQUIRE(v.measured["facets_whose_dual_crosses_sigma"].get<std::size_t>() > 10);
  // Holds: errata lem-6.7 refutes the text's final inequality for λ > 0.352, not the statement; on
  // this sample the worst s(u)/((5/2)ε²f(û)) is about 0.18 (docs/checks.md), far below 1.
  REQUIRE(v.status == Status::Holds);
  // Each instance replaced by a triangle spanning the ellipse (sites far apart along Σ): its
  // interior lies deep inside S.
  const std::uint32_t m = static_cast<std::uint32_t>(sample->points().size());
  tamper_lemma_6_7_simplex([m](const Simplex&) { return Simplex{SiteId(0), SiteId(m / 3), SiteId(2 * m / 3)}; });
  const Verdict doctored = run("lem-6.7", *sample);
  tamper_lemma_6_7_simplex({});
  REQUIRE(doctored.status == Status::Violated);
}

TEST_CASE("lem-6.14: I is flow-tight and misses the outer critical points — violated when doctored", "[wrap]") {
  // Within the hypotheses formally (torus at ε = 0.2 with f inflated tenfold: certified ε < 0.03),
  // as the doctored thm-6.15 test; and below them on the real torus sample.
  const std::shared_ptr<const Surface> real = surfaces::make_surface("torus:R=2,r=0.7");
  auto coarse = SampleContext::sample_surface(real, 0.2, 0, options());
  const Verdict below = run("lem-6.14", *coarse);
  REQUIRE(below.status == Status::HypothesisUnmet);
  REQUIRE(below.measured["precedences_leaving_I"].get<std::size_t>() == 0);
  REQUIRE(below.measured["outer_critical_simplices_in_closure_of_I"].get<std::size_t>() == 0);
  REQUIRE(below.measured["outer_medial_critical_simplices"].get<std::size_t>() > 0);
  const auto inflated = std::make_shared<flowcert::test::InflatedFeature>(real, 10);
  auto sample = SampleContext::from_points("torus eps 0.2, f x10", coarse->points(), inflated, options());
  REQUIRE(sample->epsilon()->upper < 0.03);
  const Verdict v = run("lem-6.14", *sample);
  if (!sample->analysis().general_position()) {
    REQUIRE(v.status == Status::Degenerate);
    return;
  }
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured["precedences_leaving_I"].get<std::size_t>() == 0);
  // Doctored: every kept successor of a kept tangential triangle moved to O.
  tamper_wrap([](WrapRun& run) {
    const WrapFlow& flow = *run.flow;
    for (std::uint32_t i = flow.first(2); i < flow.first(3); ++i) {
      if (run.result.removed[i] || flow.successors(WrapSimplexId(i)).size() == 0) continue;
      run.result.removed[*flow.successors(WrapSimplexId(i)).begin()] = true;
      break;
    }
  });
  const Verdict doctored = run("lem-6.14", *sample);
  tamper_wrap({});
  REQUIRE(doctored.measured["precedences_leaving_I"].get<std::size_t>() > 0);
  REQUIRE(doctored.status == Status::Violated);
}

TEST_CASE("cor-6.6: flow lines of h_Q1 from ∂Σ_δ stay in Σ_δ — violated when doctored", "[wrap]") {
  auto sample = ellipse(0.05);
  const Verdict v = run("cor-6.6", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.measured["lines"].get<std::size_t>() > 20);
  // Holds: Corollary 6.6's inequality is certified on its whole domain (errata lem-6.3-min-on-cor-6.6)
  // and the measured lines stay inside Σ_δ on this sample (docs/checks.md: holds at ε ≤ 0.041).
  REQUIRE(v.status == Status::Holds);
  // Each line's first piece doctored to run from x away from Σ, to x + 3(x − x̂).
  tamper_corollary_6_6_line([](FlowLine& line, const ExactPoint& x, const ExactPoint& xhat) {
    if (line.pieces.empty()) return;
    line.pieces.front().start = x;
    line.pieces.front().end = x;
    for (std::size_t a = 0; a < x.size(); ++a) line.pieces.front().end[a] += 3 * (x[a] - xhat[a]);
  });
  const Verdict doctored = run("cor-6.6", *sample);
  tamper_corollary_6_6_line({});
  REQUIRE(doctored.status == Status::Violated);
}

TEST_CASE("lem-6.13: E has the Betti numbers of S on an ellipse — violated when doctored", "[wrap]") {
  auto sample = ellipse(0.05);
  const Verdict v = run("lem-6.13", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.status == Status::Holds);
  CHECK(v.measured["betti_E"]["Z/2"] == nlohmann::json::array({1, 0}));
  CHECK(v.measured["unstable_manifolds"].get<std::size_t>() > sample->points().size() / 2);
  // a square annulus far from the ellipse joins E: a second component with a hole
  tamper_lemma_6_13_pieces([](std::vector<std::vector<ExactPoint>>& pieces) {
    auto p = [](long x, long y) { return ExactPoint{Rational(x), Rational(y)}; };
    pieces.push_back({p(10, 10), p(14, 10), p(13, 11), p(11, 11)});
    pieces.push_back({p(14, 10), p(14, 14), p(13, 13), p(13, 11)});
    pieces.push_back({p(14, 14), p(10, 14), p(11, 13), p(13, 13)});
    pieces.push_back({p(10, 14), p(10, 10), p(11, 11), p(11, 13)});
  });
  const Verdict doctored = run("lem-6.13", *sample);
  tamper_lemma_6_13_pieces({});
  REQUIRE(doctored.status == Status::Violated);
  CHECK(doctored.measured["betti_E"]["Z/2"] == nlohmann::json::array({2, 1}));
  // outside the hypotheses: ε > 1/10
  auto coarse = ellipse(0.2);
  CHECK(run("lem-6.13", *coarse).status == Status::HypothesisUnmet);
}

TEST_CASE("lem-6.13 in R³: E has the Betti numbers of the ball on a sphere sample — violated when doctored", "[wrap]") {
  // ε ≤ 0.09 < 1/10: the 1509-point sphere sample, within the hypotheses
  auto sample = SampleContext::sample_surface(surfaces::make_surface("sphere:r=1"), 0.09, 0, options());
  const Verdict v = run("lem-6.13", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.status == Status::Holds);
  CHECK(v.measured["betti_E"]["Z/2"] == nlohmann::json::array({1, 0, 0}));
  CHECK(v.measured["betti_E"]["Z/3"] == nlohmann::json::array({1, 0, 0}));
  CHECK(v.measured["nerve"]["corners"].get<std::size_t>() > 0);
  // without the pieces that reach the slab |x| < 1/4 (whose hulls meet it), E falls into two caps
  tamper_lemma_6_13_pieces_3([](std::vector<WrapUnstablePiece>& pieces) {
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                                [](const WrapUnstablePiece& p) {
                                  const auto [lo, hi] = std::minmax_element(
                                      p.points.begin(), p.points.end(),
                                      [](const ExactPoint& a, const ExactPoint& b) { return a[0] < b[0]; });
                                  return (*lo)[0] < Rational(1, 4) && (*hi)[0] > Rational(-1, 4);
                                }),
                 pieces.end());
  });
  const Verdict doctored = run("lem-6.13", *sample);
  tamper_lemma_6_13_pieces_3({});
  REQUIRE(doctored.status == Status::Violated);
  CHECK(doctored.measured["betti_E"]["Z/2"][0].get<int>() >= 2);
}

namespace {
const std::shared_ptr<const Surface>& torus() {
  static const std::shared_ptr<const Surface> t = surfaces::make_surface("torus:R=2,r=0.7");
  return t;
}
SampleContext& coarse_torus() {
  static auto sample = SampleContext::sample_surface(torus(), 0.2, 0, options());
  return *sample;
}
// The coarse torus presented with f inflated tenfold: certified ε < 0.03, so the hypotheses of the
// R³ statements are met formally (a constructed input, as in test_wrap_surfaces.cpp).
SampleContext& inflated_torus() {
  static auto sample = SampleContext::from_points("torus eps 0.2, f x10", coarse_torus().points(),
                                                  std::make_shared<flowcert::test::InflatedFeature>(torus(), 10),
                                                  options());
  return *sample;
}
}  // namespace

TEST_CASE("lem-6.8: cells holding points of conv P ∩ S*_δ have circumcentres in S*_{1/2} — violated when doctored",
          "[wrap]") {
  // The torus (its hole is outside S, inside conv P) at ε = 0.2: beyond the ε ≤ 1/10 of the lemmas
  // the proof uses, so hypothesis-unmet, but measured: no instance fails. (The ellipse is convex:
  // vacuous there.)
  SampleContext& sample = coarse_torus();
  const Verdict v = run("lem-6.8", sample);
  REQUIRE(v.status == Status::HypothesisUnmet);
  REQUIRE(v.measured["instances"].get<std::size_t>() > 10);
  REQUIRE(v.measured["instances_violated"].get<std::size_t>() == 0);
  REQUIRE(v.measured["lambda_eps"]["instances_violated"].get<std::size_t>() == 0);
  // The ellipse is convex: no instance in conv P, but the outside is covered in Del P1 (the sphere).
  const Verdict convex = run("lem-6.8", *ellipse(0.05));
  REQUIRE(convex.status == Status::Holds);
  REQUIRE(convex.measured["instances"].get<std::size_t>() == 0);
  REQUIRE(convex.measured["in_del_p1"]["instances"].get<std::size_t>() > 100);
  REQUIRE(convex.measured["in_del_p1"]["instances_violated"].get<std::size_t>() == 0);
  // Doctored: the circumcentre mirrored through x̂, inside S; on the inflated torus (hypotheses met).
  tamper_lemma_6_8_centre([](const ExactPoint&, const ExactPoint& x, const ExactPoint& xhat) {
    ExactPoint r(x.size());
    for (std::size_t a = 0; a < x.size(); ++a) r[a] = 2 * xhat[a] - x[a];
    return r;
  });
  const Verdict doctored = run("lem-6.8", inflated_torus());
  tamper_lemma_6_8_centre({});
  REQUIRE(doctored.hypotheses_met());
  REQUIRE(doctored.status == Status::Violated);
}

TEST_CASE("lem-6.10: no flow line from Del P ∖ D enters the interior of |D| — violated when doctored", "[wrap]") {
  const Verdict below = run("lem-6.10", coarse_torus());
  REQUIRE(below.status == Status::HypothesisUnmet);
  for (const char* lambda : {"eps", "1/4"}) {
    REQUIRE(below.measured["per_lambda"][lambda]["interior_simplices"].get<std::size_t>() > 1000);
    REQUIRE(below.measured["per_lambda"][lambda]["interior_simplices_entered"].get<std::size_t>() == 0);
  }
  // Doctored D: every cell but the one σ' a flow line crosses from into its neighbour σ through
  // the equivocal triangle τ (σ' ≺ τ ≺ σ = τ*): σ is interior to |D| and reached from σ' ∉ D.
  tamper_lemma_6_10_cells([](const WrapFlow& flow, std::vector<std::optional<bool>>& in_d) {
    const int n = flow.dimension();
    for (std::uint32_t t = flow.first(n - 1); t < flow.first(n); ++t) {
      const WrapSimplexId tau(t);
      if (flow.tangential(tau) || flow.simplex(flow.driver_face(tau)).dimension() != n) continue;
      for (std::uint32_t c = flow.first(n); c < flow.size(); ++c) {
        const WrapSimplexId other(c);
        if (other == flow.driver_face(tau) || !flow.precedes(other, tau)) continue;
        for (std::uint32_t k = flow.first(n); k < flow.size(); ++k) in_d[k] = k != c;
        return;
      }
    }
  });
  const Verdict doctored = run("lem-6.10", inflated_torus());
  tamper_lemma_6_10_cells({});
  REQUIRE(doctored.hypotheses_met());
  REQUIRE(doctored.status == Status::Violated);
}

// Regression (lem_6_9_bound_undefined_far_outside): on a torus sample at ε = 0.3 Lemma 4.9's β in
// the bound has an arcsine argument beyond 1; `flowcert check --points` died with "internal error:
// asin of an interval leaving [-1, 1]" (exit 1). Root cause: the bound was evaluated before the
// hypotheses were looked at. Now: hypothesis-unmet, nothing measured.
TEST_CASE("lem-6.9: hypothesis-unmet, not an internal error, where its bound is undefined (ε = 0.3)", "[wrap]") {
  auto sample = SampleContext::sample_surface(torus(), 0.3, 0, options());
  const Verdict v = run("lem-6.9", *sample);
  REQUIRE(v.status == Status::HypothesisUnmet);
  REQUIRE(v.measured["angle_bound_degrees"].get<std::string>().find("undefined") == 0);
}

TEST_CASE("lem-6.9: triangles of ∂|D| are flat, x − y within the angle bound, v_i beyond x — violated when doctored",
          "[wrap]") {
  const Verdict below = run("lem-6.9", coarse_torus());
  REQUIRE(below.status == Status::HypothesisUnmet);
  REQUIRE(below.measured["boundary_triangles_measured"].get<std::size_t>() > 100);
  REQUIRE(below.measured["instances_violated"].get<std::size_t>() == 0);
  REQUIRE(below.measured["flat"]["instances_violated"].get<std::size_t>() == 0);
  REQUIRE(below.measured["v_i_beyond_x"]["instances_violated"].get<std::size_t>() == 0);
  // Doctored: x reflected through the centroid g of τ, to the other side of its plane.
  tamper_lemma_6_9_point([](const ExactPoint& x, const ExactPoint& g) {
    ExactPoint r(x.size());
    for (std::size_t a = 0; a < x.size(); ++a) r[a] = 2 * g[a] - x[a];
    return r;
  });
  const Verdict doctored = run("lem-6.9", inflated_torus());
  tamper_lemma_6_9_point({});
  REQUIRE(doctored.hypotheses_met());
  REQUIRE(doctored.status == Status::Violated);
  REQUIRE(doctored.measured["v_i_beyond_x"]["instances_violated"].get<std::size_t>() > 0);
}
