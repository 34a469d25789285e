#include "flowcert/algorithms/complex/flow_complex_2.h"

#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

Rational cross(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

ExactPoint midpoint(const ExactPoint& a, const ExactPoint& b) { return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2}; }

bool in_closed_triangle(const std::array<ExactPoint, 3>& t, const ExactPoint& x) {
  const CGAL::Sign a = sign_of(cross(t[0], t[1], x)), b = sign_of(cross(t[1], t[2], x)), c = sign_of(cross(t[2], t[0], x));
  const bool negative = a < 0 || b < 0 || c < 0, positive = a > 0 || b > 0 || c > 0;
  return !(negative && positive);
}

void require_planar(const Kernel& kernel, const char* what) {
  if (kernel.sites().dimension() != 2) throw std::invalid_argument(std::string(what) + ": planar sites only");
}

void require_planar_unweighted(const Kernel& kernel, const char* what) {
  if (kernel.sites().dimension() != 2 || kernel.sites().weighted())
    throw std::invalid_argument(std::string(what) + ": unweighted planar sites only (not implemented in 3D or for weighted sites yet)");
}

CriticalId id_of(std::size_t i) { return CriticalId(static_cast<std::uint32_t>(i)); }

void note(std::vector<std::string>& list, const std::string& what) {
  if (std::find(list.begin(), list.end(), what) == list.end()) list.push_back(what);
}

/// Exact bounding box of a stable manifold's closure.
struct Box {
  bool empty = true;
  Rational lo[2], hi[2];
  void add(const ExactPoint& p) {
    for (int a = 0; a < 2; ++a) {
      if (empty || p[a] < lo[a]) lo[a] = p[a];
      if (empty || p[a] > hi[a]) hi[a] = p[a];
    }
    empty = false;
  }
};

}  // namespace

std::vector<FlowCell> flow_cells_2(const Kernel& kernel, const std::vector<Simplex>& critical) {
  require_planar(kernel, "flow_cells_2");
  std::vector<FlowCell> cells;
  for (const Simplex& s : critical) {
    FlowCell c;
    c.simplex = s;
    c.index = s.dimension();
    c.location = s.dimension() == 0 ? kernel.sites().exact_point(s[0]) : kernel.weighted_circumcenter(s);
    cells.push_back(c);
  }
  FlowCell infinity;
  infinity.index = 2;
  infinity.at_infinity = true;
  cells.push_back(infinity);
  return cells;
}

FlowComplex2 stable_flow_complex_2(const Kernel& kernel, const DelaunayComplex& complex,
                                   const std::vector<Simplex>& critical) {
  std::map<Simplex, StableManifold2> cache;
  return stable_flow_complex_2(kernel, complex, critical, [&](const Simplex& s) -> const StableManifold2& {
    auto it = cache.find(s);
    if (it == cache.end()) it = cache.emplace(s, stable_manifold_2(kernel, complex, s)).first;
    return it->second;
  });
}

