#include "flowcert/proofs/surfaces/epsilon_certificate.h"

#include "flowcert/kernel/arithmetic.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <string>
#include <queue>

namespace flowcert::surfaces {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  double U = kInf;    ///< certified upper bound of dist(x, P)/f(x) over X(box)
  double est = 0;     ///< plain-double ratio at the centre (guides termination only)
  ParamBox box;
  std::size_t version = 0;  ///< index size when evaluated
  bool filled = false;
  bool operator<(const Node& o) const { return U < o.U; }
};

std::vector<Rational> rational(const SamplePoint& p, int n) {
  std::vector<Rational> z;
  for (int i = 0; i < n; ++i) z.emplace_back(p[static_cast<std::size_t>(i)]);
  return z;
}

// Parameter-space speeds |∂X/∂uᵢ| at the centre (central differences: a heuristic for choosing
// split directions and box diameters, never a bound).
std::array<double, 2> extents(const Surface& s, const ParamBox& box) {
  const int k = s.parameter_dimension();
  const auto c = box.centre();
  std::array<double, 2> out{0, 0};
  for (int i = 0; i < k; ++i) {
    const double h = std::max(1e-7, 1e-3 * (box.hi[i] - box.lo[i]));
    auto a = c, b = c;
    a[i] -= h;
    b[i] += h;
    const SamplePoint xa = s.point_double(box.patch, a.data());
    const SamplePoint xb = s.point_double(box.patch, b.data());
    out[i] = std::sqrt(SampleIndex::squared(xa, xb, s.dimension())) / (2 * h) * (box.hi[i] - box.lo[i]);
  }
  return out;
}

Node evaluate(const Surface& s, const SampleIndex& index, const ParamBox& box) {
  Node node;
  node.box = box;
  node.version = index.size();
  const auto c = box.centre();
  const SamplePoint xc = s.point_double(box.patch, c.data());
  const std::size_t p = index.nearest(xc);
  if (p == SampleIndex::npos) return node;
  const double fc = s.feature_size_double(box.patch, c.data());
  node.est = std::sqrt(SampleIndex::squared(xc, index[p], s.dimension())) / fc;
  try {
    const std::vector<Ival> X = s.point(box);
    Ival d2;
    for (std::size_t i = 0; i < X.size(); ++i) d2 = d2 + sqr(X[i] - ival(index[p][i]));
    const Ival D = sqrt(d2);
    const Ival F = s.feature_size_over(box);
    if (sgn(F.lower()) > 0) node.U = upper_double(D / F);
  } catch (const certified::IntervalDomainError&) {
    node.U = kInf;
  }
  return node;
}

std::pair<ParamBox, ParamBox> split(const Surface& s, const ParamBox& box) {
  const auto e = extents(s, box);
  const int axis = s.parameter_dimension() == 2 && e[1] > e[0] ? 1 : 0;
  ParamBox a = box, b = box;
  const double mid = 0.5 * box.lo[axis] + 0.5 * box.hi[axis];
  a.hi[axis] = mid;
  b.lo[axis] = mid;
  return {a, b};
}

ParamBox point_box(const ParamBox& box) {
  const auto c = box.centre();
  return ParamBox{box.patch, {c[0], c[1]}, {c[0], c[1]}};
}

// Certified lower bound of dist(X(c), P)/f(X(c)) at the centre c of `box`.
double certified_ratio_at(const Surface& s, const std::vector<SamplePoint>& points,
                          const ParamBox& box, SamplePoint& witness) {
  const ParamBox at = point_box(box);
  const std::vector<Ival> X = s.point(at);
  const double f_upper = upper_double(s.feature_size_over(at));
  const int n = s.dimension();
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int i = 0; i < n; ++i) {
    lo[i] = lower_double(X[static_cast<std::size_t>(i)]);
    hi[i] = upper_double(X[static_cast<std::size_t>(i)]);
    witness[i] = 0.5 * lo[i] + 0.5 * hi[i];
  }
  RoundingGuard guard;
  double min_lower = kInf;
  for (const SamplePoint& p : points) {
    Interval d2(0);
    for (int i = 0; i < n; ++i) {
      const Interval diff = Interval(lo[i], hi[i]) - Interval(p[i]);
      d2 += CGAL::square(diff);
    }
    min_lower = std::min(min_lower, d2.inf());
  }
  if (points.empty() || !(f_upper > 0)) return 0;
  const Interval ratio = CGAL::sqrt(Interval(min_lower)) / Interval(f_upper);
  return std::max(0.0, ratio.inf());
}

}  // namespace

