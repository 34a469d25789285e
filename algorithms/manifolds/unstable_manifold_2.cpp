#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"

#include "flowcert/algorithms/delaunay/power_cells_2.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace flowcert {

using planar::clip_polygon;
using planar::clip_to_cell;
using planar::cross;
using planar::dot;
using planar::power_difference;

namespace {

void note(std::vector<std::string>& list, const std::string& what) {
  if (std::find(list.begin(), list.end(), what) == list.end()) list.push_back(what);
}

ExactPoint plus(const ExactPoint& a, const Rational& t, const ExactPoint& a_minus) {  // a + t (a − a_minus)
  return {a[0] + t * (a[0] - a_minus[0]), a[1] + t * (a[1] - a_minus[1])};
}

bool on_segment(const ExactPoint& a, const ExactPoint& b, const ExactPoint& x) {
  return cross(a, b, x) == 0 && dot(x, a, b) <= 0;
}

}  // namespace

PlanarOutflow::PlanarOutflow(const Kernel& kernel, const DelaunayComplex& complex) : kernel_(kernel), complex_(complex) {
  const PointSet& sites = kernel.sites();
  if (sites.dimension() != 2) throw std::invalid_argument("PlanarOutflow: planar sites only");
  bool first = true;
  auto add = [&](const ExactPoint& x) {
    for (int a = 0; a < 2; ++a) {
      if (first || x[a] < lo_[a]) lo_[a] = x[a];
      if (first || x[a] > hi_[a]) hi_[a] = x[a];
    }
    first = false;
  };
  for (std::uint32_t i = 0; i < sites.size(); ++i) add(sites.exact_point(SiteId(i)));
  for (const DelaunayComplex::Cell& c : complex.finite_cells())
    add(kernel.weighted_circumcenter(Simplex{SiteId(c[0]), SiteId(c[1]), SiteId(c[2])}));
  const Rational margin = std::max(hi_[0] - lo_[0], hi_[1] - lo_[1]) + 1;
  for (int a = 0; a < 2; ++a) lo_[a] -= margin, hi_[a] += margin;
}

/// One Outflow run: the regions, segments and traced vertices of Um(c).
struct PlanarOutflow::Sweep {
  const PlanarOutflow& outflow;
  PlanarUnstableManifold& out;
  std::set<ExactPoint> traced;
  std::size_t regions = 0;

  const PointSet& sites() const { return outflow.kernel_.sites(); }

  std::vector<ExactPoint> box_polygon() const {
    const auto &lo = outflow.lo_, &hi = outflow.hi_;
    return {{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}};
  }
  std::vector<ExactPoint> clip_to_box(std::vector<ExactPoint> polygon) const {
    for (int a = 0; a < 2 && !polygon.empty(); ++a) {
      const Rational lo = outflow.lo_[a], hi = outflow.hi_[a];
      polygon = clip_polygon(polygon, [&](const ExactPoint& x) { return x[a] - hi; });
      polygon = clip_polygon(polygon, [&](const ExactPoint& x) { return lo - x[a]; });
    }
    return polygon;
  }
  bool on_box_side(const ExactPoint& u, const ExactPoint& v) const {
    for (int a = 0; a < 2; ++a)
      if ((u[a] == outflow.lo_[a] && v[a] == outflow.lo_[a]) || (u[a] == outflow.hi_[a] && v[a] == outflow.hi_[a]))
        return true;
    return false;
  }

  void trace(const ExactPoint& w) {
    if (!traced.insert(w).second) return;
    const FlowLine line = trace_flow(outflow.kernel_, outflow.complex_, w);
    PlanarFlowPath path;
    path.points.push_back(w);
    for (const FlowPiece& piece : line.pieces) {
      if (!piece.end.empty()) path.points.push_back(piece.end);
      else path.ray = ExactPoint{piece.start[0] - piece.driver[0], piece.start[1] - piece.driver[1]};
    }
    path.end = line.end;
    path.critical = line.critical;
    if (line.end == FlowEnd::Infinity) out.unbounded = true;
    if (line.end == FlowEnd::PieceLimit) note(out.degeneracies, "a traced flow line reached the piece limit");
    for (const std::string& d : line.degeneracies) note(out.degeneracies, d);
    out.lines.push_back(std::move(path));
  }

