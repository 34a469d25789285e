#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

#include "flowcert/algorithms/manifolds/facet_flow_closure_3.h"
#include "flowcert/algorithms/flow/flow_from_site.h"
#include "flowcert/algorithms/manifolds/unstable_geometry_3.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <cstdio>
#include <cstdlib>
#include <tuple>

namespace flowcert {

namespace {

using namespace unstable_detail;

struct WorkItem {
  Simplex edge;  ///< the Voronoi edge V(edge), edge a Delaunay triangle
  HomPoint a, b;
  std::int64_t step = -1;  ///< index into UnstableManifold3::steps (not part of the key)
  friend bool operator<(const WorkItem& x, const WorkItem& y) {
    return std::tie(x.edge, x.a, x.b) < std::tie(y.edge, y.a, y.b);
  }
};

/// The flow line from `start` (with `site` ∈ A(start)), as a polyline from `from`.
UnstableBranch branch_from(const Kernel& kernel, const DelaunayComplex& complex, const P3& from, const P3& start, SiteId site) {
  UnstableBranch b;
  b.line = trace_flow_from_site(kernel, complex, start, site);
  b.points.push_back(from);
  if (start != from) b.points.push_back(start);
  for (const FlowPiece& piece : b.line.pieces) {
    if (!piece.end.empty()) {
      if (b.points.back() != piece.end) b.points.push_back(piece.end);
    } else {
      b.ray = sub(piece.start, piece.driver);
    }
  }
  return b;
}

SiteId entry_site_of(const Simplex& tri, const Simplex& facet_edge) {
  for (SiteId s : tri)
    if (!facet_edge.contains(s)) return s;
  return SiteId();
}

/// The running Outflow of one manifold.
class Outflow {
 public:
  Outflow(VoronoiGeometry3& geometry, UnstableManifold3& um, const UnstableOptions& options)
      : g_(geometry), kernel_(geometry.kernel()), um_(um), options_(options) {}

  void push(const Simplex& edge, const HomPoint& a, const HomPoint& b, std::int64_t parent = -1,
            const ExactPoint& driver = {}) {
    um_.steps.push_back({a, b, parent, driver});
    work_.push_back({edge, a, b, static_cast<std::int64_t>(um_.steps.size() - 1)});
  }

  void run() {
    while (!work_.empty()) {
      const WorkItem item = work_.back();
      work_.pop_back();
      WorkItem key = item;
      if (key.b < key.a) std::swap(key.a, key.b);
      if (!seen_.insert(key).second) continue;
      if (seen_.size() > options_.max_work) {
        um_.piece_limit = true;
        add_event(um_.events, Assumption::WorkLimitReached, item.edge, "Outflow stopped after its work limit; the manifold is incomplete");
        return;
      }
      process(item);
    }
  }

  /// Traces the Voronoi vertex v, reached from the point `preimage` of work item `step`.
  void trace_vertex(const P3& v, std::int64_t step, const P3& preimage, SiteId site) {
    if (!traced_.insert(v).second) return;
    UnstableBranch b = branch_from(kernel_, g_.complex(), v, v, site);
    for (const std::string& d : b.line.degeneracies) add_event(um_.events, Assumption::StableManifoldGeneralPosition, Simplex(), "tracer: " + d);
    um_.flow_lines.push_back(std::move(b));
    um_.flow_line_step.push_back(step);
    um_.flow_line_preimage.push_back(preimage);
  }

 private:
  void process(const WorkItem& item) {
    const Simplex& tri = item.edge;
    HomPoint e0, e1;
    try {
      std::tie(e0, e1) = g_.edge(tri);
    } catch (const std::invalid_argument&) {
      // V(tri) has length 0 (its Voronoi vertices coincide: cospherical sites): the segment is a
      // point, a Voronoi vertex, which flows on its own.
      add_event(um_.events, Assumption::VoronoiGeneralPosition, tri, "a Voronoi edge of length 0 (five or more cospherical sites)");
      for (const HomPoint* end : {&item.a, &item.b})
        if (end->finite) trace_vertex(end->x, item.step, end->x, tri[0]);
      return;
    }
    // Voronoi vertices on the segment flow on their own.
    for (const HomPoint* end : {&item.a, &item.b})
      if (end->finite && ((e0.finite && *end == e0) || (e1.finite && *end == e1))) trace_vertex(end->x, item.step, end->x, tri[0]);
    const Driver driver = kernel_.driver(tri);
    P3 edge_origin, edge_dir;
    side_line(e0, e1, edge_origin, edge_dir);
    bool tangential = driver.face.size() == 3;
    if (driver.face.size() == 2 && is_zero(cross(sub(driver.point, edge_origin), edge_dir))) {
      add_event(um_.events, Assumption::CriticalGeneralPosition, tri,
                "right Delaunay triangle: its circumcenter is the midpoint of an edge, the flow on the Voronoi edge is "
                "tangential and runs on the boundary of the facet of that edge");
      tangential = true;
    }
    if (driver.face.size() < 2) throw std::logic_error("Outflow: the driver of a Delaunay triangle is a vertex");
    if (tangential) {
      tangential_sweep(item, e0, e1, driver.point, edge_dir);
    } else {
      um_.segments.push_back({tri, item.a, item.b});
      um_.segment_step.push_back(item.step);
      transversal_sweep(item, driver);
    }
  }

  /// The endpoint of the item's own segment with the larger (`upper`) or smaller parameter.
  template <class T, class L>
  static HomPoint hi_orig(const WorkItem& item, const T& t_of, const L& less, bool upper) {
    const bool b_above = less(t_of(item.a), t_of(item.b));
    return (b_above == upper) ? item.b : item.a;
  }

