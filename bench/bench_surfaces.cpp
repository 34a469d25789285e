// bench_surfaces: certified ε of a ~50k-point torus ε-sample, and the cost of one certified
// ground-truth query, each against a plain-double baseline measured in the same run.
//
//   bench_surfaces [EPS]    torus:R=2,r=0.7 ε-sample at EPS (default 0.047: about 50k points)
//
// Certification: certify_epsilon (branch and bound with MPFI enclosures) and certify_delta.
// Baseline: an uncertified double estimate of ε — nearest sample point (same grid index) at as
// many parameter-grid points as the certificate evaluated boxes. Queries: Surface::ground_truth
// on 10⁴ random rational points (torus, ellipsoid); baseline: the torus closest point in doubles.
#include "bench/bench_filter.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include "flowcert/proofs/surfaces/random_samples.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace flowcert;
using namespace flowcert::surfaces;

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

int main(int argc, char** argv) {
  const double eps = argc > 1 ? std::atof(argv[1]) : 0.047;
  const auto torus = make_surface("torus:R=2,r=0.7");

  auto t0 = Clock::now();
  const std::vector<SamplePoint> P = sample_epsilon(*torus, eps, 1);
  const double t_sample = seconds_since(t0);

  t0 = Clock::now();
  const EpsilonBounds e = certify_epsilon(*torus, P);
  const double t_certify = seconds_since(t0);
  t0 = Clock::now();
  const SampleBounds d = certify_delta(*torus, P);
  const double t_delta = seconds_since(t0);

  // Baseline: double estimate at as many grid points as boxes.
  t0 = Clock::now();
  SampleIndex index(3, default_cell(*torus, P.size()));
  for (const SamplePoint& p : P) index.insert(p);
  const int side = static_cast<int>(std::sqrt(static_cast<double>(e.boxes)));
  double estimate = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const double u[2] = {2 * M_PI * (i + 0.5) / side, 2 * M_PI * (j + 0.5) / side};
      const SamplePoint y = torus->point_double(0, u);
      const std::size_t k = index.nearest(y);
      estimate = std::max(estimate, std::sqrt(SampleIndex::squared(y, P[k], 3)) /
                                        torus->feature_size_double(0, u));
    }
  const double t_baseline = seconds_since(t0);

  std::printf("torus:R=2,r=0.7 eps target %.4g: %zu points, sampled in %.2f s\n", eps, P.size(), t_sample);
  std::printf("  certify_epsilon: [%.6g, %.6g] in %.2f s (%zu boxes, %.1f us/box)\n", e.lower, e.upper,
              t_certify, e.boxes, 1e6 * t_certify / static_cast<double>(e.boxes));
  std::printf("  certify_delta:   delta >= %.6g in %.2f s\n", d.delta_lower, t_delta);
  std::printf("  baseline (double estimate %.6g at %d points): %.3f s  ->  certified/baseline = %.1fx\n",
              estimate, side * side, t_baseline, t_certify / t_baseline);

  for (const char* spec : {"torus:R=2,r=0.7", "ellipsoid:a=2,b=1.5,c=1"}) {
    const auto s = make_surface(spec);
    SampleRandom random(2);
    const int queries = 10000;
    std::vector<std::vector<Rational>> xs;
    for (int i = 0; i < queries; ++i)
      xs.push_back({Rational(random.uniform(-3, 3)), Rational(random.uniform(-3, 3)),
                    Rational(random.uniform(-1.5, 1.5))});
    t0 = Clock::now();
    std::size_t medial = 0;
    for (const auto& x : xs) medial += s->ground_truth(x).closest_status != GroundTruth::Closest::Unique;
    const double t_query = seconds_since(t0);
    // Baseline: the torus closest point in plain doubles.
    t0 = Clock::now();
    double sink = 0;
    for (const auto& x : xs) {
      const double a = x[0].get_d(), b = x[1].get_d(), c = x[2].get_d();
      const double rho = std::hypot(a, b), dd = std::hypot(rho - 2, c);
      const double rh = 2 + 0.7 * (rho - 2) / dd;
      sink += rh * a / rho + rh * b / rho + 0.7 * c / dd;
    }
    const double t_plain = seconds_since(t0);
    std::printf("%s: ground_truth %.1f us/query (%zu on M); double torus closest point %.3f us/query"
                " -> ratio %.0fx (sink %.3g)\n",
                spec, 1e6 * t_query / queries, medial, 1e6 * t_plain / queries, t_query / t_plain, sink);
  }
  flowcert::bench::print_filter_stats("ground truth (MPFI intervals, no filtered signs)", flowcert::FilterStats{});
  return 0;
}
