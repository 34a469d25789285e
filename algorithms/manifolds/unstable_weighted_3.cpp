// See unstable_weighted_3.h.
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"

#include "flowcert/algorithms/geometry/exact_convex.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

using Facet = WeightedOutflow3::Facet;

std::string sites_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

Simplex with(const Simplex& sigma, SiteId s) {
  std::vector<SiteId> v = sigma.vertices();
  v.push_back(s);
  return Simplex(v);
}

/// The rank of the normals of the constraints that vanish at x.
int tight_rank(const std::vector<Facet>& constraints, const ExactPoint& x) {
  std::vector<ExactPoint> rows;
  for (const Facet& f : constraints)
    if (sgn(f(x)) == 0) rows.push_back(f.normal);
  int rank = 0;
  for (std::size_t c = 0; c < 3 && static_cast<std::size_t>(rank) < rows.size(); ++c) {
    std::size_t pivot = static_cast<std::size_t>(rank);
    while (pivot < rows.size() && sgn(rows[pivot][c]) == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[static_cast<std::size_t>(rank)], rows[pivot]);
    for (std::size_t i = static_cast<std::size_t>(rank) + 1; i < rows.size(); ++i) {
      if (sgn(rows[i][c]) == 0) continue;
      const Rational f = rows[i][c] / rows[static_cast<std::size_t>(rank)][c];
      for (std::size_t a = c; a < 3; ++a) rows[i][a] -= f * rows[static_cast<std::size_t>(rank)][a];
    }
    ++rank;
  }
  return rank;
}

/// The vertices of the polytope P ∩ {f ≥ 0}, P given by its vertices and its constraints (which
/// must include every constraint P was cut by): all-pairs clipping, pruned to the points where the
/// tight constraints have rank 3.
std::vector<ExactPoint> clip_polytope(const std::vector<ExactPoint>& vertices, const Facet& f, std::vector<Facet>& constraints) {
  constraints.push_back(f);
  std::vector<Rational> value;
  for (const ExactPoint& v : vertices) value.push_back(f(v));
  std::set<ExactPoint> out;
  for (ExactPoint& x : clip_candidates(vertices, value)) out.insert(std::move(x));
  std::vector<ExactPoint> kept;
  for (const ExactPoint& x : out)
    if (tight_rank(constraints, x) == 3) kept.push_back(x);
  return kept;
}

}  // namespace

bool weighted_piece_contains(const WeightedUnstablePiece& piece, const ExactPoint& x) {
  return convex_hull_contains(piece.points, x);
}

WeightedOutflow3::WeightedOutflow3(const Kernel& kernel, const DelaunayComplex& complex) : kernel_(kernel), complex_(complex) {
  const PointSet& sites = kernel.sites();
  if (sites.dimension() != 3) throw std::invalid_argument("WeightedOutflow3: sites in R^3 only");
  // the box: every site and power vertex, with a margin of the larger extent plus one
  std::vector<ExactPoint> points;
  for (std::uint32_t i = 0; i < sites.size(); ++i) points.push_back(sites.exact_point(SiteId(i)));
  for (const auto& cell : complex.finite_cells()) {
    std::vector<SiteId> v;
    for (std::uint32_t s : cell) v.emplace_back(s);
    points.push_back(kernel.weighted_circumcenter(Simplex(v)));
  }
  Rational extent = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    lo_[a] = hi_[a] = points.front()[a];
    for (const ExactPoint& p : points) {
      lo_[a] = std::min(lo_[a], p[a]);
      hi_[a] = std::max(hi_[a], p[a]);
    }
    extent = std::max(extent, Rational(hi_[a] - lo_[a]));
  }
  for (std::size_t a = 0; a < 3; ++a) {  // widened to integers: the box only has to hold them
    const Rational low = lo_[a] - extent - 1, high = hi_[a] + extent + 1;
    mpz_class l, h;
    mpz_fdiv_q(l.get_mpz_t(), low.get_num_mpz_t(), low.get_den_mpz_t());
    mpz_cdiv_q(h.get_mpz_t(), high.get_num_mpz_t(), high.get_den_mpz_t());
    lo_[a] = Rational(l);
    hi_[a] = Rational(h);
  }
}