  /// Along V(tri) away from z: extend [a, b] to the end(s) of the edge it flows towards.
  void tangential_sweep(const WorkItem& item, const HomPoint& e0, const HomPoint& e1, const P3& z, const P3& u) {
    // Parameter t(X) = ⟨X − z, u⟩; directions are ±∞.
    auto t_of = [&](const HomPoint& x) -> std::pair<int, Rational> {
      if (!x.finite) return {sign_of(dot(x.x, u)) > 0 ? 1 : -1, Rational(0)};
      return {0, dot(sub(x.x, z), u)};
    };
    auto less = [&](const std::pair<int, Rational>& x, const std::pair<int, Rational>& y) {
      return x.first != y.first ? x.first < y.first : x.second < y.second;
    };
    HomPoint lo = item.a, hi = item.b;
    if (less(t_of(hi), t_of(lo))) std::swap(lo, hi);
    HomPoint end_lo = e0, end_hi = e1;
    if (less(t_of(end_hi), t_of(end_lo))) std::swap(end_lo, end_hi);
    const auto tl = t_of(lo), th = t_of(hi);
    const bool up = th.first > 0 || (th.first == 0 && th.second > 0);
    const bool down = tl.first < 0 || (tl.first == 0 && tl.second < 0);
    if (up) hi = end_hi;
    if (down) lo = end_lo;
    if (!up && !down) add_event(um_.events, Assumption::CriticalGeneralPosition, item.edge, "a swept segment reduces to the circumcenter of the edge");
    const HomPoint near_hi = hi_orig(item, t_of, less, true), near_lo = hi_orig(item, t_of, less, false);
    um_.segments.push_back({item.edge, lo, hi});
    um_.segment_step.push_back(item.step);
    if (up && end_hi.finite) trace_vertex(end_hi.x, item.step, near_hi.finite ? near_hi.x : end_hi.x, item.edge[0]);
    if (down && end_lo.finite) trace_vertex(end_lo.x, item.step, near_lo.finite ? near_lo.x : end_lo.x, item.edge[0]);
  }

  /// Into the facet V(driver.face), radially from its midpoint d: the shadow of [a, b].
  void transversal_sweep(const WorkItem& item, const Driver& driver) {
    const Simplex& facet_edge = driver.face;
    const VoronoiGeometry3::Facet& facet = g_.facet(facet_edge);
    for (const Degeneracy& d : facet.events) add_event(um_.events, d.assumption, Simplex(d.simplex), d.detail);
    const P3 plane_normal = sub(kernel_.sites().exact_point(facet_edge[1]), kernel_.sites().exact_point(facet_edge[0]));
    const P3& d = driver.point;
    const HomPoint& a = item.a;
    const HomPoint& b = item.b;
    auto dir_from_d = [&](const HomPoint& x) { return x.finite ? sub(x.x, d) : x.x; };
    Affine fa = line_function(plane_normal, d, dir_from_d(a));
    Affine fb = line_function(plane_normal, d, dir_from_d(b));
    if (fa(b) == 0 || fb(a) == 0) {
      add_event(um_.events, Assumption::StableManifoldGeneralPosition, item.edge, "a swept segment is collinear with the driver of the facet it enters");
      return;
    }
    if (fa(b) < 0) fa = {scale(-1, fa.normal), -fa.c};
    if (fb(a) < 0) fb = {scale(-1, fb.normal), -fb.c};
    P3 origin, dir;
    side_line(a, b, origin, dir);
    Affine fab = line_function(plane_normal, origin, dir);
    const HomPoint hd{d, true};
    if (fab(hd) > 0) fab = {scale(-1, fab.normal), -fab.c};
    Labelled poly;
    poly.v = facet.polygon.vertices;
    for (std::size_t i = 0; i < facet.side_site.size(); ++i)
      poly.label.push_back(facet.side_at_infinity[i] ? kInfinity : static_cast<std::int64_t>(facet.side_site[i].value()));
    poly = clip(clip(clip(poly, fa), fb), fab);
    if (!has_area(poly.v, plane_normal)) {
      std::string detail = "the shadow of a swept segment in facet " + sites_text(facet_edge) + " has no area (";
      detail += std::to_string(poly.v.size()) + " vertices left; f(d) across the segment's line: " +
                std::to_string(sign_of(fab(hd))) + ", a " + (a.finite ? "point" : "direction") + ", b " +
                (b.finite ? "point" : "direction") + ", facet " + std::to_string(facet.polygon.vertices.size()) + " vertices" +
                ", segment on the facet: " + std::to_string((a.finite ? polygon_contains(facet.polygon.vertices, a.x) : true) &&
                                                            (b.finite ? polygon_contains(facet.polygon.vertices, b.x) : true)) +
                ", entry " + std::to_string(entry_site_of(item.edge, facet_edge).value()) + ")";
      add_event(um_.events, Assumption::StableManifoldGeneralPosition, item.edge, detail);
      return;
    }
    um_.polygons.push_back({facet_edge, poly.v});
    um_.polygon_step.push_back(item.step);
    um_.polygon_driver.push_back(d);
    auto preimage = [&](const P3& y) { return line_meet(d, y, item.a, item.b); };
    const SiteId entry_site = [&] {
      for (SiteId s : item.edge)
        if (!facet_edge.contains(s)) return s;
      throw std::logic_error("Outflow: the entered facet is not a facet of the edge");
    }();
    const std::size_t k = poly.v.size();
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = (i + 1) % k;
      // A vertex between two Voronoi sides is a Voronoi vertex; between a Voronoi side and a cut
      // it is where the flow line of a or b leaves the facet.
      const std::int64_t before = poly.label[(i + k - 1) % k], after = poly.label[i];
      if (poly.v[i].finite && before >= 0 && after >= 0) trace_vertex(poly.v[i].x, item.step, preimage(poly.v[i].x), facet_edge[0]);
      // (the source segment's own ends start those flow lines: not an event)
      if (poly.v[i].finite && ((before >= 0) != (after >= 0)) && !(poly.v[i] == a) && !(poly.v[i] == b)) {
        for (const HomPoint& w : facet.polygon.vertices)
          if (w == poly.v[i]) {
            add_event(um_.events, Assumption::StableManifoldGeneralPosition, facet_edge, "a flow line on the boundary of a swept region runs through a Voronoi vertex");
            trace_vertex(w.x, item.step, preimage(w.x), facet_edge[0]);
          }
      }
      if (after < 0) continue;
      const SiteId r(static_cast<std::uint32_t>(after));
      if (r == entry_site) continue;
      // Exit side iff the driver lies strictly on the polygon's side of the side's line.
      P3 o, dr;
      if (!side_line(poly.v[i], poly.v[j], o, dr) || is_zero(dr)) continue;
      Affine side = line_function(plane_normal, o, dr);
      const HomPoint inside{interior_point(poly.v), true};
      if (side(inside) < 0) side = {scale(-1, side.normal), -side.c};
      const CGAL::Sign sd = sign_of(side(hd));
      const Simplex next{facet_edge[0], facet_edge[1], r};
      if (sd == CGAL::ZERO) {
        add_event(um_.events, Assumption::CriticalGeneralPosition, next, "the facet's driver lies on the line of one of its Voronoi edges");
        continue;
      }
      if (sd < 0) continue;  // an entry side
      push(next, poly.v[i], poly.v[j], item.step, d);
    }
  }

