#include "flowcert/algorithms/manifolds/stable_manifold_2.h"

#include "flowcert/algorithms/delaunay/power_cells_2.h"

#include <set>
#include <stdexcept>
#include <utility>

namespace flowcert {

namespace {

using planar::clip_to_cell;
using planar::cross;
using planar::dot;
using planar::power_difference;

ExactPoint midpoint(const ExactPoint& a, const ExactPoint& b) {
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
}

struct Walker {
  const Kernel& kernel;
  const DelaunayComplex& complex;
  StableManifold2& out;
  std::set<Simplex> visited;

  // Inflow of the Voronoi vertex c = z(t), t a Delaunay triangle.
  void inflow_vertex(const Simplex& t) {
    if (!visited.insert(t).second) return;
    const PointSet& sites = kernel.sites();
    const ExactPoint c = kernel.weighted_circumcenter(t);
    for (int skip = 0; skip < 3; ++skip) {
      std::vector<SiteId> l;
      for (int i = 0; i < 3; ++i)
        if (i != skip) l.push_back(t[i]);
      const ExactPoint p = sites.exact_point(l[0]), q = sites.exact_point(l[1]);
      // z(l), where the power bisector of l (the line of e = V(l)) crosses the line pq: the midpoint
      // when unweighted. It is the driver of e only if it lies in the segment pq; otherwise the
      // driver is the nearer end of pq, off e's line, the flow on e is transversal (it leaves e
      // into a cell) and nothing flows into c along e.
      const ExactPoint m = sites.weighted() ? kernel.weighted_circumcenter(Simplex{l[0], l[1]}) : midpoint(p, q);
      if (sites.weighted()) {
        const Rational along = dot(p, m, q);  // ⟨m − p, q − p⟩ ∈ [0, ‖q − p‖²] iff m ∈ pq
        if (along < 0 || along > dot(p, q, q)) continue;
        if (along == 0 || along == dot(p, q, q))
          out.degeneracies.push_back("Assumption 2.2: the driver of a Voronoi edge is an end of its Delaunay edge");
      }
      // The other end of e: the circumcenter of the triangle across l, if any.
      const std::optional<std::vector<SiteId>> link = complex.link(l);
      std::optional<Simplex> across;
      if (link)
        for (SiteId x : *link)
          if (x != t[skip]) across = Simplex{l[0], l[1], x};
      // e leaves c in the direction away from the opposite site t[skip] side: e lies on the
      // bisector of l; from c it runs toward the side of l's line not containing... compare
      // with the Voronoi edge's actual extent: bounded (to c′) or a ray (hull edge).
      if (across) {
        const ExactPoint c2 = kernel.weighted_circumcenter(*across);
        if (c2 == c) {
          // Four cocircular sites (Assumption 1.3): l is a diagonal of the Delaunay polygon that
          // CGAL triangulated arbitrarily, V(l) is the point c, and the Voronoi vertex c has the
          // edges of the triangle across l too: walk them at the same vertex.
          out.degeneracies.push_back("Assumption 1.3: four or more cocircular sites at a Voronoi vertex");
          inflow_vertex(*across);
          continue;
        }
        const Rational toward_m = dot(c, m, c2);  // ⟨m − c, c′ − c⟩
        if (toward_m <= 0) {
          if (toward_m == 0 && m == c) out.degeneracies.push_back("a Voronoi vertex is the midpoint of a Delaunay edge");
          continue;  // z(l) is not on e's side of c: no inflow through e
        }
        const Rational reach = dot(c, m, m), length = dot(c, c2, c2);  // compare |m − c|² with |c′ − c|²
        if (reach < length) {
          add_triangles(l[0], l[1], p, q, m, c);  // z(l) ∈ rel int e: l is Gabriel, stop at the saddle
        } else if (reach > length) {
          add_triangles(l[0], l[1], p, q, c2, c);  // all of e flows into c; continue at c′
          inflow_vertex(*across);
        } else {
          // z(l) = c′: the saddle of l lies on the boundary of V(l) (Assumption 2.2). e still
          // flows into c, and the walk stops at z(l), where v = 0.
          out.degeneracies.push_back("Assumption 2.2: the saddle of a Delaunay edge is a Voronoi vertex");
          add_triangles(l[0], l[1], p, q, m, c);
        }
      } else {
        // Hull edge: e is the ray from c away from the triangle (beyond l). z(l) is on it iff
        // c lies on t[skip]'s side of l, i.e. the triangle does not have l as its obtuse side.
        const ExactPoint o = sites.exact_point(t[skip]);
        const Rational side_c = cross(p, q, c), side_o = cross(p, q, o);
        if (side_c * side_o > 0) add_triangles(l[0], l[1], p, q, m, c);
        else if (side_c == 0) out.degeneracies.push_back("Assumption 2.2: a circumcenter on a hull edge");
      }
    }
  }