namespace {

// The measure (area or length) of Σ by a coarse midpoint rule: a heuristic for the grid only.
double surface_measure(const Surface& s) {
  double measure = 0;
  for (const ParamBox& domain : s.parameter_domain()) {
    const int k = s.parameter_dimension();
    const int steps = 48;
    for (int i = 0; i < steps; ++i)
      for (int j = 0; j < (k == 2 ? steps : 1); ++j) {
        ParamBox b = domain;
        b.lo[0] = domain.lo[0] + (domain.hi[0] - domain.lo[0]) * i / steps;
        b.hi[0] = domain.lo[0] + (domain.hi[0] - domain.lo[0]) * (i + 1) / steps;
        if (k == 2) {
          b.lo[1] = domain.lo[1] + (domain.hi[1] - domain.lo[1]) * j / steps;
          b.hi[1] = domain.lo[1] + (domain.hi[1] - domain.lo[1]) * (j + 1) / steps;
        }
        const auto e = extents(s, b);
        measure += k == 2 ? e[0] * e[1] : e[0];
      }
  }
  return measure;
}

}  // namespace

double default_cell(const Surface& s, std::size_t n) {
  // The measure depends on the surface alone (its spec names it): computed once per spec, as
  // 48² parameter boxes cost more than certifying a small sample (fuzz_certify).
  static std::mutex mutex;
  static std::map<std::string, double> measures;
  double measure = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = measures.find(s.spec());
    measure = it != measures.end() ? it->second : measures.emplace(s.spec(), surface_measure(s)).first->second;
  }
  const double count = static_cast<double>(std::max<std::size_t>(n, 1));
  return s.parameter_dimension() == 2 ? 1.5 * std::sqrt(measure / count) : 1.5 * measure / count;
}

EpsilonBounds certify_epsilon(const Surface& s, const std::vector<SamplePoint>& points,
                              const CertifyOptions& options) {
  EpsilonBounds out;
  const PrecisionScope precision(64);  // outward rounding at any precision; 64 bits is plenty
  SampleIndex index(s.dimension(), default_cell(s, points.size()));
  for (const SamplePoint& p : points) index.insert(p);
  std::priority_queue<Node> heap;
  double best_est = 0;
  std::vector<Node> witnesses;  // the few best centre estimates
  auto note = [&](const Node& node) {
    ++out.boxes;
    best_est = std::max(best_est, node.est);
    if (witnesses.size() < 6 || node.est > witnesses.back().est) {
      witnesses.push_back(node);
      std::sort(witnesses.begin(), witnesses.end(),
                [](const Node& a, const Node& b) { return a.est > b.est; });
      if (witnesses.size() > 6) witnesses.pop_back();
    }
    heap.push(node);
  };
  for (const ParamBox& box : s.parameter_domain()) note(evaluate(s, index, box));
  while (!heap.empty()) {
    const Node top = heap.top();
    if (top.U <= std::max(options.stop_at, best_est * (1 + options.relative_gap))) break;
    if (out.boxes >= options.max_boxes) {
      out.complete = false;
      break;
    }
    heap.pop();
    const auto [a, b] = split(s, top.box);
    note(evaluate(s, index, a));
    note(evaluate(s, index, b));
  }
  out.upper = heap.top().U;
  for (const Node& w : witnesses) {
    SamplePoint x{};
    const double r = certified_ratio_at(s, points, w.box, x);
    if (r > out.lower) out.lower = r, out.witness = x;
  }
  return out;
}

std::size_t cover_to_target(const Surface& s, SampleIndex& index, double target, double fill,
                            const SamplePlacer& place) {
  const PrecisionScope precision(64);
  std::priority_queue<Node> heap;
  const std::size_t before = index.size();
  auto push = [&](Node node) {
    if (node.U > target) heap.push(std::move(node));
  };
  for (const ParamBox& box : s.parameter_domain()) push(evaluate(s, index, box));
  while (!heap.empty()) {
    Node node = heap.top();
    heap.pop();
    if (node.version != index.size()) {  // points were added since: re-evaluate (bounds only drop)
      const bool filled = node.filled;
      node = evaluate(s, index, node.box);
      node.filled = filled;
      push(std::move(node));
      continue;
    }
    const auto c = node.box.centre();
    const auto e = extents(s, node.box);
    const double diameter = std::hypot(e[0], e[1]);
    if (!node.filled && diameter <= fill * target * s.feature_size_double(node.box.patch, c.data())) {
      if (!place) {
        index.insert(s.point_double(node.box.patch, c.data()));
      } else if (const std::optional<SamplePoint> x = place(node.box.patch, c)) {
        index.insert(*x);
      }
      Node again = evaluate(s, index, node.box);
      again.filled = true;
      push(std::move(again));
      continue;
    }
    const auto [a, b] = split(s, node.box);
    push(evaluate(s, index, a));
    push(evaluate(s, index, b));
  }
  return index.size() - before;
}

