#include "flowcert/proofs/surfaces/random_samples.h"

#include <cmath>

namespace flowcert {

std::uint64_t SampleRandom::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SampleRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

PointSet random_torus_points(std::size_t n, double R, double r, std::uint64_t seed) {
  SampleRandom random(seed);
  PointSet points(3, false, ArithmeticMode::DoubleInput);
  const double two_pi = 2.0 * M_PI;
  while (points.size() < n) {
    const double u = two_pi * random.uniform(), v = two_pi * random.uniform();
    // Area element (R + r cos v): rejection makes the sample area-uniform.
    if (random.uniform() * (R + r) > R + r * std::cos(v)) continue;
    const double ring = R + r * std::cos(v);
    points.add_double({ring * std::cos(u), ring * std::sin(u), r * std::sin(v)}, 0.0);
  }
  return points;
}

PointSet random_cube_points(std::size_t n, int dimension, std::uint64_t seed, double max_weight) {
  SampleRandom random(seed);
  PointSet points(dimension, max_weight > 0, ArithmeticMode::DoubleInput);
  std::vector<double> x(static_cast<std::size_t>(dimension));
  for (std::size_t i = 0; i < n; ++i) {
    for (double& c : x) c = random.uniform(-1.0, 1.0);
    points.add_double(x, max_weight > 0 ? random.uniform(0.0, max_weight) : 0.0);
  }
  return points;
}

PointSet integer_grid_points(int side) {
  PointSet points(2, false, ArithmeticMode::ExactRational);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) points.add_exact({Rational(i), Rational(j)}, Rational(0));
  return points;
}

}  // namespace flowcert
