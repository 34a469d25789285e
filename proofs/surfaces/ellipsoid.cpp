#include "flowcert/proofs/surfaces/ellipsoid.h"

#include "flowcert/proofs/surfaces/rational_trig.h"

#include <algorithm>
#include <cmath>

namespace flowcert::surfaces {

namespace {

Rational abs_q(const Rational& q) { return sgn(q) < 0 ? Rational(-q) : q; }

Rational root_function(const std::vector<Rational>& c, const std::vector<Rational>& d,
                       const std::vector<Rational>& q, const Rational& lambda) {
  Rational s = -1;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (sgn(q[i]) == 0) continue;
    const Rational den = d[i] + lambda;
    s += c[i] * q[i] * q[i] / (den * den);
  }
  return s;
}

double root_function_double(const std::vector<double>& c, const std::vector<double>& d,
                            const std::vector<double>& q, double lambda) {
  double s = -1;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] == 0) continue;
    const double den = d[i] + lambda;
    s += c[i] * q[i] * q[i] / (den * den);
  }
  return s;
}

std::vector<double> doubles(const std::vector<Rational>& v) {
  std::vector<double> out;
  for (const Rational& x : v) out.push_back(x.get_d());
  return out;
}

// A double bisection (never trusted) for the root in [lo, hi].
double approximate_root(const std::vector<double>& c, const std::vector<double>& d,
                        const std::vector<double>& q, double lo, double hi) {
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * lo + 0.5 * hi;
    if (mid <= lo || mid >= hi) break;
    (root_function_double(c, d, q, mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * lo + 0.5 * hi;
}

}  // namespace

void bracket_root(const std::vector<Rational>& c, const std::vector<Rational>& d,
                  const std::vector<Rational>& q, Rational& lo, Rational& hi, int bits) {
  // Guess in doubles, then certify a narrow bracket by two exact sign evaluations; fall back to
  // exact bisection if the guess does not bracket the root.
  const double guess = approximate_root(doubles(c), doubles(d), doubles(q), lo.get_d(), hi.get_d());
  const double w = std::ldexp(std::max(1.0, std::abs(guess)), -std::min(bits, 45));
  const Rational a(guess - w), b(guess + w);
  if (lo < a && b < hi) {
    const int sa = sgn(root_function(c, d, q, a)), sb = sgn(root_function(c, d, q, b));
    if (sa == 0) {
      lo = hi = a;
      return;
    }
    if (sb == 0) {
      lo = hi = b;
      return;
    }
    if (sa > 0 && sb < 0) {
      lo = a;
      hi = b;
      return;
    }
  }
  bisect_root(c, d, q, lo, hi, bits);
}

double Ellipsoid::medial_distance_double(const double* z) const {
  double normal_part = 0, inside = -1;
  std::vector<double> c, q;
  for (std::size_t i = 0; i < e_.size(); ++i) {
    if (in_k_[i]) {
      normal_part += z[i] * z[i];
    } else {
      const double a = alpha_[i].get_d();
      inside += z[i] * z[i] / (a * a);
      c.push_back(a * a);
      q.push_back(z[i]);
    }
  }
  if (q.empty() || inside <= 0) return std::sqrt(normal_part);
  double hi = 1;
  for (std::size_t i = 0; i < q.size(); ++i) hi += std::sqrt(c[i]) * std::abs(q[i]);
  const double lambda = approximate_root(c, c, q, 0, hi);
  double s = normal_part;
  for (std::size_t i = 0; i < q.size(); ++i) s += std::pow(q[i] * lambda / (c[i] + lambda), 2);
  return std::sqrt(s);
}

double Ellipsoid::feature_size_double(int patch, const double* u) const {
  const std::array<double, 3> y = point_double(patch, u);
  return medial_distance_double(y.data());
}

void bisect_root(const std::vector<Rational>& c, const std::vector<Rational>& d,
                 const std::vector<Rational>& q, Rational& lo, Rational& hi, int bits) {
  const Rational stop = (hi - lo) / (Rational(mpz_class(1)) << bits);
  // Dyadic midpoints between rational ends keep the numbers small enough.
  while (hi - lo > stop) {
    Rational mid = (lo + hi) / 2;
    const int s = sgn(root_function(c, d, q, mid));
    if (s == 0) {
      lo = hi = mid;
      return;
    }
    (s > 0 ? lo : hi) = mid;
  }
}

Ellipsoid::Ellipsoid(std::string family, std::string spec, std::vector<Rational> semi_axes)
    : family_(std::move(family)), spec_(std::move(spec)), e_(std::move(semi_axes)) {
  emin2_ = *std::min_element(e_.begin(), e_.end());
  emin2_ *= emin2_;
  for (const Rational& e : e_) {
    e2_.push_back(e * e);
    in_k_.push_back(e * e == emin2_);
    alpha_.push_back(in_k_.back() ? Rational(0) : (e * e - emin2_) / e);
  }
}

std::optional<std::vector<Rational>> Ellipsoid::exact_point_near(int patch, const double* u) const {
  return trigonometric_exact_point(*this, patch, u);
}

std::vector<ParamBox> Ellipsoid::parameter_domain() const {
  if (e_.size() == 2) return {ParamBox{0, {0.0, 0.0}, {kTwoPiUpper, 0.0}}};
  return {ParamBox{0, {0.0, -kHalfPiUpper}, {kTwoPiUpper, kHalfPiUpper}}};
}

Rational Ellipsoid::implicit_exact(const std::vector<Rational>& x) const {
  Rational s = -1;
  for (std::size_t i = 0; i < e_.size(); ++i) s += x[i] * x[i] / e2_[i];
  return s;
}

Ival Ellipsoid::min_feature_size() const {
  return Ival(emin2_ / *std::max_element(e_.begin(), e_.end()));
}

Ival Ellipsoid::medial_distance(const std::vector<Rational>& z) const {
  // dist² = Σ_K zᵢ² + dist(z', solid medial ellipsoid)², z' the coordinates outside K.
  Rational normal_part = 0, inside = -1;
  std::vector<Rational> c, d, q;
  for (std::size_t i = 0; i < e_.size(); ++i) {
    if (in_k_[i]) {
      normal_part += z[i] * z[i];
    } else {
      inside += z[i] * z[i] / (alpha_[i] * alpha_[i]);
      c.push_back(alpha_[i] * alpha_[i]);
      d.push_back(alpha_[i] * alpha_[i]);
      q.push_back(z[i]);
    }
  }
  if (q.empty() || sgn(inside) <= 0) return sqrt(Ival(normal_part));
  // Outside the medial ellipsoid: the root λ > 0, closest point wᵢ = αᵢ² zᵢ/(αᵢ² + λ), and
  // zᵢ − wᵢ = zᵢ λ/(αᵢ² + λ).
  Rational lo = 0, hi = 1;
  for (std::size_t i = 0; i < q.size(); ++i) hi += alpha_[i] * abs_q(q[i]);
  bracket_root(c, d, q, lo, hi, 48);
  const Ival lambda = lo == hi ? Ival(lo) : Ival(lo, hi);
  Ival s(normal_part);
  for (std::size_t i = 0; i < q.size(); ++i) s = s + sqr(Ival(q[i]) * lambda / (Ival(d[i]) + lambda));
  return sqrt(s);
}

GroundTruth Ellipsoid::ground_truth(const std::vector<Rational>& x) const {
  GroundTruth g;
  g.x = x;
  g.side = side(x);
  const std::size_t n = e_.size();
  const Rational emin = [&] { Rational e = *std::min_element(e_.begin(), e_.end()); return e; }();
  Rational qk_max = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (in_k_[i]) qk_max = std::max<Rational>(qk_max, abs_q(x[i]));
  std::vector<Rational> active_q(n);
  for (std::size_t i = 0; i < n; ++i) active_q[i] = in_k_[i] && sgn(qk_max) == 0 ? Rational(0) : x[i];
  Rational hi = 1, lo;
  for (std::size_t i = 0; i < n; ++i) hi += e_[i] * abs_q(x[i]);
  bool on_medial_axis = false;
  if (sgn(qk_max) > 0) {
    lo = -emin2_ + emin * qk_max / 2;
  } else {
    lo = -emin2_;
    const Rational at_pole = root_function(e2_, e2_, active_q, lo);
    on_medial_axis = sgn(at_pole) < 0;
    if (on_medial_axis) {
      // Closest points: x̂ᵢ = eᵢ² xᵢ/(eᵢ² − e_min²) off K, ‖x̂_K‖² = e_min²·(−F_K); s is exact.
      g.closest_status = GroundTruth::Closest::OnMedialAxis;
      Rational s2 = 0;
      std::size_t first_k = n;
      g.closest.assign(n, Ival(0));
      for (std::size_t i = 0; i < n; ++i) {
        if (in_k_[i]) {
          if (first_k == n) first_k = i;
          continue;
        }
        const Rational xi_hat = e2_[i] * x[i] / (e2_[i] - emin2_);
        g.closest[i] = Ival(xi_hat);
        s2 += (x[i] - xi_hat) * (x[i] - xi_hat);
      }
      const Rational k_norm2 = emin2_ * -at_pole;
      g.closest[first_k] = sqrt(Ival(k_norm2));
      s2 += k_norm2;
      g.distance = sqrt(Ival(s2));
      g.centre.clear();
      for (const Rational& c : x) g.centre.emplace_back(c);
      g.mu = g.distance;
      g.m = Ival(0);
      g.feature_size = feature_size_at(g.closest);
      return g;
    }
    if (sgn(at_pole) == 0) hi = lo;
  }
  if (g.side == CGAL::ON_ORIENTED_BOUNDARY) {
    lo = hi = 0;
  } else if (lo != hi) {
    bracket_root(e2_, e2_, active_q, lo, hi, 80);
  }
  const Ival lambda = lo == hi ? Ival(lo) : Ival(lo, hi);
  g.closest.clear();
  for (std::size_t i = 0; i < n; ++i)
    g.closest.push_back(sgn(active_q[i]) == 0 ? Ival(0)
                                              : Ival(e2_[i] * x[i]) / (Ival(e2_[i]) + lambda));
  g.distance = distance(g.closest, x);
  g.feature_size = feature_size_at(g.closest);
  if (g.side == CGAL::ON_NEGATIVE_SIDE) {
    Ival n2;
    for (std::size_t i = 0; i < n; ++i) {
      g.centre.push_back(g.closest[i] * Ival(1 - emin2_ / e2_[i]));
      n2 = n2 + sqr(g.closest[i] / Ival(e2_[i]));
    }
    g.mu = Ival(emin2_) * sqrt(n2);
    g.m = distance(g.centre, x);
  } else if (g.side == CGAL::ON_POSITIVE_SIDE) {
    g.centre_at_infinity = true;
  }
  return g;
}

}  // namespace flowcert::surfaces
