#include "flowcert/proofs/checks/sampling_diagnosis.h"

#include "flowcert/kernel/nearest_point_index.h"

#include <mpfi.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace flowcert::checks {

namespace {

using certified::q;
using Vec3 = std::array<double, 3>;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double approx(const Ival& x) { return mpfi_get_d(x.get()); }
Vec3 approx(const ExactPoint& x) { return {x[0].get_d(), x[1].get_d(), x[2].get_d()}; }
Vec3 approx(const std::vector<Ival>& x) { return {approx(x[0]), approx(x[1]), approx(x[2])}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

/// The farthest point from p of V_p ∩ (p + normal^⊥), from p's Delaunay neighbours (they alone
/// bound V_p): the polygon {y : 2⟨y, q − p⟩ ≤ ‖q − p‖²} in the plane, clipped from a square of
/// half-side `far`; a vertex on that square means the polygon is unbounded (∞).
double tangent_covering_radius(const Vec3& p, const std::vector<Vec3>& neighbours, const Vec3& normal, double far) {
  const Vec3 n = unit(normal);
  const Vec3 helper = std::abs(n[0]) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = unit(cross(n, helper)), e2 = cross(n, e1);
  using P2 = std::array<double, 2>;
  std::vector<P2> polygon{{-far, -far}, {far, -far}, {far, far}, {-far, far}};
  for (const Vec3& q : neighbours) {
    const Vec3 d = minus(q, p);
    const double a = dot(d, e1), b = dot(d, e2), c = dot(d, d) / 2;
    std::vector<P2> clipped;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const P2& u = polygon[i];
      const P2& v = polygon[(i + 1) % polygon.size()];
      const double fu = a * u[0] + b * u[1] - c, fv = a * v[0] + b * v[1] - c;
      if (fu <= 0) clipped.push_back(u);
      if ((fu < 0 && fv > 0) || (fu > 0 && fv < 0)) {
        const double t = fu / (fu - fv);
        clipped.push_back({u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1])});
      }
    }
    polygon = std::move(clipped);
    if (polygon.empty()) return 0;
  }
  double radius = 0;
  for (const P2& y : polygon) {
    if (std::max(std::abs(y[0]), std::abs(y[1])) >= far / 2) return kInfinity;
    radius = std::max(radius, std::hypot(y[0], y[1]));
  }
  return radius;
}

Rational squared_distance(const ExactPoint& a, const ExactPoint& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

/// ε ≥ s/(1 + s), s = sin(θ/4), θ the acute angle between the pole lines (Cor. 3.6).
Ival epsilon_from_pole_angle(const Poles& poles) {
  const Ival theta = line_angle_degrees(poles.positive, poles.negative) * certified::pi() / Ival(180);
  const Ival s = certified::sin(theta / Ival(4));
  return s / (Ival(1) + s);
}

std::vector<SparseRegion> regions_above(const SampleContext& sample, const DelaunayComplex& del,
                                        const std::vector<SiteSampling>& sites, double t) {
  std::vector<bool> seen(sites.size(), false);
  std::vector<SparseRegion> regions;
  for (std::size_t start = 0; start < sites.size(); ++start) {
    if (seen[start] || !(sites[start].epsilon_estimate > t)) continue;
    SparseRegion region;
    std::deque<std::size_t> queue{start};
    seen[start] = true;
    while (!queue.empty()) {
      const std::size_t p = queue.front();
      queue.pop_front();
      region.sites.emplace_back(static_cast<std::uint32_t>(p));
      for (SiteId q : del.adjacent_sites(SiteId(static_cast<std::uint32_t>(p)))) {
        if (seen[q.value()] || !(sites[q.value()].epsilon_estimate > t)) continue;
        seen[q.value()] = true;
        queue.push_back(q.value());
      }
    }
    for (SiteId p : region.sites) {
      for (int a = 0; a < 3; ++a) region.centroid[a] += sample.points().approx(p, a) / region.sites.size();
      region.worst_estimate = std::max(region.worst_estimate, sites[p.value()].epsilon_estimate);
      region.unbounded += std::isinf(sites[p.value()].covering_radius);
    }
    regions.push_back(std::move(region));
  }
  std::stable_sort(regions.begin(), regions.end(),
                   [](const SparseRegion& a, const SparseRegion& b) { return a.sites.size() > b.sites.size(); });
  return regions;
}

}  // namespace

const std::vector<SamplingThreshold>& sampling_thresholds() {
  static const std::vector<SamplingThreshold> thresholds{
      {q(1, 5), "1/5", "the pole classifier of Separate (Cor. 3.9, 3.11, Thm 3.12 corrected)"},
      {q(7, 50), "0.14", "inner/outer separation and S~ ~ S (Lemmas 3.17-3.21, Thm 4.23, Lemma 5.1, Thm 5.3)"},
      {q(1, 20), "0.05", "the cone envelopes (Lemmas 4.3-4.5, Thm 4.6)"},
      {q(1, 100), "0.01", "Sigma~ homeomorphic to Sigma (Thms 4.1, 4.19, with delta/eps >= 1/3)"}};
  return thresholds;
}

