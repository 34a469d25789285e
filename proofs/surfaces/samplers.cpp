#include "flowcert/proofs/surfaces/samplers.h"

#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/random_samples.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace flowcert::surfaces {

namespace {

// Area (length) element by central differences: a sampling density, never a bound.
double area_element_double(const Surface& s, int patch, const std::array<double, 2>& u) {
  const int k = s.parameter_dimension();
  std::array<SamplePoint, 2> d{};
  for (int i = 0; i < k; ++i) {
    auto a = u, b = u;
    a[i] -= 1e-6;
    b[i] += 1e-6;
    const SamplePoint xa = s.point_double(patch, a.data()), xb = s.point_double(patch, b.data());
    for (int j = 0; j < 3; ++j) d[i][j] = (xb[j] - xa[j]) / 2e-6;
  }
  if (k == 1) return std::sqrt(d[0][0] * d[0][0] + d[0][1] * d[0][1]);
  const double cx = d[0][1] * d[1][2] - d[0][2] * d[1][1];
  const double cy = d[0][2] * d[1][0] - d[0][0] * d[1][2];
  const double cz = d[0][0] * d[1][1] - d[0][1] * d[1][0];
  return std::sqrt(cx * cx + cy * cy + cz * cz);
}

struct AreaSampler {
  const Surface& s;
  std::vector<ParamBox> domain;
  std::vector<double> max_element;  ///< per box, from a 65-point grid (times 1.25)
  std::vector<double> weight;       ///< cumulative parameter measure × max element
  explicit AreaSampler(const Surface& surface) : s(surface), domain(surface.parameter_domain()) {
    const bool curve = s.parameter_dimension() == 1;
    double total = 0;
    for (const ParamBox& b : domain) {
      double m = 0;
      for (int i = 0; i <= 64; ++i)
        for (int j = 0; j <= (curve ? 0 : 64); ++j) {
          const std::array<double, 2> u{b.lo[0] + (b.hi[0] - b.lo[0]) * i / 64,
                                        curve ? 0.0 : b.lo[1] + (b.hi[1] - b.lo[1]) * j / 64};
          m = std::max(m, area_element_double(s, b.patch, u));
        }
      max_element.push_back(1.25 * m);
      total += max_element.back() * (b.hi[0] - b.lo[0]) * (curve ? 1.0 : b.hi[1] - b.lo[1]);
      weight.push_back(total);
    }
  }
  // Rejection sampling: a box with probability ∝ its parameter measure × its bound on the area
  // element, a uniform parameter in it, accepted with probability element/bound, so the
  // accepted points are uniform by area over all patches.
  std::pair<int, std::array<double, 2>> draw(SampleRandom& random) const {
    for (;;) {
      const double pick = random.uniform() * weight.back();
      const std::size_t k = std::min<std::size_t>(
          domain.size() - 1, static_cast<std::size_t>(std::upper_bound(weight.begin(), weight.end(), pick) - weight.begin()));
      const ParamBox& b = domain[k];
      std::array<double, 2> u{random.uniform(b.lo[0], b.hi[0]), random.uniform(b.lo[1], b.hi[1])};
      if (s.parameter_dimension() == 1) u[1] = 0;
      if (random.uniform() * max_element[k] <= area_element_double(s, b.patch, u)) return {b.patch, u};
    }
  }
};

// The dart throwing and cover of sample_epsilon; `place` (SamplePlacer) puts each point.
std::vector<SamplePoint> place_epsilon_sample(const Surface& s, double eps, std::uint64_t seed,
                                              double delta_ratio, const SamplePlacer& place) {
  SampleRandom random(seed);
  AreaSampler sampler(s);
  const double f0 = lower_double(s.min_feature_size());
  SampleIndex index(s.dimension(), std::max(1e-9, eps * f0));
  // Dart radius c·ε·f: c = 0.8 covers most of Σ; a tight sample spaces darts at least
  // ratio·ε·f apart (f is 1-Lipschitz, so this bounds δ below up to a factor 1 + ε).
  const double c = delta_ratio > 0 ? std::min(0.9, std::max(0.8, 1.15 * delta_ratio)) : 0.8;
  std::size_t misses = 0;
  const std::size_t patience = 3000;
  while (misses < patience) {
    const auto [patch, u] = sampler.draw(random);
    const SamplePoint x = s.point_double(patch, u.data());
    if (index.any_within(x, c * eps * s.feature_size_double(patch, u.data()))) {
      ++misses;
    } else {
      if (!place) {
        index.insert(x);
      } else if (const std::optional<SamplePoint> placed = place(patch, u)) {
        index.insert(*placed);
      }
      misses = 0;
    }
  }
  cover_to_target(s, index, eps, delta_ratio > 0 ? 0.1 : 0.25, place);
  return index.points();
}

}  // namespace

std::vector<SamplePoint> sample_epsilon(const Surface& s, double eps, std::uint64_t seed,
                                        double delta_ratio) {
  return place_epsilon_sample(s, eps, seed, delta_ratio, {});
}

