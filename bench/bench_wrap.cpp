// bench_wrap: Wrap (thesis Ch. 6) against CGAL's Delaunay triangulation of the same points, in the
// same process, and CGAL's Alpha_shape_3 with exact alpha comparison (Tag_true) as a peer (issue
// [wrap] item 6).
//
//   bench_wrap [N ...]   default: 100000. Points: uniform on the torus R = 2, r = 0.7 (seed 1).
// Times are thread CPU seconds (robust on a shared machine); ratios are against CGAL's
// Delaunay_triangulation_3 construction (Epick). Wrap = FlowCert's triangulation (DelaunayComplex)
// + the exact flow of h_Q on Del P (WrapFlow: every Delaunay simplex, drivers, α, precedence) +
// original Wrap; peak memory is the process's maximum resident set after each phase.
#include "algorithms/random_samples.h"
#include "algorithms/wrap.h"
#include "bench/bench_clock.h"

#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <cstdlib>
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

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(flowcert::bench::count_argument(argv[i], "bench_wrap [N ...]"));
  if (sizes.empty()) sizes.push_back(100000);
  for (std::size_t n : sizes) {
    const PointSet sites = random_torus_points(n, 2, 0.7, 1);
    std::vector<K::Point_3> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2));
    const double t_delaunay = delaunay_seconds(points);
    const double mem_delaunay = peak_memory_mib();

    double t0 = cpu_seconds();
    const DelaunayComplex complex(sites);
    const double t_triangulate = cpu_seconds() - t0;
    t0 = cpu_seconds();
    const Kernel kernel(sites);
    const WrapFlow flow(kernel, complex);
    const double t_flow = cpu_seconds() - t0;
    t0 = cpu_seconds();
    const WrapResult result = wrap_original(flow);
    const double t_wrap = cpu_seconds() - t0;
    const double mem_wrap = peak_memory_mib();
    const double t_total = t_triangulate + t_flow + t_wrap;

    std::size_t alpha_cells = 0;
    const double t_alpha = alpha_shape_seconds(points, alpha_cells);
    const double mem_alpha = peak_memory_mib();

    std::printf("bench_wrap: %zu torus points, %zu Delaunay simplices (%zu cells), %zu degeneracies, "
                "filter failures %llu of %llu\n",
                n, flow.size(), static_cast<std::size_t>(flow.first(4) - flow.first(3)), flow.degeneracies().size(),
                static_cast<unsigned long long>(kernel.stats().failures),
                static_cast<unsigned long long>(kernel.stats().evaluations));
    std::printf("  CGAL Delaunay_triangulation_3 (Epick)      %8.2f s   (baseline)        peak %7.0f MiB\n", t_delaunay,
                mem_delaunay);
    std::printf("  FlowCert Wrap total                        %8.2f s   ratio %6.2f        peak %7.0f MiB\n", t_total,
                t_total / t_delaunay, mem_wrap);
    std::printf("    triangulation (DelaunayComplex)          %8.2f s   ratio %6.2f\n", t_triangulate,
                t_triangulate / t_delaunay);
    std::printf("    flow of h_Q (WrapFlow, exact)            %8.2f s   ratio %6.2f\n", t_flow, t_flow / t_delaunay);
    std::printf("    original Wrap (reachability)             %8.2f s   ratio %6.2f   kept tetrahedra %zu\n", t_wrap,
                t_wrap / t_delaunay, result.kept_per_dimension[3]);
    std::printf("  CGAL Alpha_shape_3, exact comparison, GENERAL %5.2f s   ratio %6.2f        peak %7.0f MiB (%zu cells)\n",
                t_alpha, t_alpha / t_delaunay, mem_alpha, alpha_cells);
  }
  return 0;
}
