// See wrap_unstable.h.
#include "algorithms/wrap_unstable.h"

#include "algorithms/wrap_flow_trace.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace flowcert {

namespace {

using Bary = std::vector<Rational>;  // barycentric coordinates in a simplex (they sum to 1)

std::string simplex_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

Bary difference(const Bary& a, const Bary& b) {
  Bary d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

}  // namespace

std::vector<std::vector<Rational>> planar_extreme_points(std::vector<std::vector<Rational>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() <= 2) return pts;
  const Bary& p0 = pts[0];
  const Bary d1 = difference(pts[1], p0);
  const std::size_t n = p0.size();
  std::optional<Bary> d2;
  std::size_t r = 0, s = 0;
  for (std::size_t k = 2; k < pts.size() && !d2; ++k) {
    const Bary d = difference(pts[k], p0);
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
    auto t = [&](const Bary& p) -> Rational { return (p[c] - p0[c]) / d1[c]; };
    auto [lo, hi] = std::minmax_element(pts.begin(), pts.end(), [&](const Bary& a, const Bary& b) { return t(a) < t(b); });
    return {*lo, *hi};
  }
  const Rational minor = d1[r] * (*d2)[s] - d1[s] * (*d2)[r];
  struct Planar {
    Rational u, v;
    std::size_t index;
  };
  std::vector<Planar> plane;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Bary w = difference(pts[k], p0);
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
  std::vector<Bary> out;
  for (const Planar& p : hull) out.push_back(pts[p.index]);
  return out;
}

namespace {

std::vector<Bary> extreme_points(std::vector<Bary> pts) { return planar_extreme_points(std::move(pts)); }

/// The dimension of the affine hull of a non-empty point set (exact elimination).
int affine_dimension(const std::vector<Bary>& pts) {
  std::vector<Bary> rows;
  for (std::size_t i = 1; i < pts.size(); ++i) rows.push_back(difference(pts[i], pts[0]));
  int rank = 0;
  const std::size_t n = pts.front().size();
  for (std::size_t c = 0; c < n && static_cast<std::size_t>(rank) < rows.size(); ++c) {
    std::size_t pivot = static_cast<std::size_t>(rank);
    while (pivot < rows.size() && sgn(rows[pivot][c]) == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[static_cast<std::size_t>(rank)], rows[pivot]);
    const Bary& r = rows[static_cast<std::size_t>(rank)];
    for (std::size_t i = static_cast<std::size_t>(rank) + 1; i < rows.size(); ++i) {
      if (sgn(rows[i][c]) == 0) continue;
      const Rational f = rows[i][c] / r[c];
      for (std::size_t a = c; a < n; ++a) rows[i][a] -= f * r[a];
    }
    ++rank;
  }
  return rank;
}

/// conv(pts) ∩ {f ≥ 0} for an affine f, by its values at the points: the points with f ≥ 0 and
/// the zero of f on every segment between points of opposite signs (a superset of the new
/// vertices, pruned).
template <class Affine>
std::vector<Bary> clip(const std::vector<Bary>& pts, const Affine& f) {
  std::vector<Rational> value;
  value.reserve(pts.size());
  bool all_in = true;
  for (const Bary& p : pts) {
    value.push_back(f(p));
    if (sgn(value.back()) < 0) all_in = false;
  }
  if (all_in) return pts;
  std::vector<Bary> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (sgn(value[i]) >= 0) out.push_back(pts[i]);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (sgn(value[i]) <= 0) continue;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (sgn(value[k]) >= 0) continue;
      const Rational denominator = value[i] - value[k];
      Bary q(pts[i].size());
      for (std::size_t a = 0; a < q.size(); ++a) q[a] = (value[i] * pts[k][a] - value[k] * pts[i][a]) / denominator;
      out.push_back(std::move(q));
    }
  }
  return extreme_points(std::move(out));
}

