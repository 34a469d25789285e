#include "algorithms/stable_manifold_3.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

using Cycle = std::vector<ExactPoint>;

ExactPoint sub(const ExactPoint& a, const ExactPoint& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Rational dot(const ExactPoint& a, const ExactPoint& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ExactPoint cross(const ExactPoint& a, const ExactPoint& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const ExactPoint& v) { return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0; }
ExactPoint lerp(const ExactPoint& a, const ExactPoint& b, const Rational& t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
ExactPoint centroid(const std::vector<ExactPoint>& points) {
  ExactPoint g{0, 0, 0};
  for (const ExactPoint& p : points)
    for (int a = 0; a < 3; ++a) g[a] += p[a];
  const Rational n(static_cast<long>(points.size()));
  for (int a = 0; a < 3; ++a) g[a] /= n;
  return g;
}
/// Orientation of d with respect to the plane through a, b, c: sign of det(b − a, c − a, d − a).
int orient(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d) {
  return sgn(dot(cross(sub(b, a), sub(c, a)), sub(d, a)));
}

/// A hyperplane ⟨n, x⟩ + b; the halfspace is value ≤ 0.
struct Plane {
  ExactPoint normal;
  Rational offset;
  Rational value(const ExactPoint& x) const { return dot(normal, x) + offset; }
};

/// Affine dimension of a point set (exact rank of the differences).
int affine_dimension(const std::vector<ExactPoint>& points) {
  if (points.empty()) return -1;
  const ExactPoint& o = points[0];
  std::size_t i = 1;
  ExactPoint u;
  for (; i < points.size(); ++i) {
    u = sub(points[i], o);
    if (!is_zero(u)) break;
  }
  if (i == points.size()) return 0;
  ExactPoint n;
  for (++i; i < points.size(); ++i) {
    n = cross(u, sub(points[i], o));
    if (!is_zero(n)) break;
  }
  if (i >= points.size()) return 1;
  for (++i; i < points.size(); ++i)
    if (sgn(dot(n, sub(points[i], o))) != 0) return 3;
  return 2;
}

void dedupe(std::vector<ExactPoint>& points) {
  std::vector<ExactPoint> out;
  for (ExactPoint& p : points)
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(std::move(p));
  points = std::move(out);
}

/// Convex hull of a point set of affine dimension ≤ 2, as a cycle (point, segment, polygon with
/// no collinear vertices). Exact: the polygon is hulled in the coordinate plane its normal is
/// not parallel to (Andrew's monotone chain).
Cycle hull_low(std::vector<ExactPoint> points) {
  dedupe(points);
  const int dim = affine_dimension(points);
  if (dim <= 0) return points;
  if (dim == 1) {
    const ExactPoint u = sub(points[1], points[0]);
    auto key = [&](const ExactPoint& p) { return dot(u, sub(p, points[0])); };
    auto lo = points.begin(), hi = points.begin();
    for (auto it = points.begin(); it != points.end(); ++it) {
      if (key(*it) < key(*lo)) lo = it;
      if (key(*it) > key(*hi)) hi = it;
    }
    return {*lo, *hi};
  }
  if (dim == 3) throw std::logic_error("hull_low: a 3-dimensional point set");
  // the normal, and the axis it has a nonzero component on
  ExactPoint n;
  for (std::size_t i = 2; i < points.size(); ++i) {
    n = cross(sub(points[1], points[0]), sub(points[i], points[0]));
    if (!is_zero(n)) break;
  }
  int drop = 0;
  for (int a = 1; a < 3; ++a)
    if (abs(n[a]) > abs(n[drop])) drop = a;
  const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
  std::sort(points.begin(), points.end(), [&](const ExactPoint& a, const ExactPoint& b) {
    return a[ax] < b[ax] || (a[ax] == b[ax] && a[ay] < b[ay]);
  });
  auto turn = [&](const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
    return sgn((a[ax] - o[ax]) * (b[ay] - o[ay]) - (a[ay] - o[ay]) * (b[ax] - o[ax]));
  };
  std::vector<ExactPoint> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// A convex polytope of dimension ≤ 3: a cycle (dimension ≤ 2) or boundary facets (dimension 3).
struct Poly {
  int dim = -1;  ///< −1: empty
  Cycle cycle;   ///< dim ≤ 2
  std::vector<Cycle> facets;  ///< dim 3
  std::vector<ExactPoint> vertices;  ///< all vertices (dim 3; for dim ≤ 2 the cycle)
  std::optional<ExactPoint> apex;    ///< dim 3 built as conv(base ∪ apex), unclipped
  Cycle base;
};

Poly make_low(Cycle c) {
  Poly p;
  p.cycle = hull_low(std::move(c));
  p.dim = affine_dimension(p.cycle);
  p.vertices = p.cycle;
  return p;
}

/// Sutherland-Hodgman of a cycle against value ≤ 0; consecutive duplicates removed.
Cycle clip_cycle(const Cycle& c, const Plane& h) {
  if (c.size() == 1) return h.value(c[0]) <= 0 ? c : Cycle{};
  Cycle out;
  const std::size_t n = c.size();
  std::vector<Rational> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = h.value(c[i]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (sgn(v[i]) <= 0) out.push_back(c[i]);
    if ((sgn(v[i]) < 0 && sgn(v[j]) > 0) || (sgn(v[i]) > 0 && sgn(v[j]) < 0))
      out.push_back(lerp(c[i], c[j], v[i] / (v[i] - v[j])));
  }
  dedupe(out);
  return out;
}

Poly clip(const Poly& p, const Plane& h) {
  if (p.dim < 0) return p;
  bool inside = true, outside = true;
  for (const ExactPoint& v : p.vertices) {
    const int s = sgn(h.value(v));
    if (s > 0) inside = false;
    if (s < 0) outside = false;
  }
  if (inside) return p;
  if (p.dim <= 2) return make_low(clip_cycle(p.cycle, h));
  if (outside) {  // at most a face on the plane
    std::vector<ExactPoint> on;
    for (const ExactPoint& v : p.vertices)
      if (sgn(h.value(v)) == 0) on.push_back(v);
    return make_low(on);
  }
  Poly q;
  std::vector<ExactPoint> cap;
  for (const Cycle& f : p.facets) {
    Cycle g = hull_low(clip_cycle(f, h));  // no collinear vertices: f[0..2] span the facet's plane
    for (const ExactPoint& v : g)
      if (sgn(h.value(v)) == 0) cap.push_back(v);
    if (affine_dimension(g) == 2) q.facets.push_back(std::move(g));
  }
  Cycle capc = hull_low(cap);
  if (affine_dimension(capc) == 2) q.facets.push_back(capc);
  for (const Cycle& f : q.facets) q.vertices.insert(q.vertices.end(), f.begin(), f.end());
  dedupe(q.vertices);
  q.dim = affine_dimension(q.vertices);
  if (q.dim < 3) return make_low(q.vertices);
  return q;
}

/// conv(P ∪ {d}); `degenerate` when d ∈ aff P (the result is then not of dimension dim P + 1).
Poly join(const Poly& p, const ExactPoint& d, bool& degenerate) {
  std::vector<ExactPoint> all = p.vertices;
  all.push_back(d);
  const int dim = affine_dimension(all);
  degenerate = dim != p.dim + 1;
  if (dim <= 2) return make_low(all);
  Poly q;
  q.dim = 3;
  q.base = p.cycle;
  q.apex = d;
  q.facets.push_back(p.cycle);
  for (std::size_t i = 0; i < p.cycle.size(); ++i)
    q.facets.push_back({p.cycle[i], p.cycle[(i + 1) % p.cycle.size()], d});
  q.vertices = all;
  return q;
}

/// Whether g, a point of the closed polytope C, lies in its relative interior.
bool in_relative_interior(const Poly& c, const ExactPoint& g) {
  if (c.dim == 0) return g == c.cycle[0];
  if (c.dim == 1) return g != c.cycle[0] && g != c.cycle[1];
  if (c.dim == 2) {
    for (std::size_t i = 0; i < c.cycle.size(); ++i)
      if (is_zero(cross(sub(c.cycle[(i + 1) % c.cycle.size()], c.cycle[i]), sub(g, c.cycle[i])))) return false;
    return true;
  }
  for (const Cycle& f : c.facets)
    if (orient(f[0], f[1], f[2], g) == 0) return false;
  return true;
}

std::vector<SiteId> sites_of(const Simplex& s) { return s.vertices(); }

std::string sites_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

struct Inflow {
  const Kernel& kernel;
  const DelaunayComplex& complex;
  StableManifold3& out;
  std::vector<StablePiece3> all;
  std::map<Simplex, std::optional<Driver>> drivers;
  std::map<Simplex, std::optional<std::vector<SiteId>>> links;
  std::map<SiteId, ExactPoint> site_points;
  std::map<SiteId, Rational> lifted;  // ‖p̃‖² − w_p
  std::set<std::pair<Simplex, std::vector<ExactPoint>>> visited;
  std::set<std::string> noted;
  std::size_t calls = 0;

  const ExactPoint& point(SiteId s) {
    auto it = site_points.find(s);
    if (it == site_points.end()) it = site_points.emplace(s, kernel.sites().exact_point(s)).first;
    return it->second;
  }
  const Rational& lift(SiteId s) {
    auto it = lifted.find(s);
    if (it == lifted.end()) {
      const ExactPoint& p = point(s);
      it = lifted.emplace(s, dot(p, p) - kernel.sites().exact_weight(s)).first;
    }
    return it->second;
  }
  /// π_a(x) − π_s(x) = 2⟨x, s̃ − ã⟩ + (‖ã‖² − w_a) − (‖s̃‖² − w_s) ≤ 0 on the side of a.
  Plane bisector(SiteId a, SiteId s) {
    const ExactPoint& pa = point(a);
    const ExactPoint& ps = point(s);
    ExactPoint n = sub(ps, pa);
    for (Rational& c : n) c *= 2;
    return {n, lift(a) - lift(s)};
  }
  const std::optional<std::vector<SiteId>>& link(const Simplex& s) {
    auto it = links.find(s);
    if (it == links.end()) it = links.emplace(s, complex.link(s.vertices())).first;
    return it->second;
  }
  const Driver& driver(const Simplex& s) {
    auto it = drivers.find(s);
    if (it == drivers.end()) it = drivers.emplace(s, kernel.driver(s)).first;
    return *it->second;
  }
  void event(const std::string& assumption, const Simplex& s, const std::string& detail) {
    const std::string key = assumption + sites_text(s) + detail;
    if (!noted.insert(key).second) return;
    out.degeneracies.push_back({assumption, sites_of(s), detail, std::nullopt});
  }

  /// T(x) = the link sites of τ tight at x (π_a(x) = π_s(x)); `violated` if some is negative
  /// side (x ∉ V(τ)).
  std::vector<SiteId> tight(const Simplex& tau, const std::vector<SiteId>& link_sites, const ExactPoint& x,
                            bool* outside = nullptr) {
    std::vector<SiteId> t;
    if (outside) *outside = false;
    for (SiteId s : link_sites) {
      const int v = sgn(bisector(tau[0], s).value(x));
      if (v == 0) t.push_back(s);
      if (v > 0 && outside) *outside = true;
    }
    return t;
  }

  void run(const Poly& p, const Simplex& sigma) {
    if (++calls > 2000000) throw std::runtime_error("stable_manifold_3: Inflow did not terminate");
    std::vector<ExactPoint> key = p.vertices;
    std::sort(key.begin(), key.end());
    if (!visited.insert({sigma, key}).second) return;
    const int n = sigma.size();
    for (unsigned mask = 1; mask + 1 < (1u << n); ++mask) {
      std::vector<SiteId> tv;
      for (int i = 0; i < n; ++i)
        if (mask & (1u << i)) tv.push_back(sigma[i]);
      const Simplex tau(tv);
      const Driver& d = driver(tau);
      if (!(d.face == tau)) continue;  // d′ ∉ aff V′: nothing flows into P through V′
      const std::optional<std::vector<SiteId>>& lk = link(tau);
      if (!lk) continue;
      bool degenerate = false;
      const Poly conv = join(p, d.point, degenerate);
      if (degenerate) {
        event("2.2", tau, "the driver of V" + sites_text(tau) + " lies in the affine hull of the inflow polytope (tangential flow)");
        continue;
      }
      // the driver: a critical point on ∂Sm(c) when it lies in V′
      bool d_outside = false;
      const std::vector<SiteId> d_tight = tight(tau, *lk, d.point, &d_outside);
      if (!d_outside) {
        if (d_tight.empty()) {
          if (std::find(out.boundary_drivers.begin(), out.boundary_drivers.end(), tau) == out.boundary_drivers.end())
            out.boundary_drivers.push_back(tau);
        } else {
          event("2.2", tau, "the critical point of " + sites_text(tau) + " lies on the relative boundary of its Voronoi face");
        }
      }
      if (!d_outside && d_tight.empty()) {
        // d′ ∈ rel int V′ and P ⊂ V′: conv(P ∪ {d′}) ⊂ V′ needs no clipping, and its relative
        // interior S lies in rel int V′ (convexity), so V″ = V′ is the only face S meets.
        if (conv.dim <= p.dim) continue;
        record(conv, tau);
        if (tau.size() > 1) run(conv, tau);
        continue;
      }
      Poly q = conv;
      for (SiteId s : *lk) q = clip(q, bisector(tau[0], s));
      if (q.dim <= p.dim) continue;  // S ∩ V′ ⊆ P
      record(q, tau);
      // V″ = V′ itself and the proper faces V(τ ∪ A) of V′ met by S, not faces of V
      std::vector<std::vector<SiteId>> tights;
      for (const ExactPoint& v : q.vertices) tights.push_back(tight(tau, *lk, v));
      std::set<std::vector<SiteId>> candidates{{}};
      for (const std::vector<SiteId>& t : tights) {
        const int room = 4 - tau.size();
        if (static_cast<int>(t.size()) > room) {
          std::vector<SiteId> all_sites = tau.vertices();
          all_sites.insert(all_sites.end(), t.begin(), t.end());
          std::sort(all_sites.begin(), all_sites.end());
          out.degeneracies.push_back({"1.3", all_sites, "more than 4 sites have equal power at a vertex of the inflow", std::nullopt});
        }
        const unsigned m = static_cast<unsigned>(std::min<std::size_t>(t.size(), 6));
        for (unsigned sub_mask = 1; sub_mask < (1u << m); ++sub_mask) {
          std::vector<SiteId> a;
          for (unsigned i = 0; i < m; ++i)
            if (sub_mask & (1u << i)) a.push_back(t[i]);
          if (static_cast<int>(a.size()) <= room) candidates.insert(a);
        }
      }
      for (const std::vector<SiteId>& a : candidates) {
        std::vector<SiteId> rho_sites = tau.vertices();
        rho_sites.insert(rho_sites.end(), a.begin(), a.end());
        const Simplex rho(rho_sites);
        if (std::includes(rho.begin(), rho.end(), sigma.begin(), sigma.end())) continue;  // a face of V
        std::vector<ExactPoint> face;
        for (std::size_t i = 0; i < q.vertices.size(); ++i)
          if (std::includes(tights[i].begin(), tights[i].end(), a.begin(), a.end())) face.push_back(q.vertices[i]);
        if (face.empty()) continue;
        const ExactPoint g = centroid(face);
        if (!in_relative_interior(conv, g)) continue;
        if (tight(tau, *lk, g) != a) continue;  // not in rel int V(ρ)
        // Assumption 2.17: an index-k Sm meets a face of dimension ≤ n − k − 1 iff |ρ| ≥ k + 2
        if (rho.size() >= out.index + 2)
          event("2.17", rho, "Sm meets the Voronoi face V" + sites_text(rho) + " of dimension " +
                                 std::to_string(4 - rho.size()) + " (index " + std::to_string(out.index) + ")");
        if (a.empty()) {
          run(q, tau);
        } else {
          run(q.dim == 3 ? make_low(face) : make_low(face), rho);
        }
      }
    }
  }

  void record(const Poly& q, const Simplex& tau) {
    StablePiece3 piece;
    piece.dimension = q.dim;
    piece.face = tau;
    if (q.dim <= 2) {
      piece.polygon = q.cycle;
    } else {
      piece.facets = q.facets;
      piece.vertices = q.vertices;
      if (q.apex) {
        piece.polygon = q.base;
        piece.apex = q.apex;
      }
    }
    all.push_back(std::move(piece));
  }
};

}  // namespace

void index_pieces(StableManifold3& manifold) {
  manifold.by_cell.clear();
  for (std::uint32_t i = 0; i < manifold.pieces.size(); ++i)
    for (SiteId s : manifold.pieces[i].face) manifold.by_cell.emplace_back(s, i);
  std::sort(manifold.by_cell.begin(), manifold.by_cell.end());
}

StableManifold3 stable_manifold_3(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& critical) {
  const PointSet& sites = kernel.sites();
  if (sites.dimension() != 3) throw std::invalid_argument("stable_manifold_3: sites in R³ only");
  if (critical.size() == 0) throw std::invalid_argument("stable_manifold_3: an empty simplex");
  for (SiteId v : critical)
    if (v.value() >= sites.size()) throw std::invalid_argument("stable_manifold_3: no such site " + std::to_string(v.value()));
  StableManifold3 out;
  out.critical = critical;
  out.index = critical.dimension();
  Inflow inflow{kernel, complex, out, {}, {}, {}, {}, {}, {}, {}, 0};
  const std::optional<std::vector<SiteId>>& lk = inflow.link(critical);
  if (!lk) throw std::invalid_argument("stable_manifold_3: " + sites_text(critical) + " is no simplex of the triangulation");
  if (critical.dimension() > 0 && kernel.is_flat(critical)) throw std::invalid_argument("stable_manifold_3: a flat simplex");
  // c = z(σ) must lie in σ (barycentric signs) and in V(σ) (the link halfspaces)
  out.location = critical.dimension() == 0 ? inflow.point(critical[0]) : kernel.weighted_circumcenter(critical);
  if (critical.dimension() > 0) {
    const BarycentricSigns signs = kernel.circumcenter_barycentric_signs(critical);
    if (signs.any_negative())
      throw std::invalid_argument("stable_manifold_3: z" + sites_text(critical) + " lies outside the simplex (no critical point)");
    if (signs.any_zero()) inflow.event("2.2", critical, "the critical point lies on the relative boundary of its simplex");
  }
  bool outside = false;
  const std::vector<SiteId> t = inflow.tight(critical, *lk, out.location, &outside);
  if (outside)
    throw std::invalid_argument("stable_manifold_3: z" + sites_text(critical) + " lies outside its Voronoi face (no critical point)");
  if (!t.empty()) inflow.event("2.2", critical, "the critical point lies on the relative boundary of its Voronoi face");
  Poly start = make_low({out.location});
  if (critical.dimension() == 0) {
    inflow.record(start, critical);
  } else {
    inflow.run(start, critical);
  }
  for (StablePiece3& piece : inflow.all) {
    if (piece.dimension == out.index && piece.face.size() == 1) {
      out.pieces.push_back(std::move(piece));
    } else if (piece.dimension == out.index) {
      // a top-dimensional piece outside the cells: only in degenerate input; kept
      out.pieces.push_back(std::move(piece));
    } else {
      ++out.lower_pieces;
    }
  }
  index_pieces(out);
  if (out.index == 2 && !sites.weighted()) out.patch_violations = verify_patch_triangles(kernel, out);
  return out;
}

ExactPoint piece_centroid(const StablePiece3& piece) {
  return centroid(piece.dimension == 3 ? piece.vertices : piece.polygon);
}

bool piece_contains(const StablePiece3& piece, const ExactPoint& x) {
  if (piece.dimension == 3) {
    const ExactPoint g = centroid(piece.vertices);
    for (const Cycle& f : piece.facets) {
      const int inside = orient(f[0], f[1], f[2], g), side = orient(f[0], f[1], f[2], x);
      if (side != 0 && side != inside) return false;
    }
    return true;
  }
  const Cycle& c = piece.polygon;
  if (c.size() == 1) return x == c[0];
  if (c.size() == 2) {
    if (!is_zero(cross(sub(c[1], c[0]), sub(x, c[0])))) return false;
    return sgn(dot(sub(c[0], x), sub(c[1], x))) <= 0;
  }
  const ExactPoint n = cross(sub(c[1], c[0]), sub(c[2], c[0]));
  if (sgn(dot(n, sub(x, c[0]))) != 0) return false;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const ExactPoint e = cross(sub(c[(i + 1) % c.size()], c[i]), sub(x, c[i]));
    if (sgn(dot(e, n)) < 0) return false;
  }
  return true;
}

bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x) {
  for (const StablePiece3& piece : manifold.pieces)
    if (piece_contains(piece, x)) return true;
  return false;
}

bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x, const std::vector<SiteId>& closest) {
  for (SiteId s : closest) {
    auto it = std::lower_bound(manifold.by_cell.begin(), manifold.by_cell.end(), std::make_pair(s, std::uint32_t(0)));
    for (; it != manifold.by_cell.end() && it->first == s; ++it)
      if (piece_contains(manifold.pieces[it->second], x)) return true;
  }
  return false;
}

std::vector<std::string> verify_patch_triangles(const Kernel& kernel, const StableManifold3& manifold) {
  std::vector<std::string> violations;
  for (std::size_t i = 0; i < manifold.pieces.size(); ++i) {
    const StablePiece3& piece = manifold.pieces[i];
    const std::string where = "patch " + std::to_string(i);
    if (piece.dimension != 2 || piece.face.size() != 1) {
      violations.push_back(where + ": not a polygon in a Voronoi cell");
      continue;
    }
    if (piece.polygon.size() != 3) {
      violations.push_back(where + ": a polygon with " + std::to_string(piece.polygon.size()) + " vertices, not a triangle");
      continue;
    }
    const ExactPoint p = kernel.sites().exact_point(piece.face[0]);
    const auto in_p = std::count(piece.polygon.begin(), piece.polygon.end(), p);
    if (in_p != 1) violations.push_back(where + ": " + std::to_string(in_p) + " vertices at its site, not exactly one");
  }
  return violations;
}

}  // namespace flowcert
