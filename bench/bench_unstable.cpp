// bench_unstable: 3D unstable manifolds by Outflow (algorithms/manifolds/unstable_manifold_3.h) of a torus
// sample against CGAL's Delaunay_triangulation_3 of the same points, in the same process.
//
//   bench_unstable [--weighted W] [N [MAX_MANIFOLDS]]   defaults: 20000 points on the torus R = 2,
// r = 0.7; all critical points (MAX_MANIFOLDS > 0: the first that many of each index, and the
// total is extrapolated per index from their mean). --weighted W: the sites get weights in
// [0, W] (a fixed sequence; W = 0: the same points as weighted sites of weight 0, the same
// manifolds as Outflow's) and the manifolds come from the weighted Outflow
// (algorithms/manifolds/unstable_weighted_3.h). Thread CPU seconds; peak RSS.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "bench/bench_clock.h"
#include "bench/bench_filter.h"
#include "flowcert/kernel/triangulations.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

/// Times `compute(c)` over the critical points of each index (all, or the first `cap` of each),
/// extrapolating each index's total from the mean, and prints a line per index (`counts()` says
/// what the manifolds held, and is then reset) and the total. Returns 0.
template <class Compute, class Counts>
int time_by_index(const CriticalAnalysis& analysis, std::size_t cap, double baseline, const char* what, Compute compute,
                  Counts counts) {
  double total_estimate = 0;
  for (int index = 0; index <= 3; ++index) {
    std::size_t all = 0, done = 0;
    const double t = cpu_seconds();
    for (const Simplex& c : analysis.critical) {
      if (c.dimension() != index) continue;
      ++all;
      if (cap && done >= cap) continue;
      compute(c);
      ++done;
    }
    const double elapsed = cpu_seconds() - t;
    const double estimate = done ? elapsed * double(all) / double(done) : 0;
    total_estimate += estimate;
    std::printf("  index %d: %zu of %zu manifolds, %s: %.3f s CPU (%.2f ms each); all %zu: %.1f s%s = %.2f x Delaunay\n", index,
                done, all, counts().c_str(), elapsed, done ? 1e3 * elapsed / double(done) : 0.0, all, estimate,
                done < all ? " (extrapolated)" : "", estimate / baseline);
  }
  std::printf("  all %s (index 0..3): %.1f s CPU, ratio to the Delaunay construction %.1f; peak memory %.0f MiB\n", what,
              total_estimate, total_estimate / baseline, peak_memory_mib());
  flowcert::bench::print_filter_stats("3D constructions", flowcert::geometry_3_filter_stats());
  return 0;
}

/// The weighted Outflow (algorithms/manifolds/unstable_weighted_3.h).
int run_weighted(const Kernel& kernel, const DelaunayComplex& complex, const CriticalAnalysis& analysis, std::size_t cap,
                 double baseline) {
  WeightedOutflow3 outflow(kernel, complex);
  std::size_t pieces = 0, leave = 0, limits = 0, events = 0, off_skeleton = 0;
  return time_by_index(
      analysis, cap, baseline, "weighted unstable manifolds",
      [&](const Simplex& c) {
        const WeightedUnstableManifold3 um = outflow.manifold(c);
        pieces += um.pieces.size();
        leave += um.unbounded;
        limits += um.work_limit;
        events += um.degeneracies.size();
        for (const WeightedUnstablePiece& p : um.pieces)
          if (c.dimension() >= 1 && p.face.size() == 1 && p.points.size() >= 2) ++off_skeleton;
      },
      [&] {
        char line[256];
        std::snprintf(line, sizeof line, "%zu pieces (%zu in 3-cells), %zu leave the box, %zu events, %zu work limits", pieces,
                      off_skeleton, leave, events, limits);
        pieces = leave = limits = events = off_skeleton = 0;
        return std::string(line);
      });
}

int main(int argc, char** argv) {
  const char* usage = "bench_unstable [--weighted W] [N [CAP]]";
  double max_weight = 0;
  bool weighted = false;
  int first = 1;
  if (argc > 2 && std::string(argv[1]) == "--weighted") {
    char* end = nullptr;
    max_weight = std::strtod(argv[2], &end);
    if (end == argv[2] || *end != '\0' || !(max_weight >= 0) || max_weight > 1) {
      std::fprintf(stderr, "%s: --weighted wants a weight bound in [0, 1]\n", usage);
      return 2;
    }
    weighted = true;
    first = 3;
  }
  const std::size_t n = argc > first ? flowcert::bench::count_argument(argv[first], usage) : 20000;
  const std::size_t cap = argc > first + 1 ? flowcert::bench::count_argument(argv[first + 1], usage, 0) : 0;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // line-buffered: partial results survive a timeout
  const PointSet torus = random_torus_points(n, 2.0, 0.7, 9);
  PointSet sites = torus;
  if (weighted) {
    sites = PointSet(3, true, torus.mode());
    std::uint64_t state = 88172645463325252ull;  // xorshift64: the same weights on every run
    for (std::uint32_t i = 0; i < torus.size(); ++i) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      const double w = max_weight * double(state >> 11) / double(1ull << 53);
      std::vector<double> x{torus.approx(SiteId(i), 0), torus.approx(SiteId(i), 1), torus.approx(SiteId(i), 2)};
      sites.add_double(x, w);
    }
  }
  double baseline = 0;
  {
    using K = triangulation::DoubleKernel;
    std::vector<std::pair<K::Point_3, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_3(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2)), i);
    const double t = cpu_seconds();
    triangulation::Delaunay3<K> tr(points.begin(), points.end());
    baseline = cpu_seconds() - t;
    if (tr.number_of_vertices() != sites.size()) std::abort();
  }
  const double t0 = cpu_seconds();
  SiteAnalysis pipeline(sites);
  const Kernel& kernel = pipeline.kernel();
  const DelaunayComplex& complex = pipeline.complex();
  const CriticalAnalysis& analysis = pipeline.critical();
  const double setup = cpu_seconds() - t0;
  std::printf("torus N=%zu%s: CGAL Delaunay_3 %.3f s; complex + critical points %.3f s (ratio %.2f); %zu critical points\n", n,
              weighted ? (", weights in [0, " + std::to_string(max_weight) + "]").c_str() : "", baseline, setup,
              setup / baseline, analysis.critical.size());
  if (weighted) return run_weighted(kernel, complex, analysis, cap, baseline);
  VoronoiGeometry3 geometry(kernel, complex);
  std::size_t polygons = 0, segments = 0, lines = 0, events = 0, limits = 0;
  return time_by_index(
      analysis, cap, baseline, "unstable manifolds",
      [&](const Simplex& c) {
        const UnstableManifold3 um = unstable_manifold_3(geometry, c, analysis.critical);
        polygons += um.polygons.size();
        segments += um.segments.size();
        lines += um.flow_lines.size();
        events += um.events.size();
        limits += um.piece_limit;
      },
      [&] {
        char line[256];
        std::snprintf(line, sizeof line, "%zu polygons, %zu segments, %zu traced lines, %zu events, %zu work limits", polygons,
                      segments, lines, events, limits);
        polygons = segments = lines = events = limits = 0;
        return std::string(line);
      });
}