  /// The Voronoi vertices at the ends of V(qs) (one for a hull edge) and, for a hull edge, the
  /// direction of its ray (normal to qs, away from the third site).
  void edge_ends(SiteId q, SiteId s, std::vector<ExactPoint>& ends, std::optional<ExactPoint>& ray) const {
    const std::optional<std::vector<SiteId>> link = outflow.complex_.link({q, s});
    if (!link) return;
    const ExactPoint a = sites().exact_point(q), b = sites().exact_point(s);
    for (SiteId o : *link) ends.push_back(outflow.kernel_.weighted_circumcenter(Simplex{q, s, o}));
    if (link->size() == 1) {
      const ExactPoint o = sites().exact_point((*link)[0]);
      ExactPoint n{a[1] - b[1], b[0] - a[0]};
      if (sign_of(cross(a, b, {a[0] + n[0], a[1] + n[1]})) == sign_of(cross(a, b, o))) n = {-n[0], -n[1]};
      ray = n;
    }
  }

  /// [u, v] ⊂ V(qs) with the flow tangential: it runs along V(qs) away from z(qs) to the edge's
  /// ends, which are traced on.
  void flow_along(SiteId q, SiteId s, const ExactPoint& z, const ExactPoint& u, const ExactPoint& v) {
    out.segments.push_back({u, v});
    std::vector<ExactPoint> ends;
    std::optional<ExactPoint> ray;
    edge_ends(q, s, ends, ray);
    for (const ExactPoint& w : ends) {
      if (w == z) {
        note(out.degeneracies, "Assumption 2.2: the saddle of a Delaunay edge is a Voronoi vertex");
        continue;
      }
      const Rational du = dot(z, u, w), dv = dot(z, v, w);  // ⟨x − z, w − z⟩: x on w's side of z
      if (du <= 0 && dv <= 0) continue;
      out.segments.push_back({du >= dv ? u : v, w});
      trace(w);
    }
    if (ray) {
      const ExactPoint far{z[0] + (*ray)[0], z[1] + (*ray)[1]};
      if (dot(z, u, far) > 0 || dot(z, v, far) > 0) out.unbounded = true;
    }
  }

  /// The side [u, v] of a region in V(q) on the edge V(qs): tangential, transversal into V(s), or
  /// (z(qs) beyond q) flowing into V(q), where no flow leaves.
  void exit_through(SiteId q, SiteId s, const ExactPoint& u, const ExactPoint& v) {
    const ExactPoint a = sites().exact_point(q), b = sites().exact_point(s);
    const ExactPoint z = outflow.kernel_.weighted_circumcenter(Simplex{q, s});
    const Rational along = dot(a, z, b), length = dot(a, b, b);  // z = q + (along/length)(s − q)
    if (along == 0 || along == length)
      note(out.degeneracies, "Assumption 2.2: the driver of a Voronoi edge is an end of its Delaunay edge");
    if (along < 0) return;
    if (along <= length) {
      flow_along(q, s, z, u, v);
      return;
    }
    // Transversal into V(s): the driver is s, points of V(qs) move by x − s into V(s) and on
    // radially from s: the region {s + t(y − s) : y ∈ [u, v], t ≥ 1} ∩ V(s), cut by the box.
    Rational reach = 0;
    for (const ExactPoint& y : {u, v})
      for (int k = 0; k < 2; ++k) {
        const Rational d = abs(y[k] - b[k]);
        if (d > 0 && (reach == 0 || d < reach)) reach = d;
      }
    const Rational span = std::max(outflow.hi_[0] - outflow.lo_[0], outflow.hi_[1] - outflow.lo_[1]);
    const Rational t = reach == 0 ? Rational(0) : 2 * span / reach + 1;
    std::vector<ExactPoint> cone{u, v, plus(v, t, b), plus(u, t, b)};
    ++out.transversal_sweeps;
    region(s, clip_to_cell(sites(), outflow.complex_, s, clip_to_box(cone)), q);
  }

