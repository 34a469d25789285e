// One test per encoded thesis claim: its domain is the statement's, and its status is the one
// found by hand analysis of the text (docs/claims.md, docs/errata.md); refuted claims carry a
// counterexample inside the domain, re-checked at higher precision and, where the expression is
// rational, exactly.
#include "flowcert/proofs/claims/prover.h"
#include "flowcert/proofs/claims/thesis_claims.h"

#include <catch2/catch.hpp>
#include <mpfr.h>

#include <map>

using namespace flowcert::certified;
using namespace flowcert::claims;
using flowcert::Rational;

namespace {

struct Expected {
  Status status;
  std::vector<std::pair<Rational, Rational>> domain;
};

const std::map<std::string, Expected>& expectations() {
  const Rational z(0), one(1);
  static const std::map<std::string, Expected> e = {
      {"thm-3.3-disc", {Status::Certified, {{z, Rational(1, 3)}, {z, one}}}},
      {"thm-3.3-lmin", {Status::Certified, {{z, Rational(1, 3)}, {z, one}}}},
      {"thm-3.3-lmax", {Status::Certified, {{z, Rational(1, 3)}, {z, one}}}},
      {"cor-3.9", {Status::Certified, {{z, Rational(1, 5)}}}},
      {"cor-3.11", {Status::Certified, {{z, Rational(1, 5)}}}},
      {"lem-3.17", {Status::Certified, {{z, Rational(7, 50)}, {one, Rational(10)}}}},
      {"lem-4.3", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"lem-4.4", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"cor-4.7-1.23", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"cor-4.7-1.12", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"lem-4.9", {Status::Certified, {{z, Rational(1, 4)}}}},
      {"lem-4.10-edge-angle", {Status::Refuted, {{z, Rational(1, 20)}}}},
      {"lem-4.10-compare", {Status::Certified, {{z, Rational(1, 20)}, {z, one}}}},
      {"lem-4.10-compare-corrected", {Status::Certified, {{z, Rational(1, 20)}, {z, one}}}},
      {"cor-4.11-18deg-corrected", {Status::Certified, {{z, Rational(1, 20)}, {Rational(1, 2), one}}}},
      {"cor-4.11-18deg", {Status::Certified, {{z, Rational(1, 20)}, {Rational(1, 2), one}}}},
      {"cor-4.11-1.3eps", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"cor-4.11-5deg", {Status::Certified, {{z, Rational(1, 20)}}}},
      {"lem-4.15-beta", {Status::Certified, {{z, Rational(1, 100)}}}},
      {"lem-4.15-normals", {Status::Certified, {{z, Rational(1, 100)}}}},
      {"lem-4.16-asin", {Status::Certified, {{z, Rational(1, 100)}, {Rational(1, 3), one}}}},
      {"lem-4.16-reach", {Status::Certified, {{z, Rational(1, 100)}, {Rational(1, 3), one}}}},
      {"lem-4.16-cone-angle", {Status::Refuted, {{z, Rational(1, 100)}}}},
      {"lem-4.16-cone-angle-corrected", {Status::Certified, {{z, Rational(1, 100)}}}},
      {"lem-5.1", {Status::Certified, {{z, Rational(7, 50)}}}},
      {"lem-5.2-xi", {Status::Certified, {{z, Rational(7, 50)}}}},
      {"lem-6.3-min", {Status::Refuted, {{z, Rational(1, 10)}, {z, one}, {z, one}}}},
      {"lem-6.3-min-on-cor-6.6", {Status::Refuted, {{z, Rational(1, 10)}, {z, one}, {z, one}}}},
      {"lem-6.3-exact-min-low", {Status::Certified, {{z, Rational(3, 10)}, {z, one}, {z, one}}}},
      {"lem-6.3-exact-min-high", {Status::Certified, {{z, Rational(1, 10)}, {z, one}, {z, one}}}},
      {"lem-6.3-min-fails-near-9eps2", {Status::Certified, {{z, Rational(1, 10)}, {z, one}}}},
      {"lem-6.3-final", {Status::Refuted, {{z, Rational(1, 10)}, {z, one}}}},
      {"lem-6.4", {Status::Refuted, {{z, Rational(1, 3)}, {z, one}}}},
      {"lem-6.4-corrected", {Status::Certified, {{z, Rational(1, 3)}, {z, one}}}},
      {"cor-6.6", {Status::Certified, {{z, Rational(1, 10)}, {z, one}}}},
      {"cor-6.6-corrected", {Status::Certified, {{z, Rational(3, 50)}}}},
      {"lem-6.7", {Status::Refuted, {{z, Rational(1, 10)}, {z, Rational(1, 2)}}}},
      {"lem-6.7-corrected", {Status::Certified, {{z, Rational(1, 10)}, {z, Rational(1, 2)}}}},
      {"lem-6.8-step", {Status::Certified, {{z, Rational(1, 10)}, {z, Rational(1, 2)}}}},
      {"lem-6.9-flat", {Status::Certified, {{z, Rational(3, 100)}}}},
      {"lem-6.9-11deg", {Status::Certified, {{z, Rational(3, 100)}}}},
      {"lem-6.9-acute", {Status::Certified, {{z, Rational(3, 100)}}}},
  };
  return e;
}

}  // namespace