  /// The pieces (p, end, c) ∩ V(p) and (q, end, c) ∩ V(q) of l = pq: the points of the cells whose
  /// radial flow (away from the site, Prop. 2.1) crosses the segment [end, c] of e. Unweighted, a
  /// site lies in its cell and the triangles are whole; weighted, a site outside its power cell
  /// gives the triangle clipped to the cell, and more flows in across transversal edges
  /// (inflow_cell).
  void add_triangles(SiteId p_id, SiteId q_id, const ExactPoint& p, const ExactPoint& q, const ExactPoint& end,
                     const ExactPoint& c) {
    if (!kernel.sites().weighted()) {
      out.triangles.push_back({p, end, c});
      out.triangles.push_back({q, end, c});
      return;
    }
    inflow_cell(p_id, clip_to_cell(kernel.sites(), complex, p_id, {p, end, c}));
    inflow_cell(q_id, clip_to_cell(kernel.sites(), complex, q_id, {q, end, c}));
  }

  /// Weighted: K ⊂ V(p), a convex polygon of Sm (fanned into the output), and what flows into K
  /// across the cell's boundary. A side [a, b] of K on the edge V(ps) of the cell lets the flow of
  /// V(s) in iff V(ps) is transversal into V(p): its driver is the end p of ps (z(ps) lies on the
  /// line ps beyond p), so points of V(ps) move by x − p into V(p); then the points of V(s)
  /// flowing radially from s into [a, b], conv(s, a, b) ∩ V(s), join Sm — recursively. The flow
  /// is a semiflow along which h increases, so the recursion ends; a budget guards it.
  void inflow_cell(SiteId p, const std::vector<ExactPoint>& piece) {
    if (piece.size() < 3) return;
    if (++cell_pieces > 1000000) throw std::runtime_error("stable_manifold_2: more than 10^6 weighted inflow pieces");
    for (std::size_t i = 1; i + 1 < piece.size(); ++i)
      if (cross(piece[0], piece[i], piece[i + 1]) != 0) out.triangles.push_back({piece[0], piece[i], piece[i + 1]});
    const PointSet& sites = kernel.sites();
    const std::optional<std::vector<SiteId>> link = complex.link({p});
    if (!link) return;
    const ExactPoint site = sites.exact_point(p);
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const ExactPoint& a = piece[i];
      const ExactPoint& b = piece[(i + 1) % piece.size()];
      for (SiteId s : *link) {
        if (power_difference(sites, p, s, a) != 0 || power_difference(sites, p, s, b) != 0) continue;
        const ExactPoint z = kernel.weighted_circumcenter(Simplex{p, s});
        const ExactPoint other = sites.exact_point(s);
        const Rational along = dot(site, z, other);  // ⟨z − p, s − p⟩ < 0: z beyond p, the driver is p
        if (along == 0) out.degeneracies.push_back("Assumption 2.2: the driver of a Voronoi edge is an end of its Delaunay edge");
        if (along >= 0) continue;
        inflow_cell(s, clip_to_cell(sites, complex, s, {other, a, b}));
      }
      // A vertex of K that is a Voronoi vertex w = V(pst) whose driver is the site p: the flow
      // leaves w into V(p) along the ray from p, into K, so what flows into w joins Sm — the walk
      // from w (tangential edges toward w and their pieces).
      std::vector<SiteId> tight;
      for (SiteId t : *link)
        if (power_difference(sites, p, t, a) == 0) tight.push_back(t);
      if (tight.size() < 2) continue;
      if (tight.size() > 2) {
        out.degeneracies.push_back("Assumption 1.3: four or more sites tight at a power vertex");
        continue;
      }
      const Simplex t{p, tight[0], tight[1]};
      if (!complex.link(t.vertices())) continue;
      const Driver d = kernel.driver(t);
      if (d.face.dimension() == 0 && d.face[0] == p) inflow_vertex(t);
    }
  }

