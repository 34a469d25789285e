// The usual baseline of the benchmarks: CGAL's Delaunay_triangulation_3 (double kernel) of the
// sites' doubles, construction only (thread CPU seconds; building the input vector not counted).
#pragma once

#include "bench/bench_clock.h"
#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/triangulations.h"

#include <cstdlib>
#include <utility>
#include <vector>

namespace flowcert::bench {

inline double delaunay_3_seconds(const PointSet& sites) {
  using K = triangulation::DoubleKernel;
  std::vector<std::pair<K::Point_3, std::uint32_t>> points;
  points.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    points.emplace_back(K::Point_3(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2)), i);
  const double start = cpu_seconds();
  triangulation::Delaunay3<K> tr(points.begin(), points.end());
  const double elapsed = cpu_seconds() - start;
  if (tr.number_of_vertices() != sites.size()) std::abort();
  return elapsed;
}

}  // namespace flowcert::bench
