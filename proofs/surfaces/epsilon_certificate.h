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

#include "flowcert/proofs/surfaces/sample_index.h"
#include "flowcert/proofs/surfaces/surface.h"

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

/// Adds points of Σ (as doubles) to `index` until the certified ε(P) ≤ target: boxes that stay
/// above the target after shrinking to diameter ≤ fill·target·f receive their centre X(u).
/// Returns the number of points added.
std::size_t cover_to_target(const Surface& surface, SampleIndex& index, double target,
                            double fill = 0.25);

struct SampleBounds {
  double delta_lower = 0;   ///< δ(P) ≥ delta_lower
  double offset_upper = 0;  ///< max_p s(p)/f(p̂) ≤ offset_upper (0 only if every p is on Σ)
  std::size_t duplicates = 0;
};
/// Certified lower bound on δ(P) and upper bound on the relative distance of P from Σ.
SampleBounds certify_delta(const Surface& surface, const std::vector<SamplePoint>& points);

/// A grid cell size suited to n points on the surface.
double default_cell(const Surface& surface, std::size_t n);

}  // namespace flowcert::surfaces
