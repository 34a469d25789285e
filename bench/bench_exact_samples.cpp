// bench_exact_samples: what an exact sample (rationals exactly on Σ, docs/surfaces.md) costs
// against the double sample of the same surface and ε, each stage in the same process:
//
//   bench_exact_samples [SPEC [EPS]]    default torus:R=2,r=0.7 at ε ≤ 0.12 (the quick suite's)
//
// Stages: the ε-sampler (sample_epsilon vs sample_epsilon_exact); the certificates
// (certify_epsilon + certify_delta vs exact_sample_bounds, which adds the exact F(p) = 0 test);
// the exact critical-point analysis of each set, with the ratio to CGAL's Delaunay_triangulation_3
// of the same points' doubles (the usual baseline) and the filter statistics.
#include "bench/bench_clock.h"
#include "bench/bench_delaunay_baseline.h"
#include "bench/bench_filter.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace flowcert;
using namespace flowcert::surfaces;
using flowcert::bench::cpu_seconds;
using flowcert::bench::peak_memory_mib;

namespace {

struct Row {
  double sample = 0, certify = 0, delaunay = 0, critical = 0;
  std::size_t points = 0, critical_points = 0;
  double epsilon_upper = 0;
};

Row analyse(const char* name, const PointSet& sites, double sample_seconds, double certify_seconds, double eps_upper) {
  Row r{sample_seconds, certify_seconds, flowcert::bench::delaunay_3_seconds(sites), 0, sites.size(), 0, eps_upper};
  const double start = cpu_seconds();
  const CriticalAnalysis analysis = find_critical_points(sites);
  r.critical = cpu_seconds() - start;
  r.critical_points = analysis.critical.size();
  std::printf("%-7s %6zu points  sample %6.2f s  certify %6.2f s (eps <= %.6g)  Delaunay_3 %6.3f s  critical %7.3f s "
              "(%.2f x DT)  %zu critical points, general position %s\n",
              name, r.points, r.sample, r.certify, r.epsilon_upper, r.delaunay, r.critical, r.critical / r.delaunay,
              r.critical_points, analysis.general_position() ? "yes" : "no");
  const std::string what = std::string(name) + " critical classification";
  flowcert::bench::print_filter_stats(what.c_str(), analysis.filter);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string spec = argc > 1 ? argv[1] : "torus:R=2,r=0.7";
  const double eps = argc > 2 ? std::atof(argv[2]) : 0.12;
  const auto s = make_surface(spec);
  if (s->dimension() != 3) {
    std::fprintf(stderr, "bench_exact_samples: a surface in R³, please\n");
    return 2;
  }
  std::printf("%s at eps <= %g, seed 1 (CPU seconds of this thread)\n", s->spec().c_str(), eps);

  double t0 = cpu_seconds();
  const std::vector<SamplePoint> doubles = sample_epsilon(*s, eps, 1);
  const double t_sample = cpu_seconds() - t0;
  t0 = cpu_seconds();
  const EpsilonBounds e = certify_epsilon(*s, doubles);
  const SampleBounds d = certify_delta(*s, doubles);
  const double t_certify = cpu_seconds() - t0;
  PointSet double_sites(3, false, ArithmeticMode::DoubleInput);
  for (const SamplePoint& p : doubles) double_sites.add_double({p[0], p[1], p[2]}, 0);
  const Row a = analyse("double", double_sites, t_sample, t_certify, std::min(e.upper, eps));

  t0 = cpu_seconds();
  const ExactSurfaceSample exact = sample_epsilon_exact(*s, eps, 1);
  const double t_sample_exact = cpu_seconds() - t0;
  t0 = cpu_seconds();
  const ExactSampleBounds b = exact_sample_bounds(*s, exact.points, exact.target);
  const double t_certify_exact = cpu_seconds() - t0;
  const Row x = analyse("exact", exact.points, t_sample_exact, t_certify_exact, b.epsilon.upper);
  std::printf("exact: every point on the surface %s, rounding distance %.3g, delta >= %.6g (double sample: %.6g, "
              "offset <= %.3g)\n",
              b.on_surface ? "yes (F(p) = 0 exactly)" : "NO", b.rounding, b.spacing.delta_lower, d.delta_lower,
              d.offset_upper);
  std::printf("exact / double:  sample %.2fx  certify %.2fx  critical analysis %.2fx   (peak RSS %.0f MiB)\n",
              x.sample / a.sample, x.certify / a.certify, x.critical / a.critical, peak_memory_mib());
  return b.on_surface ? 0 : 1;
}
