// β₀, β₁ of unions of closed convex sets in the plane by the exact nerve (convex_nerve_2.h), on
// configurations whose topology is known by construction.
#include "flowcert/algorithms/topology/convex_nerve_2.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using flowcert::topology::convex_union_betti_2;

namespace {
ExactPoint P(long x, long y) { return {Rational(x), Rational(y)}; }
std::vector<int> b2(const std::vector<std::vector<ExactPoint>>& pieces) { return convex_union_betti_2(pieces).betti_z2; }
}  // namespace

TEST_CASE("convex nerve: a square annulus of four trapezoids has one hole, a disk none", "[topology][nerve]") {
  // outer square [0,4]², inner [1,3]²: four trapezoids meeting along the diagonals' segments
  const std::vector<std::vector<ExactPoint>> annulus{{P(0, 0), P(4, 0), P(3, 1), P(1, 1)},
                                                     {P(4, 0), P(4, 4), P(3, 3), P(3, 1)},
                                                     {P(4, 4), P(0, 4), P(1, 3), P(3, 3)},
                                                     {P(0, 4), P(0, 0), P(1, 1), P(1, 3)}};
  const auto a = convex_union_betti_2(annulus);
  CHECK(a.betti_z2 == std::vector<int>{1, 1});
  CHECK(a.betti_z3 == std::vector<int>{1, 1});
  CHECK(a.meeting_pairs == 4);  // each trapezoid meets its two neighbours only
  CHECK(a.meeting_triples == 0);
  // the same with the hole filled (clockwise orientation on purpose)
  std::vector<std::vector<ExactPoint>> disk = annulus;
  disk.push_back({P(1, 1), P(1, 3), P(3, 3), P(3, 1)});
  CHECK(b2(disk) == std::vector<int>{1, 0});
}

TEST_CASE("convex nerve: three segments bounding a triangle make a loop, three overlapping triangles do not", "[topology][nerve]") {
  // every two meet, no point is common to all three: the nerve is a hollow triangle
  CHECK(b2({{P(0, 0), P(4, 0)}, {P(4, 0), P(0, 4)}, {P(0, 4), P(0, 0)}}) == std::vector<int>{1, 1});
  // every two meet and all three share (1, 1): a filled triangle
  CHECK(b2({{P(0, 0), P(3, 0), P(0, 3)}, {P(0, 0), P(3, 3), P(0, 2)}, {P(0, 0), P(2, 0), P(3, 3)}}) == std::vector<int>{1, 0});
  // two segments crossing at an interior point, and a point on neither: two components
  CHECK(b2({{P(0, 0), P(2, 2)}, {P(0, 2), P(2, 0)}, {P(5, 5)}}) == std::vector<int>{2, 0});
  // a point exactly on a segment is connected to it; a collinear "polygon" is its segment
  CHECK(b2({{P(0, 0), P(4, 4)}, {P(3, 3)}, {P(4, 4), P(5, 5), P(6, 6)}}) == std::vector<int>{1, 0});
}

TEST_CASE("convex nerve: bad pieces are refused", "[topology][nerve]") {
  CHECK_THROWS_AS(convex_union_betti_2({{}}), std::invalid_argument);
  CHECK_THROWS_AS(convex_union_betti_2({{ExactPoint{1, 2, 3}}}), std::invalid_argument);
  // a non-convex quadrilateral (a dart)
  CHECK_THROWS_AS(convex_union_betti_2({{P(0, 0), P(4, 0), P(1, 1), P(0, 4)}}), std::invalid_argument);
  CHECK(convex_union_betti_2({}).betti_z2 == std::vector<int>{0, 0});
}
