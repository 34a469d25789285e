// The thesis's numeric steps ("it can be verified", "plugging in the values", ...) as claims.
//
// Conventions. f(x̂) is the unit of length, as in the thesis. Decimal constants are the exact
// rationals they denote (0.14 = 7/50, 1.23 = 123/100); 1/√3, π and degree constants are MPFI
// enclosures. Open domain ends (ε > 0, λ < 1/2) are covered by the closed box: a claim certified
// on the closed box holds on the open domain. Forms after the first rewrite the thesis's expression
// by an exact algebraic identity whose derivation is given at the claim (mostly: dividing out the
// power of ε that vanishes at ε = 0, where no box can be certified otherwise); `sufficient` forms
// only imply the claim and are never used to refute.
#include "flowcert/proofs/claims/thesis_claims.h"
#include "flowcert/proofs/claims/internal/claim_building.h"

namespace flowcert::claims {

namespace {

using namespace building;

std::vector<Claim> build() {
  std::vector<Claim> claims;
  auto add = [&](Claim c) { claims.push_back(std::move(c)); };

  // ---- Theorem 3.3 (lines 3614-3745) ---------------------------------------------------------
  // Variables: e = ε² ∈ [0, 1/3] (ε ≤ 1/√3 exactly), u = 1/µ ∈ (0, 1] (µ ≥ 1, unbounded).
  // a = µ − ε²/2, D = a² − 2ε². In u: u·a = 1 − ue/2 =: A, u²D = A² − 2eu² =: E.
  const std::string thm33_domain = "eps <= 1/sqrt(3), mu >= 1";
  const std::string thm33_sub = "e = eps^2 in [0,1/3], u = 1/mu in (0,1]";
  add({"thm-3.3-disc", "Theorem 3.3", "3671-3678",
       {"is sufficient to have (µ− ε2/2)2 − 2ε2 ≥ 0"},
       "(mu - eps^2/2)^2 - 2 eps^2 >= 0", thm33_domain, {"e", "u"}, thm33_sub,
       box({{0, q(1, 3)}, {0, 1}}),
       {component("discriminant >= 0", GE,
                  {make_form("as-stated", "(1/u - e/2)^2 - 2e", true,
                             [](const auto& x) { return sqr(1 / x[1] - x[0] / 2) - 2 * x[0]; }),
                   make_form("mu-scaled", "u^2 * ((mu - e/2)^2 - 2e) = (1 - ue/2)^2 - 2eu^2", true,
                             [](const auto& x) {
                               return sqr(1 - x[1] * x[0] / 2) - 2 * x[0] * sqr(x[1]);
                             })})},
       {0, true}});
  // λmin = (a − √D)/2 = ε²/(a + √D) (multiply by a + √D: (a² − D)/2 = ε²), so
  // ε² − λmin = ε²(1 − 1/(a + √D)) = ε²(1 − u/(A + √E)).
  add({"thm-3.3-lmin", "Theorem 3.3", "3680-3701",
       {"The assumption of ε ≤ 1/ √ 3 can be written as 3ε2 ≤ 1", "rearranging results λmin ≤ ε2"},
       "lambda_min <= eps^2", thm33_domain, {"e", "u"}, thm33_sub, box({{0, q(1, 3)}, {0, 1}}),
       {component("eps^2 - lambda_min >= 0", GE,
                  {make_form("as-stated", "e - (a - sqrt(a^2 - 2e))/2, a = 1/u - e/2", true,
                             [](const auto& x) {
                               const auto a = 1 / x[1] - x[0] / 2;
                               return x[0] - (a - sqrt(sqr(a) - 2 * x[0])) / 2;
                             }),
                   make_form("eps-factored", "(e - lambda_min)/e = 1 - u/(A + sqrt(A^2 - 2eu^2)), A = 1 - ue/2",
                             true, [](const auto& x) {
                               const auto A = 1 - x[1] * x[0] / 2;
                               return 1 - x[1] / (A + sqrt(sqr(A) - 2 * x[0] * sqr(x[1])));
                             })})},
       {0, true}});
  // λmax − µ + 2ε² = (√D − a)/2 + 7ε²/4 = −ε²/(a + √D) + 3ε²/2 = ε²(3/2 − u/(A + √E)).
  add({"thm-3.3-lmax", "Theorem 3.3", "3702-3742",
       {"As for λmax, using the inequality", "≥ µ− 2ε2."}, "lambda_max >= mu - 2 eps^2",
       thm33_domain, {"e", "u"}, thm33_sub, box({{0, q(1, 3)}, {0, 1}}),
       {component("lambda_max - mu + 2eps^2 >= 0", GE,
                  {make_form("as-stated", "(a + sqrt(a^2 - 2e))/2 - 1/u + 2e, a = 1/u - e/2", true,
                             [](const auto& x) {
                               const auto a = 1 / x[1] - x[0] / 2;
                               return (a + sqrt(sqr(a) - 2 * x[0])) / 2 - 1 / x[1] + 2 * x[0];
                             }),
                   make_form("eps-factored", "3/2 - u/(A + sqrt(A^2 - 2eu^2)), A = 1 - ue/2", true,
                             [](const auto& x) {
                               const auto A = 1 - x[1] * x[0] / 2;
                               return q(3, 2) - x[1] / (A + sqrt(sqr(A) - 2 * x[0] * sqr(x[1])));
                             })})},
       {0, true}});

  // ---- Corollary 3.9 (lines 3938-3955): cos∠ ≤ ε(1+ε)/(1−ε(1+2ε)), angle ≥ 70° for ε ≤ 1/5.
  add({"cor-3.9", "Corollary 3.9", "3938-3955",
       {"Thus for ε ≤ 1/5, the resulting angles are both larger than 70 degrees"},
       "arccos(eps(1+eps)/(1-eps(1+2eps))) >= 70 deg", "eps <= 1/5", {"eps"}, "",
       box({{0, q(1, 5)}}),
       {component("angle >= 70 deg", GE,
                  {make_form("as-stated", "acos(eps(1+eps)/(1-eps(1+2eps))) - 70 deg", true,
                             [](const auto& x) {
                               return acos(x[0] * (1 + x[0]) / (1 - x[0] * (1 + 2 * x[0]))) -
                                      degrees(70);
                             })})},
       {0, true}});

  // ---- Corollary 3.11 (lines 4006-4057): 3 asin(ε/(1−ε)) + asin(ε/((1−2ε²)(1−ε))) < 60°.
  add({"cor-3.11", "Corollary 3.11", "4006-4057",
       {"To complete the proof we simply use ε ≤ 1/5 in the above bound"},
       "3 asin(eps/(1-eps)) + asin(eps/((1-2eps^2)(1-eps))) < 60 deg", "eps <= 1/5", {"eps"}, "",
       box({{0, q(1, 5)}}),
       {component("angle < 60 deg", GT,
                  {make_form("as-stated", "60 deg - 3 asin(eps/(1-eps)) - asin(eps/((1-2eps^2)(1-eps)))",
                             true, [](const auto& x) {
                               return degrees(60) - 3 * asin(x[0] / (1 - x[0])) -
                                      asin(x[0] / ((1 - 2 * sqr(x[0])) * (1 - x[0])));
                             })})},
       {0, true}});

  // ---- Lemma 3.17 with 3.15, 3.16 (lines 4211-4222, 4282-4295, 4323-4328) ---------------------
  // Lemma 3.16's bound arccos(A), A = (2δ(1−ε−δ) − ε²)/(2(1−δ)(δ+ε)), must be in [0,1] and below
  // Lemma 3.15's arctan((1−δ)/(2δ)), for ε ≤ 0.14, ε² ≤ δ ≤ 10ε². δ = tε², t ∈ [1, 10].
  // A = ε·Â with Â = (2t(1−ε−tε²) − 1)/(2(1−tε²)(1+tε)). For A ∈ [0,1] and B = (1−δ)/(2δ) > 0,
  // arccos A < arctan B ⟺ A > cos(arctan B) = 1/√(1+B²) ⟺ A²(4δ² + (1−δ)²) > 4δ²
  // ⟺ (dividing by ε²) Â²(4δ² + (1−δ)²) − 4t²ε² > 0 (and a negative value refutes for any A).
  {
    auto A = [](const auto& x) {
      const auto d = x[1] * sqr(x[0]);
      return (2 * d * (1 - x[0] - d) - sqr(x[0])) / (2 * (1 - d) * (d + x[0]));
    };
    auto Ahat = [](const auto& x) {
      const auto d = x[1] * sqr(x[0]);
      return (2 * x[1] * (1 - x[0] - d) - 1) / (2 * (1 - d) * (1 + x[1] * x[0]));
    };
    add({"lem-3.17", "Lemma 3.17 (with 3.15, 3.16)", "4211-4222, 4282-4295, 4323-4328",
         {"as can be checked by plugging in the values into the bounds provided by these two lemmas"},
         "0 <= A <= 1 and arccos(A) < arctan((1-delta)/(2 delta)), "
         "A = (2delta(1-eps-delta) - eps^2)/(2(1-delta)(delta+eps))",
         "eps <= 0.14, eps^2 <= delta <= 10 eps^2", {"eps", "t"}, "delta = t eps^2, t in [1,10]",
         box({{0, q(7, 50)}, {1, 10}}),
         {component("arccos argument >= 0", GE,
                    {make_form("as-stated", "A", true, A),
                     make_form("eps-factored", "A/eps", true, Ahat)}),
          component("arccos argument <= 1", GE,
                    {make_form("as-stated", "1 - A", true, [A](const auto& x) { return 1 - A(x); }),
                     make_form("eps-factored", "1 - eps * (A/eps)", true,
                               [Ahat](const auto& x) { return 1 - x[0] * Ahat(x); })}),
          component("arccos(A) < arctan((1-delta)/(2delta))", GT,
                    {make_form("as-stated", "atan((1-delta)/(2delta)) - acos(A)", true,
                               [A](const auto& x) {
                                 const auto d = x[1] * sqr(x[0]);
                                 return atan((1 - d) / (2 * d)) - acos(A(x));
                               }),
                     make_form("squared-eps-factored",
                               "(A/eps)^2 (4delta^2 + (1-delta)^2) - 4 t^2 eps^2", true,
                               [Ahat](const auto& x) {
                                 const auto d = x[1] * sqr(x[0]);
                                 return sqr(Ahat(x)) * (4 * sqr(d) + sqr(1 - d)) -
                                        4 * sqr(x[1]) * sqr(x[0]);
                               })})},
         {0, true}});
  }

  // ---- Lemma 4.3 (lines 4638-4687), θ = π/2 − 1.1ε, β ≤ ε/(1−3ε) ------------------------------
  add({"lem-4.3", "Lemma 4.3", "4638-4687",
       {"which is a contradiction for ε ≤ 0.05"},
       "eps/(1-3eps) < theta and sin(1.1eps) cos(1.1eps + eps/(1-3eps)) >= eps/(1-eps) "
       "(the contradiction)",
       "eps <= 0.05", {"eps"}, "", box({{0, q(1, 20)}}),
       {component("beta bound < theta", GT,
                  {make_form("as-stated", "pi/2 - 1.1eps - eps/(1-3eps)", true,
                             [](const auto& x) {
                               return pi() / 2 - q(11, 10) * x[0] - x[0] / (1 - 3 * x[0]);
                             })}),
        component("contradiction", GE,
                  {make_form("as-stated", "sin(1.1eps) cos(1.1eps + eps/(1-3eps)) - eps/(1-eps)", true,
                             [](const auto& x) {
                               return sin(q(11, 10) * x[0]) *
                                          cos(q(11, 10) * x[0] + x[0] / (1 - 3 * x[0])) -
                                      x[0] / (1 - x[0]);
                             }),
                   make_form("eps-factored",
                             "1.1 sinc(1.1eps) cos(1.1eps + eps/(1-3eps)) - 1/(1-eps)", true,
                             [](const auto& x) {
                               return q(11, 10) * sinc(q(11, 10) * x[0]) *
                                          cos(q(11, 10) * x[0] + x[0] / (1 - 3 * x[0])) -
                                      1 / (1 - x[0]);
                             })})},
       {0, true}});

  // ---- Lemma 4.4 (lines 4688-4722): 2cos²θ/(1 − 3cos θ) ≤ 3ε², cos θ = sin(1.1ε) ---------------
  add({"lem-4.4", "Lemma 4.4", "4688-4722",
       {"for ε ≤ 0.05 and θ = π/2− 1.1ε"},
       "2 cos^2(theta)/(1 - 3 cos(theta)) <= 3 eps^2, theta = pi/2 - 1.1 eps",
       "eps <= 0.05", {"eps"}, "", box({{0, q(1, 20)}}),
       {component("1 - 3 cos(theta) > 0", GT,
                  {make_form("as-stated", "1 - 3 cos(pi/2 - 1.1eps)", true,
                             [](const auto& x) { return 1 - 3 * cos(pi() / 2 - q(11, 10) * x[0]); })}),
        component("bound <= 3eps^2", GE,
                  {make_form("as-stated", "3eps^2 - 2cos^2(theta)/(1 - 3cos(theta))", true,
                             [](const auto& x) {
                               const auto c = cos(pi() / 2 - q(11, 10) * x[0]);
                               return 3 * sqr(x[0]) - 2 * sqr(c) / (1 - 3 * c);
                             }),
                   make_form("eps-factored", "3 - 2 (1.1 sinc(1.1eps))^2/(1 - 3 sin(1.1eps))", true,
                             [](const auto& x) {
                               return 3 - 2 * sqr(q(11, 10) * sinc(q(11, 10) * x[0])) /
                                              (1 - 3 * sin(q(11, 10) * x[0]));
                             })})},
       {0, true}});

  // ---- Corollary 4.7 (lines 4787-4824): (ε+ξ)/(1−ε−2ξ) with ξ = 3ε² (Σ^O_M ⊂ Σ_{3ε²}, Thm 4.6)
  // and ξ = ε² (surface critical points, Cor 3.4); both need ξ < (1−ε)/2.
  add({"cor-4.7-1.23", "Corollary 4.7", "4787-4824",
       {"Using ε ≤ 0.05 along with Theorem 4.6 implies the bounds"},
       "(eps + 3eps^2)/(1 - eps - 6eps^2) <= 1.23 eps (xi = 3eps^2 < (1-eps)/2)", "eps <= 0.05",
       {"eps"}, "", box({{0, q(1, 20)}}),
       {component("xi < (1-eps)/2", GT,
                  {make_form("as-stated", "(1-eps)/2 - 3eps^2", true,
                             [](const auto& x) { return (1 - x[0]) / 2 - 3 * sqr(x[0]); })}),
        component("bound <= 1.23 eps", GE,
                  {make_form("as-stated", "1.23eps - (eps+3eps^2)/(1-eps-6eps^2)", true,
                             [](const auto& x) {
                               return q(123, 100) * x[0] -
                                      (x[0] + 3 * sqr(x[0])) / (1 - x[0] - 6 * sqr(x[0]));
                             }),
                   make_form("eps-factored", "1.23 - (1+3eps)/(1-eps-6eps^2)", true,
                             [](const auto& x) {
                               return q(123, 100) - (1 + 3 * x[0]) / (1 - x[0] - 6 * sqr(x[0]));
                             })})},
       {0, true}});
  add({"cor-4.7-1.12", "Corollary 4.7", "4787-4824",
       {"we invoke Corollary 3.4, instead"},
       "(eps + eps^2)/(1 - eps - 2eps^2) <= 1.12 eps (xi = eps^2 < (1-eps)/2)", "eps <= 0.05",
       {"eps"}, "", box({{0, q(1, 20)}}),
       {component("xi < (1-eps)/2", GT,
                  {make_form("as-stated", "(1-eps)/2 - eps^2", true,
                             [](const auto& x) { return (1 - x[0]) / 2 - sqr(x[0]); })}),
        component("bound <= 1.12 eps", GE,
                  {make_form("as-stated", "1.12eps - (eps+eps^2)/(1-eps-2eps^2)", true,
                             [](const auto& x) {
                               return q(112, 100) * x[0] -
                                      (x[0] + sqr(x[0])) / (1 - x[0] - 2 * sqr(x[0]));
                             }),
                   make_form("eps-factored", "1.12 - (1+eps)/(1-eps-2eps^2)", true,
                             [](const auto& x) {
                               return q(112, 100) - (1 + x[0]) / (1 - x[0] - 2 * sqr(x[0]));
                             })})},
       {0, true}});

  // ---- Lemma 4.9 (lines 4848-4866): β(λ) ≤ 4λ for λ ≤ 1/4 --------------------------------------
  add({"lem-4.9", "Lemma 4.9", "4848-4866",
       {"≤ 4λ, for λ ≤ 1"},
       "beta(lambda) = asin(lambda) + asin(2/sqrt(3) sin(2 asin(lambda))) <= 4 lambda",
       "lambda <= 1/4", {"lambda"}, "", box({{0, q(1, 4)}}),
       {component("beta(lambda) <= 4 lambda", GE,
                  {make_form("as-stated", "4 lambda - beta(lambda)", true,
                             [](const auto& x) { return 4 * x[0] - beta(x[0]); }),
                   make_form("lambda-factored", "4 - beta(lambda)/lambda (asinc/sinc form)", true,
                             [](const auto& x) { return 4 - beta_over_arg(x[0]); })})},
       {0, true}});

  // ---- Lemma 4.10 (lines 4875-5025) -------------------------------------------------------------
  // Lemma 4.8 with ‖p − q‖ ≤ 2.46εf(p) gives an angle > π/2 − arcsin(1.23ε); the text uses
  // "at least π/2 − 1.23ε", i.e. arcsin(1.23ε) ≤ 1.23ε.
  add({"lem-4.10-edge-angle", "Lemma 4.10", "4834-4846, 4939-4941",
       {"q − p makes an angle of at least π 2 − 1.23ε < θ"},
       "pi/2 - asin(1.23 eps) >= pi/2 - 1.23 eps (Lemma 4.8 read as 'at least pi/2 - 1.23eps')",
       "0 < eps <= 0.05", {"eps"}, "", box({{0, q(1, 20)}}),
       {component("asin(1.23eps) <= 1.23eps", GE,
                  {make_form("as-stated", "1.23eps - asin(1.23eps)", true,
                             [](const auto& x) { return q(123, 100) * x[0] - asin(q(123, 100) * x[0]); })})},
       {0, true}});
  // "It can be verified that this bound results a smaller angle than the one obtained above ...
  // whenever the two bounds are defined, for any 0 < ε ≤ 0.05 and 0 < ρ < 1" (lines 5023-5025).
  // arcsin is increasing, so comparing the arguments suffices (sufficient form, scaled by ρ/ε):
  // general·ρ/ε = 1.23·2.46·sinc(1.23ε)/(asinc(ρ/2.46)·sinc(a/2)), a = asin(ρ/2.46);
  // special·ρ/ε = 2.24·1.12·sinc(1.12ε).
  add({"lem-4.10-compare", "Lemma 4.10", "5005-5025",
       {"It can be verified that the this bound results a smaller angle than the one obtained above"},
       "asin(cos(pi/2 - 1.12eps)/(2rho/4.48)) <= asin(sin(1.23eps)/(2 sin(asin(rho/2.46)/2))) "
       "where both are defined",
       "0 < eps <= 0.05, 0 < rho < 1", {"eps", "rho"}, "", box({{0, q(1, 20)}, {0, 1}}),
       {component("special-case angle <= general angle", GE,
                  {make_form("as-stated", "asin(sin(1.23eps)/(2sin(asin(rho/2.46)/2))) - asin(cos(pi/2-1.12eps)/(2rho/4.48))",
                             true, [](const auto& x) {
                               return asin(sin(q(123, 100) * x[0]) /
                                           (2 * sin(asin(x[1] / q(246, 100)) / 2))) -
                                      asin(cos(pi() / 2 - q(112, 100) * x[0]) /
                                           (2 * x[1] / q(448, 100)));
                             }),
                   make_form("arguments-scaled",
                             "1.23*2.46 sinc(1.23eps)/(asinc(rho/2.46) sinc(asin(rho/2.46)/2)) - 2.24*1.12 sinc(1.12eps)",
                             false, [](const auto& x) {
                               const auto a = asin(x[1] / q(246, 100));
                               return Rational(q(123, 100) * q(246, 100)) * sinc(q(123, 100) * x[0]) /
                                          (asinc(x[1] / q(246, 100)) * sinc(a / 2)) -
                                      Rational(q(224, 100) * q(112, 100)) * sinc(q(112, 100) * x[0]);
                             })})},
       {0, true}});

  // ---- Corollary 4.11 (lines 5027-5046) ---------------------------------------------------------
  add({"cor-4.11-18deg", "Corollary 4.11", "5027-5035",
       {"gives an upper bound of 18 degrees"},
       "asin(sin(1.23eps)/(2 sin(asin(rho/2.46)/2))) <= 18 deg", "eps <= 0.05, 1/2 <= rho < 1",
       {"eps", "rho"}, "", box({{0, q(1, 20)}, {q(1, 2), 1}}),
       {component("Lemma 4.10 bound <= 18 deg", GE,
                  {make_form("as-stated", "18 deg - asin(sin(1.23eps)/(2sin(asin(rho/2.46)/2)))", true,
                             [](const auto& x) {
                               return degrees(18) - asin(sin(q(123, 100) * x[0]) /
                                                         (2 * sin(asin(x[1] / q(246, 100)) / 2)));
                             })})},
       {0, true}});
  add({"cor-4.11-1.3eps", "Corollary 4.11", "5040-5042",
       {"≤ (6ε2 + ε)f(x̂) ≤ 1.3εf(x̂), for ε ≤ 0.05"}, "6eps^2 + eps <= 1.3 eps",
       "eps <= 0.05", {"eps"}, "", box({{0, q(1, 20)}}),
       {component("6eps^2 + eps <= 1.3eps", GE,
                  {make_form("as-stated", "1.3eps - 6eps^2 - eps", true,
                             [](const auto& x) { return q(13, 10) * x[0] - 6 * sqr(x[0]) - x[0]; }),
                   make_form("eps-factored", "0.3 - 6eps", true,
                             [](const auto& x) { return q(3, 10) - 6 * x[0]; })})},
       {0, true}});
  add({"cor-4.11-5deg", "Corollary 4.11", "5042-5046",
       {"is at most 1.3ε/(1 − 3 · 1.3ε) ≤ 5◦"}, "1.3eps/(1 - 3*1.3eps) <= 5 deg",
       "eps <= 0.05", {"eps"}, "", box({{0, q(1, 20)}}),
       {component("normal angle <= 5 deg", GE,
                  {make_form("as-stated", "5 deg - 1.3eps/(1 - 3.9eps)", true,
                             [](const auto& x) {
                               return degrees(5) - q(13, 10) * x[0] / (1 - q(39, 10) * x[0]);
                             })})},
       {0, true}});

  // ---- Lemma 4.15 (lines 5200-5228) -------------------------------------------------------------
  add({"lem-4.15-beta", "Lemma 4.15", "5211-5217",
       {"is at most β(1.23ε) ≤ 5ε"}, "beta(1.23 eps) <= 5 eps", "eps <= 0.01",
       {"eps"}, "", box({{0, q(1, 100)}}),
       {component("beta(1.23eps) <= 5eps", GE,
                  {make_form("as-stated", "5eps - beta(1.23eps)", true,
                             [](const auto& x) { return 5 * x[0] - beta(q(123, 100) * x[0]); }),
                   make_form("eps-factored", "5 - 1.23 beta(1.23eps)/(1.23eps)", true,
                             [](const auto& x) {
                               return 5 - q(123, 100) * beta_over_arg(q(123, 100) * x[0]);
                             })})},
       {0, true}});
  add({"lem-4.15-normals", "Lemma 4.15 (and 4.16)", "5219-5228, 5307-5319",
       {"1− 3 · 2.46ε ≤ 3ε for ε ≤ 0.01"},
       "2.46eps/(1 - 3*2.46eps) <= 3 eps", "eps <= 0.01", {"eps"}, "", box({{0, q(1, 100)}}),
       {component("2.46eps/(1-7.38eps) <= 3eps", GE,
                  {make_form("as-stated", "3eps - 2.46eps/(1 - 7.38eps)", true,
                             [](const auto& x) {
                               return 3 * x[0] - q(246, 100) * x[0] / (1 - q(738, 100) * x[0]);
                             }),
                   make_form("eps-factored", "3 - 2.46/(1 - 7.38eps)", true,
                             [](const auto& x) {
                               return 3 - q(246, 100) / (1 - q(738, 100) * x[0]);
                             })})},
       {0, true}});

  // ---- Lemma 4.16 (lines 5273-5540), ρ ≥ 1/3, ε ≤ 0.01 --------------------------------------------
  add({"lem-4.16-asin", "Lemma 4.16", "5486-5501",
       {"13ε > arcsin ( ρ 2.46 )", "in particular for ε0 ≤ 0.01 when ρ ≥ 1/3"},
       "13 eps <= asin(rho/2.46) (so that 13eps > asin(rho/2.46) is contradicted)",
       "eps <= 0.01, 1/3 <= rho < 1", {"eps", "rho"}, "", box({{0, q(1, 100)}, {q(1, 3), 1}}),
       {component("asin(rho/2.46) - 13eps >= 0", GE,
                  {make_form("as-stated", "asin(rho/2.46) - 13eps", true,
                             [](const auto& x) { return asin(x[1] / q(246, 100)) - 13 * x[0]; })})},
       {0, true}});
  add({"lem-4.16-reach", "Lemma 4.16", "5517-5530",
       {"where the middle inequality holds for ε ≤ 0.01 and ρ ≥ 1/3"},
       "2*1.23eps sin(1.1eps)/cos(9.1eps) < delta/2 = rho eps/2", "eps <= 0.01, 1/3 <= rho < 1",
       {"eps", "rho"}, "delta = rho eps", box({{0, q(1, 100)}, {q(1, 3), 1}}),
       {component("2.46 eps sin(1.1eps)/cos(9.1eps) < rho eps/2", GT,
                  {make_form("as-stated", "rho eps/2 - 2.46eps sin(1.1eps)/cos(9.1eps)", true,
                             [](const auto& x) {
                               return x[1] * x[0] / 2 - q(246, 100) * x[0] * sin(q(11, 10) * x[0]) /
                                                            cos(q(91, 10) * x[0]);
                             }),
                   make_form("eps-factored", "rho/2 - 2.46 sin(1.1eps)/cos(9.1eps)", true,
                             [](const auto& x) {
                               return x[1] / 2 -
                                      q(246, 100) * sin(q(11, 10) * x[0]) / cos(q(91, 10) * x[0]);
                             })})},
       {0, true}});
  add({"lem-4.16-cone-angle", "Lemma 4.16", "5510-5513",
       {"ms makes an angle of at least π 2 − 1.23ε > θ"},
       "pi/2 - 1.23eps > theta = pi/2 - 1.1eps (so that m lies between O_s and M_s)",
       "0 < eps <= 0.01", {"eps"}, "", box({{0, q(1, 100)}}),
       {component("pi/2 - 1.23eps > pi/2 - 1.1eps", GT,
                  {make_form("as-stated", "(pi/2 - 1.23eps) - (pi/2 - 1.1eps)", true,
                             [](const auto& x) {
                               return (pi() / 2 - q(123, 100) * x[0]) - (pi() / 2 - q(11, 10) * x[0]);
                             })})},
       {0, true}});

  // ---- Lemma 5.1 (lines 6161-6168), Lemma 5.2 (lines 6171-6217) ---------------------------------
  add({"lem-5.1", "Lemma 5.1", "6161-6165",
       {"1− 2ε2 > 10ε2 implies"}, "1 - 2eps^2 > 10 eps^2", "eps <= 0.14", {"eps"}, "",
       box({{0, q(7, 50)}}),
       {component("1 - 2eps^2 > 10eps^2", GT,
                  {make_form("as-stated", "1 - 2eps^2 - 10eps^2", true,
                             [](const auto& x) { return 1 - 2 * sqr(x[0]) - 10 * sqr(x[0]); })})},
       {0, true}});
  add({"lem-5.2-xi", "Lemma 5.2", "6194-6210",
       {"if we use δ = 2ε2 and λ = ε2"},
       "xi/f0 = (1-eps^2)eps^2/(1+3eps^2) > 0 (the ball radius (delta-lambda)(1-lambda)/(1-lambda+2delta) "
       "at delta = 2eps^2, lambda = eps^2)",
       "0 < eps <= 0.14", {"eps"}, "", box({{0, q(7, 50)}}),
       {component("xi > 0", GT,
                  {make_form("as-stated", "(delta-lambda)(1-lambda)/(1-lambda+2delta), delta=2eps^2, lambda=eps^2", true,
                             [](const auto& x) {
                               const auto d = 2 * sqr(x[0]);
                               const auto l = sqr(x[0]);
                               return (d - l) * (1 - l) / (1 - l + 2 * d);
                             }),
                   make_form("eps-factored", "(1-eps^2)/(1+3eps^2)", true,
                             [](const auto& x) { return (1 - sqr(x[0])) / (1 + 3 * sqr(x[0])); })})},
       {0, true}});

  // ---- Lemma 6.3 (lines 7252-7328) ---------------------------------------------------------------
  // F(r) = (2r(1−3ε) − 6ε − 2δ² + 9ε²)/(2(1+δ)√(r² + (1−δ)² − 1)) on r² > 2δ − δ²; the proof
  // minimises over r. With r² = 2δ − δ² + t², t = u/(1−u), u ∈ (0,1), the root is t and
  // F(r) ≥ 1 − δ − 6ε ⟺ (× 2(1+δ)t(1−u) > 0)
  // K = 2(1−3ε)√((2δ−δ²)(1−u)² + u²) + (1−u)(9ε² − 6ε − 2δ²) − 2(1+δ)(1−δ−6ε)u ≥ 0.
  add({"lem-6.3-min", "Lemma 6.3", "7301-7314",
       {"It can be verified that its derivative has a unique root corresponding to a global minimum"},
       "F(r) >= 1 - delta - 6eps for every admissible r (the minimisation over r)",
       "eps <= 1/10, 0 < delta < 1, r^2 > 1 - (1-delta)^2", {"eps", "delta", "u"},
       "r = sqrt(2delta - delta^2 + t^2), t = u/(1-u), u in (0,1)",
       box({{0, q(1, 10)}, {0, 1}, {0, 1}}),
       {component("F(r) - (1 - delta - 6eps) >= 0", GE,
                  {make_form("as-stated", "F(r) - (1 - delta - 6eps)", true,
                             [](const auto& x) {
                               const auto& e = x[0];
                               const auto& d = x[1];
                               const auto t = x[2] / (1 - x[2]);
                               const auto r = sqrt(2 * d - sqr(d) + sqr(t));
                               const auto F = (2 * r * (1 - 3 * e) - 6 * e - 2 * sqr(d) + 9 * sqr(e)) /
                                              (2 * (1 + d) * sqrt(sqr(r) + sqr(1 - d) - 1));
                               return F - (1 - d - 6 * e);
                             }),
                   make_form("cleared", "K (see source)", true,
                             [](const auto& x) {
                               const auto& e = x[0];
                               const auto& d = x[1];
                               const auto& u = x[2];
                               return 2 * (1 - 3 * e) * sqrt((2 * d - sqr(d)) * sqr(1 - u) + sqr(u)) +
                                      (1 - u) * (9 * sqr(e) - 6 * e - 2 * sqr(d)) -
                                      2 * (1 + d) * (1 - d - 6 * e) * u;
                             })})},
       {0, true}});
  // Not a thesis statement: the same minimisation on the δ range Corollary 6.6 uses Lemma 6.3 on
  // (9ε² < δ ≤ 3/10 − 2ε, δ = 9ε² + t(3/10 − 2ε − 9ε²)), to decide whether that later use survives.
  add({"lem-6.3-min-on-cor-6.6", "Lemma 6.3 as used by Corollary 6.6", "7301-7314, 7434-7467",
       {"It can be verified that its derivative has a unique root corresponding to a global minimum",
        "the inequality is enforced when 9ε2 < δ ≤ 3/10− 2ε"},
       "F(r) >= 1 - delta - 6eps for every admissible r, on Corollary 6.6's delta range",
       "eps <= 1/10, 9eps^2 < delta <= 3/10 - 2eps, r^2 > 1 - (1-delta)^2", {"eps", "t", "u"},
       "delta = 9eps^2 + t(3/10 - 2eps - 9eps^2), r = sqrt(2delta - delta^2 + t'^2), t' = u/(1-u)",
       box({{0, q(1, 10)}, {0, 1}, {0, 1}}),
       {component("F(r) - (1 - delta - 6eps) >= 0", GE,
                  {make_form("as-stated", "F(r) - (1 - delta - 6eps)", true,
                             [](const auto& x) {
                               const auto& e = x[0];
                               const auto d = 9 * sqr(e) + x[1] * (q(3, 10) - 2 * e - 9 * sqr(e));
                               const auto t = x[2] / (1 - x[2]);
                               const auto r = sqrt(2 * d - sqr(d) + sqr(t));
                               const auto F = (2 * r * (1 - 3 * e) - 6 * e - 2 * sqr(d) + 9 * sqr(e)) /
                                              (2 * (1 + d) * sqrt(sqr(r) + sqr(1 - d) - 1));
                               return F - (1 - d - 6 * e);
                             }),
                   make_form("cleared", "K (see lem-6.3-min)", true,
                             [](const auto& x) {
                               const auto& e = x[0];
                               const auto d = 9 * sqr(e) + x[1] * (q(3, 10) - 2 * e - 9 * sqr(e));
                               const auto& u = x[2];
                               return 2 * (1 - 3 * e) * sqrt((2 * d - sqr(d)) * sqr(1 - u) + sqr(u)) +
                                      (1 - u) * (9 * sqr(e) - 6 * e - 2 * sqr(d)) -
                                      2 * (1 + d) * (1 - d - 6 * e) * u;
                             })})},
       {0, true}});
  // Not a thesis statement: certifies that the previous claim fails next to its lower end
  // δ = 9ε² for *every* ε ∈ (0, 1/10], so that no sub-domain ε ≤ b exists. With a = 2(1−3ε),
  // b = 6ε + 2δ² − 9ε², s² = 2δ − δ², C = 2(1+δ), F(r) = (a r − b)/(C√(r² − s²)) takes at
  // r* = a s²/b (admissible: r* > s ⟺ a s > b) the value √(a² − (b/s)²)/C (exact identity:
  // a r* − b = (a²s² − b²)/b, √(r*² − s²) = s√(a²s² − b²)/b). With δ = 9ε²h, h = 1 + v/100:
  // b/s = (6 − 9ε + 162ε³h²)/(3√(2h − 9ε²h²)), free of the 0/0 at ε = 0.
  {
    auto h = [](const auto& x) { return 1 + x[1] / 100; };
    auto b_over_s = [h](const auto& x) {
      const auto& e = x[0];
      return (6 - 9 * e + 162 * e * sqr(e) * sqr(h(x))) / (3 * sqrt(2 * h(x) - 9 * sqr(e) * sqr(h(x))));
    };
    add({"lem-6.3-min-fails-near-9eps2", "Lemma 6.3 as used by Corollary 6.6", "7301-7314, 7434-7467",
         {"It can be verified that its derivative has a unique root corresponding to a global minimum",
          "the inequality is enforced when 9ε2 < δ ≤ 3/10− 2ε"},
         "1 - delta - 6eps > F(r*) at delta = 9eps^2(1 + v/100), r* = a s^2/b (a certified failure of "
         "lem-6.3-min-on-cor-6.6 for every eps: it has no sub-domain eps <= b)",
         "0 < eps <= 1/10, 0 < v <= 1 (delta = 9eps^2(1 + v/100) is in 9eps^2 < delta <= 3/10 - 2eps)",
         {"eps", "v"}, "delta = 9eps^2(1 + v/100)", box({{0, q(1, 10)}, {0, 1}}),
         {component("r* admissible: a - b/s > 0", GT,
                    {make_form("as-stated", "2(1-3eps) - b/s", true,
                               [b_over_s](const auto& x) { return 2 * (1 - 3 * x[0]) - b_over_s(x); })}),
          component("1 - delta - 6eps - F(r*) > 0", GT,
                    {make_form("as-stated", "1 - delta - 6eps - F(a s^2/b)", true,
                               [h](const auto& x) {
                                 const auto& e = x[0];
                                 const auto d = 9 * sqr(e) * h(x);
                                 const auto a = 2 * (1 - 3 * e);
                                 const auto b = 6 * e + 2 * sqr(d) - 9 * sqr(e);
                                 const auto s2 = 2 * d - sqr(d);
                                 const auto r = a * s2 / b;
                                 return 1 - d - 6 * e - (a * r - b) / (2 * (1 + d) * sqrt(sqr(r) - s2));
                               }),
                     make_form("closed-form", "1 - delta - 6eps - sqrt(a^2 - (b/s)^2)/C", true,
                               [h, b_over_s](const auto& x) {
                                 const auto& e = x[0];
                                 const auto d = 9 * sqr(e) * h(x);
                                 return 1 - d - 6 * e -
                                        sqrt(sqr(2 * (1 - 3 * e)) - sqr(b_over_s(x))) / (2 * (1 + d));
                               })})},
         {0, true}});
  }
  // The value the text gives "at this minimum" (lines 7316-7325) against 1 − δ − 6ε.
  add({"lem-6.3-final", "Lemma 6.3", "7314-7328",
       {"Calculating the value of the function at this minimum gives us",
        "Elementary algebraic simplifications assuming that ε ≤ 1/10 entails the statement"},
       "G(eps,delta) >= 1 - delta - 6eps, G the displayed value at the minimum",
       "eps <= 1/10, 0 < delta < 1", {"eps", "delta"}, "", box({{0, q(1, 10)}, {0, 1}}),
       {component("G - (1 - delta - 6eps) >= 0", GE,
                  {make_form("as-stated",
                             "(-2d^2 - 6e + 9e^2 + 4(1-3e)(2-9e+9e^2)/(2+3e)) / "
                             "(2(1+d) sqrt(-1 + (1-d)^2 + 4(2-9e+9e^2)^2/(2+3e)^2)) - (1-d-6e)",
                             true, [](const auto& x) {
                               const auto& e = x[0];
                               const auto& d = x[1];
                               const auto w = 2 - 9 * e + 9 * sqr(e);
                               const auto num = -2 * sqr(d) - 6 * e + 9 * sqr(e) +
                                                4 * (1 - 3 * e) * w / (2 + 3 * e);
                               const auto den =
                                   2 * (1 + d) * sqrt(-1 + sqr(1 - d) + 4 * sqr(w) / sqr(2 + 3 * e));
                               return num / den - (1 - d - 6 * e);
                             })})},
       {0, true}});

  // ---- Lemma 6.4 (lines 7330-7369) ----------------------------------------------------------------
  // (6.3) R ≤ d − 1 + 3ε and (6.5) R² ≥ d² − 2d(1−δ) + 1 (d ≥ 1) combine to exactly
  // δ ≤ δ*(ε, d) = (9ε² + 6ε(d−1))/(2d) (take R = d − 1 + 3ε); the text concludes δ ≤ 9ε²,
  // i.e. claims δ*(ε, d) ≤ 9ε² for all d ≥ 1. u = 1/d ∈ (0, 1].
  add({"lem-6.4", "Lemma 6.4", "7330-7369",
       {"Combining Equations (6.3) and (6.5) plus using the fact that d ≥ f(x̂) implies that δ ≤ 9ε2"},
       "(6.3) and (6.5) with d >= f(x^) imply delta <= 9 eps^2, i.e. (9eps^2 + 6eps(d-1))/(2d) <= 9eps^2",
       "eps < 1/3, d >= 1", {"eps", "u"}, "u = 1/d in (0,1]", box({{0, q(1, 3)}, {0, 1}}),
       {component("delta*(eps,d) <= 9eps^2", GE,
                  {make_form("as-stated", "9eps^2 - (9eps^2 + 6eps(d-1))/(2d), d = 1/u", true,
                             [](const auto& x) {
                               const auto d = 1 / x[1];
                               return 9 * sqr(x[0]) - (9 * sqr(x[0]) + 6 * x[0] * (d - 1)) / (2 * d);
                             }),
                   make_form("u-form", "9eps^2 - (9eps^2 u + 6eps(1-u))/2", true,
                             [](const auto& x) {
                               return 9 * sqr(x[0]) -
                                      (9 * sqr(x[0]) * x[1] + 6 * x[0] * (1 - x[1])) / 2;
                             })})},
       {0, true}});

  // ---- Corollary 6.6 (lines 7434-7467) ------------------------------------------------------------
  // δ = 9ε² + t(3/10 − 2ε − 9ε²), t ∈ (0, 1]. Clearing the positive denominators 4δ² and
  // (1−δ−6ε)² gives (1−δ−6ε)²(4δ² + (1−δ)²) − 4δ² ≥ 0.
  {
    auto delta = [](const auto& x) {
      return 9 * sqr(x[0]) + x[1] * (q(3, 10) - 2 * x[0] - 9 * sqr(x[0]));
    };
    add({"cor-6.6", "Corollary 6.6", "7434-7467",
         {"It can be verified that for ε ≤ 1/10, the inequality is enforced when 9ε2 < δ ≤ 3/10− 2ε"},
         "1/(1-delta-6eps)^2 <= 1 + (1-delta)^2/(4delta^2) (with 1 - delta - 6eps > 0)",
         "eps <= 1/10, 9eps^2 < delta <= 3/10 - 2eps", {"eps", "t"},
         "delta = 9eps^2 + t(3/10 - 2eps - 9eps^2), t in (0,1]", box({{0, q(1, 10)}, {0, 1}}),
         {component("delta range non-empty", GT,
                    {make_form("as-stated", "3/10 - 2eps - 9eps^2", true,
                               [](const auto& x) { return q(3, 10) - 2 * x[0] - 9 * sqr(x[0]); })}),
          component("1 - delta - 6eps > 0", GT,
                    {make_form("as-stated", "1 - delta - 6eps", true,
                               [delta](const auto& x) { return 1 - delta(x) - 6 * x[0]; })}),
          component("tan bound", GE,
                    {make_form("as-stated", "1 + (1-delta)^2/(4delta^2) - 1/(1-delta-6eps)^2", true,
                               [delta](const auto& x) {
                                 const auto d = delta(x);
                                 return 1 + sqr(1 - d) / (4 * sqr(d)) - 1 / sqr(1 - d - 6 * x[0]);
                               }),
                     make_form("cleared", "(1-delta-6eps)^2 (4delta^2 + (1-delta)^2) - 4delta^2", true,
                               [delta](const auto& x) {
                                 const auto d = delta(x);
                                 return sqr(1 - d - 6 * x[0]) * (4 * sqr(d) + sqr(1 - d)) - 4 * sqr(d);
                               })})},
         {0, true}});
  }

  // ---- Lemma 6.7 (lines 7479-7554), k = (1+λ)/(1−λ) -----------------------------------------------
  add({"lem-6.7", "Lemma 6.7", "7479-7554",
       {"for λ < 1/2 and ε ≤ 1/10"},
       "eps^2 k/(1 - eps sqrt(k) - eps^2 k) <= (5/2) eps^2, k = (1+lambda)/(1-lambda)",
       "lambda < 1/2, eps <= 1/10", {"eps", "lambda"}, "", box({{0, q(1, 10)}, {0, q(1, 2)}}),
       {component("bound <= 5/2 eps^2", GE,
                  {make_form("as-stated", "5/2 eps^2 - eps^2 k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [](const auto& x) {
                               const auto k = (1 + x[1]) / (1 - x[1]);
                               return q(5, 2) * sqr(x[0]) -
                                      sqr(x[0]) * k / (1 - x[0] * sqrt(k) - sqr(x[0]) * k);
                             }),
                   make_form("eps-factored", "5/2 - k/(1 - eps sqrt(k) - eps^2 k)", true,
                             [](const auto& x) {
                               const auto k = (1 + x[1]) / (1 - x[1]);
                               return q(5, 2) - k / (1 - x[0] * sqrt(k) - sqr(x[0]) * k);
                             })})},
       {1, true}});

