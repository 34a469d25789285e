#include "flowcert/proofs/surfaces/torus.h"

#include "flowcert/proofs/surfaces/rational_trig.h"

namespace flowcert::surfaces {

Torus::Torus(const Rational& R, const Rational& r) : R_(R), r_(r) {}

std::string Torus::spec() const {
  return "torus:R=" + to_exact_string(R_) + ",r=" + to_exact_string(r_);
}

std::optional<std::vector<Rational>> Torus::exact_point_near(int patch, const double* u) const {
  return trigonometric_exact_point(*this, patch, u);
}

std::vector<ParamBox> Torus::parameter_domain() const {
  return {ParamBox{0, {0.0, 0.0}, {kTwoPiUpper, kTwoPiUpper}}};
}

Rational Torus::implicit_exact(const std::vector<Rational>& x) const {
  const Rational rho2 = x[0] * x[0] + x[1] * x[1];
  const Rational s = rho2 + x[2] * x[2] + R_ * R_ - r_ * r_;
  return s * s - 4 * R_ * R_ * rho2;
}

Ival Torus::medial_distance(const std::vector<Rational>& z) const {
  // M = core circle ∪ z axis: dist = min(√((ρ − R)² + z²), ρ).
  const Rational rho2 = z[0] * z[0] + z[1] * z[1];
  const Ival rho = sqrt(Ival(rho2));
  const Ival to_core = sqrt(sqr(rho - Ival(R_)) + Ival(z[2] * z[2]));
  return ival_min(rho, to_core);
}

Ival Torus::feature_size_over(const ParamBox& box) const {
  const Ival phi = ival(box.lo[1], box.hi[1]);
  return ival_min(Ival(r_), Ival(R_) + Ival(r_) * cos(phi));
}

double Torus::feature_size_double(int, const double* u) const {
  return std::min(r_.get_d(), R_.get_d() + r_.get_d() * std::cos(u[1]));
}

Ival Torus::min_feature_size() const { return Ival(std::min<Rational>(r_, R_ - r_)); }

namespace {

/// sign(A·√X − C) for rationals A, C and X > 0, exactly.
CGAL::Sign sign_of_root_difference(const Rational& A, const Rational& X, const Rational& C) {
  const int a = sgn(A), c = sgn(C);
  if (a >= 0 && c <= 0) return a == 0 && c == 0 ? CGAL::ZERO : CGAL::POSITIVE;
  if (a <= 0 && c >= 0) return CGAL::NEGATIVE;
  const int squares = sgn(A * A * X - C * C);  // same signs: compare the squares
  return CGAL::Sign(a > 0 ? squares : -squares);
}

}  // namespace

std::optional<CGAL::Sign> Torus::medial_sphere_side(const std::vector<Rational>& x, const std::vector<Rational>& a) const {
  if (side(x) != CGAL::ON_NEGATIVE_SIDE) return std::nullopt;
  const Rational rho2 = x[0] * x[0] + x[1] * x[1];
  if (sgn(x[2]) == 0 && rho2 == R_ * R_) return std::nullopt;  // x on the core circle: x ∈ M
  // ‖a − x̌‖² − r² = ‖a‖² + R² − r² − 2R⟨a, (x₁, x₂, 0)⟩/ρ, of the sign of A·ρ − C
  const Rational A = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + R_ * R_ - r_ * r_;
  const Rational C = 2 * R_ * (a[0] * x[0] + a[1] * x[1]);
  return sign_of_root_difference(A, rho2, C);
}

std::optional<CGAL::Sign> Torus::medial_radius_excess(const std::vector<Rational>& x) const {
  if (side(x) != CGAL::ON_NEGATIVE_SIDE || R_ < 2 * r_) return std::nullopt;
  if (sgn(x[2]) == 0 && x[0] * x[0] + x[1] * x[1] == R_ * R_) return std::nullopt;  // x ∈ M
  return CGAL::ZERO;
}

GroundTruth Torus::ground_truth(const std::vector<Rational>& x) const {
  GroundTruth g;
  g.x = x;
  g.side = side(x);
  const Rational rho2 = x[0] * x[0] + x[1] * x[1];
  const Ival R(R_), r(r_);
  if (sgn(rho2) == 0) {
    // On the axis (outer medial axis): a whole parallel circle is closest.
    g.closest_status = GroundTruth::Closest::OnMedialAxis;
    const Ival L = sqrt(Ival(R_ * R_ + x[2] * x[2]));
    g.closest = {R - r * R / L, Ival(0), r * Ival(x[2]) / L};
    g.distance = L - r;
    g.centre = {Ival(x[0]), Ival(x[1]), Ival(x[2])};
    g.mu = g.distance;
    g.m = Ival(0);
    g.feature_size = ival_min(r, R - r * R / L);
    return g;
  }
  if (sgn(x[2]) == 0 && rho2 == R_ * R_) {
    // On the core circle (inner medial axis): the whole tube circle is closest.
    g.closest_status = GroundTruth::Closest::OnMedialAxis;
    g.closest = {Ival(x[0]) * (R + r) / R, Ival(x[1]) * (R + r) / R, Ival(0)};
    g.distance = r;
    g.centre = {Ival(x[0]), Ival(x[1]), Ival(x[2])};
    g.mu = r;
    g.m = Ival(0);
    g.feature_size = Ival(std::min<Rational>(r_, R_ - r_), r_);
    return g;
  }
  const Ival rho = sqrt(Ival(rho2));
  const Ival d = sqrt(sqr(rho - R) + Ival(x[2] * x[2]));
  const Ival cos_phi = (rho - R) / d, sin_phi = Ival(x[2]) / d;
  const Ival rho_hat = R + r * cos_phi;
  if (g.side == CGAL::ON_ORIENTED_BOUNDARY) {
    g.closest = {Ival(x[0]), Ival(x[1]), Ival(x[2])};
    g.distance = Ival(0);
  } else {
    g.closest = {rho_hat * Ival(x[0]) / rho, rho_hat * Ival(x[1]) / rho, r * sin_phi};
    g.distance = g.side == CGAL::ON_NEGATIVE_SIDE ? r - d : d - r;
  }
  g.feature_size = ival_min(r, rho_hat);
  if (g.side == CGAL::ON_NEGATIVE_SIDE) {
    g.centre = {R * Ival(x[0]) / rho, R * Ival(x[1]) / rho, Ival(0)};
    g.mu = r;
    g.m = d;
  } else if (g.side == CGAL::ON_POSITIVE_SIDE) {
    if (rho2 < R_ * R_) {  // cos φ < 0, decided exactly
      g.centre = {Ival(0), Ival(0), R * Ival(x[2]) / (R - rho)};
      g.mu = rho_hat / (-cos_phi);
      g.m = distance(g.centre, x);
    } else {
      g.centre_at_infinity = true;
    }
  }
  return g;
}

}  // namespace flowcert::surfaces