FlowComplex2 stable_flow_complex_2(const Kernel& kernel, const DelaunayComplex&, const std::vector<Simplex>& critical,
                                   const StableManifoldSource& manifold) {
  FlowComplex2 out;
  out.cells = flow_cells_2(kernel, critical);
  const std::size_t finite = out.cells.size() - 1;
  // Finite critical points by exact x, so that each cl Sm(c′) tests only those in its box.
  std::vector<std::size_t> by_x(finite);
  for (std::size_t i = 0; i < finite; ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return out.cells[a].location[0] < out.cells[b].location[0]; });
  std::set<Incidence> incidences;
  // covered[l] = the sides of the line of l (signs of cross(p, q, ·)) covered by finite maxima
  std::map<std::size_t, std::set<int>> covered;
  for (std::size_t j = 0; j < finite; ++j) {
    const FlowCell& coface = out.cells[j];
    if (coface.index == 0) continue;  // Sm(site) is the site: nothing below it
    const StableManifold2& sm = manifold(coface.simplex);
    for (const std::string& d : sm.degeneracies) note(out.degeneracies, d);
    Box box;
    for (const auto& t : sm.triangles)
      for (const ExactPoint& p : t) box.add(p);
    for (const auto& s : sm.segments)
      for (const ExactPoint& p : s) box.add(p);
    for (const ExactPoint& p : sm.points) box.add(p);
    if (box.empty) continue;
    auto first = std::lower_bound(by_x.begin(), by_x.end(), box.lo[0],
                                  [&](std::size_t i, const Rational& x) { return out.cells[i].location[0] < x; });
    for (auto it = first; it != by_x.end() && out.cells[*it].location[0] <= box.hi[0]; ++it) {
      const std::size_t i = *it;
      const ExactPoint& x = out.cells[i].location;
      if (i == j || x[1] < box.lo[1] || x[1] > box.hi[1] || !stable_manifold_contains(sm, x)) continue;
      incidences.insert({id_of(i), id_of(j)});
      if (out.cells[i].index != 1 || coface.index != 2) continue;
      // The side of l that Inflow of c′ covers at z(l): where its triangles through z(l) lie.
      const Simplex& l = out.cells[i].simplex;
      const ExactPoint p = kernel.sites().exact_point(l[0]), q = kernel.sites().exact_point(l[1]);
      for (const auto& t : sm.triangles)
        if (in_closed_triangle(t, x))
          for (const ExactPoint& v : t) {
            const CGAL::Sign side = sign_of(cross(p, q, v));
            if (side != CGAL::ZERO) covered[i].insert(side);
          }
    }
  }
  // The maximum at infinity: the saddles with a side no finite maximum covers, and their ends.
  for (std::size_t i = 0; i < finite; ++i) {
    if (out.cells[i].index != 1) continue;
    const auto it = covered.find(i);
    if (it != covered.end() && it->second.size() == 2) continue;
    incidences.insert({id_of(i), out.infinity()});
    // the ends of Sm(z(l)): l's sites unweighted; weighted, the minima its polyline reaches
    const StableManifold2& saddle = manifold(out.cells[i].simplex);
    for (std::size_t k = 0; k < finite; ++k)
      if (out.cells[k].index == 0 && stable_manifold_contains(saddle, out.cells[k].location))
        incidences.insert({id_of(k), out.infinity()});
  }
  out.incidences.assign(incidences.begin(), incidences.end());
  return out;
}

namespace {

UnstableBranch branch_from(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& from,
                           const ExactPoint& start) {
  UnstableBranch b;
  b.line = trace_flow(kernel, complex, start);
  b.points.push_back(from);
  for (const FlowPiece& piece : b.line.pieces) {
    if (!piece.end.empty()) {
      b.points.push_back(piece.end);
    } else {
      b.ray = ExactPoint{piece.start[0] - piece.driver[0], piece.start[1] - piece.driver[1]};
    }
  }
  return b;
}

/// Upper half-plane (y > 0, or y = 0 and x > 0) first: the exact angular order about the origin.
bool angle_less(const ExactPoint& a, const ExactPoint& b) {
  const bool upper_a = a[1] > 0 || (a[1] == 0 && a[0] > 0), upper_b = b[1] > 0 || (b[1] == 0 && b[0] > 0);
  if (upper_a != upper_b) return upper_a;
  return a[0] * b[1] - a[1] * b[0] > 0;
}

}  // namespace

