// See exact_convex.h.
#include "flowcert/algorithms/geometry/exact_convex.h"

#include <algorithm>
#include <optional>

namespace flowcert {

namespace {

ExactPoint difference(const ExactPoint& a, const ExactPoint& b) {
  ExactPoint d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

/// Affine coordinates of x in the affinely independent points `basis`, if x ∈ their affine hull.
std::optional<std::vector<Rational>> affine_coordinates(const std::vector<const ExactPoint*>& basis, const ExactPoint& x) {
  const std::size_t m = basis.size() - 1, n = x.size();
  std::vector<std::vector<Rational>> g(m, std::vector<Rational>(m + 1));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t a = 0; a < n; ++a) g[i][j] += ((*basis[i + 1])[a] - (*basis[0])[a]) * ((*basis[j + 1])[a] - (*basis[0])[a]);
    for (std::size_t a = 0; a < n; ++a) g[i][m] += ((*basis[i + 1])[a] - (*basis[0])[a]) * (x[a] - (*basis[0])[a]);
  }
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t pivot = c;
    while (pivot < m && sgn(g[pivot][c]) == 0) ++pivot;
    if (pivot == m) return std::nullopt;  // dependent
    std::swap(g[c], g[pivot]);
    for (std::size_t r = 0; r < m; ++r) {
      if (r == c || sgn(g[r][c]) == 0) continue;
      const Rational f = g[r][c] / g[c][c];
      for (std::size_t j = c; j <= m; ++j) g[r][j] -= f * g[c][j];
    }
  }
  std::vector<Rational> lambda(m + 1);
  lambda[0] = 1;
  for (std::size_t i = 0; i < m; ++i) {
    lambda[i + 1] = g[i][m] / g[i][i];
    lambda[0] -= lambda[i + 1];
  }
  for (std::size_t a = 0; a < n; ++a) {  // x must be the affine combination (x ∈ aff basis)
    Rational y = 0;
    for (std::size_t i = 0; i <= m; ++i) y += lambda[i] * (*basis[i])[a];
    if (y != x[a]) return std::nullopt;
  }
  return lambda;
}

}  // namespace

std::vector<ExactPoint> planar_extreme_points(std::vector<ExactPoint> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() <= 2) return pts;
  const ExactPoint& p0 = pts[0];
  const ExactPoint d1 = difference(pts[1], p0);
  const std::size_t n = p0.size();
  std::optional<ExactPoint> d2;
  std::size_t r = 0, s = 0;
  for (std::size_t k = 2; k < pts.size() && !d2; ++k) {
    const ExactPoint d = difference(pts[k], p0);
    for (std::size_t a = 0; a < n && !d2; ++a)
      for (std::size_t b = a + 1; b < n && !d2; ++b)
        if (sgn(d1[a] * d[b] - d1[b] * d[a]) != 0) {
          d2 = d;
          r = a;
          s = b;
        }
  }
  if (!d2) {  // collinear: the two ends along d1
    std::size_t c = 0;
    while (sgn(d1[c]) == 0) ++c;
    auto t = [&](const ExactPoint& p) -> Rational { return (p[c] - p0[c]) / d1[c]; };
    auto [lo, hi] = std::minmax_element(pts.begin(), pts.end(), [&](const ExactPoint& a, const ExactPoint& b) { return t(a) < t(b); });
    return {*lo, *hi};
  }
  const Rational minor = d1[r] * (*d2)[s] - d1[s] * (*d2)[r];
  struct Planar {
    Rational u, v;
    std::size_t index;
  };
  std::vector<Planar> plane;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const ExactPoint w = difference(pts[k], p0);
    const Rational u = (w[r] * (*d2)[s] - w[s] * (*d2)[r]) / minor, v = (d1[r] * w[s] - d1[s] * w[r]) / minor;
    for (std::size_t a = 0; a < n; ++a)
      if (w[a] != u * d1[a] + v * (*d2)[a]) return pts;  // not planar
    plane.push_back({u, v, k});
  }
  std::sort(plane.begin(), plane.end(), [](const Planar& a, const Planar& b) { return a.u != b.u ? a.u < b.u : a.v < b.v; });
  auto turn = [](const Planar& o, const Planar& a, const Planar& b) {
    return sgn((a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u));
  };
  std::vector<Planar> hull;  // Andrew's monotone chain, strict turns only
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t k = 0; k < plane.size(); ++k) {
      const Planar& p = pass == 0 ? plane[k] : plane[plane.size() - 1 - k];
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
  }
  std::vector<ExactPoint> out;
  for (const Planar& p : hull) out.push_back(pts[p.index]);
  return out;
}

