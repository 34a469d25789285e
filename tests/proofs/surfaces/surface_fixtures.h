// Independent knowledge about each test family, derived by hand (never from the code under
// test): bounds on the parametrisation's speed, dense samples of the medial axis M, random
// points of M, and the coordinate whose sign separates the two closest points of a medial point.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace flowcert::surfaces::test {

/// A point of M with a way to tell two of its closest points apart: `part(y)` sorts points of Σ
/// into classes 0 and 1 (−1: neither) such that each class holds a closest point of m, the two
/// being distinct; moving m by 2⁻¹⁰ along `nudge_axis` leaves M.
struct MedialProbe {
  std::vector<Rational> m;
  std::function<int(const std::array<double, 3>&)> part;
  int nudge_axis = 0;
};

/// Classes y_axis > band and y_axis < −band (a band > 0 keeps the two apart when a whole circle
/// of closest points crosses y_axis = 0).
inline MedialProbe split_by_sign(std::vector<Rational> m, int axis, double band = 0) {
  return {std::move(m),
          [axis, band](const std::array<double, 3>& y) { return y[axis] > band ? 0 : (y[axis] < -band ? 1 : -1); },
          axis};
}

struct Family {
  std::string spec;
  /// Per patch, sup |∂X/∂uᵢ| (torus: R + r and r; ellipse: a; ellipsoid: max axis for both).
  std::vector<std::array<double, 2>> speed;
  /// A dense sample of M and its covering radius (every point of M is within it of the sample).
  std::vector<std::array<double, 3>> medial_sample;
  double medial_spacing;
  /// A point of M from t ∈ [0, 1)² (exact rationals).
  std::function<MedialProbe(double, double)> medial_probe;
  /// Random queries are drawn from [−extent, extent]ⁿ.
  double query_extent = 3.2;
  /// Extra queries near Σ (more where several regimes of x̌ need visiting).
  int near_queries = 8;
  /// Every x̌ lies in the sampled part of cl M (false for the torus: its axis is unbounded).
  bool centre_in_medial_sample = true;
};

inline Rational dyadic(double v) { return Rational(std::ldexp(std::round(std::ldexp(v, 20)), -20)); }

inline Family torus_family(double R, double r) {
  Family f;
  f.spec = "torus:R=" + std::to_string(R) + ",r=" + std::to_string(r);
  f.speed = {{R + r, r}};
  const int n = 20000;
  const double zmax = 4 * (R + r);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    f.medial_sample.push_back({R * std::cos(t), R * std::sin(t), 0});
    f.medial_sample.push_back({0, 0, -zmax + 2 * zmax * i / n});
  }
  f.medial_spacing = std::max(R * M_PI / n, zmax / n) + 1e-12;
  // Axis points (0, 0, z): the closest circle is split by the sign of x.
  f.medial_probe = [R, r](double a, double) {
    return split_by_sign({0, 0, dyadic(4 * R * (a - 0.5))}, 0, (R - r) / 2);  // circle radius ≥ R − r
  };
  f.centre_in_medial_sample = false;
  return f;
}