std::string to_string(SamplingVerdict verdict) {
  switch (verdict) {
    case SamplingVerdict::WithinEstimate: return "within-estimate";
    case SamplingVerdict::LocallySparse: return "locally-sparse";
    case SamplingVerdict::Sparse: return "sparse";
    case SamplingVerdict::NoisyOrUnresolved: return "noisy-or-unresolved";
  }
  return "?";
}

SamplingDiagnosis diagnose_sampling(SampleContext& sample) {
  const PointSet& points = sample.points();
  if (points.dimension() != 3 || points.weighted())
    throw std::invalid_argument("the sampling diagnosis takes unweighted samples in R³");
  const DelaunayComplex& del = sample.complex();
  const std::size_t n = points.size();

  // The poles of every sample point: the estimate of the medial axis f̂ measures against.
  std::vector<Vec3> pole_points;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Poles& poles = sample.poles(SiteId(i));
    if (poles.positive_pole) pole_points.push_back(approx(*poles.positive_pole));
    if (poles.negative_pole) pole_points.push_back(approx(*poles.negative_pole));
  }
  const NearestPointIndex3 nearest_pole(pole_points);
  Vec3 low{kInfinity, kInfinity, kInfinity}, high{-kInfinity, -kInfinity, -kInfinity};
  for (std::uint32_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], points.approx(SiteId(i), a));
      high[a] = std::max(high[a], points.approx(SiteId(i), a));
    }
  const double far = 1e4 * std::max(1e-300, std::sqrt(dot(minus(high, low), minus(high, low))));

  SamplingDiagnosis out;
  out.sites.resize(n);
  std::size_t beyond_fifth = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const SiteId p(i);
    SiteSampling& s = out.sites[i];
    const ExactPoint pe = points.exact_point(p);
    const Vec3 pd = approx(pe);
    const Poles& poles = sample.poles(p);
    std::vector<Vec3> neighbours;
    std::optional<Rational> nn_squared;
    for (SiteId q : del.adjacent_sites(p)) {
      const ExactPoint qe = points.exact_point(q);
      neighbours.push_back(approx(qe));
      const Rational d = squared_distance(pe, qe);
      if (!nn_squared || d < *nn_squared) nn_squared = d;
    }
    const Ival nn = certified::sqrt(Ival(nn_squared.value_or(Rational(0))));
    s.feature_size = nearest_pole.distance_to_nearest(pd);
    s.covering_radius = tangent_covering_radius(pd, neighbours, approx(poles.positive), far);
    // no pole anywhere (f̂ = ∞) or a pole at p: no estimate, reported as ∞ (never as within)
    s.epsilon_estimate = s.feature_size > 0 && std::isfinite(s.feature_size) ? s.covering_radius / s.feature_size : kInfinity;
    if (poles.negative_pole) s.epsilon_from_poles = epsilon_from_pole_angle(poles);
    if (poles.positive_pole && nn_squared) {
      const Ival pole_distance = certified::sqrt(Ival(squared_distance(pe, *poles.positive_pole)));
      s.epsilon_from_spacing = nn / (nn + Ival(2) * pole_distance);
    }
    for (const auto& bound : {s.epsilon_from_poles, s.epsilon_from_spacing})
      if (bound && bound->enclosure_lower() > s.epsilon_necessary) s.epsilon_necessary = bound->enclosure_lower();
    if (s.epsilon_necessary > out.epsilon_necessary) {
      out.epsilon_necessary = s.epsilon_necessary;
      out.epsilon_necessary_at = p;
    }
    beyond_fifth += s.epsilon_necessary > q(1, 5);
  }

  std::vector<double> estimates;
  for (const SiteSampling& s : out.sites) estimates.push_back(s.epsilon_estimate);
  std::sort(estimates.begin(), estimates.end());
  const double shares[5] = {0.5, 0.9, 0.99, 0.999, 1.0};
  for (int k = 0; k < 5 && n; ++k) {  // nearest rank
    const double rank = std::ceil(shares[k] * static_cast<double>(n));
    out.estimate_quantiles[k] = estimates[std::min(n - 1, static_cast<std::size_t>(std::max(1.0, rank)) - 1)];
  }

  for (const SamplingThreshold& t : sampling_thresholds()) {
    ThresholdReport report{t, 0, 0, {}};
    for (const SiteSampling& s : out.sites) {
      report.estimated_beyond += s.epsilon_estimate > t.epsilon.get_d();
      report.certified_beyond += s.epsilon_necessary > t.epsilon;
    }
    report.regions = regions_above(sample, del, out.sites, t.epsilon.get_d());
    out.thresholds.push_back(std::move(report));
  }
  out.certified_share_beyond_fifth = n ? static_cast<double>(beyond_fifth) / n : 0;
  const ThresholdReport& fifth = out.thresholds.front();
  if (out.certified_share_beyond_fifth >= kNoisyShare) out.verdict = SamplingVerdict::NoisyOrUnresolved;
  else if (2 * fifth.estimated_beyond >= n) out.verdict = SamplingVerdict::Sparse;
  else if (fifth.estimated_beyond || fifth.certified_beyond) out.verdict = SamplingVerdict::LocallySparse;
  else out.verdict = SamplingVerdict::WithinEstimate;
  return out;
}

std::vector<SparseRegion> sparse_regions(SampleContext& sample, const SamplingDiagnosis& diagnosis, double threshold) {
  return regions_above(sample, sample.complex(), diagnosis.sites, threshold);
}

}  // namespace flowcert::checks
