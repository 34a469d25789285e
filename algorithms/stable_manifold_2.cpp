#include "algorithms/stable_manifold_2.h"

#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

Rational cross(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
Rational dot(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return (a[0] - o[0]) * (b[0] - o[0]) + (a[1] - o[1]) * (b[1] - o[1]);
}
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
      const ExactPoint m = midpoint(p, q);  // driver of the Voronoi edge e = V(l)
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
          add_triangles(p, q, m, c);  // z(l) ∈ rel int e: l is Gabriel, stop at the saddle
        } else if (reach > length) {
          add_triangles(p, q, c2, c);  // all of e flows into c; continue at c′
          inflow_vertex(*across);
        } else {
          // z(l) = c′: the saddle of l lies on the boundary of V(l) (Assumption 2.2). e still
          // flows into c, and the walk stops at z(l), where v = 0.
          out.degeneracies.push_back("Assumption 2.2: the saddle of a Delaunay edge is a Voronoi vertex");
          add_triangles(p, q, m, c);
        }
      } else {
        // Hull edge: e is the ray from c away from the triangle (beyond l). z(l) is on it iff
        // c lies on t[skip]'s side of l, i.e. the triangle does not have l as its obtuse side.
        const ExactPoint o = sites.exact_point(t[skip]);
        const Rational side_c = cross(p, q, c), side_o = cross(p, q, o);
        if (side_c * side_o > 0) add_triangles(p, q, m, c);
        else if (side_c == 0) out.degeneracies.push_back("Assumption 2.2: a circumcenter on a hull edge");
      }
    }
  }

  void add_triangles(const ExactPoint& p, const ExactPoint& q, const ExactPoint& end, const ExactPoint& c) {
    out.triangles.push_back({p, end, c});
    out.triangles.push_back({q, end, c});
  }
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
  if (sites.dimension() != 2 || sites.weighted())
    throw std::invalid_argument("stable_manifold_2: unweighted planar sites only");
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
    if (critical.dimension() == 1) {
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
  switch (critical.dimension()) {
    case 0: out.points.push_back(sites.exact_point(critical[0])); break;
    case 1: out.segments.push_back({sites.exact_point(critical[0]), sites.exact_point(critical[1])}); break;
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