UnstableManifold2 saddle_unstable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& edge) {
  require_planar_unweighted(kernel, "saddle_unstable_manifold_2");
  if (edge.dimension() != 1) throw std::invalid_argument("saddle_unstable_manifold_2: not an edge");
  const std::optional<std::vector<SiteId>> link = complex.link(edge.vertices());
  if (!link || link->empty()) throw std::invalid_argument("saddle_unstable_manifold_2: not an edge of the triangulation");
  UnstableManifold2 um;
  um.critical = edge;
  const ExactPoint p = kernel.sites().exact_point(edge[0]), q = kernel.sites().exact_point(edge[1]);
  const ExactPoint m = midpoint(p, q);
  um.location = m;
  for (SiteId o : *link) {
    const CGAL::Sign angle = kernel.angle_sign(edge[0], o, edge[1]);
    if (angle == CGAL::NEGATIVE) throw std::invalid_argument("saddle_unstable_manifold_2: not a Gabriel edge (no saddle)");
    if (angle == CGAL::ZERO) note(um.degeneracies, "Assumption 2.2: a site on the diametral circle of the saddle's edge");
  }
  // Start points on V(l) strictly between z(l) and each end of V(l): halfway to the circumcenter
  // of the triangle on that side, or, on the unbounded side of a hull edge, beyond z(l).
  std::vector<ExactPoint> starts;
  for (SiteId o : *link) {
    const ExactPoint w = kernel.weighted_circumcenter(Simplex{edge[0], edge[1], o});
    if (w == m) continue;  // reported above (the angle at o is right)
    starts.push_back(midpoint(m, w));
    if (link->size() == 1) starts.push_back({2 * m[0] - w[0], 2 * m[1] - w[1]});
  }
  if (link->size() == 1 && starts.empty()) {
    // z(l) is the circumcenter of the only triangle: V(l) is the ray from z(l) away from it.
    const ExactPoint o = kernel.sites().exact_point((*link)[0]);
    ExactPoint n{p[1] - q[1], q[0] - p[0]};
    if (sign_of(cross(p, q, {m[0] + n[0], m[1] + n[1]})) == sign_of(cross(p, q, o))) n = {-n[0], -n[1]};
    starts.push_back({m[0] + n[0], m[1] + n[1]});
  }
  for (const ExactPoint& start : starts) {
    UnstableBranch b = branch_from(kernel, complex, m, start);
    for (const std::string& d : b.line.degeneracies) note(um.degeneracies, d);
    um.branches.push_back(std::move(b));
  }
  return um;
}

SiteUnstableManifold2 site_unstable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, SiteId site) {
  require_planar_unweighted(kernel, "site_unstable_manifold_2");
  if (site.value() >= kernel.sites().size()) throw std::invalid_argument("site_unstable_manifold_2: no such site");
  SiteUnstableManifold2 um;
  um.site = site;
  const ExactPoint p = kernel.sites().exact_point(site);
  const auto& cells = complex.finite_cells();
  std::vector<ExactPoint> vertices;
  std::set<std::vector<SiteId>> hull_edges;
  for (std::uint32_t t : complex.star(site)) {
    const Simplex triangle{SiteId(cells[t][0]), SiteId(cells[t][1]), SiteId(cells[t][2])};
    const ExactPoint w = kernel.weighted_circumcenter(triangle);
    if (std::find(vertices.begin(), vertices.end(), w) == vertices.end()) vertices.push_back(w);  // cocircular sites
    for (SiteId other : triangle) {
      if (other == site) continue;
      const auto link = complex.link({site, other});
      if (!link || link->size() != 1 || !hull_edges.insert({site, other}).second) continue;
      // V(p other) is the ray from w away from the triangle's third site
      const ExactPoint q = kernel.sites().exact_point(other);
      const ExactPoint o = kernel.sites().exact_point((*link)[0]);
      ExactPoint n{p[1] - q[1], q[0] - p[0]};
      if (sign_of(cross(p, q, {p[0] + n[0], p[1] + n[1]})) == sign_of(cross(p, q, o))) n = {-n[0], -n[1]};
      um.rays.emplace_back(w, n);
    }
  }
  std::sort(vertices.begin(), vertices.end(), [&](const ExactPoint& a, const ExactPoint& b) {
    return angle_less({a[0] - p[0], a[1] - p[1]}, {b[0] - p[0], b[1] - p[1]});
  });
  um.cell = vertices;
  for (const ExactPoint& v : um.cell) um.flow_lines.push_back(branch_from(kernel, complex, v, v));
  return um;
}

