#include "flowcert/proofs/surfaces/rational_fibres.h"

#include "flowcert/proofs/surfaces/ellipsoid.h"
#include "flowcert/proofs/surfaces/torus.h"
#include "flowcert/proofs/surfaces/torus_in_sphere.h"

#include <cmath>

namespace flowcert::surfaces {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGolden = 0.61803398874989484820;  // (√5 − 1)/2: a rank-1 lattice, well spread

/// The k-th of `count` points of a rank-1 lattice in [0, 1)², offset from the grid lines.
std::array<double, 2> lattice(std::size_t k, std::size_t count) {
  const double a = (static_cast<double>(k) + 0.5) / static_cast<double>(count);
  const double b = std::fmod(0.1234 + static_cast<double>(k) * kGolden, 1.0);
  return {a, b};
}

using Vec = std::vector<Rational>;

/// (cos φ cos θ, cos φ sin θ, sin φ) with rational cosines and sines: a rational unit vector.
Vec unit_vector(double theta, double phi) {
  const auto [ct, st] = rational_unit_circle_point(theta);
  const auto [cp, sp] = rational_unit_circle_point(phi);
  return {cp * ct, cp * st, sp};
}

/// Torus fibre at (θ, φ): y = core point + r·n, n the unit vector above (torus.h's normal).
ExactFibre torus_fibre(const Rational& R, const Rational& r, double theta, double phi) {
  const auto [ct, st] = rational_unit_circle_point(theta);
  const auto [cp, sp] = rational_unit_circle_point(phi);
  const Rational rho = R + r * cp;
  return {{rho * ct, rho * st, r * sp}, {cp * ct, cp * st, sp}};
}

/// Points spread by area on the unit sphere: heights uniform in (−1, 1), azimuths on the lattice.
std::vector<Vec> sphere_directions(std::size_t count) {
  std::vector<Vec> out;
  for (std::size_t k = 0; k < count; ++k) {
    const auto [a, b] = lattice(k, count);
    out.push_back(unit_vector(2 * kPi * b, std::asin(1 - 2 * a)));
  }
  return out;
}

std::vector<ExactFibre> torus_fibres(const Rational& R, const Rational& r, std::size_t count) {
  std::vector<ExactFibre> out;
  for (std::size_t k = 0; k < count; ++k) {
    const auto [a, b] = lattice(k, count);
    out.push_back(torus_fibre(R, r, 2 * kPi * a, 2 * kPi * b));
  }
  return out;
}

}  // namespace

std::array<Rational, 2> rational_unit_circle_point(double angle) {
  // angle = q·π/2 + α with |α| ≤ π/4; t ≈ tan(α/2) rounded to a multiple of 2⁻¹⁶ (|t| < 0.42)
  const double quarter = std::nearbyint(angle / (kPi / 2));
  const double alpha = angle - quarter * (kPi / 2);
  Rational t(static_cast<long>(std::nearbyint(std::tan(alpha / 2) * 65536)), 65536);
  t.canonicalize();  // mpq_class(n, d) does not reduce, and GMP's arithmetic needs reduced operands
  const Rational d = 1 + t * t;
  Rational c = (1 - t * t) / d, s = 2 * t / d;
  const long q = ((static_cast<long>(quarter) % 4) + 4) % 4;
  for (long i = 0; i < q; ++i) {  // a quarter turn: (c, s) ↦ (−s, c), exact
    const Rational c0 = c;
    c = -s;
    s = c0;
  }
  return {c, s};
}

std::vector<ExactFibre> rational_normal_fibres(const Surface& surface, std::size_t count) {
  if (surface.dimension() != 3 || count == 0) return {};
  if (const auto* torus = dynamic_cast<const Torus*>(&surface)) return torus_fibres(torus->R(), torus->r(), count);
  if (const auto* e = dynamic_cast<const Ellipsoid*>(&surface)) {
    const std::vector<Rational>& axes = e->semi_axes();
    std::vector<ExactFibre> out;
    for (const Vec& u : sphere_directions(count))
      out.push_back({{axes[0] * u[0], axes[1] * u[1], axes[2] * u[2]}, {u[0] / axes[0], u[1] / axes[1], u[2] / axes[2]}});
    return out;
  }
  if (const auto* both = dynamic_cast<const TorusInSphere*>(&surface)) {
    std::vector<ExactFibre> out = torus_fibres(both->R(), both->r(), count / 2);
    for (const Vec& u : sphere_directions(count - count / 2))
      out.push_back({{both->Rs() * u[0], both->Rs() * u[1], both->Rs() * u[2]}, u});
    return out;
  }
  return {};
}

}  // namespace flowcert::surfaces
