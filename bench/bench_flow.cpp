// bench_flow: exact flow lines and planar stable manifolds against CGAL's own Delaunay
// triangulation of the same points, in the same process (issue [flow] item 8).
//
//   bench_flow [N2 [N3 [TRACES]]]   defaults: 100000 (plane) 20000 (torus) 1000 (traces)
// Plane: N2 uniform points in a square — the stable manifolds of *all* maxima by Inflow, and
// TRACES exact flow lines from random start points. Torus (R = 2, r = 0.7): TRACES exact flow
// lines from points near the surface. Times are thread CPU seconds (robust on a shared machine),
// ratios are against CGAL's Delaunay_triangulation_2/3 construction of the same points.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "bench/bench_clock.h"
#include "bench/bench_filter.h"
#include "flowcert/kernel/triangulations.h"

#include <time.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

namespace {

double baseline_delaunay_seconds(const PointSet& sites) {
  using K = triangulation::DoubleKernel;
  const double start = cpu_seconds();
  if (sites.dimension() == 2) {
    std::vector<std::pair<K::Point_2, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_2(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1)), i);
    triangulation::Delaunay2<K> tr(points.begin(), points.end());
    if (tr.number_of_vertices() != sites.size()) std::abort();
  } else {
    std::vector<std::pair<K::Point_3, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_3(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2)), i);
    triangulation::Delaunay3<K> tr(points.begin(), points.end());
    if (tr.number_of_vertices() != sites.size()) std::abort();
  }
  return cpu_seconds() - start;
}

/// Exact start points: the sites moved by a fixed fraction towards a pseudo-random neighbour
/// direction (inside the hull, off every Voronoi face in practice).
std::vector<ExactPoint> start_points(const PointSet& sites, std::size_t count, double spread) {
  SampleRandom random(12345);
  std::vector<ExactPoint> out;
  for (std::size_t k = 0; k < count; ++k) {
    const SiteId s(static_cast<std::uint32_t>(random.next() % sites.size()));
    ExactPoint x = sites.exact_point(s);
    for (Rational& c : x) c += Rational(spread * (2 * random.uniform() - 1));
    out.push_back(x);
  }
  return out;
}

void trace_many(const char* name, const Kernel& kernel, const DelaunayComplex& complex,
                const std::vector<ExactPoint>& starts, double baseline) {
  std::size_t pieces = 0, at_critical = 0, at_infinity = 0;
  const double start = cpu_seconds();
  for (const ExactPoint& x : starts) {
    const FlowLine line = trace_flow(kernel, complex, x);
    pieces += line.pieces.size();
    at_critical += line.end == FlowEnd::CriticalPoint;
    at_infinity += line.end == FlowEnd::Infinity;
  }
  const double elapsed = cpu_seconds() - start;
  std::printf("  %s: %zu exact flow lines, %zu pieces (%.1f per line; %zu end at a critical point, %zu at infinity)\n"
              "    %.3f s CPU = %.2f ms/line, %.1f us/piece; ratio to the Delaunay construction %.2f\n",
              name, starts.size(), pieces, double(pieces) / double(starts.size()), at_critical, at_infinity, elapsed,
              1e3 * elapsed / double(starts.size()), 1e6 * elapsed / double(pieces ? pieces : 1), elapsed / baseline);
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "bench_flow [N_PLANE [N_SPACE [TRACES]]]";
  const std::size_t n2 = argc > 1 ? flowcert::bench::count_argument(argv[1], usage) : 100000;
  const std::size_t n3 = argc > 2 ? flowcert::bench::count_argument(argv[2], usage) : 20000;
  const std::size_t traces = argc > 3 ? flowcert::bench::count_argument(argv[3], usage) : 1000;

  {  // the plane
    const PointSet sites = random_cube_points(n2, 2, 7);
    const double baseline = baseline_delaunay_seconds(sites);
    const double t0 = cpu_seconds();
    SiteAnalysis pipeline(sites);
    const Kernel& kernel = pipeline.kernel();
    const DelaunayComplex& complex = pipeline.complex();
    const CriticalAnalysis& analysis = pipeline.critical();
    const double setup = cpu_seconds() - t0;
    std::printf("plane N=%zu: CGAL Delaunay_2 %.3f s; complex + critical points %.3f s (ratio %.2f)\n", n2, baseline,
                setup, setup / baseline);
    std::size_t maxima = 0, triangles = 0, degenerate = 0;
    const double t1 = cpu_seconds();
    for (const Simplex& c : analysis.critical) {
      if (c.dimension() != 2) continue;
      const StableManifold2 sm = stable_manifold_2(kernel, complex, c);
      ++maxima;
      triangles += sm.triangles.size();
      degenerate += !sm.degeneracies.empty();
    }
    const double inflow = cpu_seconds() - t1;
    std::printf("  Inflow: all %zu maxima, %zu exact triangles (%zu with Assumption 2.17 events): %.3f s CPU, "
                "ratio to the Delaunay construction %.2f\n",
                maxima, triangles, degenerate, inflow, inflow / baseline);
    trace_many("flow", kernel, complex, start_points(sites, traces, 0.5 / std::sqrt(double(n2))), baseline);
    flowcert::bench::print_filter_stats(kernel);
  }
  {  // the torus
    const PointSet sites = random_torus_points(n3, 2.0, 0.7, 9);
    const double baseline = baseline_delaunay_seconds(sites);
    const double t0 = cpu_seconds();
    SiteAnalysis pipeline(sites);
    const Kernel& kernel = pipeline.kernel();
    const DelaunayComplex& complex = pipeline.complex();
    const double setup = cpu_seconds() - t0;
    std::printf("torus N=%zu: CGAL Delaunay_3 %.3f s; complex %.3f s\n", n3, baseline, setup);
    trace_many("flow", kernel, complex, start_points(sites, traces / 10, 0.2), baseline);
    flowcert::bench::print_filter_stats(kernel);
  }
  std::printf("peak memory %.0f MiB\n", peak_memory_mib());
  return 0;
}
