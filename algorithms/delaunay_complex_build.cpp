// CGAL triangulations → flat cells (kept apart: this is the slow-to-compile unit).
#include "algorithms/delaunay_complex.h"
#include "kernel/triangulations.h"

#include <stdexcept>

namespace flowcert::detail {

namespace {

template <class Tr, class K, bool Weighted, int N>
void build(const PointSet& sites, std::vector<DelaunayComplex::Cell>& cells, std::vector<SiteId>& hidden) {
  using Point = typename Tr::Point;
  std::vector<std::pair<Point, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const SiteId s(i);
    auto bare = [&] {
      if constexpr (N == 2)
        return typename K::Point_2(triangulation::coordinate<K>(sites, s, 0), triangulation::coordinate<K>(sites, s, 1));
      else
        return typename K::Point_3(triangulation::coordinate<K>(sites, s, 0), triangulation::coordinate<K>(sites, s, 1),
                                   triangulation::coordinate<K>(sites, s, 2));
    }();
    if constexpr (Weighted)
      input.emplace_back(Point(bare, triangulation::weight<K>(sites, s)), i);
    else
      input.emplace_back(bare, i);
  }
  Tr tr;
  tr.insert(input.begin(), input.end());
  if (tr.dimension() < N) throw std::invalid_argument("the non-hidden sites do not span R^" + std::to_string(N));
  std::vector<bool> present(sites.size(), false);
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) present[v->info()] = true;
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (!present[i]) hidden.emplace_back(i);
  auto add = [&](auto handle) {
    DelaunayComplex::Cell c;
    c.fill(DelaunayComplex::kInfinite);
    for (int i = 0; i <= N; ++i) c[i] = handle->vertex(i)->info();
    cells.push_back(c);
  };
  if constexpr (N == 2) {
    for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) add(f);
  } else {
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) add(c);
  }
}

}  // namespace

void triangulate_2(const PointSet& sites, std::vector<DelaunayComplex::Cell>& cells, std::vector<SiteId>& hidden) {
  using namespace triangulation;
  const bool exact = sites.mode() == ArithmeticMode::ExactRational;
  if (sites.weighted())
    exact ? build<Regular2<ExactKernel>, ExactKernel, true, 2>(sites, cells, hidden)
          : build<Regular2<DoubleKernel>, DoubleKernel, true, 2>(sites, cells, hidden);
  else
    exact ? build<Delaunay2<ExactKernel>, ExactKernel, false, 2>(sites, cells, hidden)
          : build<Delaunay2<DoubleKernel>, DoubleKernel, false, 2>(sites, cells, hidden);
}

void triangulate_3(const PointSet& sites, std::vector<DelaunayComplex::Cell>& cells, std::vector<SiteId>& hidden) {
  using namespace triangulation;
  const bool exact = sites.mode() == ArithmeticMode::ExactRational;
  if (sites.weighted())
    exact ? build<Regular3<ExactKernel>, ExactKernel, true, 3>(sites, cells, hidden)
          : build<Regular3<DoubleKernel>, DoubleKernel, true, 3>(sites, cells, hidden);
  else
    exact ? build<Delaunay3<ExactKernel>, ExactKernel, false, 3>(sites, cells, hidden)
          : build<Delaunay3<DoubleKernel>, DoubleKernel, false, 3>(sites, cells, hidden);
}

}  // namespace flowcert::detail
