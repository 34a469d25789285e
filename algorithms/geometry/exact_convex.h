// Small exact convex-geometry helpers on point lists (coordinates of any length: Cartesian, or
// barycentric in a simplex), for the unstable-manifold sweeps (wrap_unstable.h,
// unstable_weighted_3.h). Every decision is a sign of an exact rational.
#pragma once

#include "flowcert/kernel/point_set.h"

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

/// The points of the segments between points of `points` whose values (`value`, one per point,
/// of an affine f) have strictly opposite signs, at f = 0, and the points with f ≥ 0: a superset
/// of the vertices of conv(points) ∩ {f ≥ 0}, unpruned.
std::vector<ExactPoint> clip_candidates(const std::vector<ExactPoint>& points, const std::vector<Rational>& value);

/// conv(points) ∩ {f ≥ 0} for an affine f: clip_candidates pruned by planar_extreme_points (so for
/// sets of dimension ≤ 2).
template <class Affine>
std::vector<ExactPoint> clip_convex(const std::vector<ExactPoint>& points, const Affine& f) {
  std::vector<Rational> value;
  value.reserve(points.size());
  bool all_in = true;
  for (const ExactPoint& p : points) {
    value.push_back(f(p));
    if (sgn(value.back()) < 0) all_in = false;
  }
  if (all_in) return points;
  return planar_extreme_points(clip_candidates(points, value));
}

/// Barycentric points on the facet opposite vertex `drop` (coordinate `drop` zero), in the
/// facet's coordinates (that coordinate removed).
std::vector<ExactPoint> points_on_facet(const std::vector<ExactPoint>& points, std::size_t drop);

}  // namespace flowcert