// The medial ellipsoid of semi-axes e (thesis-independent derivation in ellipsoid.h's comment,
// re-derived here: αᵢ = (eᵢ² − e_min²)/eᵢ on the axes with eᵢ > e_min).
inline Family ellipsoid_family(const std::string& spec, std::vector<double> e) {
  Family f;
  f.spec = spec;
  const double emax = *std::max_element(e.begin(), e.end());
  const double emin = *std::min_element(e.begin(), e.end());
  f.speed = {{emax, emax}};
  std::vector<double> alpha;
  int k = -1;
  for (std::size_t i = 0; i < e.size(); ++i) {
    alpha.push_back((e[i] * e[i] - emin * emin) / e[i]);
    if (e[i] == emin && k < 0) k = static_cast<int>(i);
  }
  const int n = static_cast<int>(e.size());
  // Sample the solid medial ellipsoid on a polar grid: X = ρ·(α₀ cos t, α₁ sin t, α₂ ...).
  const int steps = n == 2 ? 20000 : 500;
  double spacing = 0;
  if (n == 2) {
    for (int i = 0; i <= steps; ++i) {
      const double s = -1 + 2.0 * i / steps;
      f.medial_sample.push_back({alpha[0] * s, alpha[1] * s, 0});
    }
    spacing = std::max(alpha[0], alpha[1]) / steps;
  } else {
    std::vector<int> active;
    for (int i = 0; i < 3; ++i)
      if (alpha[i] > 0) active.push_back(i);
    const double amax = std::max({alpha[0], alpha[1], alpha[2]});
    if (active.empty()) {
      f.medial_sample.push_back({0, 0, 0});
    } else if (active.size() == 1) {
      for (int i = 0; i <= 20000; ++i) {
        std::array<double, 3> p{0, 0, 0};
        p[active[0]] = alpha[active[0]] * (-1 + 2.0 * i / 20000);
        f.medial_sample.push_back(p);
      }
      spacing = amax / 20000;
    } else {
      for (int i = 0; i <= steps; ++i)
        for (int j = 0; j < steps; ++j) {
          const double rho = static_cast<double>(i) / steps, t = 2 * M_PI * j / steps;
          std::array<double, 3> p{0, 0, 0};
          p[active[0]] = rho * alpha[active[0]] * std::cos(t);
          p[active[1]] = rho * alpha[active[1]] * std::sin(t);
          f.medial_sample.push_back(p);
        }
      spacing = amax * (1 + 2 * M_PI) / steps;
    }
  }
  f.medial_spacing = spacing + 1e-12;
  f.medial_probe = [alpha, n, k](double a, double b) {
    std::vector<Rational> m(static_cast<std::size_t>(n), Rational(0));
    // Strictly inside the medial ellipsoid: scale 0.9.
    const double t = 2 * M_PI * b;
    std::array<double, 2> dir{std::cos(t), std::sin(t)};
    int used = 0;
    for (int i = 0; i < n; ++i)
      if (alpha[i] > 0) m[i] = dyadic(0.9 * a * alpha[i] * (used < 2 ? dir[used++] : 0.0));
    return split_by_sign(m, k);
  };
  return f;
}

// Stadium (n = 2) and capsule (n = 3): M = the core segment [−a, a] × {0} (its interior
// points have the two closest points x ± r·e₁, split by the sign of the second coordinate).
inline Family segment_offset_family(int n, double a, double r) {
  Family f;
  f.spec = std::string(n == 2 ? "stadium" : "capsule") + ":a=" + std::to_string(a) + ",r=" + std::to_string(r);
  // Stadium patches: sides a·t (speed a), caps r·(c(t), s(t)) with |d/dt| = 2r/(1 + t²) ≤ 2r.
  // Capsule (θ, t): cylinder (r, a); caps |∂/∂θ| = r·s(t) ≤ r, |∂/∂t| ≤ 2r.
  if (n == 2)
    f.speed = {{a, 0}, {2 * r, 0}, {a, 0}, {2 * r, 0}};
  else
    f.speed = {{r, a}, {r, 2 * r}, {r, 2 * r}};
  const int steps = 20000;
  for (int i = 0; i <= steps; ++i) f.medial_sample.push_back({a * (-1 + 2.0 * i / steps), 0, 0});
  f.medial_spacing = a / steps + 1e-12;
  f.medial_probe = [a, n, r](double t, double) {
    std::vector<Rational> m(static_cast<std::size_t>(n), Rational(0));
    m[0] = dyadic(0.9 * a * (2 * t - 1));
    return split_by_sign(m, 1, n == 3 ? r / 2 : 0.0);  // capsule: a circle of closest points
  };
  return f;
}

