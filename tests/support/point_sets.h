// Small exact point sets written inline in tests.
#pragma once

#include "flowcert/kernel/point_set.h"

#include <vector>

namespace flowcert::testing {

/// Exact-rational sites from rows of coordinates; weighted iff `weights` is given.
inline PointSet exact_points(int dimension, const std::vector<std::vector<Rational>>& rows,
                             const std::vector<Rational>& weights = {}) {
  PointSet sites(dimension, !weights.empty(), ArithmeticMode::ExactRational);
  for (std::size_t i = 0; i < rows.size(); ++i)
    sites.add_exact(rows[i], weights.empty() ? Rational(0) : weights[i]);
  return sites;
}

/// The centroid of a non-empty list of exact points (exact).
inline ExactPoint centroid(const std::vector<ExactPoint>& points) {
  ExactPoint c(points.front().size(), Rational(0));
  for (const ExactPoint& p : points)
    for (std::size_t a = 0; a < c.size(); ++a) c[a] += p[a];
  for (Rational& x : c) x /= static_cast<long>(points.size());
  return c;
}

}  // namespace flowcert::testing
