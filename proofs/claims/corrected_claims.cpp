// The corrected statements: for each refuted or mis-stated numeric step of the thesis
// (docs/errata.md), the statement its own argument does prove, encoded beside the printed one
// (`Claim::corrects`) and proved by the same branch and bound. Each claim's `correction` writes
// the change out; the derivations of rewritten forms are in the comments, as in
// thesis_claims.cpp. Nothing here changes a printed claim: the printed rows stay refuted.
#include "flowcert/proofs/claims/internal/claim_building.h"
#include "flowcert/proofs/claims/thesis_claims.h"

namespace flowcert::claims {

using namespace building;

namespace {

Claim corrected(Claim claim, std::string printed_id, std::string correction) {
  claim.corrects = std::move(printed_id);
  claim.correction = std::move(correction);
  return claim;
}

// ---- Lemma 4.10 and Corollary 4.11 with Lemma 4.8 read exactly -----------------------------------
// Lemma 4.8 gives ∠(q − p, n_p) > π/2 − arcsin(‖p − q‖/2f(p)); with ‖p − q‖ ≤ 2.46εf(p) that is
// π/2 − arcsin(1.23ε), not π/2 − 1.23ε (lem-4.10-edge-angle). The proof's bound
// arcsin(cos(π/2 − angle)/(2 sin(α/2))) then has cos(π/2 − (π/2 − arcsin 1.23ε)) = 1.23ε in the
// numerator where the statement has sin(1.23ε); likewise 1.12ε for the special case o = c.
void lemma_4_10(std::vector<Claim>& out) {
  const std::string correction =
      "Lemma 4.8 gives the edge angle pi/2 - asin(1.23eps) (not pi/2 - 1.23eps), so Lemma 4.10's "
      "numerator sin(1.23eps) becomes 1.23eps and the special case's cos(pi/2 - 1.12eps) becomes "
      "1.12eps";
  // Comparing the arguments suffices (arcsin increases): with a = arcsin(ρ/2.46),
  // 1.23ε/(2 sin(a/2)) ≥ 1.12ε·4.48/(2ρ) ⟺ 1.23ρ/sin(a/2) ≥ 1.12·4.48 (ε > 0), and
  // ρ/sin(a/2) = 4.92/(asinc(ρ/2.46)·sinc(a/2)) since sin(a/2) = (a/2)sinc(a/2), a = (ρ/2.46)asinc(ρ/2.46).
  out.push_back(corrected(
      {"lem-4.10-compare-corrected", "Lemma 4.10", "4939-4941, 5005-5025",
       {"q − p makes an angle of at least π",
        "It can be verified that the this bound results a smaller angle than the one obtained above"},
       "asin(1.12eps/(2rho/4.48)) <= asin(1.23eps/(2 sin(asin(rho/2.46)/2))) where both are defined",
       "0 < eps <= 0.05, 0 < rho < 1", {"eps", "rho"}, "", box({{0, q(1, 20)}, {0, 1}}),
       {component("special-case angle <= general angle", GE,
                  {make_form("as-stated",
                             "asin(1.23eps/(2sin(asin(rho/2.46)/2))) - asin(1.12eps/(2rho/4.48))", true,
                             [](const auto& x) {
                               return asin(q(123, 100) * x[0] / (2 * sin(asin(x[1] / q(246, 100)) / 2))) -
                                      asin(q(112, 100) * x[0] / (2 * x[1] / q(448, 100)));
                             }),
                   make_form("arguments-scaled",
                             "1.23*4.92/(asinc(rho/2.46) sinc(asin(rho/2.46)/2)) - 1.12*4.48", false,
                             [](const auto& x) {
                               const auto a = asin(x[1] / q(246, 100));
                               return Rational(q(123, 100) * q(492, 100)) /
                                          (asinc(x[1] / q(246, 100)) * sinc(a / 2)) -
                                      Rational(q(112, 100) * q(448, 100));
                             })})},
       {0, true}},
      "lem-4.10-edge-angle", correction));
  out.push_back(corrected(
      {"cor-4.11-18deg-corrected", "Corollary 4.11", "5027-5035",
       {"gives an upper bound of 18 degrees"},
       "asin(1.23eps/(2 sin(asin(rho/2.46)/2))) <= 18 deg (Lemma 4.10 with the exact edge angle)",
       "eps <= 0.05, 1/2 <= rho < 1", {"eps", "rho"}, "", box({{0, q(1, 20)}, {q(1, 2), 1}}),
       {component("corrected Lemma 4.10 bound <= 18 deg", GE,
                  {make_form("as-stated", "18 deg - asin(1.23eps/(2sin(asin(rho/2.46)/2)))", true,
                             [](const auto& x) {
                               return degrees(18) - asin(q(123, 100) * x[0] /
                                                         (2 * sin(asin(x[1] / q(246, 100)) / 2)));
                             })})},
       {0, true}},
      "lem-4.10-edge-angle", correction));
}

// ---- Lemma 4.16, case 5: the cone angle θ = π/2 − 1.1ε works with Corollary 4.7's own factor ------
// Case 5 needs ∠(m − s, n_s) > θ (m between the cones O_s and M_s). ‖r − s‖ = 2‖m − s‖ ≤ 2‖y − s‖ and
// Corollary 4.7 (ξ = 3ε², y ∈ Σ^O_M ⊂ Σ_{3ε²}, s ∈ A_P(y)) gives ‖y − s‖ ≤ κ(ε)εf(s) with
// κ(ε) = (1 + 3ε)/(1 − ε − 6ε²); the text rounds κ up to 1.23 (valid for ε ≤ 0.05). Lemma 4.8 then
// gives ∠ > π/2 − arcsin(κ(ε)ε), and arcsin(κε) < 1.1ε holds for ε ≤ 0.01 (κ(0.01) ≈ 1.041). No
// cone angle works with the rounded 1.23: θ = π/2 − cε would need c > arcsin(1.23ε)/ε > 1.23, and
// Lemma 4.4's 2cos²θ/(1 − 3cos θ) ≤ 3ε² needs 2c² < 3 + O(ε), i.e. c < 1.225 at ε → 0.
// eps-factored: (1.1ε − arcsin(κε))/ε = 1.1 − κ·asinc(κε).
void lemma_4_16(std::vector<Claim>& out) {
  auto kappa = [](const auto& x) { return (1 + 3 * x[0]) / (1 - x[0] - 6 * sqr(x[0])); };
  out.push_back(corrected(
      {"lem-4.16-cone-angle-corrected", "Lemma 4.16 (with Corollary 4.7)", "5509-5513",
       {"ms makes an angle of at least π"},
       "pi/2 - asin((eps + 3eps^2)/(1 - eps - 6eps^2)) > theta = pi/2 - 1.1eps (Lemma 4.8 with "
       "Corollary 4.7's factor in place of its rounding 1.23eps)",
       "0 < eps <= 0.01", {"eps"}, "", box({{0, q(1, 100)}}),
       {component("pi/2 - asin(kappa eps) > pi/2 - 1.1eps", GT,
                  {make_form("as-stated", "1.1eps - asin((eps + 3eps^2)/(1 - eps - 6eps^2))", true,
                             [kappa](const auto& x) {
                               return q(11, 10) * x[0] - asin(kappa(x) * x[0]);
                             }),
                   make_form("eps-factored", "1.1 - kappa asinc(kappa eps), kappa = (1+3eps)/(1-eps-6eps^2)",
                             true, [kappa](const auto& x) {
                               return q(11, 10) - kappa(x) * asinc(kappa(x) * x[0]);
                             })})},
       {0, true}},
      "lem-4.16-cone-angle",
      "case 5 bounds ||y - s|| by Corollary 4.7's exact factor (eps + 3eps^2)/(1 - eps - 6eps^2) "
      "instead of 1.23eps and Lemma 4.8 exactly: ms makes an angle of at least pi/2 - "
      "asin((eps + 3eps^2)/(1 - eps - 6eps^2)) > theta = pi/2 - 1.1eps for eps <= 0.01, so the "
      "cones of Lemma 4.3 stand; with the rounded 1.23eps no cone angle satisfies both this step "
      "and Lemma 4.4"));
}

// ---- Lemma 6.3 via the exact minimum, on Corollary 6.6's range ------------------------------------
// F(r) = (a r − b)/(C√(r² − s²)), a = 2(1−3ε), b = 6ε + 2δ² − 9ε², C = 2(1+δ), s² = 2δ − δ²; every
// Delaunay ball of the proof has r² ≥ s² ((6.2) with ‖x − c‖² ≥ 0). F′ = 0 at r* = a s²/b, where
// F(r*) = √(a² − b²/s²)/C (exists when a s > b); Corollary 6.6 needs tan β ≤ (1−δ)/(2δ), i.e.
// cos β ≥ γ(δ) = 2δ/√(4δ² + (1−δ)²). The claims certify F(r) ≥ γ(δ) for every admissible r
// directly (so the minimum's closed form is not relied on). F is a lower bound of cos α only where
// a r − b ≥ 0 (the proof divides by the largest ‖x − c‖); F ≥ γ > 0 implies that, so the
// certificate also covers the validity of the bound.
//
// With r = s√(1 + t²), t = u/(1−u) ∈ [0, ∞): F − γ ≥ 0 ⟺ (× 2(1+δ)t(1−u)/s > 0)
//   2(1−3ε)√((1−u)² + u²) − (1−u)·b/s − 2γ(1+δ)u ≥ 0.
// Two pieces, so that no box meets the corner ε = δ = 0 (where b/s is 0/0):
//   δ ≤ 9/100: δ = σ², ε = wσ/3 (w ∈ (0,1] is 9ε² < δ), b/s = (2w + 2σ³ − w²σ)/√(2 − σ²);
//   δ ≥ 9/100: δ = 9/100 + t(21/100 − 2ε) (then 9ε² ≤ 9/100 ≤ δ).
template <class T>
T lemma_6_3_scaled(const T& eps, const T& delta, const T& b_over_s, const T& u) {
  const T gamma = 2 * delta / sqrt(4 * sqr(delta) + sqr(1 - delta));
  return 2 * (1 - 3 * eps) * sqrt(sqr(1 - u) + sqr(u)) - (1 - u) * b_over_s -
         2 * gamma * (1 + delta) * u;
}
template <class T>
T lemma_6_3_as_stated(const T& eps, const T& delta, const T& u) {
  const T s = sqrt(2 * delta - sqr(delta));
  const T t = u / (1 - u);
  const T r = s * sqrt(1 + sqr(t));
  const T F = (2 * r * (1 - 3 * eps) - 6 * eps - 2 * sqr(delta) + 9 * sqr(eps)) /
              (2 * (1 + delta) * sqrt(sqr(r) - sqr(s)));
  return F - 2 * delta / sqrt(4 * sqr(delta) + sqr(1 - delta));
}

void lemma_6_3(std::vector<Claim>& out) {
  const std::string correction =
      "Lemma 6.3 with its exact bound: cos alpha >= min over admissible r of F(r) (not "
      "1 - delta - 6eps), and on Corollary 6.6's range that minimum is at least "
      "2delta/sqrt(4delta^2 + (1-delta)^2), which is what Corollary 6.6 needs of cos beta "
      "(tan beta <= (1-delta)/(2delta)); F bounds cos alpha where a r - b >= 0, implied here";
  const std::string statement =
      "F(r) >= 2delta/sqrt(4delta^2 + (1-delta)^2) for every admissible r (so min_r F >= it), "
      "F(r) = (2r(1-3eps) - 6eps - 2delta^2 + 9eps^2)/(2(1+delta)sqrt(r^2 + (1-delta)^2 - 1))";
  const std::vector<std::string> quotes = {
      "It can be verified that its derivative has a unique root corresponding to a global minimum",
      "the inequality is enforced when 9ε2 < δ ≤ 3/10− 2ε"};
  const std::string lines = "7301-7314, 7434-7467";
  const std::string reference = "Lemma 6.3 as used by Corollary 6.6";
  out.push_back(corrected(
      {"lem-6.3-exact-min-low", reference, lines, quotes, statement + " (delta <= 9/100)",
       "eps <= 1/10, 9eps^2 < delta <= 9/100 (there delta <= 3/10 - 2eps), r^2 > 1 - (1-delta)^2",
       {"sigma", "w", "u"},
       "delta = sigma^2, eps = w sigma/3, r = sqrt(2delta - delta^2) sqrt(1 + t^2), t = u/(1-u)",
       box({{0, q(3, 10)}, {0, 1}, {0, 1}}),
       {component("F(r) - 2delta/sqrt(4delta^2 + (1-delta)^2) >= 0", GE,
                  {make_form("as-stated", "F(r) - 2delta/sqrt(4delta^2 + (1-delta)^2)", true,
                             [](const auto& x) {
                               return lemma_6_3_as_stated(x[1] * x[0] / 3, sqr(x[0]), x[2]);
                             }),
                   make_form("scaled",
                             "2(1-3eps)sqrt((1-u)^2+u^2) - (1-u)(2w + 2sigma^3 - w^2 sigma)/sqrt(2-sigma^2)"
                             " - 2gamma(1+delta)u",
                             true, [](const auto& x) {
                               const auto& sigma = x[0];
                               const auto& w = x[1];
                               const auto b_over_s =
                                   (2 * w + 2 * sigma * sqr(sigma) - sqr(w) * sigma) / sqrt(2 - sqr(sigma));
                               return lemma_6_3_scaled(w * sigma / 3, sqr(sigma), b_over_s, x[2]);
                             })})},
       {0, true}},
      "lem-6.3-min-on-cor-6.6", correction));
  auto delta_high = [](const auto& x) { return q(9, 100) + x[1] * (q(21, 100) - 2 * x[0]); };
  out.push_back(corrected(
      {"lem-6.3-exact-min-high", reference, lines, quotes, statement + " (delta >= 9/100)",
       "eps <= 1/10, 9/100 <= delta <= 3/10 - 2eps (there 9eps^2 < delta), r^2 > 1 - (1-delta)^2",
       {"eps", "t", "u"},
       "delta = 9/100 + t(21/100 - 2eps), r = sqrt(2delta - delta^2) sqrt(1 + t'^2), t' = u/(1-u)",
       box({{0, q(1, 10)}, {0, 1}, {0, 1}}),
       {component("F(r) - 2delta/sqrt(4delta^2 + (1-delta)^2) >= 0", GE,
                  {make_form("as-stated", "F(r) - 2delta/sqrt(4delta^2 + (1-delta)^2)", true,
                             [delta_high](const auto& x) {
                               return lemma_6_3_as_stated(x[0], delta_high(x), x[2]);
                             }),
                   make_form("scaled",
                             "2(1-3eps)sqrt((1-u)^2+u^2) - (1-u)b/s - 2gamma(1+delta)u, "
                             "b = 6eps + 2delta^2 - 9eps^2, s = sqrt(2delta - delta^2)",
                             true, [delta_high](const auto& x) {
                               const auto& e = x[0];
                               const auto d = delta_high(x);
                               const auto b_over_s = (6 * e + 2 * sqr(d) - 9 * sqr(e)) /
                                                     sqrt(2 * d - sqr(d));
                               return lemma_6_3_scaled(e, d, b_over_s, x[2]);
                             })})},
       {0, true}},
      "lem-6.3-min-on-cor-6.6", correction));
}

// ---- Lemma 6.4 with the threshold its argument proves, and Corollary 6.6 on that range ------------
// δ*(ε, d) = (9ε² + 6ε(d−1))/(2d) (lem-6.4) increases to 3ε as d → ∞: 3ε − δ* = (6ε − 9ε²)/(2d)
// = εu(6 − 9ε)/2 ≥ 0 (eps-u-factored divides by εu > 0). So the contradiction is reached for δ > 3ε, every d ≥ f(x̂).
void lemma_6_4(std::vector<Claim>& out) {
  out.push_back(corrected(
      {"lem-6.4-corrected", "Lemma 6.4", "7330-7369",
       {"Combining Equations (6.3) and (6.5) plus using the fact that d ≥ f(x̂) implies that δ ≤ 9ε2"},
       "(6.3) and (6.5) with d >= f(x^) imply delta <= 3eps, i.e. (9eps^2 + 6eps(d-1))/(2d) <= 3eps: "
       "the lemma holds for delta > 3eps",
       "eps < 1/3, d >= 1", {"eps", "u"}, "u = 1/d in (0,1]", box({{0, q(1, 3)}, {0, 1}}),
       {component("delta*(eps,d) <= 3eps", GE,
                  {make_form("as-stated", "3eps - (9eps^2 + 6eps(d-1))/(2d), d = 1/u", true,
                             [](const auto& x) {
                               const auto d = 1 / x[1];
                               return 3 * x[0] - (9 * sqr(x[0]) + 6 * x[0] * (d - 1)) / (2 * d);
                             }),
                   make_form("u-form", "3eps - (9eps^2 u + 6eps(1-u))/2", true,
                             [](const auto& x) {
                               return 3 * x[0] - (9 * sqr(x[0]) * x[1] + 6 * x[0] * (1 - x[1])) / 2;
                             }),
                   make_form("eps-u-factored", "(3eps - delta*)/(eps u) = (6 - 9eps)/2", true,
                             [](const auto& x) { return (6 - 9 * x[0]) / 2; })})},
       {0, true}},
      "lem-6.4",
      "the threshold is delta > 3eps (the supremum over d >= f(x^) of delta*), not delta > 9eps^2"));
  // Corollary 6.6 rests on Lemma 6.4 (c and x on one side) and Lemma 6.3. With δ > 3ε its range
  // is 3ε < δ ≤ 3/10 − 2ε: non-empty only for ε < 3/50, and inside 9ε² < δ (3ε ≥ 9ε² for ε ≤ 1/3),
  // where lem-6.3-exact-min-low/-high certify the tan bound.
  out.push_back(corrected(
      {"cor-6.6-corrected", "Corollary 6.6 (with Lemma 6.4)", "7434-7467",
       {"By Lemma 6.3, cos β ≥ 1− δ − 6ε",
        "It can be verified that for ε ≤ 1/10, the inequality is enforced when 9ε2 < δ ≤ 3/10− 2ε"},
       "3eps < delta <= 3/10 - 2eps is non-empty and lies inside 9eps^2 < delta <= 3/10 - 2eps "
       "(where lem-6.3-exact-min-* certify tan beta <= (1-delta)/(2delta)): Sigma_delta is "
       "flow-tight for eps < 3/50, 3eps < delta <= 3/10 - 2eps",
       "eps < 3/50", {"eps"}, "", box({{0, q(3, 50)}}),
       {component("range non-empty: 3/10 - 2eps - 3eps >= 0", GE,
                  {make_form("as-stated", "3/10 - 5eps", true,
                             [](const auto& x) { return q(3, 10) - 5 * x[0]; })}),
        component("3eps >= 9eps^2", GE,
                  {make_form("as-stated", "3eps - 9eps^2", true,
                             [](const auto& x) { return 3 * x[0] - 9 * sqr(x[0]); })})},
       {0, true}},
      "cor-6.6",
      "Corollary 6.6 holds for eps < 3/50 and 3eps < delta <= 3/10 - 2eps: Lemma 6.4 gives c and x "
      "on one side only for delta > 3eps, and Lemma 6.3's exact minimum (not 1 - delta - 6eps) "
      "gives cos beta >= 2delta/sqrt(4delta^2 + (1-delta)^2)"));
}

// ---- Lemma 6.7 with its certified constant at λ ≤ 1/2, and Lemma 6.8's step -----------------------
// The bound ε²k/(1 − ε√k − ε²k), k = (1+λ)/(1−λ), increases with λ and ε; at λ = 1/2 (k = 3) it is
// 3ε²/(1 − √3ε − 3ε²) ≤ 3.7651ε² at ε = 1/10.
void lemma_6_7(std::vector<Claim>& out) {
  auto bound_over_eps2 = [](const auto& x) {
    const auto k = (1 + x[1]) / (1 - x[1]);
    return k / (1 - x[0] * sqrt(k) - sqr(x[0]) * k);
  };
  out.push_back(corrected(
      {"lem-6.7-corrected", "Lemma 6.7", "7479-7554", {"for λ < 1/2 and ε ≤ 1/10"},
       "eps^2 k/(1 - eps sqrt(k) - eps^2 k) <= 3.77 eps^2, k = (1+lambda)/(1-lambda)",
       "lambda <= 1/2, eps <= 1/10", {"eps", "lambda"}, "", box({{0, q(1, 10)}, {0, q(1, 2)}}),
       {component("bound <= 3.77 eps^2", GE,
                  {make_form("as-stated", "3.77 eps^2 - eps^2 k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [bound_over_eps2](const auto& x) {
                               return q(377, 100) * sqr(x[0]) - sqr(x[0]) * bound_over_eps2(x);
                             }),
                   make_form("eps-factored", "3.77 - k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [bound_over_eps2](const auto& x) {
                               return q(377, 100) - bound_over_eps2(x);
                             })})},
       {1, true}},
      "lem-6.7",
      "the constant at lambda <= 1/2, eps <= 1/10 is 3.77 (5/2 holds only for lambda <= 0.352): "
      "tau is contained in Sigma_delta for delta >= 3.77eps^2"));
  // Lemma 6.8: "‖c − ĉ‖ ≥ ½f(ĉ) since otherwise τ ⊂ Σ_{2.5ε²} while x ∈ τ is in S*_{9ε²}". Any
  // bound of Lemma 6.7 below 9ε² closes the step for every λ < 1/2; with Lemma 6.4's corrected
  // threshold (x ∈ S*_δ, δ > 3ε) the bound must be below 3ε. eps-factored: 9 − K and 3 − εK.
  out.push_back(corrected(
      {"lem-6.8-step", "Lemma 6.8 (with Lemma 6.7)", "7566-7572", {"since otherwise"},
       "eps^2 k/(1 - eps sqrt(k) - eps^2 k) < 9eps^2 and <= 3eps for every lambda <= 1/2: Lemma 6.8's "
       "step holds for every lambda < 1/2 (with delta > 9eps^2 as printed, delta > 3eps with "
       "lem-6.4-corrected)",
       "lambda <= 1/2, eps <= 1/10", {"eps", "lambda"}, "", box({{0, q(1, 10)}, {0, q(1, 2)}}),
       {component("bound < 9 eps^2", GT,
                  {make_form("eps-factored", "9 - k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [bound_over_eps2](const auto& x) { return 9 - bound_over_eps2(x); })}),
        component("bound <= 3 eps", GE,
                  {make_form("eps-factored", "3 - eps k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [bound_over_eps2](const auto& x) {
                               return 3 - x[0] * bound_over_eps2(x);
                             })})},
       {1, true}},
      "lem-6.7",
      "Lemma 6.8 needs only tau inside a tube thinner than x's: with lem-6.7-corrected's 3.77eps^2 "
      "the step holds for every lambda < 1/2, not only lambda <= 0.352"));
}

}  // namespace

std::vector<Claim> corrected_claims() {
  std::vector<Claim> out;
  lemma_4_10(out);
  lemma_4_16(out);
  lemma_6_3(out);
  lemma_6_4(out);
  lemma_6_7(out);
  return out;
}

}  // namespace flowcert::claims
