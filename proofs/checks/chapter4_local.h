// Shared by the Chapter 4 checks that need only local structures (thesis.txt lines 4590-4960):
// the Delaunay edges and triangles of the sample, the sample points p̂ ∈ Σ as enclosures, and the
// sink cones O_p, M_p of Lemma 4.2 with the fixed angle θ(ε) = π/2 − 1.1ε (line 4630).
#pragma once

#include "flowcert/proofs/checks/chapter2_common.h"

#include <cmath>
#include <map>
#include <set>

namespace flowcert::checks {

using certified::pi;
using certified::q;

/// The k-simplices (k + 1 vertices) of the finite Delaunay cells of the sample, sorted.
inline std::vector<Simplex> delaunay_faces(SampleContext& sample, int k) {
  std::set<Simplex> out;
  const int n = sample.complex().dimension();
  for (const DelaunayComplex::Cell& cell : sample.complex().finite_cells()) {
    // every (k+1)-subset of the n+1 vertices: bitmask over at most 4 vertices
    for (unsigned mask = 0; mask < (1u << (n + 1)); ++mask) {
      if (__builtin_popcount(mask) != k + 1) continue;
      std::vector<SiteId> v;
      for (int i = 0; i <= n; ++i)
        if (mask & (1u << i)) v.push_back(SiteId(cell[static_cast<std::size_t>(i)]));
      out.insert(Simplex(v));
    }
  }
  return {out.begin(), out.end()};
}

/// p̂ ∈ Σ, the point of Σ the double sample p stands for (an enclosure; the statements of
/// Sec. 4.1.2 are about points of Σ).
inline const std::vector<Ival>& on_surface(SampleContext& sample, SiteId p) {
  return sample.site_truth(p).truth.closest;
}

/// θ(ε) = π/2 − 1.1ε, the fixed cone angle of Sec. 4.1.1 (line 4630), in radians.
inline Ival cone_angle(const Rational& eps) { return pi() / Ival(2) - Ival(Rational(11, 10)) * Ival(eps); }

/// Starts the verdict of a statement about the fixed cones "when ε ≤ 0.05" (Lemmas 4.3, 4.4):
/// hypotheses ε ≤ 0.05 and P ⊂ Σ. False (the verdict finished, nothing measured) without a
/// surface or when a hypothesis is unmet: ε > 0.05 is outside the statement.
inline bool start_cone_verdict(Verdict& v, const Check& check, SampleContext& sample) {
  v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return false;
  v.hypotheses.push_back(sample.epsilon_at_most(q(1, 20), "0.05"));
  v.hypotheses.push_back(sample.samples_on_surface());
  if (v.hypotheses_met()) return true;
  finish_verdict(v, InstanceTally(Bound::AtMost), sample);
  return false;
}

/// The site p of a witness with its surface point and f.
inline nlohmann::json site_witness(SampleContext& sample, SiteId p) {
  const SiteTruth& t = sample.site_truth(p);
  return nlohmann::json{{"site", p.value()},
                        {"point", point_json(sample.points().exact_point(p))},
                        {"f", interval_json(t.truth.feature_size)},
                        {"normal", point_json(t.normal)}};
}

/// Unit tangent directions at a point with unit normal n (enclosures): ±(−n₂, n₁) in the plane;
/// in R³ `count` directions cos φ·t₁ + sin φ·t₂, φ = 2πk/count, for an orthonormal frame t₁, t₂ ⊥ n
/// (t₁ from the coordinate axis least aligned with n; the choice of directions decides nothing).
inline std::vector<std::vector<Ival>> tangent_directions(const std::vector<Ival>& n, int count) {
  if (n.size() == 2) return {{Ival(0) - n[1], n[0]}, {n[1], Ival(0) - n[0]}};
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(surfaces::upper_double(n[a])) < std::abs(surfaces::upper_double(n[axis]))) axis = a;
  std::vector<Ival> t1(3, Ival(0));
  t1[axis] = Ival(1);
  const Ival along = n[axis];
  for (int a = 0; a < 3; ++a) t1[a] = t1[a] - along * n[a];
  const Ival len = sqrt(squared_norm(t1));
  for (Ival& x : t1) x = x / len;
  const std::vector<Ival> t2{n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  std::vector<std::vector<Ival>> out;
  for (int k = 0; k < count; ++k) {
    const Ival phi = Ival(2) * pi() * Ival(k) / Ival(count);
    const Ival c = cos(phi), s = sin(phi);
    out.push_back({c * t1[0] + s * t2[0], c * t1[1] + s * t2[1], c * t1[2] + s * t2[2]});
  }
  return out;
}

/// Certified points of Σ on a parameter grid of about `count` points (patch boxes, row-major):
/// enclosures X(u) at rational parameters u (the cell centres of an even grid over each box).
inline std::vector<std::vector<Ival>> surface_grid(const Surface& surface, std::size_t count) {
  std::vector<std::vector<Ival>> out;
  const auto boxes = surface.parameter_domain();
  const std::size_t per_box = std::max<std::size_t>(1, count / boxes.size());
  const bool curve = surface.parameter_dimension() == 1;
  const std::size_t nu = curve ? per_box : static_cast<std::size_t>(std::sqrt(2.0 * per_box));
  const std::size_t nv = curve ? 1 : std::max<std::size_t>(1, per_box / nu);
  for (const surfaces::ParamBox& b : boxes)
    for (std::size_t i = 0; i < nu; ++i)
      for (std::size_t j = 0; j < nv; ++j) {
        std::vector<Ival> u{Ival(Rational(b.lo[0] + (i + 0.5) / nu * (b.hi[0] - b.lo[0])))};
        if (!curve) u.push_back(Ival(Rational(b.lo[1] + (j + 0.5) / nv * (b.hi[1] - b.lo[1]))));
        out.push_back(surface.point(b.patch, u));
      }
  return out;
}

/// The line y(λ) = p + w + λm against the infinite double cone {⟨z − p, a⟩² = cos²θ‖z − p‖²}
/// (apex p, unit axis a, w = y(0) − p): y(λ) is on it iff Aλ² + Bλ + C = 0 with
///   A = ⟨m, a⟩² − cos²θ‖m‖², B = 2⟨w, a⟩⟨m, a⟩ − 2cos²θ⟨w, m⟩, C = ⟨w, a⟩² − cos²θ‖w‖².
/// (Substitute z − p = w + λm into ⟨z − p, a⟩² − cos²θ‖z − p‖².) m is a unit vector in every
/// caller, so ‖m‖² is written as 1.
struct LineConeQuadratic {
  Ival A, B, C;
};
inline LineConeQuadratic line_cone_quadratic(const std::vector<Ival>& w, const std::vector<Ival>& m,
                                             const std::vector<Ival>& axis, const Ival& cos2) {
  const Ival mn = dot(m, axis), wn = dot(w, axis);
  return {sqr(mn) - cos2, Ival(2) * wn * mn - Ival(2) * cos2 * dot(w, m), sqr(wn) - cos2 * squared_norm(w)};
}

/// A uniform grid over double approximations of points, for box queries. `near` returns every
/// point whose double lies in the box centre ± radius (per axis), a superset of the points of the
/// ball B(centre, radius) when the caller pads radius beyond the doubles' rounding error.
class PointGrid {
 public:
  explicit PointGrid(std::vector<std::vector<double>> points) : points_(std::move(points)) {
    if (points_.empty()) return;
    n_ = points_[0].size();
    lo_.assign(n_, INFINITY);
    std::vector<double> hi(n_, -INFINITY);
    for (const auto& x : points_)
      for (std::size_t k = 0; k < n_; ++k) lo_[k] = std::min(lo_[k], x[k]), hi[k] = std::max(hi[k], x[k]);
    double volume = 1;
    for (std::size_t k = 0; k < n_; ++k) volume *= std::max(hi[k] - lo_[k], 1e-9);
    cell_ = std::pow(volume / static_cast<double>(points_.size()), 1.0 / static_cast<double>(n_)) * 2;
    for (std::size_t k = 0; k < n_; ++k) dims_.push_back(static_cast<long>((hi[k] - lo_[k]) / cell_) + 1);
    for (std::size_t i = 0; i < points_.size(); ++i) cells_[key(points_[i])].push_back(i);
  }
  const std::vector<double>& point(std::size_t i) const { return points_[i]; }
  std::size_t size() const { return points_.size(); }