Facet WeightedOutflow3::difference(SiteId p, SiteId s) const {
  // π_s(x) − π_p(x) = −2⟨x, s − p⟩ + ‖s‖² − w_s − ‖p‖² + w_p
  const PointSet& sites = kernel_.sites();
  const ExactPoint ps = sites.exact_point(p), ss = sites.exact_point(s);
  Facet f{static_cast<long>(s.value()), ExactPoint(3), sites.exact_weight(p) - sites.exact_weight(s)};
  for (std::size_t a = 0; a < 3; ++a) {
    f.normal[a] = -2 * (ss[a] - ps[a]);
    f.constant += ss[a] * ss[a] - ps[a] * ps[a];
  }
  return f;
}

const std::vector<Facet>& WeightedOutflow3::facets(const Simplex& sigma) {
  auto it = facets_.find(sigma);
  if (it != facets_.end()) return it->second;
  std::vector<Facet> list;
  const std::optional<std::vector<SiteId>> link = complex_.link(sigma.vertices());
  if (!link) throw std::invalid_argument("WeightedOutflow3: " + sites_text(sigma) + " is no simplex of the regular triangulation");
  for (SiteId s : *link) list.push_back(difference(sigma[0], s));
  for (std::size_t a = 0; a < 3; ++a) {
    ExactPoint e(3, Rational(0));
    e[a] = 1;
    list.push_back({-1 - 2 * static_cast<long>(a), e, -lo_[a]});
    e[a] = -1;
    list.push_back({-2 - 2 * static_cast<long>(a), e, hi_[a]});
  }
  return facets_.emplace(sigma, std::move(list)).first->second;
}

std::vector<Facet> WeightedOutflow3::equalities(const Simplex& sigma) const {
  std::vector<Facet> out;
  for (int i = 1; i < sigma.size(); ++i) {
    Facet f = difference(sigma[0], sigma[i]);
    out.push_back(f);
    for (Rational& x : f.normal) x = -x;
    f.constant = -f.constant;
    out.push_back(f);
  }
  return out;
}

