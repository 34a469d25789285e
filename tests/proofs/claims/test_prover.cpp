#include "flowcert/proofs/claims/prover.h"

#include <catch2/catch.hpp>
#include <mpfr.h>

using namespace flowcert::certified;
using namespace flowcert::claims;
using flowcert::Rational;

namespace {

Claim one_component(std::string id, Box domain, Relation relation, Form form) {
  Claim c;
  c.id = std::move(id);
  c.variables = domain.dimension() == 1 ? std::vector<std::string>{"x"}
                                        : std::vector<std::string>{"x", "y"};
  c.domain = std::move(domain);
  c.components.push_back(Component{"g", relation, {std::move(form)}});
  return c;
}

Box interval_box(Rational lo, Rational hi) { return Box{{lo}, {hi}}; }

// sin(10x)^2 + cos(10x)^2 - 1 + 1/1000 > 0: true, but the natural extension overestimates
// badly, so it needs many boxes.
Claim hard_claim() {
  return one_component("test-hard", interval_box(0, 1), Relation::Positive,
                       make_form("as-stated", "sin^2+cos^2-1+1/1000", true, [](const auto& x) {
                         return sqr(sin(10 * x[0])) + sqr(cos(10 * x[0])) - 1 + q(1, 1000);
                       }));
}

}  // namespace

TEST_CASE("certifies known-true inequalities", "[claims][prover]") {
  ProverOptions options;
  const Claim sin_le_x = one_component(
      "test-sin", interval_box(0, 1), Relation::NonNegative,
      make_form("as-stated", "x - sin x", true, [](const auto& x) { return x[0] - sin(x[0]); }));
  REQUIRE(prove_on(sin_le_x, sin_le_x.domain, options).status == Status::Certified);
  const Claim exp_ge = one_component(
      "test-exp", interval_box(-1, 1), Relation::NonNegative,
      make_form("as-stated", "exp x - 1 - x", true, [](const auto& x) { return exp(x[0]) - 1 - x[0]; }));
  REQUIRE(prove_on(exp_ge, exp_ge.domain, options).status == Status::Certified);
  const Claim square = one_component(
      "test-square", Box{{-1, -1}, {1, 1}}, Relation::NonNegative,
      make_form("as-stated", "(x-y)^2", true, [](const auto& x) { return sqr(x[0] - x[1]); }));
  REQUIRE(prove_on(square, square.domain, options).status == Status::Certified);
  const ClaimResult hard = prove_on(hard_claim(), hard_claim().domain, options);
  REQUIRE(hard.status == Status::Certified);
  REQUIRE(hard.boxes() > 10);
}

TEST_CASE("refutes a known-false inequality with a valid counterexample", "[claims][prover]") {
  // cos x >= 1/2 on [0, 2] is false for x > pi/3.
  const Claim claim = one_component(
      "test-cos", interval_box(0, 2), Relation::NonNegative,
      make_form("as-stated", "cos x - 1/2", true, [](const auto& x) { return cos(x[0]) - q(1, 2); }));
  const ClaimResult r = prove_on(claim, claim.domain, ProverOptions{});
  REQUIRE(r.status == Status::Refuted);
  const Rational c = r.components[0].counterexample->at(0);
  REQUIRE(c >= 0);
  REQUIRE(c <= 2);
  // Independent check with MPFR at 512 bits, rounding cos upwards: cos(c) < 1/2 for certain.
  mpfr_t x, y;
  mpfr_inits2(512, x, y, (mpfr_ptr)0);
  // c is a dyadic rational here (midpoint of [0,2] bisections): exactly representable.
  REQUIRE(mpfr_set_q(x, c.get_mpq_t(), MPFR_RNDN) == 0);
  mpfr_cos(y, x, MPFR_RNDU);
  REQUIRE(mpfr_cmp_d(y, 0.5) < 0);
  mpfr_clears(x, y, (mpfr_ptr)0);
}

