// TriangleUnion (algorithms/geometry/triangle_union.h): exact unions of convex polygons in a triangle, in
// barycentric coordinates, checked by exact areas (shoelace on the chart (b1, b2)).
#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/geometry/triangle_union.h"

#include <catch2/catch.hpp>

using flowcert::ExactPoint;
using flowcert::Rational;
using flowcert::TriangleUnion;

namespace {

/// The barycentric point of the chart point (x, y).
ExactPoint at(const Rational& x, const Rational& y) { return {Rational(1 - x - y), x, y}; }

/// Exact area on the chart of a convex polygon given by barycentric points.
Rational chart_area(const std::vector<ExactPoint>& polygon) {
  const std::vector<ExactPoint> hull = flowcert::planar_extreme_points(polygon);
  Rational twice = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const ExactPoint& a = hull[i];
    const ExactPoint& b = hull[(i + 1) % hull.size()];
    twice += a[1] * b[2] - a[2] * b[1];
  }
  return abs(twice) / 2;
}

Rational total_area(const std::vector<std::vector<ExactPoint>>& pieces) {
  Rational sum = 0;
  for (const auto& p : pieces) sum += chart_area(p);
  return sum;
}

}  // namespace

TEST_CASE("TriangleUnion: two halves make the whole triangle, and a difference is the other half", "[wrap][unstable]") {
  const ExactPoint e0 = at(0, 0), e1 = at(1, 0), e2 = at(0, 1), m = at(Rational(1, 2), Rational(1, 2));
  TriangleUnion first, both;
  first.add({e0, e1, m});
  REQUIRE_FALSE(first.empty());
  REQUIRE_FALSE(first.whole());
  both.add({e0, m, e2});
  both.join(first);
  REQUIRE(both.whole());
  const auto rest = both.convex_pieces_minus(first);
  REQUIRE(total_area(rest) == Rational(1, 4));
  for (const auto& piece : rest)
    for (const ExactPoint& p : piece) REQUIRE(p[1] <= p[2]);  // in the half b1 ≤ b2
  REQUIRE(first.convex_pieces_minus(both).empty());
  REQUIRE(TriangleUnion().empty());
}

TEST_CASE("TriangleUnion: a non-convex union is cut into convex pieces of its exact area", "[wrap][unstable]") {
  // two overlapping rectangles on the chart: an L-shaped union, area 1/16 + 1/16 − 1/64
  TriangleUnion u;
  const Rational q(1, 8), h(1, 4), e(1, 2);
  u.add({at(q, q), at(h + q, q), at(h + q, e - q), at(q, e - q)});  // [1/8, 3/8] × [1/8, 3/8]
  u.add({at(q + q, q + q), at(e, q + q), at(e, e), at(q + q, e)});  // [1/4, 1/2] × [1/4, 1/2]
  const auto pieces = u.convex_pieces_minus(TriangleUnion());
  REQUIRE(pieces.size() >= 2);  // not convex
  REQUIRE(total_area(pieces) == Rational(1, 16) + Rational(1, 16) - Rational(1, 64));
  for (const auto& piece : pieces) {
    for (const ExactPoint& p : piece) REQUIRE(p[0] + p[1] + p[2] == 1);
    REQUIRE(chart_area(piece) > 0);
  }
  // a piece of dimension below 2 is refused
  REQUIRE_THROWS_AS(u.add({at(0, 0), at(q, q)}), std::invalid_argument);
}
