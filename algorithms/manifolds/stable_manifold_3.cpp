#include "flowcert/algorithms/manifolds/stable_manifold_3.h"

#include "flowcert/kernel/filtered_geometry_3.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

// Every vertex is a FilteredPoint3: exact rational coordinates plus an interval box, so that the
// signs below are decided by intervals and reach the rationals only at exact zeros.
using Point = FilteredPoint3;
using Cycle = std::vector<Point>;

Point centroid(const std::vector<Point>& points) {
  ExactPoint g{0, 0, 0};
  for (const Point& p : points)
    for (int a = 0; a < 3; ++a) g[a] += p[a];
  const Rational n(static_cast<long>(points.size()));
  for (int a = 0; a < 3; ++a) g[a] /= n;
  return Point(std::move(g));
}
std::vector<ExactPoint> exact_points(const Cycle& points) {
  std::vector<ExactPoint> out;
  out.reserve(points.size());
  for (const Point& p : points) out.push_back(p.exact);
  return out;
}
Cycle filtered_points(const std::vector<ExactPoint>& points) {
  Cycle out;
  out.reserve(points.size());
  for (const ExactPoint& p : points) out.emplace_back(p);
  return out;
}

/// Affine dimension of a point set (exact). `coplanar`: the caller knows the points lie in one
/// plane (a clipped polygon, points on a bisector), so the answer is at most 2 and the
/// coplanarity of the rest — exact zeros, which no filter decides — is not re-tested.
int affine_dimension(const std::vector<Point>& points, bool coplanar = false) {
  if (points.empty()) return -1;
  const Point& o = points[0];
  std::size_t i = 1;
  while (i < points.size() && same_point(points[i], o)) ++i;
  if (i == points.size()) return 0;
  std::size_t j = i + 1;
  while (j < points.size() && collinear(o, points[i], points[j])) ++j;
  if (j >= points.size()) return 1;
  if (coplanar) return 2;
  for (std::size_t k = j + 1; k < points.size(); ++k)
    if (orientation(o, points[i], points[j], points[k]) != CGAL::ZERO) return 3;
  return 2;
}

void dedupe(std::vector<Point>& points) {
  std::vector<Point> out;
  for (Point& p : points)
    if (std::none_of(out.begin(), out.end(), [&](const Point& q) { return same_point(p, q); })) out.push_back(std::move(p));
  points = std::move(out);
}

/// Convex hull of a point set of affine dimension ≤ 2, as a cycle (point, segment, polygon with
/// no collinear vertices). Exact: the polygon is hulled in the coordinate plane its normal is
/// not parallel to (Andrew's monotone chain).
Cycle hull_low(std::vector<Point> points, bool coplanar = false) {
  dedupe(points);
  const int dim = affine_dimension(points, coplanar);
  if (dim <= 0) return points;
  if (dim == 1) {
    // the extremes along u = p1 − p0: b is further than a iff ⟨u, b − a⟩ > 0
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (sign_of_dot(points[0], points[1], points[i], points[lo]) == CGAL::POSITIVE) lo = i;
      if (sign_of_dot(points[0], points[1], points[hi], points[i]) == CGAL::POSITIVE) hi = i;
    }
    return {points[lo], points[hi]};
  }
  if (dim == 3) throw std::logic_error("hull_low: a 3-dimensional point set");
  // a non-collinear triple gives the normal; project along an axis it has a nonzero component on
  std::size_t j = 2;
  while (collinear(points[0], points[1], points[j])) ++j;
  const int drop = dominant_normal_axis(points[0], points[1], points[j]);
  const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
  std::sort(points.begin(), points.end(), [&](const Point& a, const Point& b) { return lexicographically_less(a, b, ax, ay); });
  std::vector<Point> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && planar_turn(hull[k - 2], hull[k - 1], points[i], ax, ay) != CGAL::POSITIVE) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && planar_turn(hull[k - 2], hull[k - 1], points[i], ax, ay) != CGAL::POSITIVE) --k;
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
  std::vector<Point> vertices;  ///< all vertices (dim 3; for dim ≤ 2 the cycle)
  std::optional<Point> apex;    ///< dim 3 built as conv(base ∪ apex), unclipped
  Cycle base;
};

