// Simple random point sets for demos, tests and benchmarks (double-input mode). Certified
// ε-samples of analytic surfaces are proofs/surfaces' job; these make no density promise.
#pragma once

#include "flowcert/kernel/point_set.h"

#include <cstdint>
#include <string>

namespace flowcert {

/// Deterministic 64-bit generator (splitmix64) with a platform-independent uniform double.
class SampleRandom {
 public:
  explicit SampleRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  ///< in [0, 1), 53 random bits
  double uniform(double low, double high) { return low + (high - low) * uniform(); }

 private:
  std::uint64_t state_;
};

/// n points on the torus of radii R > r about the z axis, uniform with respect to area.
PointSet random_torus_points(std::size_t n, double R, double r, std::uint64_t seed);
/// n points uniform in the cube [−1, 1]^dimension; weights uniform in [0, max_weight) if > 0.
PointSet random_cube_points(std::size_t n, int dimension, std::uint64_t seed,
                            double max_weight = 0.0);
/// The side×side integer grid {0..side−1}² (exact): Assumption 1.3 fails on every unit square.
PointSet integer_grid_points(int side);

}  // namespace flowcert