namespace {

// δ(P) and the offsets of P from Σ. `points` are the doubles the grid index works on; `exact`,
// when given, holds the rationals they stand for (site i ↔ points[i], each within `slack` of
// it): ground truth and distances are then taken at the rationals, and a point on Σ exactly
// (F(p) = 0) has offset 0.
SampleBounds delta_bounds(const Surface& s, const std::vector<SamplePoint>& points, const PointSet* exact,
                          double slack, std::size_t* exactly_on_surface = nullptr) {
  SampleBounds out;
  if (exactly_on_surface) *exactly_on_surface = 0;
  if (points.size() < 2) {
    if (exactly_on_surface && exact)
      for (std::size_t i = 0; i < exact->size(); ++i)
        *exactly_on_surface += s.side(exact->exact_point(SiteId(static_cast<std::uint32_t>(i)))) == CGAL::ON_ORIENTED_BOUNDARY;
    return out;
  }
  const int n = s.dimension();
  SampleIndex index(n, default_cell(s, points.size()));
  for (const SamplePoint& p : points) index.insert(p);
  auto coordinate = [&](std::size_t i, int a) {
    return exact ? exact->interval(SiteId(static_cast<std::uint32_t>(i)), a) : Interval(points[i][static_cast<std::size_t>(a)]);
  };
  double delta = kInf, offset = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SamplePoint& p = points[i];
    const std::vector<Rational> z = exact ? exact->exact_point(SiteId(static_cast<std::uint32_t>(i))) : rational(p, n);
    const GroundTruth g = s.ground_truth(z);
    const double f_upper = upper_double(g.feature_size);
    const double f_lower = lower_double(g.feature_size);
    if (exact && s.side(z) == CGAL::ON_ORIENTED_BOUNDARY) {
      if (exactly_on_surface) ++*exactly_on_surface;
    } else {
      offset = std::max(offset, f_lower > 0 ? upper_double(g.distance / Ival(Rational(f_lower))) : kInf);
    }
    const std::size_t q = index.nearest(p, i);
    const double d_est = std::sqrt(SampleIndex::squared(p, points[q], n));
    const long rings = static_cast<long>(std::ceil((d_est + 2 * slack) / index.cell())) + 2;
    double min_lower = kInf;
    bool duplicate = false;
    {
      RoundingGuard guard;
      index.for_each_in_rings(p, rings, [&](std::uint32_t j) {
        if (j == i) return;
        Interval d2(0);
        for (int a = 0; a < n; ++a) d2 += CGAL::square(coordinate(i, a) - coordinate(j, a));
        if (d2.sup() == 0) duplicate = true;
        min_lower = std::min(min_lower, d2.inf());
      });
    }
    if (duplicate) ++out.duplicates;
    // Unvisited points are farther than (rings − 1)·cell from p (sample_index.h), so farther
    // than that less 2·slack from the rational p stands for.
    RoundingGuard guard;
    const double far = (Interval(static_cast<double>(rings - 1)) * Interval(index.cell()) * Interval(1 - 1e-12) -
                        Interval(2) * Interval(slack)).inf();
    const double d_lower = std::min(CGAL::sqrt(Interval(min_lower)).inf(), far);
    delta = std::min(delta, (Interval(d_lower) / Interval(f_upper)).inf());
  }
  out.delta_lower = std::max(0.0, delta);
  out.offset_upper = offset;
  return out;
}

}  // namespace

SampleBounds certify_delta(const Surface& s, const std::vector<SamplePoint>& points) {
  return delta_bounds(s, points, nullptr, 0);
}

double rounding_distance(const PointSet& points) {
  // max ‖p − p̃‖ over the sites, p̃ the nearest doubles: exact squares, rounded up at the end
  Rational worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SiteId id(static_cast<std::uint32_t>(i));
    Rational d2 = 0;
    for (int a = 0; a < points.dimension(); ++a) {
      const Rational d = points.exact(id, a) - Rational(points.approx(id, a));
      d2 += d * d;
    }
    worst = std::max(worst, d2);
  }
  return upper_double(sqrt(Ival(worst)));
}

std::vector<SamplePoint> rounded_points(const PointSet& points) {
  std::vector<SamplePoint> out(points.size(), SamplePoint{0, 0, 0});
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < points.dimension(); ++a)
      out[i][static_cast<std::size_t>(a)] = points.approx(SiteId(static_cast<std::uint32_t>(i)), a);
  return out;
}

ExactSampleBounds exact_sample_bounds(const Surface& s, const PointSet& points, double rounded_epsilon_proven,
                                      const CertifyOptions& options) {
  ExactSampleBounds out;
  const std::vector<SamplePoint> rounded = rounded_points(points);
  out.rounding = rounding_distance(points);
  out.epsilon = certify_epsilon(s, rounded, options);
  const PrecisionScope precision(64);
  const Ival shift = Ival(Rational(out.rounding)) / s.min_feature_size();  // η/f₀
  const double upper = std::min(out.epsilon.upper, rounded_epsilon_proven);
  out.epsilon.upper = upper_double(Ival(Rational(upper)) + shift);
  out.epsilon.lower = std::max(0.0, lower_double(Ival(Rational(out.epsilon.lower)) - shift));
  std::size_t on_surface = 0;
  out.spacing = delta_bounds(s, rounded, &points, out.rounding, &on_surface);
  out.on_surface = points.size() > 0 && on_surface == points.size();
  return out;
}

}  // namespace flowcert::surfaces
