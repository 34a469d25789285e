// Critical points in space: CGAL Delaunay_triangulation_3 / Regular_triangulation_3.
#include "algorithms/critical_classify.h"
#include "kernel/triangulations.h"

#include <stdexcept>

namespace flowcert::detail {

namespace {

template <class Tr>
std::vector<SiteId> cell_sites(const Tr& tr, typename Tr::Cell_handle c) {
  std::vector<SiteId> ids;
  for (int i = 0; i < 4; ++i)
    if (!tr.is_infinite(c->vertex(i))) ids.emplace_back(c->vertex(i)->info());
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
    typename K::Point_3 p(triangulation::coordinate<K>(sites, s, 0),
                          triangulation::coordinate<K>(sites, s, 1),
                          triangulation::coordinate<K>(sites, s, 2));
    if constexpr (Weighted)
      input.emplace_back(Point(p, triangulation::weight<K>(sites, s)), i);
    else
      input.emplace_back(p, i);
  }
  Tr tr(input.begin(), input.end());
  if (tr.dimension() < 3)
    throw std::invalid_argument(Weighted ? "the non-hidden sites do not span space"
                                         : "the sites do not span space (all coplanar)");

  timer.lap("triangulation");
  out.dimension = 3;
  out.points = sites.size();
  out.weighted = Weighted;
  out.arithmetic = sites.mode();
  out.critical_counts.assign(4, 0);
  out.delaunay_simplices.assign(4, 0);
  const Kernel kernel(sites, options.evaluation);
  CriticalCollector collect(kernel, out);

  // Index 0.
  std::vector<bool> present(sites.size(), false);
  std::vector<SiteId> link;
  std::vector<typename Tr::Vertex_handle> neighbours;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
    present[v->info()] = true;
    link.clear();
    if constexpr (Weighted) {
      neighbours.clear();
      tr.finite_adjacent_vertices(v, std::back_inserter(neighbours));
      for (auto w : neighbours) link.emplace_back(w->info());
    }
    collect.classify(Simplex{SiteId(v->info())}, link, true);
  }
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (!present[i]) out.hidden_sites.emplace_back(i);
  timer.lap("index 0");

  // Index 1: V(e) is bounded by the bisectors with the vertices of the ring around e.
  // The ring is visited lazily, so a non-Gabriel edge stops at its first conflicting site.
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    const auto a = e->first->vertex(e->second), b = e->first->vertex(e->third);
    const Simplex edge{SiteId(a->info()), SiteId(b->info())};
    collect.classify_streaming(
        edge,
        [&](auto&& visit) {
          auto cell = tr.incident_cells(*e), done = cell;
          typename Tr::Vertex_handle previous;
          do {
            for (int i = 0; i < 4; ++i) {
              const auto w = cell->vertex(i);
              if (w == a || w == b || w == previous || tr.is_infinite(w)) continue;
              if (!visit(SiteId(w->info()))) return;
              previous = w;
            }
          } while (++cell != done);
        },
        !Weighted);
  }
  timer.lap("index 1");

  // Index 2: V(t) is bounded by the bisectors with the two opposite vertices.
  for (auto f = tr.finite_facets_begin(); f != tr.finite_facets_end(); ++f) {
    const auto c = f->first;
    const int i = f->second;
    std::vector<SiteId> ids;
    for (int j = 0; j < 4; ++j)
      if (j != i) ids.emplace_back(c->vertex(j)->info());
    link.clear();
    if (!tr.is_infinite(c->vertex(i))) link.emplace_back(c->vertex(i)->info());
    const auto mirror = tr.mirror_vertex(c, i);
    if (!tr.is_infinite(mirror)) link.emplace_back(mirror->info());
    collect.classify(Simplex(ids), link);
  }

  timer.lap("index 2");

  // Index 3: V(σ) is the Voronoi vertex itself.
  const std::vector<SiteId> no_link;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    collect.classify(Simplex{SiteId(c->vertex(0)->info()), SiteId(c->vertex(1)->info()),
                             SiteId(c->vertex(2)->info()), SiteId(c->vertex(3)->info())},
                     no_link);
  timer.lap("index 3");

  // Assumption 1.3: adjacent cells sharing their circumsphere, coplanar hull facets.
  CosphericalGroups cospherical, coplanar_hull;
  for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c) {
    const bool finite = !tr.is_infinite(c);
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if (&*n < &*c) continue;  // each adjacency once
      const auto mirror = tr.mirror_vertex(c, i);
      if (finite && !tr.is_infinite(n)) {
        CGAL::Bounded_side side;
        if constexpr (Weighted)
          side = tr.side_of_power_sphere(c, mirror->point());
        else
          side = tr.side_of_sphere(c, mirror->point());
        if (side == CGAL::ON_BOUNDARY) cospherical.add_pair(cell_sites(tr, c), cell_sites(tr, n));
      } else if (!finite && tr.is_infinite(n) && !tr.is_infinite(c->vertex(i)) &&
                 !tr.is_infinite(mirror)) {
        // Two hull facets sharing an edge: coplanar hull sites (a sphere through infinity).
        const std::vector<SiteId> facet = cell_sites(tr, c);
        const auto& p = c->vertex(i)->point();
        std::vector<typename Tr::Vertex_handle> others;
        for (int j = 0; j < 4; ++j)
          if (j != i && !tr.is_infinite(c->vertex(j))) others.push_back(c->vertex(j));
        if (others.size() == 2 &&
            CGAL::orientation(triangulation::bare<Weighted>(p), triangulation::bare<Weighted>(others[0]->point()),
                              triangulation::bare<Weighted>(others[1]->point()),
                              triangulation::bare<Weighted>(mirror->point())) == CGAL::COPLANAR)
          coplanar_hull.add_pair(facet, cell_sites(tr, n));
      }
    }
  }
  cospherical.report(out, Weighted ? "sites with a common orthogonal sphere (a non-simplicial regular cell)"
                                   : "cospherical sites on an empty sphere (a non-simplicial Delaunay cell)");
  coplanar_hull.report(out, "coplanar sites on the convex hull (a sphere through infinity)");
  timer.lap("assumption 1.3");
  finish_analysis(kernel, out);
  return out;
}

}  // namespace

CriticalAnalysis find_critical_points_3(const PointSet& sites, const CriticalOptions& options) {
  using namespace triangulation;
  const bool exact = sites.mode() == ArithmeticMode::ExactRational;
  if (sites.weighted())
    return exact ? analyse<Regular3<ExactKernel>, ExactKernel, true>(sites, options)
                 : analyse<Regular3<DoubleKernel>, DoubleKernel, true>(sites, options);
  return exact ? analyse<Delaunay3<ExactKernel>, ExactKernel, false>(sites, options)
               : analyse<Delaunay3<DoubleKernel>, DoubleKernel, false>(sites, options);
}

}  // namespace flowcert::detail