/// The position of each vertex of `face` in `simplex` (face ⊆ simplex, both sorted).
std::vector<std::size_t> positions(const Simplex& face, const Simplex& simplex) {
  std::vector<std::size_t> at;
  for (int i = 0; i < face.size(); ++i) {
    int k = 0;
    while (k < simplex.size() && simplex[k] != face[i]) ++k;
    if (k == simplex.size()) throw std::logic_error("wrap_unstable: a face that is not in its coface");
    at.push_back(static_cast<std::size_t>(k));
  }
  return at;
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

bool convex_hull_contains(const std::vector<ExactPoint>& points, const ExactPoint& x) {
  const std::size_t m = points.size();
  const std::size_t most = std::min(m, x.size() + 1);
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

WrapUnstableSweep::WrapUnstableSweep(const Kernel& kernel, const WrapFlow& flow) : kernel_(kernel), flow_(flow) {
  if (kernel.sites().weighted()) throw std::invalid_argument("WrapUnstableSweep: unweighted sites only");
}

const std::vector<Rational>& WrapUnstableSweep::driver_coordinates(WrapSimplexId face) {
  auto it = driver_coordinates_.find(face.value());
  if (it == driver_coordinates_.end())
    it = driver_coordinates_
             .emplace(face.value(), barycentric_coordinates(kernel_.sites(), flow_.simplex(face), flow_.driver_point(face)))
             .first;
  return it->second;
}

WrapUnstableResult WrapUnstableSweep::unstable_union(const std::vector<WrapSimplexId>& critical,
                                                     const WrapUnstableOptions& options) {
  const PointSet& sites = kernel_.sites();
  WrapUnstableResult result;
  result.critical = critical;
  std::set<std::pair<std::uint32_t, std::vector<Bary>>> seen;
  // Driver faces swept whole (a swept piece that is the closed simplex): every ray of h_Q's flow
  // in them is followed already, so an item driven into one adds nothing (the flow is a function).
  std::vector<bool> swept_whole(flow_.size(), false);
  auto is_whole = [](const std::vector<Bary>& pts, std::size_t k) {  // every vertex of the simplex is a point
    std::size_t vertices = 0;
    for (const Bary& p : pts)
      if (std::count_if(p.begin(), p.end(), [](const Rational& x) { return sgn(x) != 0; }) == 1) ++vertices;
    return vertices == k;
  };

  std::vector<std::pair<WrapSimplexId, std::vector<Bary>>> work;
  std::set<std::string> events;
  auto emit = [&](WrapSimplexId carrier, const std::vector<Bary>& pts, bool holds_driver) {
    const Simplex& s = flow_.simplex(carrier);
    WrapUnstablePiece piece;
    piece.carrier = carrier;
    for (const Bary& b : pts) {
      ExactPoint x(static_cast<std::size_t>(sites.dimension()), Rational(0));
      for (int i = 0; i < s.size(); ++i) {
        if (sgn(b[static_cast<std::size_t>(i)]) == 0) continue;
        const ExactPoint p = sites.exact_point(s[i]);
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += b[static_cast<std::size_t>(i)] * p[a];
      }
      piece.points.push_back(std::move(x));
    }
    piece.coordinates = pts;
    piece.holds_driver = holds_driver;
    result.pieces.push_back(std::move(piece));
  };
  auto facet = [&](WrapSimplexId face, std::size_t drop) {
    const Simplex& s = flow_.simplex(face);
    std::vector<SiteId> v;
    for (int i = 0; i < s.size(); ++i)
      if (static_cast<std::size_t>(i) != drop) v.push_back(s[i]);
    const std::optional<WrapSimplexId> id = flow_.find(Simplex(v));
    if (!id) throw std::logic_error("wrap_unstable: a facet of a Delaunay simplex is missing");
    return *id;
  };
  auto push = [&](WrapSimplexId face, std::vector<Bary> pts) {
    if (pts.empty()) return;
    std::sort(pts.begin(), pts.end());
    if (seen.size() >= options.max_items) {
      result.work_limit = true;
      return;
    }
    if (seen.emplace(face.value(), pts).second) work.emplace_back(face, std::move(pts));
  };
  auto restrict_to_facet = [](const std::vector<Bary>& pts, std::size_t drop) {
    std::vector<Bary> out;
    for (const Bary& p : pts) {
      if (sgn(p[drop]) != 0) continue;
      Bary q;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (i != drop) q.push_back(p[i]);
      out.push_back(std::move(q));
    }
    return out;
  };

  for (WrapSimplexId c : critical) {
    if (flow_.type(c) != WrapFlowType::Centred)
      throw std::invalid_argument("WrapUnstableSweep: " + simplex_text(flow_.simplex(c)) + " is not a centred simplex");
    const std::size_t size = static_cast<std::size_t>(flow_.simplex(c).size());
    std::vector<Bary> whole;
    for (std::size_t i = 0; i < size; ++i) {
      Bary e(size, Rational(0));
      e[i] = 1;
      whole.push_back(std::move(e));
    }
    emit(c, whole, true);  // V_Q(c) = σ
    swept_whole[c.value()] = true;
    if (size > 1)
      for (std::size_t j = 0; j < size; ++j) push(facet(c, j), restrict_to_facet(whole, j));
  }

  while (!work.empty()) {
    auto [face, pts] = std::move(work.back());
    work.pop_back();
    const Simplex& h = flow_.simplex(face);
    const std::size_t size = static_cast<std::size_t>(h.size());
    if (size == 1) {  // a site: a maximum of h_Q
      emit(face, pts, true);
      continue;
    }
    // rel int A lies in rel int F for the face F of H spanned by the coordinates A uses
    std::vector<SiteId> support;
    for (std::size_t i = 0; i < size; ++i)
      if (std::any_of(pts.begin(), pts.end(), [&](const Bary& p) { return sgn(p[i]) != 0; })) support.push_back(h[static_cast<int>(i)]);
    if (support.size() < size) {
      const std::optional<WrapSimplexId> lower = flow_.find(Simplex(support));
      if (!lower) throw std::logic_error("wrap_unstable: a face of a Delaunay simplex is missing");
      const std::vector<std::size_t> at = positions(Simplex(support), h);
      std::vector<Bary> restricted;
      for (const Bary& p : pts) {
        Bary q;
        for (std::size_t i : at) q.push_back(p[i]);
        restricted.push_back(std::move(q));
      }
      push(*lower, std::move(restricted));
      continue;
    }
    const WrapSimplexId sigma_id = flow_.driver_face(face);
    if (swept_whole[sigma_id.value()]) continue;
    const Simplex& sigma = flow_.simplex(sigma_id);
    const std::size_t k = static_cast<std::size_t>(sigma.size());
    const Bary& d = driver_coordinates(sigma_id);
    std::vector<Bary> a;  // A in σ's coordinates
    const std::vector<std::size_t> at = positions(h, sigma);
    for (const Bary& p : pts) {
      Bary q(k, Rational(0));
      for (std::size_t i = 0; i < size; ++i) q[at[i]] = p[i];
      a.push_back(std::move(q));
    }
    std::vector<bool> in_h(k, false);
    for (std::size_t i : at) in_h[i] = true;
    for (std::size_t i = 0; i < k; ++i)
      if (!in_h[i]) {
        if (sgn(d[i]) > 0)
          throw std::logic_error("wrap_unstable: the flow of " + simplex_text(h) + " does not enter its driver face " +
                                 simplex_text(sigma));
        if (sgn(d[i]) == 0)
          events.insert("the flow of " + simplex_text(h) + " runs on a face of its driver face " + simplex_text(sigma) +
                        " (a zero barycentric coordinate of z" + simplex_text(sigma) + ", Assumption 2.17)");
      }
    for (std::size_t j = 0; j < k; ++j)
      if (sgn(d[j]) == 0 && in_h[j] && sigma_id == face)
        events.insert("z" + simplex_text(sigma) + " lies on the plane of a facet of " + simplex_text(sigma) +
                      " (a zero barycentric coordinate: no exit there, Assumption 2.17)");
    // The rays from d through A. If d ∈ A (A holds the critical point z(σ): the flow passes
    // through it), they are the rays through the facets of A that miss d.
    std::vector<std::vector<Bary>> sources;
    const bool holds_driver = convex_hull_contains(a, d);
    if (!holds_driver) {
      sources.push_back(a);
    } else {
      const std::vector<Bary> hull = extreme_points(a);
      if (hull.size() == 2) {
        sources = {{hull[0]}, {hull[1]}};
      } else if (hull.size() > 2) {
        for (std::size_t v = 0; v < hull.size(); ++v) sources.push_back({hull[v], hull[(v + 1) % hull.size()]});
      }
      sources.erase(std::remove_if(sources.begin(), sources.end(), [&](const std::vector<Bary>& f) { return convex_hull_contains(f, d); }),
                    sources.end());
    }
    std::vector<Bary> swept = a;
    std::vector<std::vector<Bary>> exits(k);
    for (std::size_t j = 0; j < k; ++j) {
      if (sgn(d[j]) <= 0) continue;
      std::vector<Bary> exit;
      for (const std::vector<Bary>& source : sources) {
        std::vector<Bary> aj = source;
        for (std::size_t i = 0; i < k && !aj.empty(); ++i) {
          if (i == j) continue;
          aj = clip(aj, [&](const Bary& p) -> Rational { return d[j] * p[i] - p[j] * d[i]; });
        }
        for (const Bary& p : aj) {
          const Rational w = d[j] - p[j];
          if (sgn(w) <= 0) throw std::logic_error("wrap_unstable: an exit point at the horizon of " + simplex_text(sigma));
          Bary y(k);
          for (std::size_t i = 0; i < k; ++i) y[i] = (d[j] * p[i] - p[j] * d[i]) / w;
          exit.push_back(std::move(y));
        }
      }
      if (exit.empty()) continue;
      exit = extreme_points(std::move(exit));
      swept.insert(swept.end(), exit.begin(), exit.end());
      exits[j] = std::move(exit);
    }
    // The exit sets of the largest dimension go on. The others lie in their closure (the exit
    // boundary is the image of A's rays, the closure of its part of top dimension), and so, the
    // flow being continuous (Thm 2.11), do their flow lines: Um is closed.
    int top = -1;
    for (const auto& x : exits)
      if (!x.empty()) top = std::max(top, affine_dimension(x));
    for (std::size_t j = 0; j < k; ++j)
      if (!exits[j].empty() && affine_dimension(exits[j]) == top) push(facet(sigma_id, j), restrict_to_facet(exits[j], j));
    std::vector<Bary> piece = extreme_points(std::move(swept));
    if (is_whole(piece, k)) swept_whole[sigma_id.value()] = true;
    emit(sigma_id, piece, holds_driver);
  }
  result.items = seen.size();
  result.degeneracies.assign(events.begin(), events.end());
  return result;
}

}  // namespace flowcert