  VoronoiGeometry3& g_;
  const Kernel& kernel_;
  UnstableManifold3& um_;
  const UnstableOptions& options_;
  std::vector<WorkItem> work_;
  std::set<WorkItem> seen_;
  std::set<P3> traced_;
};

/// Delaunay simplices σ ⊇ face: the subsets of the finite cells holding face.
std::vector<Simplex> cofaces(const DelaunayComplex& complex, const Simplex& face) {
  std::set<Simplex> out;
  if (face.size() == 0) return {};
  auto holds = [&](const std::vector<SiteId>& v) {
    return std::all_of(face.begin(), face.end(), [&](SiteId s) { return std::find(v.begin(), v.end(), s) != v.end(); });
  };
  for (std::uint32_t cell : complex.star(face[0])) {
    const auto& c = complex.finite_cells()[cell];
    const std::vector<SiteId> v{SiteId(c[0]), SiteId(c[1]), SiteId(c[2]), SiteId(c[3])};
    if (!holds(v)) continue;
    for (int mask = 1; mask < 16; ++mask) {
      std::vector<SiteId> sub;
      for (int i = 0; i < 4; ++i)
        if (mask & (1 << i)) sub.push_back(v[static_cast<std::size_t>(i)]);
      if (holds(sub)) out.insert(Simplex(sub));
    }
  }
  return {out.begin(), out.end()};
}

/// The critical simplices of a list as a set, kept for the last list seen by this thread (the
/// same list is passed for every manifold of a sample).
const std::set<Simplex>& critical_set_of(const std::vector<Simplex>& critical) {
  thread_local const void* key = nullptr;
  thread_local std::size_t size = 0;
  thread_local std::vector<Simplex> copy;
  thread_local std::set<Simplex> set;
  // the same list object (pointer and size) is compared element-wise, which is linear but
  // allocation-free; only a different list rebuilds the set
  if (key != critical.data() || size != critical.size() || copy != critical) {
    copy = critical;
    set = std::set<Simplex>(critical.begin(), critical.end());
    key = critical.data();
    size = critical.size();
  }
  return set;
}

/// The critical points on the pieces: a critical z(σ) lies on the Voronoi face V(τ) only if
/// τ ⊆ σ, so only the Delaunay cofaces of the pieces' faces are tested (exact containment).
void collect_contents(VoronoiGeometry3& geometry, UnstableManifold3& um, const std::vector<Simplex>& critical_set) {
  std::set<Simplex> in;
  in.insert(um.critical);
  for (const UnstableBranch& b : um.flow_lines) {
    if (b.line.end == FlowEnd::CriticalPoint) in.insert(b.line.critical);
    if (b.line.end == FlowEnd::Infinity) um.contains_infinity = true;
  }
  for (const UnstablePolygon& p : um.polygons) um.contains_infinity |= p.unbounded();
  for (const UnstablePolygon& p : um.cell_facets) um.contains_infinity |= p.unbounded();
  for (const UnstableSegment& s : um.segments) um.contains_infinity |= !s.a.finite || !s.b.finite;
  const std::set<Simplex>& critical = critical_set_of(critical_set);
  std::map<Simplex, ExactPoint> location;
  auto test = [&](const Simplex& face, const auto& contains) {
    for (const Simplex& sigma : cofaces(geometry.complex(), face)) {
      if (sigma.size() < 2 || in.count(sigma) || !critical.count(sigma)) continue;
      auto it = location.find(sigma);
      if (it == location.end()) it = location.emplace(sigma, geometry.kernel().weighted_circumcenter(sigma)).first;
      if (contains(it->second)) in.insert(sigma);
    }
  };
  for (const UnstablePolygon& p : um.polygons) test(p.face, [&](const ExactPoint& z) { return piece_contains(p, z); });
  for (const UnstablePolygon& p : um.cell_facets) test(p.face, [&](const ExactPoint& z) { return piece_contains(p, z); });
  for (const UnstableSegment& s : um.segments) test(s.face, [&](const ExactPoint& z) { return piece_contains(s, z); });
  um.contains.assign(in.begin(), in.end());
}

}  // namespace

