// CGAL triangulations → flat cells and neighbours (kept apart: this is the slow-to-compile unit).
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/triangulations.h"

#include <stdexcept>
#include <type_traits>

namespace flowcert::detail {

namespace {

template <class Tr, class K, bool Weighted, int N>
FlatTriangulation build(const PointSet& sites) {
  using Point = typename Tr::Point;
  const std::vector<Point> points = triangulation::cgal_points<K, Weighted, N>(sites);
  std::vector<std::pair<Point, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) input.emplace_back(points[i], i);
  Tr tr;
  tr.insert(input.begin(), input.end());
  if (tr.dimension() < N) {
    if constexpr (N == 2)
      throw std::invalid_argument(Weighted ? "the non-hidden sites do not span the plane"
                                           : "the sites do not span the plane (all collinear)");
    else
      throw std::invalid_argument(Weighted ? "the non-hidden sites do not span space"
                                           : "the sites do not span space (all coplanar)");
  }
  FlatTriangulation flat;
  std::vector<bool> present(sites.size(), false);
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) present[v->info()] = true;
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (!present[i]) flat.hidden.emplace_back(i);

  // Number the cells: finite ones first (in CGAL's order), then the infinite ones.
  auto all_cells = [&](auto&& visit) {
    if constexpr (N == 2) {
      for (auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f) visit(f);
    } else {
      for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c) visit(c);
    }
  };
  std::uint32_t finite_count = 0;
  all_cells([&](auto c) {
    if (!tr.is_infinite(c)) ++finite_count;
  });
  std::uint32_t next_finite = 0, next_infinite = finite_count;
  all_cells([&](auto c) { c->info() = tr.is_infinite(c) ? next_infinite++ : next_finite++; });
  flat.finite.resize(finite_count);
  flat.infinite.resize(next_infinite - finite_count);
  flat.neighbours.resize(next_infinite);
  all_cells([&](auto c) {
    DelaunayComplex::Cell ids, across;
    ids.fill(DelaunayComplex::kInfinite);
    across.fill(DelaunayComplex::kInfinite);
    for (int i = 0; i <= N; ++i) {
      ids[i] = tr.is_infinite(c->vertex(i)) ? DelaunayComplex::kInfinite : c->vertex(i)->info();
      across[i] = c->neighbor(i)->info();
    }
    const std::uint32_t index = c->info();
    (index < finite_count ? flat.finite[index] : flat.infinite[index - finite_count]) = ids;
    flat.neighbours[index] = across;
  });
  return flat;
}

}  // namespace

FlatTriangulation triangulate(const PointSet& sites) {
  return triangulation::with_kernel_of(sites, [&](auto choice) {
    using K = typename decltype(choice)::Kernel;
    constexpr bool weighted = decltype(choice)::weighted;
    if (sites.dimension() == 2)
      return build<std::conditional_t<weighted, triangulation::Regular2<K>, triangulation::Delaunay2<K>>, K, weighted, 2>(sites);
    return build<std::conditional_t<weighted, triangulation::Regular3<K>, triangulation::Delaunay3<K>>, K, weighted, 3>(sites);
  });
}

}  // namespace flowcert::detail
