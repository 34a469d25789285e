// Small exact convex-geometry helpers on point lists (coordinates of any length: Cartesian, or
// barycentric in a simplex), for the unstable-manifold sweeps (wrap_unstable.h,
// unstable_weighted_3.h). Every decision is a sign of an exact rational.
#pragma once

#include "kernel/point_set.h"

#include <utility>
#include <vector>

namespace flowcert {

/// The extreme points of a finite set of exact points whose affine hull has dimension ≤ 2, in
/// cyclic order (a planar convex hull on two coordinates independent on that plane; collinear
/// points are not extreme; two ends for a segment). A set of dimension 3 is returned sorted and
/// deduplicated, unpruned.
std::vector<ExactPoint> planar_extreme_points(std::vector<ExactPoint> points);

/// The dimension of the affine hull of a non-empty point set (exact elimination).
int affine_dimension(const std::vector<ExactPoint>& points);

/// Whether the exact point x lies in the closed convex hull of `points` (x lies in a simplex
/// spanned by at most d + 1 of them, d the dimension of their hull: Carathéodory). For small sets:
/// O(m^(d+1)) in their number m.
bool convex_hull_contains(const std::vector<ExactPoint>& points, const ExactPoint& x);

/// conv(points) ∩ {f ≥ 0} for an affine f, by its values at the points: the points with f ≥ 0 and
/// the zero of f on every segment between points of opposite signs (a superset of the new
/// vertices), pruned by planar_extreme_points (so for sets of dimension ≤ 2).
template <class Affine>
std::vector<ExactPoint> clip_convex(const std::vector<ExactPoint>& pts, const Affine& f) {
  std::vector<Rational> value;
  value.reserve(pts.size());
  bool all_in = true;
  for (const ExactPoint& p : pts) {
    value.push_back(f(p));
    if (sgn(value.back()) < 0) all_in = false;
  }
  if (all_in) return pts;
  std::vector<ExactPoint> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (sgn(value[i]) >= 0) out.push_back(pts[i]);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (sgn(value[i]) <= 0) continue;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (sgn(value[k]) >= 0) continue;
      const Rational denominator = value[i] - value[k];
      ExactPoint q(pts[i].size());
      for (std::size_t a = 0; a < q.size(); ++a) q[a] = (value[i] * pts[k][a] - value[k] * pts[i][a]) / denominator;
      out.push_back(std::move(q));
    }
  }
  return planar_extreme_points(std::move(out));
}

}  // namespace flowcert