  // ---- Lemma 6.9 (lines 7604-7823), δ = λ = ε: r = ε√((1+ε)/(1−ε)), ℓ = ε√(2+ε) (Lemma 3.2) ----
  {
    auto r = [](const auto& x) { return x[0] * sqrt((1 + x[0]) / (1 - x[0])); };
    auto l = [](const auto& x) { return x[0] * sqrt(2 + x[0]); };
    add({"lem-6.9-flat", "Lemma 6.9", "7686-7706",
         {"≤ 13◦, for our choices of ε and δ"}, "beta(l/(1-r)) + 2r/(1-3r) <= 13 deg",
         "eps <= 0.03, delta = eps", {"eps"}, "", box({{0, q(3, 100)}}),
         {component("<= 13 deg", GE,
                    {make_form("as-stated", "13 deg - beta(l/(1-r)) - 2r/(1-3r)", true,
                               [r, l](const auto& x) {
                                 return degrees(13) - beta(l(x) / (1 - r(x))) - 2 * r(x) / (1 - 3 * r(x));
                               })})},
         {0, true}});
    add({"lem-6.9-11deg", "Lemma 6.9", "7716-7738",
         {"< 11◦, for δ = ε ≤ 0.03"}, "r/(1-3r) + beta(l/(1-r)) < 11 deg",
         "eps <= 0.03, delta = eps", {"eps"}, "", box({{0, q(3, 100)}}),
         {component("< 11 deg", GT,
                    {make_form("as-stated", "11 deg - r/(1-3r) - beta(l/(1-r))", true,
                               [r, l](const auto& x) {
                                 return degrees(11) - r(x) / (1 - 3 * r(x)) - beta(l(x) / (1 - r(x)));
                               })})},
         {0, true}});
    add({"lem-6.9-acute", "Lemma 6.9", "7738-7782",
         {"the angle between x− p and n+ τ is less than 90◦"},
         "r/(1-3r) + beta(l/(1-r)) + asin(r/l) < 90 deg (x - p makes an acute angle with n+_tau)",
         "eps <= 0.03, delta = eps", {"eps"}, "", box({{0, q(3, 100)}}),
         {component("< 90 deg", GT,
                    {make_form("as-stated", "90 deg - r/(1-3r) - beta(l/(1-r)) - asin(r/l)", true,
                               [r, l](const auto& x) {
                                 return degrees(90) - r(x) / (1 - 3 * r(x)) -
                                        beta(l(x) / (1 - r(x))) - asin(r(x) / l(x));
                               }),
                     make_form("ratio-simplified",
                               "same with r/l = sqrt((1+eps)/(1-eps))/sqrt(2+eps)", true,
                               [r, l](const auto& x) {
                                 return degrees(90) - r(x) / (1 - 3 * r(x)) -
                                        beta(l(x) / (1 - r(x))) -
                                        asin(sqrt((1 + x[0]) / (1 - x[0])) / sqrt(2 + x[0]));
                               })})},
         {0, true}});
  }
  return claims;
}

}  // namespace

const std::vector<Claim>& thesis_claims() {
  static const std::vector<Claim> claims = [] {
    // Each corrected statement right after the printed one it repairs.
    const std::vector<Claim> printed = build();
    const std::vector<Claim> corrected = corrected_claims();
    std::vector<Claim> all;
    for (const Claim& p : printed) {
      all.push_back(p);
      for (const Claim& c : corrected)
        if (c.corrects == p.id) all.push_back(c);
    }
    return all;
  }();
  return claims;
}

Ival lemma_4_9_beta(const Ival& lambda) { return beta(lambda); }

const Claim* find_claim(const std::string& id) {
  for (const Claim& c : thesis_claims())
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace flowcert::claims
