#include "flowcert/proofs/surfaces/torus_in_sphere.h"

#include "flowcert/proofs/surfaces/rational_trig.h"

#include <algorithm>
#include <cmath>

namespace flowcert::surfaces {

namespace {

Rational abs_q(const Rational& q) { return sgn(q) < 0 ? Rational(-q) : q; }

// |v| as an enclosure (the lower end may be below the true minimum when v straddles 0: still
// an enclosure).
Ival abs_ival(const Ival& v) { return ival_max(ival_max(v, -v), Ival(0)); }

}  // namespace

TorusInSphere::TorusInSphere(const Rational& R, const Rational& r, const Rational& Rs)
    : torus_(R, r), Rs_(Rs), L_(Rs + r) {
  a_ = L_ / 2;
  b2_ = (L_ * L_ - R * R) / 4;
  zstar_ = b2_ / a_;
}

std::string TorusInSphere::spec() const {
  return "torus-in-sphere:R=" + to_exact_string(R()) + ",r=" + to_exact_string(r()) +
         ",Rs=" + to_exact_string(Rs_);
}

std::optional<std::vector<Rational>> TorusInSphere::exact_point_near(int patch, const double* u) const {
  return trigonometric_exact_point(*this, patch, u);
}

std::vector<ParamBox> TorusInSphere::parameter_domain() const {
  return {ParamBox{0, {0.0, 0.0}, {kTwoPiUpper, kTwoPiUpper}},
          ParamBox{1, {0.0, -kHalfPiUpper}, {kTwoPiUpper, kHalfPiUpper}}};
}

Rational TorusInSphere::implicit_exact(const std::vector<Rational>& x) const {
  const Rational n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  return torus_.implicit_exact(x) * (n2 - Rs_ * Rs_);
}

Ival TorusInSphere::min_feature_size() const {
  return Ival(std::min<Rational>({r(), R() - r(), (Rs_ - R() - r()) / 2}));
}

int TorusInSphere::ellipse_side(const std::vector<Rational>& x) const {
  // a²b²·((ρ − R/2)²/a² + z²/b² − 1) = α − βρ with ρ² rational:
  // α = b²(ρ² + R²/4) + a²z² − a²b², β = b²R > 0.
  const Rational rho2 = x[0] * x[0] + x[1] * x[1];
  const Rational a2 = a_ * a_;
  const Rational alpha = b2_ * (rho2 + R() * R() / 4) + a2 * x[2] * x[2] - a2 * b2_;
  const Rational beta = b2_ * R();
  if (sgn(alpha) <= 0) return sgn(alpha) == 0 && sgn(rho2) == 0 ? 0 : -1;
  return sgn(alpha * alpha - beta * beta * rho2);
}

Ival TorusInSphere::ellipse_distance(const Ival& X, const Rational& Z) const {
  const Rational a2 = a_ * a_, gap = a2 - b2_;  // gap = R²/4 = a² − b²
  const Ival X2 = sqr(X);
  if (sgn(Z) == 0) {
    // On the major axis: d² = (a² − b²)u² − 2aXu + X² + b² over u = cos t ∈ [−1, 1]. Its
    // vertex value b²(1 − X²/(a² − b²)) is attained iff |X| ≤ (a² − b²)/a, and is a lower
    // bound otherwise; the endpoint value (a − |X|)² is always an upper bound.
    const Rational c2 = gap * gap / a2;
    const Ival endpoint = abs_ival(Ival(a_) - sqrt(X2));
    auto vertex = [&] { return sqrt(Ival(b2_) * (Ival(1) - X2 / Ival(gap))); };
    if (X2.upper() <= c2) return vertex();
    if (X2.lower() >= c2) return endpoint;
    const Ival v = vertex();
    return Ival(std::min(v.lower(), endpoint.lower()), std::max(v.upper(), endpoint.upper()));
  }
  // Eberly: the nearest point is (a²X/(a² + λ), b²Z/(b² + λ)) with λ the root of
  // G(λ) = a²X²/(a² + λ)² + b²Z²/(b² + λ)² − 1, decreasing on (−b², ∞). Bracket µ = b² + λ > 0
  // (relative precision where the root is close to −b²): G > 0 at lo, G < 0 at hi for every X
  // in the enclosure, so every root lies in [lo, hi]. The endpoints are doubles (exact).
  const Rational Z2 = Z * Z;
  const Ival a2_i(a2), gap_i(gap), b2z2_i(b2_ * Z2);
  auto G = [&](double mu) {
    const Ival m = ival(mu);
    return a2_i * X2 / sqr(gap_i + m) + b2z2_i / sqr(m) - Ival(1);
  };
  const double x2 = 0.5 * lower_double(X2) + 0.5 * upper_double(X2);
  const double a2_d = a2.get_d(), gap_d = gap.get_d(), b2z2_d = Rational(b2_ * Z2).get_d();
  auto G_double = [&](double mu) { return a2_d * x2 / ((gap_d + mu) * (gap_d + mu)) + b2z2_d / (mu * mu) - 1; };
  // µ ≤ b² + a|X| + b|Z| (each term of G is at most its numerator over λ², and the sum of
  // those is ≤ 1 for λ ≥ a|X| + b|Z|); the bound is checked below, not trusted.
  double hi_d = b2_.get_d() + 1 + a_.get_d() * (std::sqrt(x2) + std::abs(Z.get_d())) * 1.01;
  for (int i = 0; i < 64 && !(sgn(G(hi_d).upper()) < 0); ++i) hi_d *= 2;
  if (!(sgn(G(hi_d).upper()) < 0)) throw certified::IntervalDomainError("ellipse distance: no upper bracket");
  const double hi0 = hi_d;
  double lo_d = 0;
  // Plain bisection: while lo = 0 it halves hi, reaching a small root geometrically.
  for (int i = 0; i < 2000 && lo_d < hi_d; ++i) {
    const double mid = 0.5 * lo_d + 0.5 * hi_d;
    if (mid <= lo_d || mid >= hi_d) break;
    (G_double(mid) > 0 ? lo_d : hi_d) = mid;
  }
  double lo = 0, hi = hi0;
  bool bracketed = false;
  const double guess = 0.5 * lo_d + 0.5 * hi_d;
  for (int k = 40; k >= 16 && !bracketed && guess > 0; k -= 8) {
    const double w = std::ldexp(guess, -k);
    const double l = guess - w, h = guess + w;
    if (l > 0 && h < hi0 && sgn(G(l).lower()) > 0 && sgn(G(h).upper()) < 0) {
      lo = l;
      hi = h;
      bracketed = true;
    }
  }
  if (!bracketed) {
    // Certified bisection on (0, hi0]: G(0⁺) = +∞ since Z ≠ 0.
    for (int i = 0; i < 1100; ++i) {
      const double mid = 0.5 * lo + 0.5 * hi;
      if (mid <= lo || mid >= hi) break;
      const Ival g = G(mid);
      if (sgn(g.lower()) > 0) {
        lo = mid;
      } else if (sgn(g.upper()) < 0) {
        hi = mid;
      } else {
        break;  // the enclosure of X cannot separate further
      }
    }
  }
  if (!(lo > 0)) {
    // No positive lower bound on µ (never seen in practice): fall back to the trivial bounds
    // 0 ≤ dist ≤ distance to the vertex (a, 0).
    return Ival(Rational(0), Rational(upper_double(sqrt(sqr(abs_ival(X) - Ival(a_)) + Ival(Z2)))));
  }
  const Ival mu = ival(lo, hi);
  const Ival lambda = mu - Ival(b2_);
  // q − x̂ = λ·(X/(a² + λ), Z/(b² + λ)).
  const Ival d = abs_ival(lambda) * sqrt(X2 / sqr(gap_i + mu) + Ival(Z2) / sqr(mu));
  return ival_max(d, Ival(0));
}

Ival TorusInSphere::medial_distance(const std::vector<Rational>& z) const {
  const Rational rho2 = z[0] * z[0] + z[1] * z[1];
  const Ival rho = sqrt(Ival(rho2)), z2(z[2] * z[2]), R(this->R());
  const Ival to_core = sqrt(sqr(rho - R) + z2);
  const Rational height = abs_q(z[2]);
  const Ival to_segment =
      height <= zstar_ ? rho : sqrt(Ival(rho2 + (height - zstar_) * (height - zstar_)));
  const Ival near = ival_min(to_core, to_segment);
  // g(q) = ‖q‖ + ‖q − c‖ is 2-Lipschitz and 𝓔 = {g = L}, so dist(q, 𝓔) ≥ |g(q) − L|/2: when
  // that already exceeds the other two distances the ellipse cannot be nearest.
  const Ival lipschitz = abs_ival(sqrt(Ival(rho2) + z2) + to_core - Ival(L_)) / Ival(2);
  if (lipschitz.lower() >= near.upper()) return near;
  return ival_min(near, ellipse_distance(rho - R / Ival(2), z[2]));
}

double TorusInSphere::medial_distance_double(const double* z) const {
  const double R = this->R().get_d(), a = a_.get_d(), b2 = b2_.get_d(), zs = zstar_.get_d();
  const double rho = std::hypot(z[0], z[1]), h = std::abs(z[2]);
  const double to_core = std::hypot(rho - R, z[2]);
  const double to_segment = h <= zs ? rho : std::hypot(rho, h - zs);
  const double X = rho - R / 2, gap = a * a - b2;
  double to_ellipse;
  if (h == 0) {
    to_ellipse = std::abs(X) <= gap / a ? std::sqrt(std::max(0.0, b2 * (1 - X * X / gap)))
                                        : std::abs(a - std::abs(X));
  } else {
    double lo = 0, hi = b2 + 1 + a * (std::abs(X) + h);
    for (int i = 0; i < 2000 && lo < hi; ++i) {
      const double mid = 0.5 * lo + 0.5 * hi;
      if (mid <= lo || mid >= hi) break;
      const double G = a * a * X * X / ((gap + mid) * (gap + mid)) + b2 * h * h / (mid * mid) - 1;
      (G > 0 ? lo : hi) = mid;
    }
    const double mu = 0.5 * lo + 0.5 * hi, lambda = mu - b2;
    to_ellipse = std::abs(lambda) * std::hypot(X / (gap + mu), h / mu);
  }
  return std::min({to_core, to_segment, to_ellipse});
}

Ival TorusInSphere::feature_size_over(const ParamBox& box) const {
  // Both patches have θ = u₀ as the angle about the z axis, so the box's image is the
  // rotation of the meridian arc X({0} × [u₁]); on it the point at the centre has y = 0 and
  // ρ = |x| exactly.
  const ParamBox meridian{box.patch, {0.0, box.lo[1]}, {0.0, box.hi[1]}};
  return Surface::feature_size_over(meridian);
}

double TorusInSphere::feature_size_double(int patch, const double* u) const {
  const std::array<double, 3> y = point_double(patch, u);
  return medial_distance_double(y.data());
}

GroundTruth TorusInSphere::torus_side(const std::vector<Rational>& x, GroundTruth g) const {
  // x in V or in W with the torus strictly closer: the torus alone gives x̂ and s (torus.h).
  const Ival R(this->R()), r(this->r());
  const Rational rho2 = x[0] * x[0] + x[1] * x[1];
  const GroundTruth t = torus_.ground_truth(x);
  g.closest_status = t.closest_status;
  g.closest = t.closest;
  g.distance = t.distance;
  if (t.closest_status == GroundTruth::Closest::OnMedialAxis) {
    // The core circle (in V) or the axis segment (in W): x̌ = x. For the core, every closest
    // point has f ≤ r (the core is at distance r) and ≥ f₀; on the axis the closest circle is
    // one orbit of the rotation, along which f is constant.
    g.centre = t.centre;
    g.mu = g.distance;
    g.m = Ival(0);
    g.feature_size = sgn(rho2) == 0 ? feature_size_at(g.closest)
                                    : Ival(min_feature_size().lower(), this->r());
    return g;
  }
  g.feature_size = feature_size_at(g.closest);
  if (g.side == CGAL::ON_POSITIVE_SIDE) {  // in V: the inner medial ball of the torus alone
    g.centre = t.centre;
    g.mu = t.mu;
    g.m = t.m;
    return g;
  }
  // In W: x̌ = c + w·v, w = min(w_𝓔, w_axis).
  const Ival rho = sqrt(Ival(rho2));
  const Ival d = sqrt(sqr(rho - R) + Ival(x[2] * x[2]));
  const Ival cos_phi = (rho - R) / d, sin_phi = Ival(x[2]) / d;
  const Ival L(L_);
  Ival w = (sqr(L) - sqr(R)) / (Ival(2) * (L + R * cos_phi));
  if (rho2 < this->R() * this->R()) {  // cos φ < 0, decided exactly: the ray meets the axis
    if (sgn(cos_phi.upper()) < 0) {
      w = ival_min(w, -R / cos_phi);
    } else if ((R / Ival(-cos_phi.lower())).lower() < w.upper()) {
      // |cos φ| is below the enclosure's resolution, so w_axis = R/|cos φ| is huge; give up
      // rather than guess which of the two is smaller.
      throw certified::IntervalDomainError("torus-in-sphere: cos φ not separated from 0");
    }
  }
  const Ival rho_c = R + w * cos_phi;
  g.centre = {rho_c * Ival(x[0]) / rho, rho_c * Ival(x[1]) / rho, w * sin_phi};
  g.mu = w - r;
  g.m = w - d;
  return g;
}

GroundTruth TorusInSphere::ground_truth(const std::vector<Rational>& x) const {
  GroundTruth g;
  g.x = x;
  g.side = side(x);
  const Rational n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  const int on_sphere = sgn(n2 - Rs_ * Rs_);
  const int on_torus = sgn(torus_.implicit_exact(x));
  if (g.side == CGAL::ON_ORIENTED_BOUNDARY) {
    for (const Rational& c : x) g.closest.emplace_back(c);
    g.distance = Ival(0);
    g.feature_size = feature_size_at(g.closest);
    return g;
  }
  if (on_torus < 0) return torus_side(x, g);  // in V
  const Ival norm_x = sqrt(Ival(n2)), Rs(Rs_);
  auto sphere_point = [&] {
    std::vector<Ival> p;
    for (const Rational& c : x) p.push_back(Rs * Ival(c) / norm_x);
    return p;
  };
  if (on_sphere > 0) {  // in E: radial projection, x̌ at infinity
    g.closest = sphere_point();
    g.distance = norm_x - Rs;
    g.feature_size = feature_size_at(g.closest);
    g.centre_at_infinity = true;
    return g;
  }
  // In W = S.
  const int e = ellipse_side(x);
  if (e < 0) return torus_side(x, g);
  g.closest = sphere_point();
  g.distance = Rs - norm_x;
  if (e == 0) {
    // On 𝓔: the sphere point (shown) and the torus point(s) are both closest.
    g.closest_status = GroundTruth::Closest::OnMedialAxis;
    const GroundTruth t = torus_.ground_truth(x);
    g.feature_size = hull(feature_size_at(g.closest), feature_size_at(t.closest));
    for (const Rational& c : x) g.centre.emplace_back(c);
    g.mu = g.distance;
    g.m = Ival(0);
    return g;
  }
  g.feature_size = feature_size_at(g.closest);
  const Ival L(L_), R(this->R());
  const Ival cos_alpha = sqrt(Ival(x[0] * x[0] + x[1] * x[1])) / norm_x;
  const Ival sigma = (sqr(L) - sqr(R)) / (Ival(2) * (L - R * cos_alpha));
  for (const Rational& c : x) g.centre.push_back(sigma * Ival(c) / norm_x);
  g.mu = Rs - sigma;
  g.m = norm_x - sigma;
  return g;
}

}  // namespace flowcert::surfaces