  /// A convex region of Um in V(q) (entered from V(source), if any): kept, its exits followed,
  /// its Voronoi vertices traced.
  void region(SiteId q, const std::vector<ExactPoint>& polygon, std::optional<SiteId> source) {
    if (polygon.size() < 3) return;
    if (++regions > 100000) throw std::runtime_error("PlanarOutflow: more than 10^5 regions swept");
    out.regions.push_back(polygon);
    const std::optional<std::vector<SiteId>> link = outflow.complex_.link({q});
    if (!link) return;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const ExactPoint& u = polygon[i];
      const ExactPoint& v = polygon[(i + 1) % polygon.size()];
      if (on_box_side(u, v)) {
        out.unbounded = true;
        continue;
      }
      for (SiteId s : *link) {
        if (source && s == *source) continue;
        if (power_difference(sites(), q, s, u) == 0 && power_difference(sites(), q, s, v) == 0) exit_through(q, s, u, v);
      }
    }
    for (const ExactPoint& x : polygon) {
      std::size_t tight = 0;
      for (SiteId s : *link) tight += power_difference(sites(), q, s, x) == 0;
      if (tight >= 2) trace(x);  // a Voronoi vertex of V(q)
      if (tight > 2) note(out.degeneracies, "Assumption 1.3: four or more sites tight at a power vertex");
    }
  }
};

PlanarUnstableManifold PlanarOutflow::manifold(const Simplex& critical) const {
  PlanarUnstableManifold out;
  out.critical = critical;
  Sweep sweep{*this, out, {}, 0};
  const PointSet& sites = kernel_.sites();
  switch (critical.dimension()) {
    case 0: {
      const SiteId p = critical[0];
      if (p.value() >= sites.size()) throw std::invalid_argument("PlanarOutflow: no such site");
      out.location = sites.exact_point(p);
      const std::optional<std::vector<SiteId>> link = complex_.link({p});
      if (!link) throw std::invalid_argument("PlanarOutflow: a hidden site is no critical point");
      for (SiteId s : *link)
        if (power_difference(sites, p, s, out.location) >= 0)
          throw std::invalid_argument("PlanarOutflow: the site is not inside its power cell (no minimum)");
      sweep.region(p, clip_to_cell(sites, complex_, p, sweep.box_polygon()), std::nullopt);
      break;
    }
    case 1: {
      out.location = kernel_.weighted_circumcenter(critical);
      std::vector<ExactPoint> ends;
      std::optional<ExactPoint> ray;
      sweep.edge_ends(critical[0], critical[1], ends, ray);
      if (ends.empty()) throw std::invalid_argument("PlanarOutflow: not an edge of the triangulation");
      for (const ExactPoint& w : ends) {
        if (w == out.location) {
          note(out.degeneracies, "Assumption 2.2: the saddle of a Delaunay edge is a Voronoi vertex");
          continue;
        }
        out.segments.push_back({out.location, w});
        sweep.trace(w);
      }
      if (ray) out.unbounded = true;
      break;
    }
    case 2:
      out.location = kernel_.weighted_circumcenter(critical);
      break;
    default:
      throw std::invalid_argument("PlanarOutflow: not a planar simplex");
  }
  return out;
}

bool planar_unstable_contains(const PlanarUnstableManifold& um, const ExactPoint& x) {
  if (x == um.location) return true;
  for (const std::vector<ExactPoint>& r : um.regions) {
    bool negative = false, positive = false;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const CGAL::Sign s = sign_of(cross(r[i], r[(i + 1) % r.size()], x));
      negative |= s == CGAL::NEGATIVE, positive |= s == CGAL::POSITIVE;
    }
    if (!(negative && positive)) return true;
  }
  for (const auto& s : um.segments)
    if (on_segment(s[0], s[1], x)) return true;
  for (const PlanarFlowPath& line : um.lines) {
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i)
      if (on_segment(line.points[i], line.points[i + 1], x)) return true;
    if (line.ray) {
      const ExactPoint& last = line.points.back();
      const ExactPoint ahead{last[0] + (*line.ray)[0], last[1] + (*line.ray)[1]};
      if (cross(last, ahead, x) == 0 && dot(last, ahead, x) >= 0) return true;
    }
  }
  return false;
}

}  // namespace flowcert
