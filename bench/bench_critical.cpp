// bench_critical: the full exact critical-point analysis against CGAL's own Delaunay
// triangulation of the same points, in the same process (issue [kernel] item 6).
//
//   bench_critical [N ...]     default: 100000 1000000
// For each N and each input (torus R = 2, r = 0.7; uniform in a cube) it prints the baseline
// time (Delaunay_triangulation_3 construction alone), the analysis time (construction
// included), their ratio, the per-phase split, the filter-failure rate and peak memory.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "bench/bench_clock.h"
#include "bench/bench_delaunay_baseline.h"
#include "bench/bench_filter.h"
#include "flowcert/kernel/triangulations.h"

#include <time.h>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

namespace {

void run(const std::string& name, const PointSet& sites) {
  const double baseline = flowcert::bench::delaunay_3_seconds(sites);
  const double memory_after_baseline = peak_memory_mib();
  const double start = cpu_seconds();
  const CriticalAnalysis analysis = find_critical_points(sites);
  const double full = cpu_seconds() - start;
  std::printf("%-6s N=%-8zu  CGAL Delaunay_3: %7.3f s   critical (incl. construction): %7.3f s   ratio %.2f   (CPU time)\n",
              name.c_str(), sites.size(), baseline, full, full / baseline);
  std::printf("       phases (CPU):");
  for (const auto& [phase, seconds] : analysis.phase_seconds) std::printf("  %s %.3f s", phase.c_str(), seconds);
  std::printf("\n       counts c0..c3 =");
  for (auto c : analysis.critical_counts) std::printf(" %llu", static_cast<unsigned long long>(c));
  std::printf("  simplices examined:");
  for (auto c : analysis.delaunay_simplices) std::printf(" %llu", static_cast<unsigned long long>(c));
  std::printf("  euler_sum %lld  general_position %s\n", analysis.euler_sum(),
              analysis.general_position() ? "true" : "false");
  std::printf("       filter: %llu evaluations, %llu past the semi-static stage, %llu exact fallbacks (rate %.2e)   peak RSS: %.0f MiB after baseline, %.0f MiB after analysis\n",
              static_cast<unsigned long long>(analysis.filter.evaluations),
              static_cast<unsigned long long>(analysis.filter.semi_static_misses),
              static_cast<unsigned long long>(analysis.filter.failures), analysis.filter.failure_rate(),
              memory_after_baseline, peak_memory_mib());
  flowcert::bench::print_filter_stats("critical classification", analysis.filter);
  // The same analysis with the classification passes on two workers (CriticalOptions::threads),
  // wall-clock; the result must be the sequential one, to the order of its lists.
  CriticalOptions parallel;
  parallel.threads = 2;
  const double wall_start = flowcert::bench::wall_seconds();
  const DelaunayComplex complex(sites);
  const double construction = flowcert::bench::wall_seconds() - wall_start;
  const CriticalAnalysis two = find_critical_points(sites, complex, parallel);
  const double wall = flowcert::bench::wall_seconds() - wall_start;
  const bool same = two.critical == analysis.critical && two.critical_counts == analysis.critical_counts &&
                    two.degeneracies.size() == analysis.degeneracies.size() &&
                    two.delaunay_simplices == analysis.delaunay_simplices;
  std::printf("       2 threads (wall): %.3f s = complex %.3f s + classification %.3f s; ratio to the sequential "
              "Delaunay_3 %.2f; same result: %s\n",
              wall, construction, wall - construction, wall / baseline, same ? "yes" : "NO");
  if (!same) std::abort();
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(flowcert::bench::count_argument(argv[i], "bench_critical [N ...]"));
  if (sizes.empty()) sizes = {100000, 1000000};
  for (std::size_t n : sizes) {
    run("torus", random_torus_points(n, 2.0, 0.7, 7));
    run("cube", random_cube_points(n, 3, 7));
  }
  return 0;
}