ExactSurfaceSample sample_epsilon_exact(const Surface& s, double eps, std::uint64_t seed,
                                        double delta_ratio) {
  const double probe[2] = {0.5, 0.5};
  if (!s.exact_point_near(s.parameter_domain().front().patch, probe))
    throw InputError("surface " + s.spec() + " has no rational parametrisation: exact samples exist for " +
                     "circle, ellipse, sphere, spheroid, ellipsoid, torus and torus-in-sphere");
  ExactSurfaceSample out{PointSet(s.dimension(), false, ArithmeticMode::ExactRational), {},
                         eps * (1 - std::ldexp(1.0, -30))};
  std::set<std::vector<Rational>> seen;
  const SamplePlacer place = [&](int patch, const std::array<double, 2>& u) -> std::optional<SamplePoint> {
    std::optional<std::vector<Rational>> p = s.exact_point_near(patch, u.data());
    if (!p) throw std::logic_error("exact_point_near: no rational point of " + s.spec() + " near a parameter");
    if (!seen.insert(*p).second) return std::nullopt;
    out.points.add_exact(*p, 0);
    const SiteId id(static_cast<std::uint32_t>(out.points.size() - 1));
    SamplePoint rounded{0, 0, 0};
    for (int a = 0; a < s.dimension(); ++a) rounded[static_cast<std::size_t>(a)] = out.points.approx(id, a);
    return rounded;
  };
  out.rounded = place_epsilon_sample(s, out.target, seed, delta_ratio, place);
  return out;
}

std::vector<SamplePoint> sample_uniform(const Surface& s, std::size_t n, std::uint64_t seed) {
  SampleRandom random(seed);
  AreaSampler sampler(s);
  std::vector<SamplePoint> points;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [patch, u] = sampler.draw(random);
    points.push_back(s.point_double(patch, u.data()));
  }
  return points;
}

void add_noise(const Surface& s, std::vector<SamplePoint>& points, double relative,
               std::uint64_t seed) {
  SampleRandom random(seed ^ 0x9e3779b97f4a7c15ULL);
  const int n = s.dimension();
  for (SamplePoint& p : points) {
    std::vector<Rational> z;
    for (int i = 0; i < n; ++i) z.emplace_back(p[i]);
    const GroundTruth g = s.ground_truth(z);
    if (g.closest_status != GroundTruth::Closest::Unique) continue;
    // Outward normal at x̂ from the implicit gradient (doubles: the noise is a distribution).
    std::vector<Ad> x;
    for (int i = 0; i < n; ++i) x.push_back(Ad::variable(g.closest[i], i, n));
    const Ad F = s.implicit_ad(x);
    double len = 0;
    std::array<double, 3> normal{0, 0, 0};
    for (int i = 0; i < n; ++i) {
      const Ival& gi = F.gradient[i];
      normal[i] = 0.5 * lower_double(gi) + 0.5 * upper_double(gi);
      len += normal[i] * normal[i];
    }
    len = std::sqrt(len);
    const double f = 0.5 * lower_double(g.feature_size) + 0.5 * upper_double(g.feature_size);
    const double t = relative * f * random.uniform(-1.0, 1.0);
    for (int i = 0; i < n; ++i) p[i] += t * normal[i] / len;
  }
}

PointSet exact_circle_points(const Rational& r, std::size_t n, std::uint64_t seed) {
  SampleRandom random(seed);
  PointSet out(2, false, ArithmeticMode::ExactRational);
  std::set<std::pair<Rational, Rational>> seen;
  const long m = 1L << 20;
  while (out.size() < n) {
    const Rational t(static_cast<long>(random.uniform() * 4 * m) - 2 * m, m);
    const Rational den = 1 + t * t;
    Rational x = r * (1 - t * t) / den, y = r * 2 * t / den;
    if (random.uniform() < 0.5) x = -x;  // reach both halves evenly
    if (seen.insert({x, y}).second) out.add_exact({x, y}, 0);
  }
  return out;
}

PointSet exact_sphere_points(const Rational& r, std::size_t n, std::uint64_t seed) {
  SampleRandom random(seed);
  PointSet out(3, false, ArithmeticMode::ExactRational);
  std::set<std::vector<Rational>> seen;
  const long m = 1L << 16;
  while (out.size() < n) {
    const Rational u(static_cast<long>(random.uniform() * 4 * m) - 2 * m, m);
    const Rational v(static_cast<long>(random.uniform() * 4 * m) - 2 * m, m);
    const Rational den = 1 + u * u + v * v;
    std::vector<Rational> p{r * 2 * u / den, r * 2 * v / den, r * (u * u + v * v - 1) / den};
    if (random.uniform() < 0.5) p[2] = -p[2];
    if (seen.insert(p).second) out.add_exact(p, 0);
  }
  return out;
}

PointSet lattice_sphere_points(int dimension, long N) {
  PointSet out(dimension, false, ArithmeticMode::ExactRational);
  const long b = static_cast<long>(std::sqrt(static_cast<double>(N))) + 1;
  for (long x = -b; x <= b; ++x)
    for (long y = -b; y <= b; ++y) {
      if (dimension == 2) {
        if (x * x + y * y == N) out.add_exact({Rational(x), Rational(y)}, 0);
        continue;
      }
      for (long z = -b; z <= b; ++z)
        if (x * x + y * y + z * z == N) out.add_exact({Rational(x), Rational(y), Rational(z)}, 0);
    }
  return out;
}

PointSet with_duplicates(const PointSet& points, std::size_t copies) {
  PointSet out(points.dimension(), points.weighted(), ArithmeticMode::ExactRational);
  for (std::size_t i = 0; i < points.size(); ++i)
    out.add_exact(points.exact_point(SiteId(static_cast<std::uint32_t>(i))),
                  points.exact_weight(SiteId(static_cast<std::uint32_t>(i))));
  for (std::size_t i = 0; i < copies && points.size() > 0; ++i) {
    const SiteId id(static_cast<std::uint32_t>(i % points.size()));
    out.add_exact(points.exact_point(id), points.exact_weight(id));
  }
  return out;
}

}  // namespace flowcert::surfaces