bool UnstablePolygon::unbounded() const {
  return std::any_of(vertices.begin(), vertices.end(), [](const HomPoint& p) { return !p.finite; });
}

VoronoiGeometry3::VoronoiGeometry3(const Kernel& kernel, const DelaunayComplex& complex)
    : kernel_(kernel), complex_(complex), circumcenter_(complex.finite_cells().size()) {
  require_unweighted_3(kernel, "VoronoiGeometry3");
}

const ExactPoint& VoronoiGeometry3::circumcenter(std::uint32_t cell) {
  if (!circumcenter_[cell]) {
    const auto& c = complex_.finite_cells()[cell];
    circumcenter_[cell] = kernel_.weighted_circumcenter(Simplex{SiteId(c[0]), SiteId(c[1]), SiteId(c[2]), SiteId(c[3])});
  }
  return *circumcenter_[cell];
}

const VoronoiGeometry3::Facet& VoronoiGeometry3::facet(const Simplex& edge) {
  const auto found = facets_.find(edge);
  if (found != facets_.end()) return found->second;
  if (edge.size() != 2) throw std::invalid_argument("VoronoiGeometry3::facet: not an edge");
  const SiteId p = edge[0], q = edge[1];
  // The cells around pq: each gives its other two vertices r, s (adjacent in the link of pq).
  std::map<SiteId, std::vector<std::pair<SiteId, std::uint32_t>>> next;
  for (std::uint32_t cell : complex_.star(p)) {
    const auto& c = complex_.finite_cells()[cell];
    std::vector<SiteId> others;
    bool has_q = false;
    for (int i = 0; i < 4; ++i) {
      const SiteId v(c[i]);
      if (v == q) has_q = true;
      else if (v != p) others.push_back(v);
    }
    if (!has_q) continue;
    next[others[0]].emplace_back(others[1], cell);
    next[others[1]].emplace_back(others[0], cell);
  }
  if (next.empty()) throw std::invalid_argument("VoronoiGeometry3::facet: " + sites_text(edge) + " is no Delaunay edge");
  // A path (pq on the hull) starts at a link site with one neighbour; a cycle anywhere.
  SiteId start = next.begin()->first;
  bool path = false;
  for (const auto& [r, list] : next)
    if (list.size() == 1) {
      start = r;
      path = true;
      break;
    }
  std::vector<SiteId> ring{start};
  std::vector<std::uint32_t> cells;
  SiteId prev = start, cur = start;
  std::set<std::uint32_t> used;
  while (true) {
    bool moved = false;
    for (const auto& [r, cell] : next[cur]) {
      if (used.count(cell)) continue;
      used.insert(cell);
      cells.push_back(cell);
      prev = cur;
      cur = r;
      moved = true;
      break;
    }
    if (!moved || cur == start) break;
    ring.push_back(cur);
  }
  (void)prev;
  Facet f;
  f.polygon.face = edge;
  const ExactPoint pp = kernel_.sites().exact_point(p), qq = kernel_.sites().exact_point(q);
  auto ray = [&](SiteId r, std::uint32_t cell) {
    // V(pqr) for a hull triangle pqr: the normal of pqr pointing away from the cell's 4th vertex.
    const ExactPoint rr = kernel_.sites().exact_point(r);
    P3 n = cross(sub(qq, pp), sub(rr, pp));
    const auto& c = complex_.finite_cells()[cell];
    for (int i = 0; i < 4; ++i) {
      const SiteId s(c[i]);
      if (s == p || s == q || s == r) continue;
      if (dot(n, sub(kernel_.sites().exact_point(s), pp)) > 0) n = scale(-1, n);
    }
    return HomPoint{n, false};
  };
  std::vector<HomPoint> v;
  std::vector<SiteId> side;
  std::vector<bool> at_inf;
  if (path) {
    // D(r_0), w_0, ..., w_{k-2}, D(r_{k-1}); sides: V(pq r_0), V(pq r_1), ..., V(pq r_{k-1}), ∞.
    v.push_back(ray(ring.front(), cells.front()));
    side.push_back(ring.front());
    at_inf.push_back(false);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      v.push_back({circumcenter(cells[i]), true});
      side.push_back(ring[i + 1]);
      at_inf.push_back(false);
    }
    v.push_back(ray(ring.back(), cells.back()));
    side.push_back(SiteId());
    at_inf.push_back(true);
  } else {
    // w_i = cell (r_i, r_{i+1}); side w_{i-1} → w_i on V(pq r_i): start at cell 0 with side r_1.
    for (std::size_t i = 0; i < cells.size(); ++i) {
      v.push_back({circumcenter(cells[i]), true});
      side.push_back(ring[(i + 1) % ring.size()]);
      at_inf.push_back(false);
    }
  }
  // Coincident Voronoi vertices (cospherical sites): one vertex, the zero-length side dropped.
  for (std::size_t i = 0; i < v.size() && v.size() > 1;) {
    const std::size_t j = (i + 1) % v.size();
    if (v[i] == v[j] && v[i].finite) {
      add_event(f.events, Assumption::VoronoiGeneralPosition, edge, "coincident Voronoi vertices around the facet (five or more cospherical sites)");
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
      side.erase(side.begin() + static_cast<std::ptrdiff_t>(i));
      at_inf.erase(at_inf.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    ++i;
  }
  f.polygon.vertices = v;
  f.side_site = side;
  f.side_at_infinity = at_inf;
  return facets_.emplace(edge, std::move(f)).first->second;
}

std::pair<HomPoint, HomPoint> VoronoiGeometry3::edge(const Simplex& triangle) {
  if (triangle.size() != 3) throw std::invalid_argument("VoronoiGeometry3::edge: not a triangle");
  const Facet& f = facet(Simplex{triangle[0], triangle[1]});
  const SiteId r = triangle[2];
  const std::size_t k = f.polygon.vertices.size();
  for (std::size_t i = 0; i < k; ++i)
    if (!f.side_at_infinity[i] && f.side_site[i] == r) {
      HomPoint a = f.polygon.vertices[i], b = f.polygon.vertices[(i + 1) % k];
      if (!a.finite) std::swap(a, b);
      if (!a.finite) throw std::logic_error("VoronoiGeometry3::edge: an edge with two directions");
      return {a, b};
    }
  throw std::invalid_argument("VoronoiGeometry3::edge: " + sites_text(triangle) + " is no Delaunay triangle (or its Voronoi edge has length 0)");
}

bool piece_contains(const UnstablePolygon& polygon, const ExactPoint& x) { return polygon_contains(polygon.vertices, x); }
bool piece_contains(const UnstableSegment& segment, const ExactPoint& x) { return segment_contains(segment.a, segment.b, x); }

namespace {
P3 embed(const ExactPoint& x) { return x.size() == 3 ? x : ExactPoint{x[0], x[1], Rational(0)}; }
ExactPoint native(const Kernel& kernel, const ExactPoint& x) {
  return kernel.sites().dimension() == 3 ? x : ExactPoint{x[0], x[1]};
}
}  // namespace

bool unstable_manifold_contains(const Kernel& kernel, const UnstableManifold3& um, const ExactPoint& x_in) {
  const P3 x = embed(x_in);
  if (x == um.location) return true;
  if (um.index == 0) {
    // V_p: no site closer than p.
    const GeneralizedGradient g = kernel.generalized_gradient(native(kernel, x));
    if (std::find(g.closest_sites.begin(), g.closest_sites.end(), um.critical[0]) != g.closest_sites.end()) return true;
  }
  for (const UnstablePolygon& p : um.polygons)
    if (piece_contains(p, x)) return true;
  for (const UnstablePolygon& p : um.cell_facets)
    if (piece_contains(p, x)) return true;
  for (const UnstableSegment& s : um.segments)
    if (piece_contains(s, x)) return true;
  for (const UnstableBranch& b : um.flow_lines) {
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i)
      if (segment_contains({b.points[i], true}, {b.points[i + 1], true}, x)) return true;
    if (b.points.size() == 1 && b.points[0] == x) return true;
    if (b.ray && segment_contains({b.points.back(), true}, {*b.ray, false}, x)) return true;
  }
  return false;
}

