// Small exact point sets written inline in tests.
#pragma once

#include "kernel/point_set.h"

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

}  // namespace flowcert::testing