  std::size_t cell_pieces = 0;
};

bool in_triangle(const std::array<ExactPoint, 3>& t, const ExactPoint& x) {
  const Rational a = cross(t[0], t[1], x), b = cross(t[1], t[2], x), c = cross(t[2], t[0], x);
  const bool has_negative = a < 0 || b < 0 || c < 0, has_positive = a > 0 || b > 0 || c > 0;
  return !(has_negative && has_positive);
}

bool on_segment(const std::array<ExactPoint, 2>& s, const ExactPoint& x) {
  return cross(s[0], s[1], x) == 0 && dot(x, s[0], s[1]) <= 0;
}

}  // namespace

StableManifold2 stable_manifold_2(const Kernel& kernel, const DelaunayComplex& complex, const Simplex& critical) {
  const PointSet& sites = kernel.sites();
  if (sites.dimension() != 2) throw std::invalid_argument("stable_manifold_2: planar sites only");
  StableManifold2 out;
  out.critical = critical;
  for (SiteId v : critical)
    if (v.value() >= sites.size()) throw std::invalid_argument("stable_manifold_2: no such site");
  // σ carries a critical point iff it is a Delaunay simplex and z(σ) ∈ σ ∩ V(σ). For an edge the
  // link decides V(σ): a site inside the diametral circle of a Delaunay edge would lie inside the
  // circumcircle of a triangle at the edge, so the link sites are the only ones to test. For a
  // triangle of the complex z(σ) ∈ V(σ) always; z(σ) ∈ σ is the sign of its barycentrics.
  if (critical.dimension() >= 1) {
    const std::optional<std::vector<SiteId>> link = complex.link(critical.vertices());
    if (!link) throw std::invalid_argument("stable_manifold_2: not a simplex of the Delaunay triangulation");
    if (critical.dimension() == 1 && sites.weighted()) {
      // z(l) ∈ rel int l and z(l) ∈ V(l): no link site in conflict with l's orthogonal circle
      const ExactPoint p = sites.exact_point(critical[0]), q = sites.exact_point(critical[1]);
      const ExactPoint z = kernel.weighted_circumcenter(critical);
      const Rational along = dot(p, z, q), length = dot(p, q, q);
      if (along < 0 || along > length) throw std::invalid_argument("stable_manifold_2: z(l) lies outside the edge (no critical point)");
      if (along == 0 || along == length) out.degeneracies.push_back("Assumption 2.2: the saddle is an end of its edge");
      for (SiteId x : *link) {
        const CGAL::Bounded_side side = kernel.side_of_orthogonal_sphere(critical, x);
        if (side == CGAL::ON_BOUNDED_SIDE) throw std::invalid_argument("stable_manifold_2: z(l) ∉ V(l) (no critical point)");
        if (side == CGAL::ON_BOUNDARY) out.degeneracies.push_back("Assumption 2.2: a site on the orthogonal circle of the saddle's edge");
      }
    } else if (critical.dimension() == 1) {
      for (SiteId x : *link) {
        const CGAL::Sign angle = kernel.angle_sign(critical[0], x, critical[1]);
        if (angle == CGAL::NEGATIVE)
          throw std::invalid_argument("stable_manifold_2: not a Gabriel edge (no critical point)");
        if (angle == CGAL::ZERO)
          out.degeneracies.push_back("Assumption 2.2: a site on the diametral circle of the saddle's edge");
      }
    } else if (critical.dimension() == 2) {
      const BarycentricSigns signs = kernel.circumcenter_barycentric_signs(critical);
      if (signs.any_negative())
        throw std::invalid_argument("stable_manifold_2: the circumcenter lies outside the triangle (no critical point)");
      if (signs.any_zero()) out.degeneracies.push_back("Assumption 2.2: the maximum lies on an edge of its triangle");
    }
  }
  if (critical.dimension() == 0 && sites.weighted()) {
    const ExactPoint p = sites.exact_point(critical[0]);
    const std::optional<std::vector<SiteId>> link = complex.link(critical.vertices());
    if (!link) throw std::invalid_argument("stable_manifold_2: a hidden site (no power cell)");
    for (SiteId s : *link) {
      const Rational d = power_difference(sites, critical[0], s, p);
      if (d > 0) throw std::invalid_argument("stable_manifold_2: the site lies outside its power cell (no minimum)");
      if (d == 0) out.degeneracies.push_back("Assumption 2.2: a site on the boundary of its power cell");
    }
  }
  switch (critical.dimension()) {
    case 0: out.points.push_back(sites.exact_point(critical[0])); break;
    case 1:
      if (!sites.weighted()) {
        out.segments.push_back({sites.exact_point(critical[0]), sites.exact_point(critical[1])});
      } else {
        // Backward from z(l) toward each site a of l: the points of az in V(a) flow radially to
        // z(l). If a lies outside V(a), the segment leaves the cell at y on an edge V(as); when
        // that edge is transversal into V(a) (z(as) beyond a: the driver is a), the points of V(s)
        // flowing radially from s into y join, and the walk goes on from y toward s. So Sm(l) is
        // a polyline on each side.
        const ExactPoint z = kernel.weighted_circumcenter(critical);
        for (int side = 0; side < 2; ++side) {
          SiteId a = critical[side];
          ExactPoint from = z;
          for (int step = 0;; ++step) {
            if (step > 100000) throw std::runtime_error("stable_manifold_2: a saddle's backward walk does not end");
            const ExactPoint site = sites.exact_point(a);
            const std::vector<ExactPoint> part = clip_to_cell(sites, complex, a, {site, from});
            ExactPoint y = from;
            for (const ExactPoint& x : part)
              if (dot(from, x, x) > dot(from, y, y)) y = x;
            if (!(y == from)) out.segments.push_back({from, y});
            if (y == site || y == from) break;
            std::vector<SiteId> tight;
            const std::optional<std::vector<SiteId>> around = complex.link({a});
            if (around)
              for (SiteId t : *around)
                if (power_difference(sites, a, t, y) == 0) tight.push_back(t);
            if (tight.size() != 1) {
              out.degeneracies.push_back("Assumption 2.17: a saddle's stable manifold meets a Voronoi vertex");
              break;
            }
            const SiteId next = tight[0];
            const Rational along = dot(site, kernel.weighted_circumcenter(Simplex{a, next}), sites.exact_point(next));
            if (along == 0) out.degeneracies.push_back("Assumption 2.2: the driver of a Voronoi edge is an end of its Delaunay edge");
            if (along >= 0) break;  // nothing flows into y from V(next)
            a = next;
            from = y;
          }
        }
      }
      break;
    case 2: {
      Walker walker{kernel, complex, out, {}};
      walker.inflow_vertex(critical);
      break;
    }
    default: throw std::invalid_argument("stable_manifold_2: not a planar simplex");
  }
  return out;
}

bool stable_manifold_contains(const StableManifold2& manifold, const ExactPoint& x) {
  for (const auto& t : manifold.triangles)
    if (in_triangle(t, x)) return true;
  for (const auto& s : manifold.segments)
    if (on_segment(s, x)) return true;
  for (const auto& p : manifold.points)
    if (p == x) return true;
  return false;
}

}  // namespace flowcert