namespace {

bool polygon_germ(const std::vector<HomPoint>& v, const P3& x, const P3& u) {
  if (!polygon_contains(v, x)) return false;
  std::vector<std::pair<P3, P3>> lines;
  for (std::size_t i = 0; i < v.size(); ++i) {
    P3 origin, dir;
    if (side_line(v[i], v[(i + 1) % v.size()], origin, dir) && !is_zero(dir)) lines.emplace_back(origin, dir);
  }
  P3 normal = cross(lines[0].second, lines[1].second);
  for (std::size_t i = 2; is_zero(normal) && i < lines.size(); ++i) normal = cross(lines[0].second, lines[i].second);
  if (dot(normal, u) != 0) return false;
  const HomPoint inside{interior_point(v), true};
  for (const auto& [origin, dir] : lines) {
    Affine f = line_function(normal, origin, dir);
    if (f(inside) < 0) f = {scale(-1, f.normal), -f.c};
    if (f(HomPoint{x, true}) == 0 && dot(f.normal, u) < 0) return false;
  }
  return true;
}

bool segment_germ(const HomPoint& a_in, const HomPoint& b_in, const P3& x, const P3& u) {
  const bool swap = !a_in.finite;
  const HomPoint& a = swap ? b_in : a_in;
  const HomPoint& b = swap ? a_in : b_in;
  if (!segment_contains(a, b, x)) return false;
  P3 origin, dir;
  side_line(a, b, origin, dir);
  if (!is_zero(cross(u, dir))) return false;
  if (a.finite && x == a.x && dot(u, dir) < 0) return false;
  if (b.finite && x == b.x && dot(u, dir) > 0) return false;
  if (!a.finite && b.finite && x == b.x && dot(u, dir) > 0) return false;
  return true;
}

}  // namespace