std::vector<Incidence> traced_incidences_2(const Kernel& kernel, const DelaunayComplex& complex,
                                           const std::vector<FlowCell>& cells, std::vector<std::string>& degeneracies) {
  require_planar(kernel, "traced_incidences_2");
  const CriticalId infinity = id_of(cells.size() - 1);
  if (kernel.sites().weighted()) {
    // Um(c) by Outflow (algorithms/manifolds/unstable_manifold_2.h): the transversal power edges make
    // Um(site) more than V_p and its vertices' flow lines; c′ ∈ Um(c) by exact membership.
    const PlanarOutflow outflow(kernel, complex);
    std::set<Incidence> out;
    for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
      if (cells[i].index == 2) continue;
      const PlanarUnstableManifold um = outflow.manifold(cells[i].simplex);
      for (const std::string& d : um.degeneracies) note(degeneracies, d);
      for (std::size_t j = 0; j + 1 < cells.size(); ++j)
        if (j != i && planar_unstable_contains(um, cells[j].location))  // any index: a wrong Um shows
          out.insert({id_of(i), id_of(j)});
      if (um.unbounded) out.insert({id_of(i), infinity});
    }
    return {out.begin(), out.end()};
  }
  std::map<Simplex, CriticalId> ids;
  std::map<SiteId, CriticalId> minima;
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    ids.emplace(cells[i].simplex, id_of(i));
    if (cells[i].index == 0) minima.emplace(cells[i].simplex[0], id_of(i));
  }
  auto end_of = [&](const FlowLine& line) -> std::optional<CriticalId> {
    if (line.end == FlowEnd::Infinity) return infinity;
    if (line.end == FlowEnd::CriticalPoint) {
      const auto it = ids.find(line.critical);
      if (it != ids.end()) return it->second;
      note(degeneracies, "a traced flow line ends at a critical point not in the list (general position fails)");
      return std::nullopt;
    }
    note(degeneracies, "a traced flow line reached the piece limit");
    return std::nullopt;
  };
  std::set<Incidence> out;
  // Sites: Um(p) = φ(V_p). The saddles in V_p are those whose A(z(l)) holds p.
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    if (cells[i].index != 1) continue;
    for (SiteId s : kernel.generalized_gradient(cells[i].location).closest_sites) {
      const auto it = minima.find(s);
      if (it != minima.end()) out.insert({it->second, id_of(i)});
    }
  }
  // The Voronoi vertices of V_p and where they flow; V_p is unbounded iff p is on the hull.
  std::map<Simplex, std::optional<CriticalId>> vertex_end;
  const auto& finite_cells = complex.finite_cells();
  for (const auto& [site, id] : minima) {
    bool hull = false;
    for (std::uint32_t t : complex.star(site)) {
      const Simplex triangle{SiteId(finite_cells[t][0]), SiteId(finite_cells[t][1]), SiteId(finite_cells[t][2])};
      auto it = vertex_end.find(triangle);
      if (it == vertex_end.end())
        it = vertex_end.emplace(triangle, end_of(trace_flow(kernel, complex, kernel.weighted_circumcenter(triangle)))).first;
      if (it->second) out.insert({id, *it->second});
      for (SiteId other : triangle) {
        if (other == site) continue;
        const auto link = complex.link({site, other});
        if (link && link->size() == 1) hull = true;
      }
    }
    if (hull) out.insert({id, infinity});
  }
  // Saddles: their two unstable flow lines.
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    if (cells[i].index != 1) continue;
    const UnstableManifold2 um = saddle_unstable_manifold_2(kernel, complex, cells[i].simplex);
    for (const std::string& d : um.degeneracies) note(degeneracies, d);
    for (const UnstableBranch& b : um.branches)
      if (const auto end = end_of(b.line)) out.insert({id_of(i), *end});
  }
  return {out.begin(), out.end()};
}

}  // namespace flowcert
