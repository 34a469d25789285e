// bench_stable: all stable manifolds of a torus sample in R³ by Inflow (exact), against CGAL's
// Delaunay triangulation of the same points in the same process (issue [flow] item 8).
//
//   bench_stable [N]     N points of torus:R=2,r=0.7, uniform by area (default 100000)
//
// Work measured: the critical points (exact, flowcert's triangulation adaptor included), then
// Sm(c) for every critical point of index 1, 2 and 3 (index 0 is the site itself), without the
// pieces' bounding planes (those serve point location, which the bench does not do). Baseline:
// CGAL's Delaunay_triangulation_3 with the double kernel of the same points. CPU seconds of this
// thread (bench/bench_clock.h), and the peak resident memory of the process.
#include "algorithms/critical_points.h"
#include "algorithms/delaunay_complex.h"
#include "algorithms/stable_manifold_3.h"
#include "bench/bench_clock.h"
#include "kernel/filtered_geometry_3.h"
#include "kernel/triangulations.h"
#include "proofs/surfaces/samplers.h"
#include "proofs/surfaces/surface.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? flowcert::bench::count_argument(argv[1], "bench_stable [N]") : 100000;
  const auto torus = surfaces::make_surface("torus:R=2,r=0.7");
  const std::vector<surfaces::SamplePoint> sample = surfaces::sample_uniform(*torus, n, 1);
  PointSet sites(3, false, ArithmeticMode::DoubleInput);
  for (const auto& p : sample) sites.add_double({p[0], p[1], p[2]}, 0.0);
  std::printf("bench_stable: %zu points of torus:R=2,r=0.7 (uniform by area, seed 1)\n", sites.size());

  using K = triangulation::DoubleKernel;
  double t = cpu_seconds();
  {
    std::vector<std::pair<K::Point_3, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_3(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2)), i);
    triangulation::Delaunay3<K> tr(points.begin(), points.end());
    if (tr.number_of_vertices() != sites.size()) std::abort();
  }
  const double t_delaunay = cpu_seconds() - t;
  std::printf("  CGAL Delaunay_triangulation_3 (double kernel): %.3f s CPU\n", t_delaunay);

  t = cpu_seconds();
  const CriticalAnalysis critical = find_critical_points(sites);
  const DelaunayComplex complex(sites);
  const Kernel kernel(sites);
  const double t_critical = cpu_seconds() - t;
  std::printf("  critical points (exact) + Delaunay complex: %.3f s CPU; c = %llu %llu %llu %llu; %zu degeneracies\n", t_critical,
              static_cast<unsigned long long>(critical.critical_counts[0]), static_cast<unsigned long long>(critical.critical_counts[1]),
              static_cast<unsigned long long>(critical.critical_counts[2]), static_cast<unsigned long long>(critical.critical_counts[3]),
              critical.degeneracies.size());

  std::size_t manifolds[4] = {0, 0, 0, 0}, pieces[4] = {0, 0, 0, 0}, events = 0, patch_violations = 0, failures = 0;
  double seconds[4] = {0, 0, 0, 0};
  InflowOptions options;  // Inflow alone: no point location follows, so no bounding planes
  options.containment_planes = false;
  for (const Simplex& s : critical.critical) {
    const int k = s.dimension();
    if (k == 0) continue;
    const double t0 = cpu_seconds();
    try {
      const StableManifold3 sm = stable_manifold_3(kernel, complex, s, options);
      pieces[k] += sm.pieces.size();
      events += sm.degeneracies.size();
      patch_violations += sm.patch_violations.size();
    } catch (const std::exception& e) {
      ++failures;
      if (failures <= 3) std::printf("  error: %s\n", e.what());
    }
    seconds[k] += cpu_seconds() - t0;
    ++manifolds[k];
  }
  const double t_stable = seconds[1] + seconds[2] + seconds[3];
  for (int k = 1; k <= 3; ++k)
    std::printf("  index %d: %zu stable manifolds, %zu exact pieces, %.3f s CPU\n", k, manifolds[k], pieces[k], seconds[k]);
  std::printf("  all stable manifolds: %.3f s CPU; ratio to the Delaunay construction %.2f (with the critical points %.2f)\n",
              t_stable, t_stable / t_delaunay, (t_stable + t_critical) / t_delaunay);
  std::printf("  Inflow general-position events %zu, patch-triangle violations %zu, failures %zu\n", events, patch_violations, failures);
  const FilterStats& filter = geometry_3_filter_stats();
  std::printf("  Inflow's filtered signs: %llu, exact fallbacks %llu (%.2f%%)\n", static_cast<unsigned long long>(filter.evaluations),
              static_cast<unsigned long long>(filter.failures), 100.0 * filter.failure_rate());
  std::printf("  peak memory %.1f MiB\n", peak_memory_mib());
  return failures == 0 ? 0 : 1;
}