  std::vector<std::size_t> near(const std::vector<double>& centre, double radius) const {
    std::vector<std::size_t> out;
    if (points_.empty()) return out;
    std::vector<long> from(n_), to(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      from[k] = std::max(0L, coordinate(centre[k] - radius, k));
      to[k] = std::min(dims_[k] - 1, coordinate(centre[k] + radius, k));
      if (from[k] > to[k]) return out;
    }
    std::vector<long> at = from;
    while (true) {
      const auto it = cells_.find(flatten(at));
      if (it != cells_.end())
        for (std::size_t i : it->second) {
          bool inside = true;
          for (std::size_t k = 0; k < n_ && inside; ++k) inside = std::fabs(points_[i][k] - centre[k]) <= radius;
          if (inside) out.push_back(i);
        }
      std::size_t k = 0;
      while (k < n_ && ++at[k] > to[k]) at[k] = from[k], ++k;
      if (k == n_) break;
    }
    return out;
  }

 private:
  long coordinate(double x, std::size_t k) const { return static_cast<long>(std::floor((x - lo_[k]) / cell_)); }
  long flatten(const std::vector<long>& c) const {
    long key = 0;
    for (std::size_t k = n_; k-- > 0;) key = key * dims_[k] + c[k];
    return key;
  }
  long key(const std::vector<double>& x) const {
    std::vector<long> c(n_);
    for (std::size_t k = 0; k < n_; ++k) c[k] = std::min(dims_[k] - 1, std::max(0L, coordinate(x[k], k)));
    return flatten(c);
  }
  std::vector<std::vector<double>> points_;
  std::size_t n_ = 0;
  std::vector<double> lo_;
  std::vector<long> dims_;
  double cell_ = 1;
  std::map<long, std::vector<std::size_t>> cells_;
};

/// Midpoint of an enclosure as a double (placing probe points only; never a decision).
inline double mid(const Ival& x) { return 0.5 * surfaces::lower_double(x) + 0.5 * surfaces::upper_double(x); }

/// a + t·u for enclosures.
inline std::vector<Ival> along(const std::vector<Ival>& a, const Ival& t, const std::vector<Ival>& u) {
  std::vector<Ival> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + t * u[i];
  return out;
}

/// The normal direction ±n_p of cone O_p (sign +1) or M_p (sign −1).
inline std::vector<Ival> signed_normal(const std::vector<Ival>& n, int sign) {
  std::vector<Ival> out(n);
  if (sign < 0)
    for (Ival& x : out) x = Ival(0) - x;
  return out;
}

}  // namespace flowcert::checks