WeightedUnstableManifold3 WeightedOutflow3::manifold(const Simplex& critical, std::size_t max_items) {
  WeightedUnstableManifold3 um;
  um.critical = critical;
  um.index = critical.dimension();
  const Driver root_driver = kernel_.driver(critical);
  const std::vector<Facet>& root_facets = facets(critical);
  bool is_critical = root_driver.face == critical;
  for (const Facet& f : root_facets)
    if (f.site >= 0 && sgn(f(root_driver.point)) <= 0) is_critical = false;
  if (!is_critical) throw std::invalid_argument("WeightedOutflow3: " + sites_text(critical) + " is not a critical simplex");
  um.location = root_driver.point;

  // V(c) ∩ box: the box's corners cut by the equalities and the link's halfspaces
  std::vector<ExactPoint> cell;
  for (int corner = 0; corner < 8; ++corner)
    cell.push_back({corner & 1 ? hi_[0] : lo_[0], corner & 2 ? hi_[1] : lo_[1], corner & 4 ? hi_[2] : lo_[2]});
  std::vector<Facet> constraints;
  for (const Facet& f : root_facets)
    if (f.site < 0) constraints.push_back(f);
  for (const Facet& f : equalities(critical)) cell = clip_polytope(cell, f, constraints);
  for (const Facet& f : root_facets)
    if (f.site >= 0) cell = clip_polytope(cell, f, constraints);
  um.pieces.push_back({critical, cell});
  std::set<std::pair<Simplex, std::vector<ExactPoint>>> seen;
  std::vector<std::pair<Simplex, std::vector<ExactPoint>>> work;
  auto push = [&](const Simplex& face, std::vector<ExactPoint> points) {
    if (points.empty()) return;
    std::sort(points.begin(), points.end());
    if (seen.size() >= max_items) {
      um.work_limit = true;
      return;
    }
    if (seen.emplace(face, points).second) work.emplace_back(face, std::move(points));
  };
  const int facet_dimension = 2 - critical.dimension();
  for (const Facet& f : root_facets) {
    std::vector<ExactPoint> on;
    for (const ExactPoint& x : cell)
      if (sgn(f(x)) == 0) on.push_back(x);
    if (on.empty() || affine_dimension(on) != facet_dimension) continue;
    if (f.site < 0) um.unbounded = true;
    else push(with(critical, SiteId(static_cast<std::uint32_t>(f.site))), on);
  }

  std::set<std::string> events;
  while (!work.empty()) {
    auto [sigma, a] = std::move(work.back());
    work.pop_back();
    // the face whose relative interior holds rel int A
    bool moved = true, outside = false;
    while (moved && !outside) {
      moved = false;
      for (const Facet& f : facets(sigma)) {
        if (!std::all_of(a.begin(), a.end(), [&](const ExactPoint& x) { return sgn(f(x)) == 0; })) continue;
        if (f.site < 0) {
          outside = true;
        } else {
          sigma = with(sigma, SiteId(static_cast<std::uint32_t>(f.site)));
          moved = true;
        }
        break;
      }
    }
    if (outside) {  // on the box: the flow has left it
      um.unbounded = true;
      continue;
    }
    const Driver driver = kernel_.driver(sigma);
    const Simplex& tau = driver.face;
    const ExactPoint& d = driver.point;
    if (a.size() == 1 && a[0] == d) {  // a critical point: the line stops
      um.pieces.push_back({sigma, a});
      continue;
    }
    const std::vector<Facet>& exits_of = facets(tau);  // std::map: stays valid as the cache grows
    std::vector<std::vector<ExactPoint>> sources;
    if (!convex_hull_contains(a, d)) {
      sources.push_back(a);
    } else {
      const std::vector<ExactPoint> hull = planar_extreme_points(a);
      if (hull.size() == 2) sources = {{hull[0]}, {hull[1]}};
      else if (hull.size() > 2)
        for (std::size_t v = 0; v < hull.size(); ++v) sources.push_back({hull[v], hull[(v + 1) % hull.size()]});
      sources.erase(std::remove_if(sources.begin(), sources.end(), [&](const std::vector<ExactPoint>& f) { return convex_hull_contains(f, d); }),
                    sources.end());
    }
    std::vector<ExactPoint> swept = a;
    std::vector<std::pair<std::size_t, std::vector<ExactPoint>>> exits;
    for (std::size_t g = 0; g < exits_of.size(); ++g) {
      const Rational gd = exits_of[g](d);
      if (sgn(gd) == 0 && exits_of[g].site >= 0 && std::any_of(a.begin(), a.end(), [&](const ExactPoint& x) { return sgn(exits_of[g](x)) > 0; }))
        events.insert("the driver of " + sites_text(tau) + " lies on the plane of its facet with site " +
                      std::to_string(exits_of[g].site) + " (Assumption 2.17)");
      if (sgn(gd) <= 0) continue;
      std::vector<ExactPoint> exit;
      for (const std::vector<ExactPoint>& source : sources) {
        std::vector<ExactPoint> ag = source;
        for (std::size_t f = 0; f < exits_of.size() && !ag.empty(); ++f) {
          if (f == g) continue;
          const Rational fd = exits_of[f](d);
          ag = clip_convex(ag, [&](const ExactPoint& x) -> Rational { return gd * exits_of[f](x) - fd * exits_of[g](x); });
        }
        for (const ExactPoint& x : ag) {
          const Rational gx = exits_of[g](x), w = gd - gx;
          if (sgn(w) <= 0) throw std::logic_error("WeightedOutflow3: an exit point at the horizon in " + sites_text(tau));
          ExactPoint y(3);
          for (std::size_t c = 0; c < 3; ++c) y[c] = (gd * x[c] - gx * d[c]) / w;
          exit.push_back(std::move(y));
        }
      }
      if (exit.empty()) continue;
      exit = planar_extreme_points(std::move(exit));
      swept.insert(swept.end(), exit.begin(), exit.end());
      if (exits_of[g].site < 0) um.unbounded = true;
      else exits.emplace_back(g, std::move(exit));
    }
    int top = -1;
    for (const auto& [g, x] : exits) top = std::max(top, affine_dimension(x));
    for (auto& [g, x] : exits)
      if (affine_dimension(x) == top) push(with(tau, SiteId(static_cast<std::uint32_t>(exits_of[g].site))), std::move(x));
    std::sort(swept.begin(), swept.end());
    swept.erase(std::unique(swept.begin(), swept.end()), swept.end());
    um.pieces.push_back({tau, planar_extreme_points(std::move(swept))});
  }
  um.items = seen.size();
  um.degeneracies.assign(events.begin(), events.end());
  return um;
}

}  // namespace flowcert
