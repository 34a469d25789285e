// bench_stable: all stable manifolds of a torus sample in R³ by Inflow (exact), against CGAL's
// Delaunay triangulation of the same points in the same process (issue [flow] item 8).
//
//   bench_stable [N] [F]   N points of torus:R=2,r=0.7, uniform by area (default 100000); with a
//                          fraction F in (0, 1) (default 1: all), Sm(c) only for a seeded random
//                          F of the critical points of each index, and the all-manifold time
//                          estimated from them (mean per manifold times the count, with its
//                          standard error) — for sizes where computing every manifold takes hours.
//
// Work measured: the critical points (exact, flowcert's triangulation adaptor included), then
// Sm(c) for every critical point of index 1, 2 and 3 (index 0 is the site itself), without the
// pieces' bounding planes (those serve point location, which the bench does not do). Baseline:
// CGAL's Delaunay_triangulation_3 with the double kernel of the same points. CPU seconds of this
// thread (bench/bench_clock.h), and the peak resident memory of the process.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "bench/bench_clock.h"
#include "bench/bench_filter.h"
#include "flowcert/kernel/filtered_geometry_3.h"
#include "flowcert/kernel/triangulations.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

int main(int argc, char** argv) {
  const char* usage = "bench_stable [N] [FRACTION]";
  const std::size_t n = argc > 1 ? flowcert::bench::count_argument(argv[1], usage) : 100000;
  const double fraction = argc > 2 ? flowcert::bench::fraction_argument(argv[2], usage) : 1.0;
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
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  const double t_critical = cpu_seconds() - t;
  std::printf("  critical points (exact) + Delaunay complex: %.3f s CPU; c = %llu %llu %llu %llu; %zu degeneracies\n", t_critical,
              static_cast<unsigned long long>(critical.critical_counts[0]), static_cast<unsigned long long>(critical.critical_counts[1]),
              static_cast<unsigned long long>(critical.critical_counts[2]), static_cast<unsigned long long>(critical.critical_counts[3]),
              critical.degeneracies.size());

  // The critical points to compute: all of them, or a seeded random FRACTION of each index.
  std::vector<const Simplex*> by_index[4];
  for (const Simplex& s : critical.critical)
    if (s.dimension() > 0) by_index[s.dimension()].push_back(&s);
  std::mt19937_64 random(1);
  std::size_t counts[4] = {0, 0, 0, 0};
  for (int k = 1; k <= 3; ++k) {
    counts[k] = by_index[k].size();
    if (fraction >= 1.0) continue;
    std::shuffle(by_index[k].begin(), by_index[k].end(), random);
    by_index[k].resize(std::min(counts[k], static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(counts[k])))));
  }

  std::size_t manifolds[4] = {0, 0, 0, 0}, pieces[4] = {0, 0, 0, 0}, events = 0, patch_violations = 0, failures = 0;
  double seconds[4] = {0, 0, 0, 0}, squared_seconds[4] = {0, 0, 0, 0};
  InflowOptions options;  // Inflow alone: no point location follows, so no bounding planes
  options.containment_planes = false;
  for (int k = 1; k <= 3; ++k)
    for (const Simplex* s : by_index[k]) {
      const double t0 = cpu_seconds();
      try {
        const StableManifold3 sm = stable_manifold_3(kernel, complex, *s, options);
        pieces[k] += sm.pieces.size();
        events += sm.degeneracies.size();
        patch_violations += sm.patch_violations.size();
      } catch (const std::exception& e) {
        ++failures;
        if (failures <= 3) std::printf("  error: %s\n", e.what());
      }
      const double elapsed = cpu_seconds() - t0;
      seconds[k] += elapsed;
      squared_seconds[k] += elapsed * elapsed;
      ++manifolds[k];
    }
  if (fraction >= 1.0) {
    const double t_stable = seconds[1] + seconds[2] + seconds[3];
    for (int k = 1; k <= 3; ++k)
      std::printf("  index %d: %zu stable manifolds, %zu exact pieces, %.3f s CPU\n", k, manifolds[k], pieces[k], seconds[k]);
    std::printf("  all stable manifolds: %.3f s CPU; ratio to the Delaunay construction %.2f (with the critical points %.2f)\n",
                t_stable, t_stable / t_delaunay, (t_stable + t_critical) / t_delaunay);
  } else {
    // Sampling without replacement: the estimate of the total is count * mean, its standard error
    // count * s / sqrt(m) * sqrt(1 - m / count) (finite-population correction).
    double estimate = 0, variance = 0;
    for (int k = 1; k <= 3; ++k) {
      const double m = static_cast<double>(manifolds[k]), count = static_cast<double>(counts[k]);
      if (m == 0) continue;
      const double mean = seconds[k] / m;
      const double sample_variance = m > 1 ? (squared_seconds[k] - m * mean * mean) / (m - 1) : 0.0;
      const double total = count * mean;
      const double error = count * std::sqrt(std::max(0.0, sample_variance) / m * (1.0 - m / count));
      estimate += total;
      variance += error * error;
      std::printf("  index %d: %zu of %zu stable manifolds computed (random), %zu exact pieces, %.3f s CPU, %.4f s each; all %zu: "
                  "about %.1f s (standard error %.1f s), about %.0f exact pieces\n",
                  k, manifolds[k], counts[k], pieces[k], seconds[k], mean, counts[k], total, error,
                  count * static_cast<double>(pieces[k]) / m);
    }
    const double error = std::sqrt(variance);
    std::printf("  all stable manifolds, estimated from the sample: %.1f s CPU (standard error %.1f s); ratio to the Delaunay "
                "construction about %.0f (%.0f to %.0f at two standard errors)\n",
                estimate, error, estimate / t_delaunay, std::max(0.0, estimate - 2 * error) / t_delaunay,
                (estimate + 2 * error) / t_delaunay);
  }
  flowcert::bench::print_filter_stats("Inflow's 3D constructions", geometry_3_filter_stats());
  std::printf("  peak memory %.1f MiB\n", peak_memory_mib());
  return failures == 0 ? 0 : 1;
}