Poly make_low(Cycle c, bool coplanar = false) {
  Poly p;
  p.cycle = hull_low(std::move(c), coplanar);
  p.dim = affine_dimension(p.cycle, true);
  p.vertices = p.cycle;
  return p;
}

/// Sutherland-Hodgman of a cycle against value ≤ 0; consecutive duplicates removed. The points
/// of the result on the plane are appended to `on_plane` (known by construction, not re-tested).
Cycle clip_cycle(const Cycle& c, const FilteredPlane3& h, std::vector<Point>* on_plane = nullptr) {
  const std::size_t n = c.size();
  std::vector<CGAL::Sign> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = h.side(c[i]);
  if (n == 1) {
    if (on_plane && s[0] == CGAL::ZERO) on_plane->push_back(c[0]);
    return s[0] != CGAL::POSITIVE ? c : Cycle{};
  }
  Cycle out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (s[i] != CGAL::POSITIVE) out.push_back(c[i]);
    if (on_plane && s[i] == CGAL::ZERO) on_plane->push_back(c[i]);
    if ((s[i] == CGAL::NEGATIVE && s[j] == CGAL::POSITIVE) || (s[i] == CGAL::POSITIVE && s[j] == CGAL::NEGATIVE)) {
      out.push_back(h.crossing(c[i], c[j]));
      if (on_plane) on_plane->push_back(out.back());
    }
  }
  dedupe(out);
  return out;
}

Poly clipped(const Poly& p, const FilteredPlane3& h, const std::vector<CGAL::Sign>& sides, bool outside);

/// p ∩ {h ≤ 0}, replacing p; p is left untouched (no copy) when it lies on the side already.
void clip_in_place(Poly& p, const FilteredPlane3& h) {
  if (p.dim < 0) return;
  bool inside = true, outside = true;
  std::vector<CGAL::Sign> sides;
  sides.reserve(p.vertices.size());
  for (const Point& v : p.vertices) {
    sides.push_back(h.side(v));
    if (sides.back() == CGAL::POSITIVE) inside = false;
    if (sides.back() == CGAL::NEGATIVE) outside = false;
  }
  if (inside) return;
  p = clipped(p, h, sides, outside);
}

Poly clipped(const Poly& p, const FilteredPlane3& h, const std::vector<CGAL::Sign>& sides, bool outside) {
  if (p.dim <= 2) return make_low(clip_cycle(p.cycle, h), true);
  if (outside) {  // at most a face on the plane
    std::vector<Point> on;
    for (std::size_t i = 0; i < p.vertices.size(); ++i)
      if (sides[i] == CGAL::ZERO) on.push_back(p.vertices[i]);
    return make_low(on, true);
  }
  Poly q;
  std::vector<Point> cap;
  for (const Cycle& f : p.facets) {
    Cycle g = hull_low(clip_cycle(f, h, &cap), true);  // no collinear vertices: g[0..2] span the facet's plane
    if (affine_dimension(g, true) == 2) q.facets.push_back(std::move(g));
  }
  Cycle capc = hull_low(cap, true);
  if (affine_dimension(capc, true) == 2) q.facets.push_back(capc);
  for (const Cycle& f : q.facets) q.vertices.insert(q.vertices.end(), f.begin(), f.end());
  dedupe(q.vertices);
  q.dim = affine_dimension(q.vertices);
  if (q.dim < 3) return make_low(q.vertices);
  return q;
}