TEST_CASE("every registered claim has an expectation and vice versa", "[claims][thesis]") {
  REQUIRE(thesis_claims().size() == expectations().size());
  for (const Claim& c : thesis_claims()) {
    INFO(c.id);
    REQUIRE(expectations().count(c.id) == 1);
    REQUIRE_FALSE(c.lines.empty());
  }
}

TEST_CASE("thesis claims: status and domain", "[claims][thesis]") {
  for (const auto& [id, expected] : expectations()) {
    DYNAMIC_SECTION(id) {
      const Claim* claim = find_claim(id);
      REQUIRE(claim != nullptr);
      REQUIRE(claim->domain.dimension() == expected.domain.size());
      for (std::size_t i = 0; i < expected.domain.size(); ++i) {
        REQUIRE(claim->domain.lo[i] == expected.domain[i].first);
        REQUIRE(claim->domain.hi[i] == expected.domain[i].second);
      }
      const ClaimResult r = prove_on(*claim, claim->domain, ProverOptions{});
      REQUIRE(r.status == expected.status);
      REQUIRE(r.domain == claim->domain);
      if (r.status == Status::Certified) {
        const nlohmann::json cert = make_certificate(*claim, r.domain, r.components, 128);
        REQUIRE(recheck_certificate(cert, thesis_claims()).valid);
      } else {
        const std::size_t k = *r.refuted_component;
        const std::vector<Rational>& p = *r.components[k].counterexample;
        for (std::size_t i = 0; i < p.size(); ++i) {
          REQUIRE(p[i] > claim->domain.lo[i]);  // interior: inside the open domain too
          REQUIRE(p[i] < claim->domain.hi[i]);
        }
        const Ival v = evaluate_at(claim->components[k].forms[0].name == r.components[k].counterexample_form
                                       ? claim->components[k].forms[0]
                                       : claim->components[k].forms[1],
                                   p, 1024);
        REQUIRE(v.upper() < 0);
      }
    }
  }
}

TEST_CASE("lem-6.4 counterexample holds in exact rational arithmetic", "[claims][thesis]") {
  const Claim* claim = find_claim("lem-6.4");
  const ClaimResult r = prove_on(*claim, claim->domain, ProverOptions{});
  REQUIRE(r.status == Status::Refuted);
  const Rational e = r.components[0].counterexample->at(0), u = r.components[0].counterexample->at(1);
  const Rational d = 1 / u;
  // delta* = (9e^2 + 6e(d-1))/(2d) is allowed by (6.3) and (6.5) but exceeds 9e^2.
  const Rational delta_star = (9 * e * e + 6 * e * (d - 1)) / (2 * d);
  REQUIRE(delta_star > 9 * e * e);
  // and R = d - 1 + 3e satisfies both (6.3) and (6.5) with that delta, exactly.
  const Rational R = d - 1 + 3 * e;
  REQUIRE(R * R >= d * d - 2 * d * (1 - delta_star) + 1);
}

TEST_CASE("lem-6.7 counterexample checked with MPFR", "[claims][thesis]") {
  const Claim* claim = find_claim("lem-6.7");
  const ClaimResult r = prove_on(*claim, claim->domain, ProverOptions{});
  REQUIRE(r.status == Status::Refuted);
  const Rational e = r.components[0].counterexample->at(0), l = r.components[0].counterexample->at(1);
  // k/(1 - e sqrt(k) - e^2 k) > 5/2 with k = (1+l)/(1-l): bound the left side from below.
  const Rational k = (1 + l) / (1 - l);
  mpfr_t s, den;
  mpfr_inits2(512, s, den, (mpfr_ptr)0);
  mpfr_set_q(s, k.get_mpq_t(), MPFR_RNDU);
  mpfr_sqrt(s, s, MPFR_RNDU);  // sqrt(k) rounded up makes the denominator smaller: safe
  const Rational kk = e * e * k;
  mpfr_mul_q(s, s, e.get_mpq_t(), MPFR_RNDU);
  mpfr_ui_sub(den, 1, s, MPFR_RNDD);
  mpfr_sub_q(den, den, kk.get_mpq_t(), MPFR_RNDD);  // den <= true denominator (rounded down)
  REQUIRE(mpfr_sgn(den) > 0);
  // k/den_true >= k/den_hi; we need a lower bound: use the true denominator's upper bound.
  mpfr_t den_hi, sk;
  mpfr_inits2(512, den_hi, sk, (mpfr_ptr)0);
  mpfr_set_q(sk, k.get_mpq_t(), MPFR_RNDD);
  mpfr_sqrt(sk, sk, MPFR_RNDD);
  mpfr_mul_q(sk, sk, e.get_mpq_t(), MPFR_RNDD);
  mpfr_ui_sub(den_hi, 1, sk, MPFR_RNDU);
  mpfr_sub_q(den_hi, den_hi, kk.get_mpq_t(), MPFR_RNDU);
  mpfr_t ratio;
  mpfr_init2(ratio, 512);
  mpfr_set_q(ratio, k.get_mpq_t(), MPFR_RNDD);
  mpfr_div(ratio, ratio, den_hi, MPFR_RNDD);  // lower bound of k / true denominator
  REQUIRE(mpfr_cmp_d(ratio, 2.5) > 0);
  mpfr_clears(s, den, den_hi, sk, ratio, (mpfr_ptr)0);
}

