// bench_reconstruct: Reconstruct (Fig. 4.1) and the medial-axis core (Ch. 5), against CGAL's
// Delaunay triangulation of the same points in the same process (issue [reconstruct-core] item 6).
//
//   bench_reconstruct [N]          default 20000: N points on the ellipse a = 2, b = 1 at equal
//   parameter steps, jittered by a pseudo-random fraction of a step (doubles; no certificate).
//   bench_reconstruct --torus [N]  default 100000: N points of torus:R=2,r=0.7 uniform by area
//   (seed 1); Separate on the saddle poset, Σ̃ from the boundary 2-saddles' patch triangles, the
//   core as the union of the inner unstable manifolds (docs/reconstruct.md, R³).
// Phases (thread CPU seconds): the sample context (triangulation, critical points), Separate
// (pole classifier + the stable flow complex with its poset: Inflow for every maximum),
// Reconstruct (poset rule + complexes), the core, their Betti numbers.
#include "flowcert/algorithms/reconstruct/medial_core.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/reconstruct/reconstruct.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "bench/bench_clock.h"
#include "bench/bench_filter.h"
#include "flowcert/kernel/triangulations.h"
#include "flowcert/proofs/checks/separate.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace flowcert;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

namespace {

int bench_torus(std::size_t n) {
  const auto torus = surfaces::make_surface("torus:R=2,r=0.7");
  PointSet sites(3, false, ArithmeticMode::DoubleInput);
  for (const auto& p : surfaces::sample_uniform(*torus, n, 1)) sites.add_double({p[0], p[1], p[2]}, 0);
  using K = triangulation::DoubleKernel;
  double start = cpu_seconds();
  {
    std::vector<std::pair<K::Point_3, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_3(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2)), i);
    triangulation::Delaunay3<K> tr(points.begin(), points.end());
    if (tr.number_of_vertices() != sites.size()) std::abort();
  }
  const double baseline = cpu_seconds() - start;
  checks::SampleOptions options;
  options.probes = options.boundary_probes = options.traced_lines = 0;
  start = cpu_seconds();
  auto sample = checks::SampleContext::from_points("torus", sites, nullptr, options);
  const std::size_t critical = sample->critical_points().size();
  const double t_critical = cpu_seconds() - start;
  start = cpu_seconds();
  const checks::Separation sep = checks::separate(*sample);
  const double t_separate = cpu_seconds() - start;
  start = cpu_seconds();
  const Reconstruction r = reconstruct_3(sep.poset, sep.inner(),
                                         [&](const Simplex& s) -> const StableManifold3& { return sample->stable_manifold_3(s); },
                                         false);
  const double t_reconstruct = cpu_seconds() - start;
  start = cpu_seconds();
  std::vector<UnstableManifold3> inner;
  const std::vector<bool> selected = sep.inner();
  for (std::size_t i = 0; i < critical; ++i)
    if (selected[i]) inner.push_back(sample->unstable_manifold(sample->critical_points()[i].simplex));
  const MedialCore3 core = medial_core_3(inner);
  const double t_core = cpu_seconds() - start;
  start = cpu_seconds();
  const auto sigma = topology::summarize(r.surface, {2}), c = topology::summarize(core.complex, {2});
  const double t_topology = cpu_seconds() - start;
  auto row = [&](const char* what, double t) { std::printf("  %-52s %9.3f s  %8.2f x\n", what, t, t / baseline); };
  std::printf("bench_reconstruct: %zu points of torus:R=2,r=0.7; %zu critical points, %zu inner (Separate)\n", sites.size(),
              critical, static_cast<std::size_t>(std::count(selected.begin(), selected.end(), true)));
  std::printf("  %-52s %9.3f s  %8s\n", "CGAL Delaunay_triangulation_3 (baseline)", baseline, "1 x");
  row("triangulation + exact critical points", t_critical);
  row("Separate (poles + saddle poset: traces, Outflow)", t_separate);
  row("Reconstruct (Σ̃: boundary 2-saddles' Inflow)", t_reconstruct);
  row("core (inner unstable manifolds, refined union)", t_core);
  row("Betti numbers of Σ̃, C_P (Z/2)", t_topology);
  row("total", t_critical + t_separate + t_reconstruct + t_core + t_topology);
  const std::vector<int>& bs = sigma.betti[0].values;
  const std::vector<int>& bc = c.betti[0].values;
  std::printf("  Σ̃: %zu triangles, genus %s, β = (%d, %d, %d); core: β = (%d, %d); peak memory %.0f MiB\n", r.surface.count(2),
              sigma.surface && sigma.surface->genus ? std::to_string(*sigma.surface->genus).c_str() : "-", bs.size() > 0 ? bs[0] : 0,
              bs.size() > 1 ? bs[1] : 0, bs.size() > 2 ? bs[2] : 0, bc.size() > 0 ? bc[0] : 0, bc.size() > 1 ? bc[1] : 0,
              peak_memory_mib());
  flowcert::bench::print_filter_stats(sample->kernel());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "bench_reconstruct [N]  |  bench_reconstruct --torus [N]";
  if (argc > 1 && std::string(argv[1]) == "--torus")
    return bench_torus(argc > 2 ? flowcert::bench::count_argument(argv[2], usage) : 100000);
  const std::size_t n = argc > 1 ? flowcert::bench::count_argument(argv[1], usage) : 20000;
  SampleRandom random(2026);
  PointSet sites(2, false, ArithmeticMode::DoubleInput);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (static_cast<double>(i) + 0.3 * random.uniform()) / static_cast<double>(n);
    sites.add_double({2 * std::cos(t), std::sin(t)}, 0);
  }
  using K = triangulation::DoubleKernel;
  double start = cpu_seconds();
  {
    std::vector<std::pair<K::Point_2, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(K::Point_2(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1)), i);
    triangulation::Delaunay2<K> tr(points.begin(), points.end());
    if (tr.number_of_vertices() != sites.size()) std::abort();
  }
  const double baseline = cpu_seconds() - start;
  checks::SampleOptions options;
  options.probes = options.boundary_probes = options.traced_lines = 0;
  start = cpu_seconds();
  auto sample = checks::SampleContext::from_points("ellipse", sites, nullptr, options);
  const std::size_t critical = sample->critical_points().size();
  const double t_critical = cpu_seconds() - start;
  start = cpu_seconds();
  const checks::Separation sep = checks::separate(*sample);
  const double t_separate = cpu_seconds() - start;
  start = cpu_seconds();
  const Reconstruction r = reconstruct_2(sample->kernel(), sample->flow_complex(), sep.inner(),
                                         [&](const Simplex& s) -> const StableManifold2& { return sample->stable_manifold(s); });
  const double t_reconstruct = cpu_seconds() - start;
  start = cpu_seconds();
  const MedialCore core = medial_core_2(sample->kernel(), sample->complex(), sample->flow_complex(), sep.inner());
  const double t_core = cpu_seconds() - start;
  start = cpu_seconds();
  const auto sigma = topology::summarize(r.surface, {2}), volume = topology::summarize(r.open_volume_model, {2}),
             c = topology::summarize(core.complex, {2});
  const double t_topology = cpu_seconds() - start;
  auto row = [&](const char* what, double t) { std::printf("  %-46s %9.3f s  %8.2f x\n", what, t, t / baseline); };
  std::printf("bench_reconstruct: %zu points on the ellipse a=2, b=1; %zu critical points, %zu inner (Separate)\n", n,
              critical, static_cast<std::size_t>(std::count(sep.inner().begin(), sep.inner().end(), true)));
  std::printf("  %-46s %9.3f s  %8s\n", "CGAL Delaunay_triangulation_2 (baseline)", baseline, "1 x");
  row("triangulation + exact critical points", t_critical);
  row("Separate (poles + Inflow for all maxima + poset)", t_separate);
  row("Reconstruct (poset rule, Σ̃, S̃ and its model)", t_reconstruct);
  row("core (exact unstable flow lines)", t_core);
  row("Betti numbers of Σ̃, S̃, C_P (Z/2)", t_topology);
  row("total", t_critical + t_separate + t_reconstruct + t_core + t_topology);
  std::printf("  Σ̃: %zu edges, closed curve %s, β = (%d, %d); S̃: β0 = %d; core: β = (%d, %d); peak memory %.0f MiB\n",
              r.surface.count(1), is_closed_curve(r.surface) ? "yes" : "no", sigma.betti[0].values[0],
              sigma.betti[0].values.size() > 1 ? sigma.betti[0].values[1] : 0, volume.betti[0].values[0],
              c.betti[0].values[0], c.betti[0].values.size() > 1 ? c.betti[0].values[1] : 0, peak_memory_mib());
  flowcert::bench::print_filter_stats(sample->kernel());
  return 0;
}