/// conv(P ∪ {d}); `degenerate` when d ∈ aff P (the result is then not of dimension dim P + 1).
Poly join(const Poly& p, const Point& d, bool& degenerate) {
  bool in_hull_plane = true;  // d ∈ aff P
  if (p.dim == 0) in_hull_plane = same_point(d, p.cycle[0]);
  if (p.dim == 1) in_hull_plane = collinear(p.cycle[0], p.cycle[1], d);
  if (p.dim == 2) in_hull_plane = orientation(p.cycle[0], p.cycle[1], p.cycle[2], d) == CGAL::ZERO;
  degenerate = in_hull_plane;
  std::vector<Point> all = p.vertices;
  all.push_back(d);
  const int dim = p.dim + (in_hull_plane ? 0 : 1);
  if (dim <= 2) return make_low(all, true);
  if (p.dim == 3) return p;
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
bool in_relative_interior(const Poly& c, const Point& g) {
  if (c.dim == 0) return same_point(g, c.cycle[0]);
  if (c.dim == 1) return !same_point(g, c.cycle[0]) && !same_point(g, c.cycle[1]);
  if (c.dim == 2) {
    for (std::size_t i = 0; i < c.cycle.size(); ++i)
      if (collinear(c.cycle[i], c.cycle[(i + 1) % c.cycle.size()], g)) return false;
    return true;
  }
  for (const Cycle& f : c.facets)
    if (orientation(f[0], f[1], f[2], g) == CGAL::ZERO) return false;
  return true;
}

std::vector<SiteId> sites_of(const Simplex& s) { return s.vertices(); }

std::string sites_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

struct Inflow {
  Inflow(const Kernel& kernel_in, const DelaunayComplex& complex_in, StableManifold3& out_in)
      : kernel(kernel_in), complex(complex_in), out(out_in) {}
  const Kernel& kernel;
  const DelaunayComplex& complex;
  StableManifold3& out;
  // per manifold: a cache shared by a worker's manifolds was measured slower (its tables outgrow
  // the processor caches, and maxima share few faces)
  struct Tables {
    std::map<Simplex, std::optional<Driver>> drivers;
    std::map<Simplex, std::optional<std::vector<SiteId>>> links;
    std::map<SiteId, Point> site_points;
    std::map<SiteId, Rational> lifted;  // ‖p̃‖² − w_p
    std::map<std::pair<SiteId, SiteId>, FilteredPlane3> bisectors;
    std::map<Simplex, Point> driver_points;
  } tables;
  std::vector<StablePiece3> all;
  std::set<std::pair<Simplex, std::vector<ExactPoint>>> visited;
  std::set<std::string> noted;
  std::size_t calls = 0;

  const Point& point(SiteId s) {
    auto it = tables.site_points.find(s);
    if (it == tables.site_points.end()) it = tables.site_points.emplace(s, Point(kernel.sites().exact_point(s))).first;
    return it->second;
  }
  const Rational& lift(SiteId s) {
    auto it = tables.lifted.find(s);
    if (it == tables.lifted.end()) {
      const Point& p = point(s);
      it = tables.lifted.emplace(s, p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - kernel.sites().exact_weight(s)).first;
    }
    return it->second;
  }
  /// π_a(x) − π_s(x) = 2⟨x, s̃ − ã⟩ + (‖ã‖² − w_a) − (‖s̃‖² − w_s) ≤ 0 on the side of a.
  const FilteredPlane3& bisector(SiteId a, SiteId s) {
    auto it = tables.bisectors.find({a, s});
    if (it == tables.bisectors.end()) {
      const Point& pa = point(a);
      const Point& ps = point(s);
      ExactPoint n{2 * (ps[0] - pa[0]), 2 * (ps[1] - pa[1]), 2 * (ps[2] - pa[2])};
      it = tables.bisectors.emplace(std::make_pair(a, s), FilteredPlane3(std::move(n), lift(a) - lift(s))).first;
    }
    return it->second;
  }
  const Point& driver_point(const Simplex& s, const Driver& d) {
    auto it = tables.driver_points.find(s);
    if (it == tables.driver_points.end()) it = tables.driver_points.emplace(s, Point(d.point)).first;
    return it->second;
  }
  const std::optional<std::vector<SiteId>>& link(const Simplex& s) {
    auto it = tables.links.find(s);
    if (it == tables.links.end()) it = tables.links.emplace(s, complex.link(s.vertices())).first;
    return it->second;
  }
  const Driver& driver(const Simplex& s) {
    auto it = tables.drivers.find(s);
    if (it == tables.drivers.end()) it = tables.drivers.emplace(s, kernel.driver(s)).first;
    return *it->second;
  }
  void event(Assumption assumption, const Simplex& s, const std::string& detail) {
    const std::string key = to_string(assumption) + sites_text(s) + detail;
    if (!noted.insert(key).second) return;
    out.degeneracies.push_back({assumption, sites_of(s), detail, std::nullopt});
  }

  /// T(x) = the link sites of τ tight at x (π_a(x) = π_s(x)); `violated` if some is negative
  /// side (x ∉ V(τ)).
  std::vector<SiteId> tight(const Simplex& tau, const std::vector<SiteId>& link_sites, const Point& x,
                            bool* outside = nullptr) {
    std::vector<SiteId> t;
    if (outside) *outside = false;
    for (SiteId s : link_sites) {
      const CGAL::Sign v = bisector(tau[0], s).side(x);
      if (v == CGAL::ZERO) t.push_back(s);
      if (v == CGAL::POSITIVE && outside) *outside = true;
    }
    return t;
  }

  void run(const Poly& p, const Simplex& sigma) {
    if (++calls > 2000000) throw std::runtime_error("stable_manifold_3: Inflow did not terminate");
    std::vector<ExactPoint> key = exact_points(p.vertices);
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
      const Point& d_point = driver_point(tau, d);
      const Poly conv = join(p, d_point, degenerate);
      if (degenerate) {
        event(Assumption::CriticalGeneralPosition, tau, "the driver of V" + sites_text(tau) + " lies in the affine hull of the inflow polytope (tangential flow)");
        continue;
      }
      // the driver: a critical point on ∂Sm(c) when it lies in V′
      bool d_outside = false;
      const std::vector<SiteId> d_tight = tight(tau, *lk, d_point, &d_outside);
      if (!d_outside) {
        if (d_tight.empty()) {
          if (std::find(out.boundary_drivers.begin(), out.boundary_drivers.end(), tau) == out.boundary_drivers.end())
            out.boundary_drivers.push_back(tau);
        } else {
          event(Assumption::CriticalGeneralPosition, tau, "the critical point of " + sites_text(tau) + " lies on the relative boundary of its Voronoi face");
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
      for (SiteId s : *lk) clip_in_place(q, bisector(tau[0], s));
      if (q.dim <= p.dim) continue;  // S ∩ V′ ⊆ P
      record(q, tau);
      // V″ = V′ itself and the proper faces V(τ ∪ A) of V′ met by S, not faces of V
      std::vector<std::vector<SiteId>> tights;
      for (const Point& v : q.vertices) tights.push_back(tight(tau, *lk, v));
      std::set<std::vector<SiteId>> candidates{{}};
      for (const std::vector<SiteId>& t : tights) {
        const int room = 4 - tau.size();
        if (static_cast<int>(t.size()) > room) {
          std::vector<SiteId> all_sites = tau.vertices();
          all_sites.insert(all_sites.end(), t.begin(), t.end());
          std::sort(all_sites.begin(), all_sites.end());
          out.degeneracies.push_back({Assumption::VoronoiGeneralPosition, all_sites, "more than 4 sites have equal power at a vertex of the inflow", std::nullopt});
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
        std::vector<Point> face;
        for (std::size_t i = 0; i < q.vertices.size(); ++i)
          if (std::includes(tights[i].begin(), tights[i].end(), a.begin(), a.end())) face.push_back(q.vertices[i]);
        if (face.empty()) continue;
        const Point g = centroid(face);
        if (!in_relative_interior(conv, g)) continue;
        if (tight(tau, *lk, g) != a) continue;  // not in rel int V(ρ)
        // Assumption 2.17: an index-k Sm meets a face of dimension ≤ n − k − 1 iff |ρ| ≥ k + 2
        if (rho.size() >= out.index + 2)
          event(Assumption::StableManifoldGeneralPosition, rho, "Sm meets the Voronoi face V" + sites_text(rho) + " of dimension " +
                                 std::to_string(4 - rho.size()) + " (index " + std::to_string(out.index) + ")");
        if (a.empty()) {
          run(q, tau);
        } else {
          run(make_low(face, true), rho);  // on the bisectors of A: coplanar
        }
      }
    }
  }

  void record(const Poly& q, const Simplex& tau) {
    StablePiece3 piece;
    piece.dimension = q.dim;
    piece.face = tau;
    if (q.dim <= 2) {
      piece.polygon = exact_points(q.cycle);
    } else {
      for (const Cycle& f : q.facets) piece.facets.push_back(exact_points(f));
      piece.vertices = exact_points(q.vertices);
      if (q.apex) {
        piece.polygon = exact_points(q.base);
        piece.apex = q.apex->exact;
      }
    }
    all.push_back(std::move(piece));
  }
};

}  // namespace

namespace {

/// The planes bounding a closed piece, each oriented so that the piece is where all values are
/// ≤ 0 (dimension 3: the facets; dimension 2: the edges' planes perpendicular to the polygon,
/// after the support plane, whose value must be 0). Dimensions 0 and 1 need none.
std::vector<FilteredPlane3> containment_planes(const StablePiece3& piece) {
  std::vector<FilteredPlane3> planes;
  if (piece.dimension == 3) {
    const Cycle vertices = filtered_points(piece.vertices);
    for (const std::vector<ExactPoint>& f : piece.facets) {
      const FilteredPlane3 h = FilteredPlane3::through(Point(f[0]), Point(f[1]), Point(f[2]));
      planes.push_back(h.side_of_centroid(vertices) == CGAL::POSITIVE ? h.flipped() : h);
    }
  } else if (piece.dimension == 2) {
    // x is outside the edge c_i c_{i+1} of the counter-clockwise cycle (seen from the normal of
    // c0 c1 c2) iff it is on the positive side of the edge's perpendicular plane
    const Cycle c = filtered_points(piece.polygon);
    planes.push_back(FilteredPlane3::through(c[0], c[1], c[2]));
    for (std::size_t i = 0; i < c.size(); ++i) planes.push_back(FilteredPlane3::edge_plane(c[i], c[(i + 1) % c.size()], c[0], c[1], c[2]));
  }
  return planes;
}

bool piece_contains_point(const StablePiece3& piece, const std::vector<FilteredPlane3>& planes, const Point& x);

/// x ∈ piece, on the planes index_pieces stored (recomputed for a piece edited since, or never
/// indexed; segments and points need none).
bool piece_contains_point(const StablePiece3& piece, const Point& x) {
  if (piece.dimension <= 1 || !piece.containment.empty()) return piece_contains_point(piece, piece.containment, x);
  return piece_contains_point(piece, containment_planes(piece), x);
}

/// Whether x is one of the piece's vertices (exact equality). A closed convex piece holds its
/// vertices; the test saves the exact plane evaluations a vertex would need, since it lies on
/// the support plane and on two edge planes, where the interval filter cannot decide (a site
/// tested against the patch triangles of its cell, StableComplexBuilder3::locate).
bool is_piece_vertex(const StablePiece3& piece, const ExactPoint& x) {
  const std::vector<ExactPoint>& vertices = piece.dimension == 3 ? piece.vertices : piece.polygon;
  return std::find(vertices.begin(), vertices.end(), x) != vertices.end();
}

bool piece_contains_point(const StablePiece3& piece, const std::vector<FilteredPlane3>& planes, const Point& x) {
  if (is_piece_vertex(piece, x.exact)) return true;
  if (piece.dimension == 3) {
    return std::all_of(planes.begin(), planes.end(), [&](const FilteredPlane3& h) { return h.side(x) != CGAL::POSITIVE; });
  }
  if (piece.dimension == 2) {
    if (planes.front().side(x) != CGAL::ZERO) return false;
    return std::all_of(planes.begin() + 1, planes.end(), [&](const FilteredPlane3& h) { return h.side(x) != CGAL::POSITIVE; });
  }
  const Cycle c = filtered_points(piece.polygon);
  if (c.size() == 1) return same_point(x, c[0]);
  return collinear(c[0], c[1], x) && sign_of_dot(x, c[0], x, c[1]) != CGAL::POSITIVE;
}

}  // namespace

void index_pieces(StableManifold3& manifold, bool with_containment_planes) {
  manifold.by_cell.clear();
  for (std::uint32_t i = 0; i < manifold.pieces.size(); ++i) {
    StablePiece3& piece = manifold.pieces[i];
    for (SiteId s : piece.face) manifold.by_cell.emplace_back(s, i);
    if (with_containment_planes) piece.containment = containment_planes(piece);
    else piece.containment.clear();
  }
  std::sort(manifold.by_cell.begin(), manifold.by_cell.end());
}

StableManifold3 stable_manifold_3(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& critical,
                                  const InflowOptions& options) {
  const PointSet& sites = kernel.sites();
  if (sites.dimension() != 3) throw std::invalid_argument("stable_manifold_3: sites in R³ only");
  if (critical.size() == 0) throw std::invalid_argument("stable_manifold_3: an empty simplex");
  for (SiteId v : critical)
    if (v.value() >= sites.size()) throw std::invalid_argument("stable_manifold_3: no such site " + std::to_string(v.value()));
  StableManifold3 out;
  out.critical = critical;
  out.index = critical.dimension();
  Inflow inflow(kernel, complex, out);
  const std::optional<std::vector<SiteId>>& lk = inflow.link(critical);
  if (!lk) throw std::invalid_argument("stable_manifold_3: " + sites_text(critical) + " is no simplex of the triangulation");
  if (critical.dimension() > 0 && kernel.is_flat(critical)) throw std::invalid_argument("stable_manifold_3: a flat simplex");
  // c = z(σ) must lie in σ (barycentric signs) and in V(σ) (the link halfspaces)
  out.location = critical.dimension() == 0 ? inflow.point(critical[0]).exact : kernel.weighted_circumcenter(critical);
  if (critical.dimension() > 0) {
    const BarycentricSigns signs = kernel.circumcenter_barycentric_signs(critical);
    if (signs.any_negative())
      throw std::invalid_argument("stable_manifold_3: z" + sites_text(critical) + " lies outside the simplex (no critical point)");
    if (signs.any_zero()) inflow.event(Assumption::CriticalGeneralPosition, critical, "the critical point lies on the relative boundary of its simplex");
  }
  bool outside = false;
  const std::vector<SiteId> t = inflow.tight(critical, *lk, Point(out.location), &outside);
  if (outside)
    throw std::invalid_argument("stable_manifold_3: z" + sites_text(critical) + " lies outside its Voronoi face (no critical point)");
  if (!t.empty()) inflow.event(Assumption::CriticalGeneralPosition, critical, "the critical point lies on the relative boundary of its Voronoi face");
  Poly start = make_low({Point(out.location)});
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
  index_pieces(out, options.containment_planes);
  if (out.index == 2 && !sites.weighted()) out.patch_violations = verify_patch_triangles(kernel, out);
  return out;
}

ExactPoint piece_centroid(const StablePiece3& piece) {
  return centroid(filtered_points(piece.dimension == 3 ? piece.vertices : piece.polygon)).exact;
}

bool piece_contains(const StablePiece3& piece, const ExactPoint& x) {
  return piece_contains_point(piece, Point(x));
}

bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x) {
  const Point fx(x);
  for (const StablePiece3& piece : manifold.pieces) {
    if (piece_contains_point(piece, fx)) return true;
  }
  return false;
}

bool stable_manifold_contains(const StableManifold3& manifold, const ExactPoint& x, const std::vector<SiteId>& closest) {
  const Point fx(x);
  for (SiteId s : closest) {
    auto it = std::lower_bound(manifold.by_cell.begin(), manifold.by_cell.end(), std::make_pair(s, std::uint32_t(0)));
    for (; it != manifold.by_cell.end() && it->first == s; ++it) {
      if (piece_contains_point(manifold.pieces[it->second], fx)) return true;
    }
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
