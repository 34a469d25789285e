// Samplers for the analytic surfaces (issue [surfaces], item 3). All positions are doubles
// (X(u) rounded), except the exact degenerate families, which are rational points exactly on Σ.
// Density promises are never taken on trust: `sample_epsilon` refines until the *certified*
// bound (epsilon_certificate.h) meets the target.
#pragma once

#include "flowcert/kernel/point_set.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"

#include <cstdint>

namespace flowcert::surfaces {

/// An ε-sample adapted to f: dart throwing in parameter space (darts uniform by area, a dart
/// is kept when no point lies within c·ε·f of it), then `cover_to_target` until the certified
/// ε(P) ≤ eps. With delta_ratio > 0 (tight (ε, δ)-sample, δ/ε ≥ ratio wanted) the dart radius is
/// raised to match and holes are filled at their centres only; the caller certifies δ.
std::vector<SamplePoint> sample_epsilon(const Surface& surface, double eps, std::uint64_t seed,
                                        double delta_ratio = 0);
/// The same construction with every point exactly on Σ (issue [3d-checks], item 6): each dart
/// and cover point is the rational point of Σ near its parameter's image
/// (Surface::exact_point_near; a point already drawn is not added twice). The cover certifies
/// ε(P̃) ≤ target for the doubles P̃ nearest the rationals (`rounded[i]` ↔ site i of `points`);
/// exact_sample_bounds (epsilon_certificate.h) carries such bounds over to the rationals.
/// Throws InputError for a surface without a rational parametrisation.
struct ExactSurfaceSample {
  PointSet points;                   ///< exact rationals, F(p) = 0 for every p
  std::vector<SamplePoint> rounded;  ///< the nearest doubles, coordinate by coordinate
  double target = 0;                 ///< certified ε(rounded) ≤ target = eps·(1 − 2⁻³⁰)
};
ExactSurfaceSample sample_epsilon_exact(const Surface& surface, double eps, std::uint64_t seed,
                                        double delta_ratio = 0);
/// n points uniform with respect to area (length); ε is reported, not promised.
std::vector<SamplePoint> sample_uniform(const Surface& surface, std::size_t n, std::uint64_t seed);
/// Moves every point along the normal of its closest parameter by relative·f·U(−1, 1).
/// `params` are the parameters the points came from (or empty: then no move is possible).
void add_noise(const Surface& surface, std::vector<SamplePoint>& points, double relative,
               std::uint64_t seed);

/// Exact rational points on the circle of radius r (Pythagorean parametrisation
/// (r(1 − t²), 2rt)/(1 + t²), t = k/m) or the sphere of radius r (inverse stereographic
/// projection of rational (u, v)). n distinct points, every one exactly on Σ.
PointSet exact_circle_points(const Rational& r, std::size_t n, std::uint64_t seed);
PointSet exact_sphere_points(const Rational& r, std::size_t n, std::uint64_t seed);
/// All integer points on x² + y² (+ z²) = N: cocircular / cospherical lattice points.
PointSet lattice_sphere_points(int dimension, long N);
/// The same set with `copies` extra copies of its first points (duplicates, for fuzzing).
PointSet with_duplicates(const PointSet& points, std::size_t copies);

}  // namespace flowcert::surfaces