// Torus (R, r) inside the sphere Rs, all given in tenths. Independent derivation of M
// (docs/surfaces.md): the core circle, the axis segment |z| ≤ z* and the surface of revolution
// of the ellipse arc {‖q‖ + ‖q − c‖ = Rs + r, ρ ≥ 0} (foci O and c = (R, 0) in the meridian).
inline Family torus_in_sphere_family(int R10, int r10, int Rs10) {
  const double R = R10 / 10.0, r = r10 / 10.0, Rs = Rs10 / 10.0;
  auto tenths = [](int v) {
    Rational q(v, 10);
    q.canonicalize();  // mpq_class(p, q) is not canonical, and == assumes it is
    return q;
  };
  const Rational Rq = tenths(R10), rq = tenths(r10), Rsq = tenths(Rs10);
  Family f;
  f.spec = "torus-in-sphere:R=" + to_exact_string(Rq) + ",r=" + to_exact_string(rq) + ",Rs=" +
           to_exact_string(Rsq);
  f.speed = {{R + r, r}, {Rs, Rs}};
  f.query_extent = 1.2 * Rs;
  f.near_queries = 60;  // inside the tube, x̌ on 𝓔 or on the axis, sphere or torus closest
  const double L = Rs + r, a = L / 2, b = std::sqrt(L * L - R * R) / 2, zs = b * b / a;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    f.medial_sample.push_back({R * std::cos(t), R * std::sin(t), 0});
  }
  for (int i = 0; i <= n; ++i) f.medial_sample.push_back({0, 0, zs * (-1 + 2.0 * i / n)});
  // The arc (R/2 + a cos t, b sin t), |t| ≤ t0 = acos(−R/(2a)), revolved: covering radius
  // ≤ a·h_t/2 + (R/2 + a)·h_θ/2 (speeds a and ρ ≤ R/2 + a); the double t0 is off by < 1e-15.
  const int nt = 800, nth = 800;
  const double t0 = std::acos(-R / (2 * a));
  for (int i = 0; i <= nt; ++i)
    for (int j = 0; j < nth; ++j) {
      const double t = -t0 + 2 * t0 * i / nt, th = 2 * M_PI * j / nth;
      const double rho = R / 2 + a * std::cos(t);
      f.medial_sample.push_back({rho * std::cos(th), rho * std::sin(th), b * std::sin(t)});
    }
  f.medial_spacing = std::max({R * M_PI / n, zs / n, a * (2 * t0 / nt) / 2 + (R / 2 + a) * (M_PI / nth)}) + 1e-12;
  const Rational Lq = Rsq + rq, aq = Lq / 2, b2q = (Lq * Lq - Rq * Rq) / 4;
  const Rational split2 = (Rq + rq + Rsq) * (Rq + rq + Rsq) / 4;
  f.medial_probe = [=](double u, double v) {
    // A rational rotation (Pythagorean cos/sin of tan(θ/2) = s).
    const Rational s = dyadic(2 * v - 1), den = 1 + s * s;
    const Rational cs = (1 - s * s) / den, sn = 2 * s / den;
    if (u < 0.5) {
      // A rational point of the ellipse: the line through the vertex (a, 0) (centred
      // coordinates) with slope t meets it again at X = a − w, Z = t·w, w = 2ab²/(b² + t²a²).
      // |t| > z*/(a + R/2), the slope to the pole (0, z*), keeps ρ = R/2 + X > 0 (checked
      // exactly below).
      const double t_pole = zs / (a + R / 2);
      const Rational t = dyadic((u < 0.25 ? 1 : -1) * (1.05 * t_pole + 8 * std::fmod(4 * u, 1.0)));
      const Rational w = 2 * aq * b2q / (b2q + t * t * aq * aq);
      const Rational rho = Rq / 2 + aq - w, z = t * w;
      MedialProbe p;
      p.m = {rho * cs, rho * sn, z};
      if (sgn(rho) <= 0) p.m.clear();  // the test rejects an empty probe
      // Two closest points: one on the sphere, one on the torus.
      const double split = split2.get_d();
      p.part = [split](const std::array<double, 3>& y) {
        return y[0] * y[0] + y[1] * y[1] + y[2] * y[2] > split ? 0 : 1;
      };
      p.nudge_axis = 2;  // z ≠ 0, where ‖q‖ + ‖q − c‖ has a non-zero z-derivative
      return p;
    }
    // The axis segment: a parallel circle of radius ≥ R − r is closest; the core circle: the
    // tube circle of radius r.
    if (u < 0.75) return split_by_sign({0, 0, dyadic(0.9 * zs * (8 * (u - 0.5) - 1))}, 0, (R - r) / 2);
    return split_by_sign({Rq * cs, Rq * sn, 0}, 2, r / 2);
  };
  return f;
}

inline std::vector<Family> all_families() {
  return {torus_family(2, 0.7),
          torus_family(1, 0.7),
          ellipsoid_family("circle:r=1.5", {1.5, 1.5}),
          ellipsoid_family("ellipse:a=2,b=1", {2, 1}),
          ellipsoid_family("sphere:r=1", {1, 1, 1}),
          ellipsoid_family("spheroid:a=2,c=1", {2, 2, 1}),
          ellipsoid_family("spheroid:a=1,c=2", {1, 1, 2}),
          ellipsoid_family("ellipsoid:a=2,b=1.5,c=1", {2, 1.5, 1}),
          segment_offset_family(2, 1.5, 0.7),
          segment_offset_family(3, 1, 0.6),
          torus_in_sphere_family(20, 7, 40),
          torus_in_sphere_family(10, 5, 20)};
}

}  // namespace flowcert::surfaces::test