bool unstable_manifold_germ_contains(const Kernel& kernel, const UnstableManifold3& um, const ExactPoint& x_in,
                                     const ExactPoint& u_in) {
  const P3 x = embed(x_in), u = embed(u_in);
  if (um.index == 0) {
    const GeneralizedGradient g = kernel.generalized_gradient(native(kernel, x));
    const SiteId p = um.critical[0];
    if (std::find(g.closest_sites.begin(), g.closest_sites.end(), p) != g.closest_sites.end()) {
      // π_p − π_s is affine: x + λu stays in V_p iff ⟨u, s − p⟩ ≤ 0 for every tied s.
      const P3 pp = embed(kernel.sites().exact_point(p));
      bool stays = true;
      for (SiteId s : g.closest_sites)
        if (s != p && dot(u, sub(embed(kernel.sites().exact_point(s)), pp)) > 0) stays = false;
      if (stays) return true;
    }
  }
  for (const UnstablePolygon& p : um.polygons)
    if (polygon_germ(p.vertices, x, u)) return true;
  for (const UnstablePolygon& p : um.cell_facets)
    if (polygon_germ(p.vertices, x, u)) return true;
  for (const UnstableSegment& s : um.segments)
    if (segment_germ(s.a, s.b, x, u)) return true;
  for (const UnstableBranch& b : um.flow_lines) {
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i)
      if (segment_germ({b.points[i], true}, {b.points[i + 1], true}, x, u)) return true;
    if (b.ray && segment_germ({b.points.back(), true}, {*b.ray, false}, x, u)) return true;
  }
  return false;
}

std::vector<ExactPoint> unstable_manifold_directions_at(const UnstableManifold3& um, const ExactPoint& x_in) {
  const P3 x = embed(x_in);
  std::vector<ExactPoint> out;
  auto vertex_dirs = [&](const std::vector<HomPoint>& v) {
    for (const HomPoint& p : v) {
      if (!p.finite) out.push_back(p.x);
      else if (p.x != x) out.push_back(sub(p.x, x));
    }
  };
  for (const UnstablePolygon& p : um.polygons)
    if (polygon_contains(p.vertices, x)) {
      vertex_dirs(p.vertices);
      const P3 inside = interior_point(p.vertices);
      if (inside != x) out.push_back(sub(inside, x));
    }
  for (const UnstableSegment& s : um.segments)
    if (segment_contains(s.a, s.b, x)) vertex_dirs({s.a, s.b});
  for (const UnstableBranch& b : um.flow_lines) {
    std::vector<HomPoint> pts;
    for (const ExactPoint& p : b.points) pts.push_back({p, true});
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      if (segment_contains(pts[i], pts[i + 1], x)) vertex_dirs({pts[i], pts[i + 1]});
    if (b.ray && segment_contains(pts.back(), {*b.ray, false}, x)) vertex_dirs({pts.back(), {*b.ray, false}});
  }
  return out;
}

namespace {

/// The closed facet V(edge) as a piece (swept from the midpoint m of `edge`, its driver on the
/// relative interior: the flow there is radial from m, Lemma 2.6) and Outflow seeded with each of
/// its bounded sides: φ(V(edge)) = V(edge) ∪ Outflow(∂V(edge)). For a Gabriel edge this is
/// Um(m) (Prop. 2.19); for any other facet it is the flow closure of Sec. 5.2.2 (thesis lines
/// 6254-6258: "computing the flow closures of a whole face at a time").
void seed_facet(VoronoiGeometry3& geometry, UnstableManifold3& um, Outflow& outflow, const Simplex& edge) {
  const VoronoiGeometry3::Facet& f = geometry.facet(edge);
  for (const Degeneracy& d : f.events) add_event(um.events, d.assumption, Simplex(d.simplex), d.detail);
  um.polygons.push_back(f.polygon);
  um.polygon_step.push_back(-1);
  um.polygon_driver.push_back(midpoint(geometry.kernel().sites().exact_point(edge[0]), geometry.kernel().sites().exact_point(edge[1])));
  const std::size_t k = f.polygon.vertices.size();
  for (std::size_t i = 0; i < k; ++i)
    if (!f.side_at_infinity[i])
      outflow.push(Simplex{edge[0], edge[1], f.side_site[i]}, f.polygon.vertices[i], f.polygon.vertices[(i + 1) % k]);
}

}  // namespace