TEST_CASE("every corrected statement sits right after the printed claim it repairs", "[claims][thesis]") {
  const std::vector<Claim>& all = thesis_claims();
  std::size_t corrected = 0;
  std::string last_printed;
  for (const Claim& c : all) {
    INFO(c.id);
    if (c.corrects.empty()) {
      last_printed = c.id;
      continue;
    }
    ++corrected;
    REQUIRE(c.corrects == last_printed);
    REQUIRE(find_claim(c.corrects) != nullptr);
    REQUIRE(find_claim(c.corrects)->corrects.empty());
    REQUIRE_FALSE(c.correction.empty());
  }
  REQUIRE(corrected == corrected_claims().size());
  REQUIRE(corrected == 9);
}

namespace {

/// `id` with its component `k`'s forms replaced by `form`: the same domain, another statement.
Claim with_form(const std::string& id, std::size_t k, Form form) {
  Claim claim = *find_claim(id);
  claim.id += "-tightened";
  claim.components[k].forms = {std::move(form)};
  return claim;
}

}  // namespace

// The corrected constants are certified with little to spare: tightening each one a little makes
// the prover refute it, so the certificates above are not vacuous.
TEST_CASE("tightened corrected statements are refuted", "[claims][thesis]") {
  SECTION("Lemma 6.7: 3.76 instead of 3.77") {
    const Claim c = with_form("lem-6.7-corrected", 0,
                              make_form("eps-factored", "3.76 - k/(...)", true, [](const auto& x) {
                                const auto k = (1 + x[1]) / (1 - x[1]);
                                return q(376, 100) - k / (1 - x[0] * sqrt(k) - sqr(x[0]) * k);
                              }));
    REQUIRE(prove_on(c, c.domain, ProverOptions{}).status == Status::Refuted);
  }
  SECTION("Corollary 4.11: 17.5 degrees instead of 18") {
    const Claim c = with_form("cor-4.11-18deg-corrected", 0,
                              make_form("as-stated", "17.5 deg - ...", true, [](const auto& x) {
                                return degrees(q(35, 2)) -
                                       asin(q(123, 100) * x[0] / (2 * sin(asin(x[1] / q(246, 100)) / 2)));
                              }));
    REQUIRE(prove_on(c, c.domain, ProverOptions{}).status == Status::Refuted);
  }
  SECTION("Lemma 4.16 case 5 on eps <= 0.03 (it holds only up to about 0.023)") {
    Claim c = *find_claim("lem-4.16-cone-angle-corrected");
    c.domain.hi[0] = q(3, 100);
    REQUIRE(prove_on(c, c.domain, ProverOptions{}).status == Status::Refuted);
  }
  SECTION("Lemma 6.3's exact minimum against 1.5 times Corollary 6.6's need") {
    // At eps = 1/10, delta = 9/100 the margin is about 0.077 of gamma(delta) ~ 0.194.
    const Claim c = with_form(
        "lem-6.3-exact-min-high", 0, make_form("as-stated", "F(r) - 1.5 gamma", true, [](const auto& x) {
          const auto d = q(9, 100) + x[1] * (q(21, 100) - 2 * x[0]);
          const auto s = sqrt(2 * d - sqr(d));
          const auto t = x[2] / (1 - x[2]);
          const auto r = s * sqrt(1 + sqr(t));
          const auto F = (2 * r * (1 - 3 * x[0]) - 6 * x[0] - 2 * sqr(d) + 9 * sqr(x[0])) /
                         (2 * (1 + d) * sqrt(sqr(r) - sqr(s)));
          return F - 3 * d / sqrt(4 * sqr(d) + sqr(1 - d));
        }));
    REQUIRE(prove_on(c, c.domain, ProverOptions{}).status == Status::Refuted);
  }
}