TEST_CASE("largest valid sub-domain of a refuted claim is found and certified", "[claims][prover]") {
  // x <= 3/4 on [0, 1]: holds exactly for x <= 3/4.
  Claim claim = one_component(
      "test-bound", interval_box(0, 1), Relation::NonNegative,
      make_form("as-stated", "3/4 - x", true, [](const auto& x) { return q(3, 4) - x[0]; }));
  const ClaimResult r = prove(claim, ProverOptions{});
  REQUIRE(r.status == Status::Refuted);
  REQUIRE(r.subdomain);
  REQUIRE(r.subdomain->found);
  REQUIRE(r.subdomain->bound <= Rational(3, 4));
  REQUIRE(r.subdomain->bound > Rational(3, 4) - Rational(1, 1000));
  REQUIRE(r.subdomain->refuted_at > Rational(3, 4));
}

TEST_CASE("a too small budget gives inconclusive, never certified", "[claims][prover]") {
  ProverOptions options;
  options.budget = 3;
  const ClaimResult r = prove_on(hard_claim(), hard_claim().domain, options);
  REQUIRE(r.status == Status::Inconclusive);
  REQUIRE_FALSE(r.components[0].undecided.empty());
}

TEST_CASE("exact coverage of a box by boxes", "[claims][prover]") {
  const Box unit{{0}, {1}};
  REQUIRE(boxes_cover(unit, {Box{{0}, {Rational(1, 2)}}, Box{{Rational(1, 2)}, {1}}}));
  REQUIRE_FALSE(boxes_cover(unit, {Box{{0}, {Rational(1, 2)}}, Box{{Rational(2, 3)}, {1}}}));
  const Box square{{0, 0}, {1, 1}};
  const Rational h(1, 2);
  REQUIRE(boxes_cover(square, {Box{{0, 0}, {h, 1}}, Box{{h, 0}, {1, h}}, Box{{h, h}, {1, 1}}}));
  REQUIRE_FALSE(boxes_cover(square, {Box{{0, 0}, {h, 1}}, Box{{h, 0}, {1, h}}}));
}

TEST_CASE("recheck accepts a certificate and rejects tampered ones", "[claims][prover]") {
  const Claim claim = hard_claim();
  const std::vector<Claim> registry{claim};
  ProverOptions options;
  const ClaimResult r = prove_on(claim, claim.domain, options);
  REQUIRE(r.status == Status::Certified);
  const nlohmann::json cert = make_certificate(claim, r.domain, r.components, options.precision);
  const RecheckResult ok = recheck_certificate(cert, registry);
  REQUIRE(ok.valid);
  REQUIRE(ok.full_domain);

  nlohmann::json removed = cert;  // a box removed: the domain is no longer covered
  removed["components"][0]["boxes"].erase(3);
  REQUIRE_FALSE(recheck_certificate(removed, registry).valid);

  nlohmann::json moved = cert;  // a box bound changed: a gap opens
  auto& side = moved["components"][0]["boxes"][0]["box"][0];
  const Rational lo(side[0].get<std::string>()), hi(side[1].get<std::string>());
  side[1] = flowcert::to_exact_string((lo + hi) / 2);
  REQUIRE_FALSE(recheck_certificate(moved, registry).valid);

  nlohmann::json inflated = cert;  // a recorded lower bound larger than what evaluation gives
  inflated["components"][0]["boxes"][0]["lower_bound"] = "1000";
  REQUIRE_FALSE(recheck_certificate(inflated, registry).valid);

  nlohmann::json negative = cert;  // a recorded bound that does not prove g > 0
  negative["components"][0]["boxes"][0]["lower_bound"] = "-1";
  REQUIRE_FALSE(recheck_certificate(negative, registry).valid);

  nlohmann::json widened = cert;  // a box widened beyond what its bound was proven on
  widened["components"][0]["boxes"][5]["box"][0][0] = "0";
  widened["components"][0]["boxes"][5]["box"][0][1] = "1";
  REQUIRE_FALSE(recheck_certificate(widened, registry).valid);
}