/// The dimension of the affine hull of a non-empty point set (exact elimination).
int affine_dimension(const std::vector<ExactPoint>& pts) {
  std::vector<ExactPoint> rows;
  for (std::size_t i = 1; i < pts.size(); ++i) rows.push_back(difference(pts[i], pts[0]));
  int rank = 0;
  const std::size_t n = pts.front().size();
  for (std::size_t c = 0; c < n && static_cast<std::size_t>(rank) < rows.size(); ++c) {
    std::size_t pivot = static_cast<std::size_t>(rank);
    while (pivot < rows.size() && sgn(rows[pivot][c]) == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[static_cast<std::size_t>(rank)], rows[pivot]);
    const ExactPoint& r = rows[static_cast<std::size_t>(rank)];
    for (std::size_t i = static_cast<std::size_t>(rank) + 1; i < rows.size(); ++i) {
      if (sgn(rows[i][c]) == 0) continue;
      const Rational f = rows[i][c] / r[c];
      for (std::size_t a = c; a < n; ++a) rows[i][a] -= f * r[a];
    }
    ++rank;
  }
  return rank;
}

bool convex_hull_contains(const std::vector<ExactPoint>& points, const ExactPoint& x) {
  if (points.empty()) return false;
  for (std::size_t a = 0; a < x.size(); ++a) {  // outside the bounding box: no
    bool below = true, above = true;
    for (const ExactPoint& p : points) {
      if (!(p[a] < x[a])) below = false;
      if (!(p[a] > x[a])) above = false;
    }
    if (below || above) return false;
  }
  const std::size_t m = points.size();
  // Carathéodory in the affine hull: simplices of at most dim + 1 points
  const std::size_t most = std::min(m, static_cast<std::size_t>(affine_dimension(points)) + 1);
  std::vector<std::size_t> pick;
  // every subset of size 1..most, in lexicographic order
  for (std::size_t size = 1; size <= most; ++size) {
    pick.assign(size, 0);
    for (std::size_t i = 0; i < size; ++i) pick[i] = i;
    while (true) {
      std::vector<const ExactPoint*> basis;
      for (std::size_t i : pick) basis.push_back(&points[i]);
      const auto lambda = affine_coordinates(basis, x);
      if (lambda && std::all_of(lambda->begin(), lambda->end(), [](const Rational& l) { return sgn(l) >= 0; })) return true;
      std::size_t i = size;
      while (i > 0 && pick[i - 1] == m - size + i - 1) --i;
      if (i == 0) break;
      ++pick[i - 1];
      for (std::size_t k = i; k < size; ++k) pick[k] = pick[k - 1] + 1;
    }
  }
  return false;
}

std::vector<ExactPoint> clip_candidates(const std::vector<ExactPoint>& points, const std::vector<Rational>& value) {
  std::vector<ExactPoint> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (sgn(value[i]) >= 0) out.push_back(points[i]);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (sgn(value[i]) <= 0) continue;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (sgn(value[k]) >= 0) continue;
      const Rational denominator = value[i] - value[k];
      ExactPoint q(points[i].size());
      for (std::size_t a = 0; a < q.size(); ++a) q[a] = (value[i] * points[k][a] - value[k] * points[i][a]) / denominator;
      out.push_back(std::move(q));
    }
  }
  return out;
}

std::vector<ExactPoint> points_on_facet(const std::vector<ExactPoint>& points, std::size_t drop) {
  std::vector<ExactPoint> out;
  for (const ExactPoint& p : points) {
    if (sgn(p[drop]) != 0) continue;
    ExactPoint q;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i != drop) q.push_back(p[i]);
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace flowcert
