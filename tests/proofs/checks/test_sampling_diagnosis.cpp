// The sampling diagnosis of real scans (proofs/checks/sampling_diagnosis.h) and the oriented-pole
// separation (proofs/checks/oriented_separation.h), against certified samples of a torus: the
// certified necessary ε never exceeds the sample's certified ε; the estimate tracks it; a hole
// cut out of the sample is mapped where it was cut; radial noise is called noisy.
#include "flowcert/proofs/checks/oriented_separation.h"
#include "flowcert/proofs/checks/sampling_diagnosis.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

SampleOptions bare_options() {
  SampleOptions o;
  o.probes = 0;
  o.boundary_probes = 0;
  o.traced_lines = 0;
  return o;
}

std::shared_ptr<const Surface> torus() { return surfaces::make_surface("torus:R=2,r=0.7"); }

/// The points of `sample`, each moved by `move` (dropped when it returns false).
template <class Move>
PointSet transformed(const PointSet& points, Move move) {
  PointSet out(3, false, ArithmeticMode::DoubleInput);
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    std::vector<double> x{points.approx(SiteId(i), 0), points.approx(SiteId(i), 1), points.approx(SiteId(i), 2)};
    if (move(x)) out.add_double(x, 0);
  }
  return out;
}

}  // namespace

TEST_CASE("the certified necessary epsilon never exceeds a certified sample's epsilon, and the estimate tracks it",
          "[sampling-diagnosis]") {
  for (double eps : {0.2, 0.12}) {
    auto sample = SampleContext::sample_surface(torus(), eps, 0, bare_options());
    REQUIRE(sample->epsilon());
    const Rational certified_upper(sample->epsilon()->upper);
    const SamplingDiagnosis d = diagnose_sampling(*sample);
    REQUIRE(d.sites.size() == sample->points().size());
    INFO("eps " << eps << ": certified [" << sample->epsilon()->lower << ", " << sample->epsilon()->upper
                << "], necessary " << d.epsilon_necessary.get_d() << ", max estimate " << d.estimate_quantiles[4]);
    // Cor. 3.6 and the spacing argument: a certified ε-sample meets both necessary conditions.
    REQUIRE(d.epsilon_necessary <= certified_upper);
    REQUIRE(d.epsilon_necessary > 0);
    for (const SiteSampling& s : d.sites) {
      REQUIRE(s.epsilon_necessary <= certified_upper);
      REQUIRE(std::isfinite(s.epsilon_estimate));  // a closed surface: no hole
    }
    // The estimate is an estimate: within a factor 1.5 of the certified value at its maximum.
    REQUIRE(d.estimate_quantiles[4] >= sample->epsilon()->lower / 1.5);
    REQUIRE(d.estimate_quantiles[4] <= sample->epsilon()->upper * 1.5);
    REQUIRE(d.verdict == SamplingVerdict::WithinEstimate);
    REQUIRE(d.thresholds.front().estimated_beyond == 0);
  }
}

TEST_CASE("a hole cut out of a torus sample is mapped where it was cut", "[sampling-diagnosis]") {
  auto whole = SampleContext::sample_surface(torus(), 0.2, 0, bare_options());
  const std::array<double, 3> centre{2.7, 0, 0};  // on the outer equator
  const double radius = 0.45;
  const PointSet holed = transformed(whole->points(), [&](const std::vector<double>& x) {
    return std::hypot(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]) > radius;
  });
  REQUIRE(holed.size() < whole->points().size());
  auto sample = SampleContext::from_points("holed torus", holed, nullptr, bare_options());
  const SamplingDiagnosis d = diagnose_sampling(*sample);
  REQUIRE(d.verdict == SamplingVerdict::LocallySparse);
  const ThresholdReport& fifth = d.thresholds.front();
  REQUIRE(!fifth.regions.empty());
  const SparseRegion& hole = fifth.regions.front();
  INFO("region of " << hole.sites.size() << " points around (" << hole.centroid[0] << ", " << hole.centroid[1] << ", "
                    << hole.centroid[2] << "), worst " << hole.worst_estimate);
  // The hole leaves Σ's points near its centre radius/f = 0.45/0.7 ≈ 0.64 f from P (f = r on the
  // outer equator): the estimate sees it within a factor 2.
  REQUIRE(hole.worst_estimate > 0.32);
  REQUIRE(hole.worst_estimate < 1.3);
  REQUIRE(std::hypot(hole.centroid[0] - centre[0], hole.centroid[1] - centre[1], hole.centroid[2] - centre[2]) < radius);
  for (SiteId p : hole.sites) {  // every point of the region lies on the rim of the hole
    const double dx = holed.approx(p, 0) - centre[0], dy = holed.approx(p, 1) - centre[1], dz = holed.approx(p, 2) - centre[2];
    REQUIRE(std::sqrt(dx * dx + dy * dy + dz * dz) < 2.5 * radius);
  }
}

TEST_CASE("radial noise on a torus sample is called noisy, the clean sample is not", "[sampling-diagnosis]") {
  auto whole = SampleContext::sample_surface(torus(), 0.12, 0, bare_options());
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);  // ±0.1 = 14 % of the tube radius
  const PointSet noisy = transformed(whole->points(), [&](std::vector<double>& x) {
    // move along the tube's normal: away from the core circle of radius 2
    const double rho = std::hypot(x[0], x[1]);
    const double cx = 2 * x[0] / rho, cy = 2 * x[1] / rho;
    const double nx = x[0] - cx, ny = x[1] - cy, nz = x[2], nn = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double t = offset(random);
    x[0] += t * nx / nn;
    x[1] += t * ny / nn;
    x[2] += t * nz / nn;
    return true;
  });
  auto sample = SampleContext::from_points("noisy torus", noisy, nullptr, bare_options());
  const SamplingDiagnosis d = diagnose_sampling(*sample);
  INFO("share certainly beyond 1/5: " << d.certified_share_beyond_fifth);
  REQUIRE(d.verdict == SamplingVerdict::NoisyOrUnresolved);
  REQUIRE(d.epsilon_necessary > certified::q(1, 5));
  REQUIRE(diagnose_sampling(*whole).verdict == SamplingVerdict::WithinEstimate);
}

TEST_CASE("oriented pole normals point out of a torus sample and agree with the poset rule", "[sampling-diagnosis]") {
  auto sample = SampleContext::sample_surface(torus(), 0.2, 0, bare_options());
  const OrientedNormals normals = orient_pole_normals(*sample);
  REQUIRE(normals.hull_sites > 0);
  REQUIRE(normals.unreached == 0);
  const PointSet& points = sample->points();
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    // outward normal of the torus at p: away from the core circle
    const double x = points.approx(SiteId(i), 0), y = points.approx(SiteId(i), 1), z = points.approx(SiteId(i), 2);
    const double rho = std::hypot(x, y);
    const std::array<double, 3> n{x - 2 * x / rho, y - 2 * y / rho, z};
    const auto& o = *normals.outward[i];
    REQUIRE(o[0] * n[0] + o[1] * n[1] + o[2] * n[2] > 0);
  }
  const Separation separation = separate(*sample);
  REQUIRE(separation.components >= 2);  // the poset rule works on this sample
  const OrientedSeparation oriented = separate_by_oriented_poles(*sample, separation);
  REQUIRE(oriented.undecided_count == 0);
  REQUIRE(oriented.joins.empty());
  REQUIRE(oriented.inner() == separation.inner());
}
