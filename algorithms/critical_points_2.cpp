// Critical points in the plane: CGAL Delaunay_triangulation_2 / Regular_triangulation_2.
#include "algorithms/critical_classify.h"
#include "kernel/triangulations.h"

#include <stdexcept>

namespace flowcert::detail {

namespace {

template <class Tr>
std::vector<SiteId> face_sites(const Tr& tr, typename Tr::Face_handle f) {
  std::vector<SiteId> ids;
  for (int i = 0; i < 3; ++i)
    if (!tr.is_infinite(f->vertex(i))) ids.emplace_back(f->vertex(i)->info());
  return ids;
}

template <class Tr, class K, bool Weighted>
CriticalAnalysis analyse(const PointSet& sites, const CriticalOptions& options) {
  using Point = typename Tr::Point;
  CriticalAnalysis out;
  PhaseTimer timer(out);
  std::vector<std::pair<Point, std::uint32_t>> input;
  input.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const SiteId s(i);
    typename K::Point_2 p(triangulation::coordinate<K>(sites, s, 0),
                          triangulation::coordinate<K>(sites, s, 1));
    if constexpr (Weighted)
      input.emplace_back(Point(p, triangulation::weight<K>(sites, s)), i);
    else
      input.emplace_back(p, i);
  }
  Tr tr;
  tr.insert(input.begin(), input.end());
  if (tr.dimension() < 2)
    throw std::invalid_argument(Weighted ? "the non-hidden sites do not span the plane"
                                         : "the sites do not span the plane (all collinear)");

  timer.lap("triangulation");
  out.dimension = 2;
  out.points = sites.size();
  out.weighted = Weighted;
  out.arithmetic = sites.mode();
  out.critical_counts.assign(3, 0);
  out.delaunay_simplices.assign(3, 0);
  const Kernel kernel(sites, options.evaluation);
  CriticalCollector collect(kernel, out);

  // Index 0: a site in its own cell. Unweighted always (no duplicates); weighted: its point
  // must not be in conflict with any neighbour's power.
  std::vector<bool> present(sites.size(), false);
  std::vector<SiteId> link;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
    present[v->info()] = true;
    link.clear();
    if constexpr (Weighted) {
      auto c = tr.incident_vertices(v), done = c;
      do {
        if (!tr.is_infinite(c)) link.emplace_back(c->info());
      } while (++c != done);
    }
    collect.classify(Simplex{SiteId(v->info())}, link, true);
  }
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (!present[i]) out.hidden_sites.emplace_back(i);
  timer.lap("index 0");

  // Index 1: edges; V(e) is bounded by the bisectors with the two opposite vertices.
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const Simplex edge{SiteId(f->vertex(tr.cw(i))->info()), SiteId(f->vertex(tr.ccw(i))->info())};
    link.clear();
    if (!tr.is_infinite(f->vertex(i))) link.emplace_back(f->vertex(i)->info());
    const auto g = f->neighbor(i);
    const auto opposite = g->vertex(tr.mirror_index(f, i));
    if (!tr.is_infinite(opposite)) link.emplace_back(opposite->info());
    // Unweighted: the midpoint is always inside the edge.
    collect.classify_streaming(
        edge,
        [&](auto&& visit) {
          for (SiteId p : link)
            if (!visit(p)) return;
          // Weighted: a site collinear with the edge (on a hull side or inside, as when a site's
          // power cell has empty interior) shares no triangle with it yet can lie on its
          // orthogonal circle (fuzz regressions collinear_*_site_on_orthogonal_circle). The
          // nearest such site along the line is a neighbour of an endpoint, so the neighbours of
          // both endpoints are tested too — lazily, only once the link found no conflict.
          if constexpr (Weighted) {
            for (const auto endpoint : {f->vertex(tr.cw(i)), f->vertex(tr.ccw(i))}) {
              auto c = tr.incident_vertices(endpoint), done = c;
              do {
                if (!tr.is_infinite(c) && !visit(SiteId(c->info()))) return;
              } while (++c != done);
            }
          }
        },
        !Weighted);
  }

  timer.lap("index 1");

  // Index 2: triangles; V(σ) is the Voronoi vertex itself. The link is the mirror vertices of
  // the finite neighbours: one on the circumcircle (a cocircular neighbour) is an Assumption 2.2
  // witness. Each triangle of a non-simplicial Delaunay cell (≥ 4 sites on one empty circle) has
  // an inner edge, so such a mirror exists.
  CosphericalGroups cocircular, collinear_hull;
  for (auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f) {
    if (!tr.is_infinite(f)) {
      link.clear();
      for (int i = 0; i < 3; ++i)
        if (!tr.is_infinite(f->neighbor(i))) link.emplace_back(f->neighbor(i)->vertex(tr.mirror_index(f, i))->info());
      collect.classify(Simplex{SiteId(f->vertex(0)->info()), SiteId(f->vertex(1)->info()),
                               SiteId(f->vertex(2)->info())},
                       link);
    }
    // Assumption 1.3: each adjacency once (by address order).
    for (int i = 0; i < 3; ++i) {
      const auto g = f->neighbor(i);
      if (&*g < &*f) continue;
      const auto mirror = g->vertex(tr.mirror_index(f, i));
      if (!tr.is_infinite(f) && !tr.is_infinite(g)) {
        CGAL::Oriented_side side;
        if constexpr (Weighted)
          side = tr.power_test(f, mirror->point());
        else
          side = tr.side_of_oriented_circle(f, mirror->point());
        if (side == CGAL::ON_ORIENTED_BOUNDARY)
          cocircular.add_pair(face_sites(tr, f), face_sites(tr, g));
      } else if (tr.is_infinite(f) && tr.is_infinite(g) && !tr.is_infinite(f->vertex(i)) &&
                 !tr.is_infinite(mirror)) {
        // Two hull edges: collinear hull sites (a circle through infinity).
        // f = (∞, a, b) and g = (∞, b, c) with a = f->vertex(i), c = the mirror vertex.
        const int inf = f->index(tr.infinite_vertex());
        const auto a = f->vertex(i), b = f->vertex(3 - inf - i);
        if (CGAL::orientation(triangulation::bare<Weighted>(a->point()), triangulation::bare<Weighted>(b->point()),
                              triangulation::bare<Weighted>(mirror->point())) == CGAL::COLLINEAR)
          collinear_hull.add_pair(face_sites(tr, f), face_sites(tr, g));
      }
    }
  }
  cocircular.report(out, Weighted ? "sites with a common orthogonal circle (a non-simplicial regular cell)"
                                  : "cocircular sites on an empty circle (a non-simplicial Delaunay cell)");
  collinear_hull.report(out, "collinear sites on the convex hull (a circle through infinity)");
  timer.lap("index 2 + assumption 1.3");
  finish_analysis(kernel, out);
  return out;
}

}  // namespace

CriticalAnalysis find_critical_points_2(const PointSet& sites, const CriticalOptions& options) {
  using namespace triangulation;
  const bool exact = sites.mode() == ArithmeticMode::ExactRational;
  if (sites.weighted())
    return exact ? analyse<Regular2<ExactKernel>, ExactKernel, true>(sites, options)
                 : analyse<Regular2<DoubleKernel>, DoubleKernel, true>(sites, options);
  return exact ? analyse<Delaunay2<ExactKernel>, ExactKernel, false>(sites, options)
               : analyse<Delaunay2<DoubleKernel>, DoubleKernel, false>(sites, options);
}

}  // namespace flowcert::detail