UnstableManifold3 unstable_manifold_3(VoronoiGeometry3& geometry, const Simplex& critical,
                                      const std::vector<Simplex>& critical_set, const UnstableOptions& options) {
  const Kernel& kernel = geometry.kernel();
  require_unweighted_3(kernel, "unstable_manifold_3");
  UnstableManifold3 um;
  um.critical = critical;
  um.index = critical.dimension();
  if (um.index < 0 || um.index > 3) throw std::invalid_argument("unstable_manifold_3: not a simplex");
  if (um.index > 0 && !kernel.circumcenter_barycentric_signs(critical).all_positive())
    throw std::invalid_argument("unstable_manifold_3: " + sites_text(critical) + " is not critical (not centred)");
  um.location = um.index == 0 ? kernel.sites().exact_point(critical[0]) : kernel.weighted_circumcenter(critical);
  Outflow outflow(geometry, um, options);
  if (um.index == 0) {
    const SiteId p = critical[0];
    const std::optional<std::vector<SiteId>> link = geometry.complex().link({p});
    if (!link) throw std::invalid_argument("unstable_manifold_3: the site is no vertex of the triangulation");
    std::set<Simplex> edges;
    for (SiteId q : *link) {
      const VoronoiGeometry3::Facet& f = geometry.facet(Simplex{p, q});
      for (const Degeneracy& d : f.events) add_event(um.events, d.assumption, Simplex(d.simplex), d.detail);
      um.cell_facets.push_back(f.polygon);
      const std::size_t k = f.polygon.vertices.size();
      for (std::size_t i = 0; i < k; ++i) {
        if (f.side_at_infinity[i]) continue;
        const Simplex tri{p, q, f.side_site[i]};
        if (edges.insert(tri).second) outflow.push(tri, f.polygon.vertices[i], f.polygon.vertices[(i + 1) % k]);
      }
    }
  } else if (um.index == 1) {
    if (!polygon_contains(geometry.facet(critical).polygon.vertices, um.location))
      throw std::invalid_argument("unstable_manifold_3: " + sites_text(critical) + " is no Gabriel edge (no saddle)");
    seed_facet(geometry, um, outflow, critical);
  } else if (um.index == 2) {
    const auto [e0, e1] = geometry.edge(critical);
    if (!segment_contains(e0, e1, um.location))
      throw std::invalid_argument("unstable_manifold_3: " + sites_text(critical) + " is no Gabriel triangle (no saddle)");
    // The two flow lines leave z along the edge: traced from a point strictly inside each half.
    for (const HomPoint& end : {e0, e1}) {
      const ExactPoint start = end.finite ? midpoint(um.location, end.x) : add(um.location, end.x);
      if (end.finite && end.x == um.location) {
        add_event(um.events, Assumption::CriticalGeneralPosition, critical, "the saddle is a Voronoi vertex");
        continue;
      }
      UnstableBranch b = branch_from(kernel, geometry.complex(), um.location, start, critical[0]);
      for (const std::string& d : b.line.degeneracies) add_event(um.events, Assumption::StableManifoldGeneralPosition, critical, "tracer: " + d);
      um.flow_lines.push_back(std::move(b));
      um.flow_line_step.push_back(-2);
      um.flow_line_preimage.push_back(start);
    }
  }
  outflow.run();
  collect_contents(geometry, um, critical_set);
  return um;
}

UnstableManifold3 facet_flow_closure_3(VoronoiGeometry3& geometry, const Simplex& edge, const std::vector<Simplex>& critical_set,
                                       const UnstableOptions& options) {
  const Kernel& kernel = geometry.kernel();
  require_unweighted_3(kernel, "facet_flow_closure_3");
  if (edge.size() != 2) throw std::invalid_argument("facet_flow_closure_3: " + sites_text(edge) + " is not an edge");
  const VoronoiGeometry3::Facet& f = geometry.facet(edge);  // throws for a non-Delaunay edge
  if (f.polygon.unbounded())
    throw std::invalid_argument("facet_flow_closure_3: the Voronoi facet of " + sites_text(edge) + " is unbounded");
  UnstableManifold3 um;
  um.critical = edge;
  um.index = 1;  // its pieces are polygons, segments and lines, as for a 1-saddle
  um.location = interior_point(f.polygon.vertices);
  Outflow outflow(geometry, um, options);
  seed_facet(geometry, um, outflow, edge);
  outflow.run();
  collect_contents(geometry, um, critical_set);
  // collect_contents counts um.critical in: only a Gabriel edge's saddle (critical) is one.
  if (std::find(critical_set.begin(), critical_set.end(), edge) == critical_set.end())
    um.contains.erase(std::remove(um.contains.begin(), um.contains.end(), edge), um.contains.end());
  return um;
}

UnstableManifold3 unstable_manifold_2_embedded(const Kernel& kernel, const DelaunayComplex& complex,
                                               const Simplex& critical, const std::vector<Simplex>& critical_set) {
  if (kernel.sites().dimension() != 2 || kernel.sites().weighted())
    throw std::invalid_argument("unstable_manifold_2_embedded: unweighted planar sites only");
  UnstableManifold3 um;
  um.critical = critical;
  um.index = critical.dimension();
  auto embed_branch = [](UnstableBranch b) {
    for (ExactPoint& p : b.points) p = embed(p);
    if (b.ray) b.ray = embed(*b.ray);
    return b;
  };
  std::vector<std::string> notes;
  if (um.index == 0) {
    const SiteUnstableManifold2 s = site_unstable_manifold_2(kernel, complex, critical[0]);
    um.location = embed(kernel.sites().exact_point(critical[0]));
    for (std::size_t i = 0; i < s.cell.size(); ++i)
      if (s.cell.size() >= 2) um.segments.push_back({Simplex(), {embed(s.cell[i]), true}, {embed(s.cell[(i + 1) % s.cell.size()]), true}});
    for (const auto& [vertex, dir] : s.rays) um.segments.push_back({Simplex(), {embed(vertex), true}, {embed(dir), false}});
    for (const UnstableBranch& b : s.flow_lines) um.flow_lines.push_back(embed_branch(b));
  } else if (um.index == 1) {
    const UnstableManifold2 m = saddle_unstable_manifold_2(kernel, complex, critical);
    um.location = embed(m.location);
    for (const UnstableBranch& b : m.branches) um.flow_lines.push_back(embed_branch(b));
    for (const std::string& d : m.degeneracies) add_event(um.events, Assumption::CriticalGeneralPosition, critical, d);
  } else {
    um.location = embed(kernel.weighted_circumcenter(critical));
  }
  std::set<Simplex> in{critical};
  for (const UnstableBranch& b : um.flow_lines) {
    for (const std::string& d : b.line.degeneracies) add_event(um.events, Assumption::StableManifoldGeneralPosition, critical, "tracer: " + d);
    if (b.line.end == FlowEnd::CriticalPoint) in.insert(b.line.critical);
    if (b.line.end == FlowEnd::Infinity || b.ray) um.contains_infinity = true;
  }
  for (const UnstableSegment& seg : um.segments) um.contains_infinity |= !seg.b.finite;
  if (um.index == 0)
    for (const Simplex& c : critical_set)
      if (c.size() >= 2 && c.contains(critical[0]) && unstable_manifold_contains(kernel, um, kernel.weighted_circumcenter(c)))
        in.insert(c);
  um.contains.assign(in.begin(), in.end());
  return um;
}

