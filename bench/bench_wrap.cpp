// bench_wrap: Wrap (thesis Ch. 6) against CGAL's Delaunay triangulation of the same points, in the
// same process, and CGAL's Alpha_shape_3 with exact alpha comparison (Tag_true) as a peer (issue
// [wrap] item 6).
//
//   bench_wrap [--no-alpha-shape] [N ...]   default: 100000. Points: uniform on the torus R = 2,
//                                           r = 0.7 (seed 1).
// Times are thread CPU seconds (robust on a shared machine); ratios are against CGAL's
// Delaunay_triangulation_3 construction (Epick). Wrap = FlowCert's triangulation (DelaunayComplex)
// + the exact flow of h_Q on Del P (WrapFlow: every Delaunay simplex, drivers, α, precedence) +
// original Wrap; peak memory is the process's maximum resident set after each phase (it only
// grows: the phase where it first reaches the final value is the peak phase).
// The Alpha_shape_3 peer runs in a forked child before Wrap, so that its peak is its own (the
// child's maximum resident set, which includes the points it inherits) and Wrap's is not
// inflated by it. --no-alpha-shape skips it (at 10⁶ points it needs more memory than the
// machine has: 2.1 GB of its own at 10⁵); the output says so.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/wrap/wrap.h"
#include "bench/bench_clock.h"
#include "bench/bench_filter.h"

#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double delaunay_seconds(const std::vector<K::Point_3>& points) {
  const double start = cpu_seconds();
  CGAL::Delaunay_triangulation_3<K> tr(points.begin(), points.end());
  if (tr.number_of_vertices() != points.size()) std::abort();
  return cpu_seconds() - start;
}

double alpha_shape_seconds(const std::vector<K::Point_3>& points, std::size_t& cells) {
  using Tag = CGAL::Tag_true;  // exact comparison of alpha values
  using Vb = CGAL::Alpha_shape_vertex_base_3<K, CGAL::Default, Tag>;
  using Cb = CGAL::Alpha_shape_cell_base_3<K, CGAL::Default, Tag>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
  using Dt = CGAL::Delaunay_triangulation_3<K, Tds, CGAL::Fast_location>;
  using Alpha = CGAL::Alpha_shape_3<Dt, Tag>;
  const double start = cpu_seconds();
  Alpha shape(points.begin(), points.end(), 0, Alpha::GENERAL);  // all alpha values (the filtration)
  const double seconds = cpu_seconds() - start;
  cells = shape.number_of_finite_cells();
  return seconds;
}

struct AlphaShapeRun {
  bool ok = false;
  double seconds = 0, peak_mib = 0;
  std::size_t cells = 0;
};

// Alpha_shape_3 in a child process: its time, cell count and own peak resident set.
AlphaShapeRun alpha_shape_in_child(const std::vector<K::Point_3>& points) {
  AlphaShapeRun run;
  int fd[2];
  if (pipe(fd) != 0) return run;
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) return run;
  if (child == 0) {
    close(fd[0]);
    AlphaShapeRun r;
    r.seconds = alpha_shape_seconds(points, r.cells);
    r.peak_mib = peak_memory_mib();
    r.ok = true;
    if (write(fd[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  AlphaShapeRun r;
  const bool got = read(fd[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  close(fd[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got && WIFEXITED(status) && WEXITSTATUS(status) == 0) run = r;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "bench_wrap [--no-alpha-shape] [N ...]";
  std::vector<std::size_t> sizes;
  bool alpha_shape = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-alpha-shape") == 0) {
      alpha_shape = false;
      continue;
    }
    sizes.push_back(flowcert::bench::count_argument(argv[i], usage));
  }
  if (sizes.empty()) sizes.push_back(100000);
  for (std::size_t n : sizes) {
    const PointSet sites = random_torus_points(n, 2, 0.7, 1);
    std::vector<K::Point_3> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2));
    const double t_delaunay = delaunay_seconds(points);
    const double mem_delaunay = peak_memory_mib();
    const AlphaShapeRun alpha = alpha_shape ? alpha_shape_in_child(points) : AlphaShapeRun{};

    SiteAnalysis pipeline(sites);
    double t0 = cpu_seconds();
    const DelaunayComplex& complex = pipeline.complex();
    const double t_triangulate = cpu_seconds() - t0;
    const double mem_triangulate = peak_memory_mib();
    t0 = cpu_seconds();
    const Kernel& kernel = pipeline.kernel();
    const WrapFlow flow(kernel, complex);
    const double t_flow = cpu_seconds() - t0;
    const double mem_flow = peak_memory_mib();
    t0 = cpu_seconds();
    const WrapResult result = wrap_original(flow);
    const double t_wrap = cpu_seconds() - t0;
    const double mem_wrap = peak_memory_mib();
    const double t_total = t_triangulate + t_flow + t_wrap;

    std::printf("bench_wrap: %zu torus points, %zu Delaunay simplices (%zu cells), %zu degeneracies, "
                "filter failures %llu of %llu, alpha comparisons %llu (%llu exact)\n",
                n, flow.size(), static_cast<std::size_t>(flow.first(4) - flow.first(3)), flow.degeneracies().size(),
                static_cast<unsigned long long>(kernel.stats().failures),
                static_cast<unsigned long long>(kernel.stats().evaluations),
                static_cast<unsigned long long>(flow.alpha_comparisons().total),
                static_cast<unsigned long long>(flow.alpha_comparisons().exact));
    std::printf("  CGAL Delaunay_triangulation_3 (Epick)      %8.2f s   (baseline)        peak %7.0f MiB\n", t_delaunay,
                mem_delaunay);
    std::printf("  FlowCert Wrap total                        %8.2f s   ratio %6.2f        peak %7.0f MiB\n", t_total,
                t_total / t_delaunay, mem_wrap);
    std::printf("    triangulation (DelaunayComplex)          %8.2f s   ratio %6.2f        peak %7.0f MiB\n", t_triangulate,
                t_triangulate / t_delaunay, mem_triangulate);
    std::printf("    flow of h_Q (WrapFlow, exact)            %8.2f s   ratio %6.2f        peak %7.0f MiB\n", t_flow,
                t_flow / t_delaunay, mem_flow);
    std::printf("    original Wrap (reachability)             %8.2f s   ratio %6.2f        peak %7.0f MiB   kept tetrahedra %zu\n",
                t_wrap, t_wrap / t_delaunay, mem_wrap, result.kept_per_dimension[3]);
    if (!alpha_shape)
      std::printf("  CGAL Alpha_shape_3: skipped (--no-alpha-shape)\n");
    else if (!alpha.ok)
      std::printf("  CGAL Alpha_shape_3: the child process failed (out of memory?)\n");
    else
      std::printf("  CGAL Alpha_shape_3, exact comparison, GENERAL %5.2f s   ratio %6.2f        peak %7.0f MiB (own process; %zu cells)\n",
                  alpha.seconds, alpha.seconds / t_delaunay, alpha.peak_mib, alpha.cells);
    flowcert::bench::print_filter_stats(kernel);
  }
  return 0;
}
