// Certified sampling density of a point set P against an analytic surface Σ (thesis Sec. 1.6,
// "Relative ε-Sample", thesis.txt ~line 1880; DESIGN.md "Ground truth"):
//   ε(P) = max_{x∈Σ} dist(x, P)/f(x),      δ(P) = min_{p∈P} dist(p, P∖p)/f(p̂).
//
// Guarantees. `upper` is a proven bound ε(P) ≤ upper: branch and bound over parameter boxes B
// covering Σ, each leaf bounded by sup‖X(B) − p‖ / inf f(X(B)) for one sample point p (MPFI,
// outward rounding; any p gives a valid bound, the grid index only picks a good one).
// `lower` is a proven bound ε(P) ≥ lower: at a witness x = X(u) (u rational) it divides the
// certified min over *all* points of ‖x − p‖ (CGAL interval arithmetic) by an upper bound of f(x).
// `delta_lower` is a proven lower bound for δ(P) (the grid argument is in sample_index.h).
// The points are the doubles given; they need not lie exactly on Σ.
#pragma once

#include "flowcert/kernel/point_set.h"
#include "flowcert/proofs/surfaces/sample_index.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <functional>
#include <optional>
#include <vector>

namespace flowcert::surfaces {

struct EpsilonBounds {
  double upper = std::numeric_limits<double>::infinity();
  double lower = 0;
  SamplePoint witness{};       ///< a point of Σ (rounded to doubles) where ε(P) ≥ lower is attained
  std::size_t boxes = 0;       ///< boxes evaluated
  bool complete = true;        ///< false: the box budget ran out; `upper` is still a bound
};

struct CertifyOptions {
  /// Refine until upper ≤ (1 + relative_gap)·(best estimate seen).
  double relative_gap = 0.02;
  /// Also stop once upper ≤ stop_at (with relative_gap = 0: "prove ε(P) ≤ stop_at").
  double stop_at = 0;
  std::size_t max_boxes = 30'000'000;
};

/// Certified bounds on ε(P).
EpsilonBounds certify_epsilon(const Surface& surface, const std::vector<SamplePoint>& points,
                              const CertifyOptions& options = {});

/// Where a sampler puts the point for parameter u of a patch: X(u) rounded (the default), or
/// the doubles nearest a rational point of Σ near X(u) (the exact sampler), or nowhere (nullopt:
/// that point is in the sample already).
using SamplePlacer = std::function<std::optional<SamplePoint>(int patch, const std::array<double, 2>& u)>;

/// Adds points of Σ (as doubles) to `index` until the certified ε(P) ≤ target: boxes that stay
/// above the target after shrinking to diameter ≤ fill·target·f receive a point placed at their
/// centre (X(u) unless `place` says otherwise). Returns the number of points added.
std::size_t cover_to_target(const Surface& surface, SampleIndex& index, double target,
                            double fill = 0.25, const SamplePlacer& place = {});

struct SampleBounds {
  double delta_lower = 0;   ///< δ(P) ≥ delta_lower
  double offset_upper = 0;  ///< max_p s(p)/f(p̂) ≤ offset_upper (0 only if every p is on Σ)
  std::size_t duplicates = 0;
};
/// Certified lower bound on δ(P) and upper bound on the relative distance of P from Σ.
SampleBounds certify_delta(const Surface& surface, const std::vector<SamplePoint>& points);

/// Exact points P (a PointSet in exact-rational mode, e.g. sample_epsilon_exact's) certified
/// through the doubles P̃ nearest them. With η ≥ max‖p − p̃‖ and f₀ = min_Σ f:
///   ε(P) ≤ ε(P̃) + η/f₀ and ε(P) ≥ ε(P̃) − η/f₀, since |dist(x, P) − dist(x, P̃)| ≤ η and f(x) ≥ f₀;
/// δ(P) and the offsets are bounded at the rationals themselves (ground truth at p, distances
/// between enclosures of the rationals), and `on_surface` is decided exactly: F(p) = 0 for all p.
struct ExactSampleBounds {
  EpsilonBounds epsilon;   ///< for P (upper = min(ε(P̃)'s certificate, the proven bound given) + η/f₀)
  SampleBounds spacing;    ///< δ(P), max s(p)/f(p̂) (0 for the points exactly on Σ)
  double rounding = 0;     ///< η
  bool on_surface = false; ///< P ⊂ Σ, decided exactly
};
ExactSampleBounds exact_sample_bounds(const Surface& surface, const PointSet& points,
                                      double rounded_epsilon_proven = std::numeric_limits<double>::infinity(),
                                      const CertifyOptions& options = {});
/// max ‖p − p̃‖ over the sites (rounded up), p̃ the nearest doubles; and P̃ itself.
double rounding_distance(const PointSet& points);
std::vector<SamplePoint> rounded_points(const PointSet& points);

/// A grid cell size suited to n points on the surface.
double default_cell(const Surface& surface, std::size_t n);

}  // namespace flowcert::surfaces