std::optional<ExactPoint> unstable_witness(const Kernel& kernel, const UnstableManifold3& um, const Simplex& target) {
  if (um.index == 3 || kernel.sites().dimension() != 3) return std::nullopt;
  auto root = [&](std::int64_t step, P3 y) -> P3 {
    while (step >= 0 && um.steps[static_cast<std::size_t>(step)].parent >= 0) {
      const UnstableManifold3::Step& s = um.steps[static_cast<std::size_t>(step)];
      const UnstableManifold3::Step& p = um.steps[static_cast<std::size_t>(s.parent)];
      y = line_meet(s.driver, y, p.a, p.b);
      step = s.parent;
    }
    return midpoint(um.location, y);  // rel int V(c): flows radially through y
  };
  // 1. a traced line ending there
  for (std::size_t k = 0; k < um.flow_lines.size() && k < um.flow_line_step.size(); ++k) {
    const FlowLine& line = um.flow_lines[k].line;
    const bool hit = target.size() == 0 ? line.end == FlowEnd::Infinity
                                        : line.end == FlowEnd::CriticalPoint && line.critical == target;
    if (!hit) continue;
    if (um.flow_line_step[k] == -2) return um.flow_line_preimage[k];
    return root(um.flow_line_step[k], um.flow_line_preimage[k]);
  }
  if (target.size() < 2) return std::nullopt;
  const P3 z = kernel.weighted_circumcenter(target);
  // 2. a swept polygon holding it
  for (std::size_t k = 0; k < um.polygons.size() && k < um.polygon_step.size(); ++k) {
    if (!piece_contains(um.polygons[k], z)) continue;
    if (um.polygon_step[k] < 0) return midpoint(um.location, z);
    const UnstableManifold3::Step& s = um.steps[static_cast<std::size_t>(um.polygon_step[k])];
    return root(um.polygon_step[k], line_meet(um.polygon_driver[k], z, s.a, s.b));
  }
  // 2b. V_p's own boundary (a site): midpoint(p, z) flows radially from p to z
  for (const UnstablePolygon& p : um.cell_facets)
    if (piece_contains(p, z)) return midpoint(um.location, z);
  // 3. a segment holding it: the item's own point, or the endpoint it was extended from
  for (std::size_t k = 0; k < um.segments.size() && k < um.segment_step.size(); ++k) {
    if (!piece_contains(um.segments[k], z) || um.segment_step[k] < 0) continue;
    const UnstableManifold3::Step& s = um.steps[static_cast<std::size_t>(um.segment_step[k])];
    if (segment_contains(s.a, s.b, z)) return root(um.segment_step[k], z);
    std::optional<P3> best;
    for (const HomPoint* e : {&s.a, &s.b}) {
      if (!e->finite) continue;
      if (!best || dot(sub(e->x, z), sub(e->x, z)) < dot(sub(*best, z), sub(*best, z))) best = e->x;
    }
    if (best) return root(um.segment_step[k], *best);
  }
  return std::nullopt;
}

std::vector<FlowCell> unstable_cells_3(const Kernel& kernel, const std::vector<Simplex>& critical) {
  std::vector<FlowCell> cells;
  for (const Simplex& s : critical) {
    FlowCell c;
    c.simplex = s;
    c.index = s.dimension();
    c.location = s.size() == 1 ? kernel.sites().exact_point(s[0]) : kernel.weighted_circumcenter(s);
    cells.push_back(std::move(c));
  }
  FlowCell inf;
  inf.index = 3;
  inf.at_infinity = true;
  cells.push_back(inf);
  return cells;
}

std::vector<Incidence> traced_incidences_3(const Kernel& kernel, const DelaunayComplex& complex,
                                           const std::vector<FlowCell>& cells, std::vector<std::string>& degeneracies) {
  require_unweighted_3(kernel, "traced_incidences_3");
  VoronoiGeometry3 geometry(kernel, complex);
  std::vector<Simplex> critical;
  std::map<Simplex, std::uint32_t> ids;
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    critical.push_back(cells[i].simplex);
    ids.emplace(cells[i].simplex, static_cast<std::uint32_t>(i));
  }
  const CriticalId infinity(static_cast<std::uint32_t>(cells.size() - 1));
  std::set<Incidence> out;
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    const UnstableManifold3 um = unstable_manifold_3(geometry, cells[i].simplex, critical);
    for (const Degeneracy& d : um.events) {
      const std::string text = "Assumption " + to_string(d.assumption) + " at " + sites_text(Simplex(d.simplex)) + ": " + d.detail;
      if (std::find(degeneracies.begin(), degeneracies.end(), text) == degeneracies.end()) degeneracies.push_back(text);
    }
    const CriticalId self(static_cast<std::uint32_t>(i));
    for (const Simplex& c : um.contains) {
      const auto it = ids.find(c);
      if (it == ids.end()) {
        degeneracies.push_back("a flow line of Um" + sites_text(cells[i].simplex) + " ends at a critical point not in the list");
        continue;
      }
      if (it->second != i) out.insert({self, CriticalId(it->second)});
    }
    if (um.contains_infinity) out.insert({self, infinity});
  }
  return {out.begin(), out.end()};
}

}  // namespace flowcert
