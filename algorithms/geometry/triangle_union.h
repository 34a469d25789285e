// Exact unions of closed convex polygons in a triangle, for the merged unstable-manifold sweep of
// h_Q (wrap_unstable.h): the sets the flow carries onto a Delaunay triangle from all its
// predecessors are joined before they are swept on, so a tetrahedron entered through several
// facets no longer splits its exit facets into one fragment per entry.
//
// Points are barycentric coordinates (b0, b1, b2) in the triangle (b0 + b1 + b2 = 1); the union
// lives on the chart (b1, b2), as a CGAL polygon set on an exact rational kernel (regularised
// Boolean operations: measure-zero parts are dropped, which the sweep may do since Um is closed
// and the flow continuous, wrap_unstable.h). Kept out of the header: CGAL's Boolean set
// operations are heavy to compile.
#pragma once

#include "flowcert/kernel/point_set.h"

#include <memory>
#include <vector>

namespace flowcert {

class TriangleUnion {
 public:
  TriangleUnion();
  ~TriangleUnion();
  TriangleUnion(TriangleUnion&&) noexcept;
  TriangleUnion& operator=(TriangleUnion&&) noexcept;

  /// Adds conv(polygon): barycentric points of a 2-dimensional convex set, any order.
  void add(const std::vector<ExactPoint>& polygon);
  void join(const TriangleUnion& other);
  bool empty() const;
  /// Whether the union is the closed triangle.
  bool whole() const;
  /// The closure of this minus `done`, as convex polygons with disjoint interiors (barycentric
  /// points, vertices in cyclic order; a vertical decomposition).
  std::vector<std::vector<ExactPoint>> convex_pieces_minus(const TriangleUnion& done) const;

 private:
  struct Set;
  std::unique_ptr<Set> set_;
};

}  // namespace flowcert
