// Kernel predicates and constructions against hand-derived values (DESIGN.md, thesis 2.1).
#include "flowcert/kernel/power_kernel.h"

#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <array>
#include <iostream>
#include <vector>
#include <random>

using namespace flowcert;
using flowcert::testing::exact_points;

namespace {
const Simplex edge01{SiteId(0), SiteId(1)};
const Simplex triangle012{SiteId(0), SiteId(1), SiteId(2)};
}  // namespace

TEST_CASE("weighted circumcenter and barycentric signs", "[kernel]") {
  // Obtuse (0,0), (4,0), (1,1): circumcenter (2, −1) by hand (x = 2 from the first bisector,
  // then 2x + 2y = 2).
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {1, 1}});
  const Kernel kernel(sites);
  REQUIRE(kernel.weighted_circumcenter(triangle012) == ExactPoint{2, -1});
  const BarycentricSigns signs = kernel.circumcenter_barycentric_signs(triangle012);
  REQUIRE(signs.size == 3);
  REQUIRE(signs.signs[2] == CGAL::NEGATIVE);  // opposite the obtuse vertex... (1,1) side
  REQUIRE(signs.signs[0] == CGAL::POSITIVE);
  REQUIRE(signs.signs[1] == CGAL::POSITIVE);
  REQUIRE(kernel.circumcenter_power(triangle012) == 5);  // ‖(2,−1)‖²
  // Weighted edge: (0,0) w 1 and (2,0) w 0 have equal power at x₁ = 5/4.
  const PointSet weighted = exact_points(2, {{0, 0}, {2, 0}, {0, -50}}, {1, 0, 0});
  const Kernel wk(weighted);
  REQUIRE(wk.weighted_circumcenter(edge01) == ExactPoint{Rational(5, 4), 0});
  REQUIRE(wk.circumcenter_power(edge01) == Rational(25, 16) - 1);
  // Projection of an arbitrary point: (3, 7) projects onto the edge's line at x₁ = 3 > 2.
  const BarycentricSigns outside = wk.barycentric_signs(edge01, ExactPoint{3, 7});
  REQUIRE(outside.signs[0] == CGAL::NEGATIVE);
  REQUIRE(outside.signs[1] == CGAL::POSITIVE);
  const BarycentricSigns at_vertex = wk.barycentric_signs(edge01, ExactPoint{2, 7});
  REQUIRE(at_vertex.signs[0] == CGAL::ZERO);
}

TEST_CASE("side of the smallest orthogonal sphere is three-valued", "[kernel]") {
  // Edge (0,0)-(2,0): diametral circle centre (1,0), radius 1.
  const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {1, 1}, {1, Rational(1, 2)}, {1, 2}});
  const Kernel kernel(sites);
  REQUIRE(kernel.side_of_orthogonal_sphere(edge01, SiteId(2)) == CGAL::ON_BOUNDARY);
  REQUIRE(kernel.side_of_orthogonal_sphere(edge01, SiteId(3)) == CGAL::ON_BOUNDED_SIDE);
  REQUIRE(kernel.side_of_orthogonal_sphere(edge01, SiteId(4)) == CGAL::ON_UNBOUNDED_SIDE);
  // Weighted vertex: site 1 with weight 5 makes (0,0) lie outside its own cell:
  // π_1((0,0)) = 4 − 5 < 0 = π_0((0,0)).
  const PointSet weighted = exact_points(2, {{0, 0}, {2, 0}, {0, 9}}, {0, 5, 0});
  const Kernel wk(weighted);
  REQUIRE(wk.side_of_orthogonal_sphere(Simplex{SiteId(0)}, SiteId(1)) == CGAL::ON_BOUNDED_SIDE);
  REQUIRE(wk.side_of_orthogonal_sphere(Simplex{SiteId(0)}, SiteId(2)) == CGAL::ON_UNBOUNDED_SIDE);
}

TEST_CASE("flat simplices are detected exactly", "[kernel]") {
  const PointSet sites = exact_points(3, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  const Kernel kernel(sites);
  REQUIRE(kernel.is_flat(triangle012));  // collinear
  REQUIRE(kernel.is_flat(Simplex{SiteId(0), SiteId(3), SiteId(4), SiteId(5)}));  // coplanar
  REQUIRE_FALSE(kernel.is_flat(Simplex{SiteId(0), SiteId(1), SiteId(3), SiteId(4)}));
  REQUIRE_THROWS_AS(kernel.circumcenter_barycentric_signs(triangle012), std::invalid_argument);
}

TEST_CASE("driver: the closest point of σ to z(σ) and its face", "[kernel][driver]") {
  // Obtuse triangle: z = (2,−1), closest point of the triangle is the midpoint (2,0) of the
  // long edge {0,1}.
  const PointSet obtuse = exact_points(2, {{0, 0}, {4, 0}, {1, 1}});
  const Driver d = Kernel(obtuse).driver(triangle012);
  REQUIRE(d.face == edge01);
  REQUIRE(d.point == ExactPoint{2, 0});
  // Acute triangle: centred, d(σ) = z(σ).
  const PointSet acute = exact_points(2, {{0, 0}, {4, 0}, {2, 3}});
  const Kernel acute_kernel(acute);
  const Driver centred = acute_kernel.driver(triangle012);
  REQUIRE(centred.face == triangle012);
  REQUIRE(centred.point == acute_kernel.weighted_circumcenter(triangle012));
  // Corner tetrahedron: circumcenter (1/2,1/2,1/2) lies beyond the face x+y+z = 1, whose
  // circumcenter (1/3,1/3,1/3) is the closest point.
  const PointSet corner = exact_points(3, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const Kernel corner_kernel(corner);
  const Simplex tet{SiteId(0), SiteId(1), SiteId(2), SiteId(3)};
  REQUIRE(corner_kernel.weighted_circumcenter(tet) == ExactPoint{Rational(1, 2), Rational(1, 2), Rational(1, 2)});
  const Driver face = corner_kernel.driver(tet);
  REQUIRE(face.face == Simplex{SiteId(1), SiteId(2), SiteId(3)});
  REQUIRE(face.point == ExactPoint{Rational(1, 3), Rational(1, 3), Rational(1, 3)});
}

TEST_CASE("generalized gradient v_Q(x) = 2(x − d_Q(x))", "[kernel][gradient]") {
  const PointSet sites = exact_points(2, {{0, 0}, {2, 0}, {0, 10}});
  const Kernel kernel(sites);
  SECTION("inside a cell: the ordinary gradient") {
    const GeneralizedGradient g = kernel.generalized_gradient({Rational(1, 3), Rational(-1)});
    REQUIRE(g.closest_sites == std::vector<SiteId>{SiteId(0)});
    REQUIRE(g.voronoi_face_dimension == 2);
    REQUIRE(g.vector == ExactPoint{Rational(2, 3), -2});
    REQUIRE(g.h == Rational(1, 9) + 1);
  }
  SECTION("on a Voronoi edge: driven by the closest point of the Delaunay edge") {
    const GeneralizedGradient g = kernel.generalized_gradient({1, Rational(1, 2)});
    REQUIRE(g.closest_sites == std::vector<SiteId>{SiteId(0), SiteId(1)});
    REQUIRE(g.voronoi_face_dimension == 1);
    REQUIRE(g.driver == ExactPoint{1, 0});
    REQUIRE(g.driver_face == edge01);
    REQUIRE(g.vector == ExactPoint{0, 1});
    REQUIRE_FALSE(g.critical());
  }
  SECTION("at the critical point of a Gabriel edge") {
    const GeneralizedGradient g = kernel.generalized_gradient({1, 0});
    REQUIRE(g.critical());
  }
  SECTION("at the Voronoi vertex of an obtuse triangle: not critical") {
    const PointSet obtuse = exact_points(2, {{0, 0}, {4, 0}, {1, 1}});
    const GeneralizedGradient g = Kernel(obtuse).generalized_gradient({2, -1});
    REQUIRE(g.closest_sites.size() == 3);
    REQUIRE(g.voronoi_face_dimension == 0);
    REQUIRE(g.driver == ExactPoint{2, 0});
    REQUIRE(g.vector == ExactPoint{0, -2});
  }
  SECTION("weighted sites") {
    const PointSet weighted = exact_points(2, {{0, 0}, {2, 0}, {0, -50}}, {1, 0, 0});
    const GeneralizedGradient g = Kernel(weighted).generalized_gradient({Rational(5, 4), 3});
    REQUIRE(g.closest_sites == std::vector<SiteId>{SiteId(0), SiteId(1)});
    REQUIRE(g.driver == ExactPoint{Rational(5, 4), 0});
    REQUIRE(g.vector == ExactPoint{0, 6});
  }
}

TEST_CASE("filter failures are counted and fall back to the exact answer", "[kernel][filter]") {
  // Decimal coordinates make the double circle test round off near zero.
  PointSet sites(2, false, ArithmeticMode::DoubleInput);
  sites.add_double({0.1, 0.1}, 0);
  sites.add_double({1.1, 0.1}, 0);
  sites.add_double({0.1, 1.1}, 0);
  sites.add_double({1.1, 1.1}, 0);
  const Kernel filtered(sites, Evaluation::Filtered);
  const Kernel exact(sites, Evaluation::ExactOnly);
  const CGAL::Bounded_side a = filtered.side_of_orthogonal_sphere(triangle012, SiteId(3));
  REQUIRE(filtered.stats().evaluations == 1);
  REQUIRE(filtered.stats().failures == 1);
  REQUIRE(a == exact.side_of_orthogonal_sphere(triangle012, SiteId(3)));
  REQUIRE(exact.stats().evaluations == 0);
}

TEST_CASE("circumcenter power intervals enclose the exact value, and the comparison is exact on ties",
          "[kernel][filter]") {
  // Non-dyadic exact-rational sites (their intervals have width) and double-input sites.
  const std::uint64_t seed = 20261213;
  std::cout << "[kernel] circumcenter power intervals, seed " << seed << "\n";
  std::mt19937_64 random(seed);
  for (int dim : {2, 3}) {
    for (ArithmeticMode mode : {ArithmeticMode::ExactRational, ArithmeticMode::DoubleInput}) {
      PointSet sites(dim, false, mode);
      for (int i = 0; i < 8; ++i) {
        std::vector<Rational> x;
        for (int a = 0; a < dim; ++a) x.emplace_back(static_cast<long>(random() % 2001) - 1000, 3 * 97);
        if (mode == ArithmeticMode::ExactRational) {
          sites.add_exact(x, Rational(0));
        } else {
          std::vector<double> d;
          for (const Rational& c : x) d.push_back(c.get_d());
          sites.add_double(d, 0);
        }
      }
      const Kernel kernel(sites);
      for (unsigned mask = 1; mask < (1u << 8); ++mask) {
        const int k = __builtin_popcount(mask);
        if (k > dim + 1) continue;
        std::vector<SiteId> v;
        for (std::uint32_t i = 0; i < 8; ++i)
          if (mask & (1u << i)) v.emplace_back(i);
        const Simplex s(v);
        if (k > 1 && kernel.is_flat(s)) continue;
        const Rational exact = kernel.circumcenter_power(s);
        const Interval enclosure = kernel.circumcenter_power_interval(s);
        INFO("dim " << dim << " mask " << mask);
        REQUIRE(Rational(enclosure.inf()) <= exact);
        REQUIRE(exact <= Rational(enclosure.sup()));
      }
    }
  }
  // Exact ties: the two triangles of a square share their circumcircle, and a translated copy of
  // a triangle has the same circumradius; the intervals overlap, the exact stage says EQUAL.
  const Rational t(1, 3);
  const PointSet square = exact_points(2, {{0, 0}, {t, 0}, {t, t}, {0, t}, {5 * t, 7 * t}, {6 * t, 7 * t}, {6 * t, 8 * t}});
  for (Evaluation evaluation : {Evaluation::Filtered, Evaluation::ExactOnly}) {
    const Kernel kernel(square, evaluation);
    const Simplex a{SiteId(0), SiteId(1), SiteId(2)}, b{SiteId(0), SiteId(2), SiteId(3)}, c{SiteId(4), SiteId(5), SiteId(6)};
    const Simplex edge{SiteId(0), SiteId(1)};
    bool exact_used = false;
    REQUIRE(kernel.compare_circumcenter_power(a, kernel.circumcenter_power_interval(a), b,
                                              kernel.circumcenter_power_interval(b), &exact_used) == CGAL::EQUAL);
    REQUIRE(exact_used);
    REQUIRE(kernel.compare_circumcenter_power(a, kernel.circumcenter_power_interval(a), c,
                                              kernel.circumcenter_power_interval(c), &exact_used) == CGAL::EQUAL);
    REQUIRE(exact_used);
    // R²(edge) = 1/36 < R²(a) = 1/18: decided by the intervals when filtered.
    REQUIRE(kernel.compare_circumcenter_power(edge, kernel.circumcenter_power_interval(edge), a,
                                              kernel.circumcenter_power_interval(a), &exact_used) == CGAL::SMALLER);
    REQUIRE(exact_used == (evaluation == Evaluation::ExactOnly));
    REQUIRE(kernel.compare_circumcenter_power(a, kernel.circumcenter_power_interval(a), edge,
                                              kernel.circumcenter_power_interval(edge)) == CGAL::LARGER);
  }
}

TEST_CASE("closed-form integer circumcenters and Voronoi-face drivers equal the Gram and projection forms",
          "[kernel][driver]") {
  // The filtered kernel builds unweighted circumcenters in closed form on integers and finds
  // drivers from site predicates alone (driver_of_voronoi_face); the exact-only kernel keeps the
  // Gram system and the projection of x. Random simplices, a flat one, and the Voronoi faces of
  // random points (A_Q(x) of an exact x, and of a circumcenter: a Voronoi vertex).
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  for (int dimension : {2, 3}) {
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<std::vector<Rational>> rows;
      for (int i = 0; i < 12; ++i) {
        std::vector<Rational> row;
        for (int a = 0; a < dimension; ++a) row.push_back(Rational(coordinate(random)));
        rows.push_back(row);
      }
      rows.push_back({Rational(1, 3), Rational(2, 7), Rational(5, 11)});
      rows.back().resize(static_cast<std::size_t>(dimension));
      const PointSet sites = exact_points(dimension, rows);
      const Kernel filtered(sites), exact(sites, Evaluation::ExactOnly);
      for (int k = 1; k <= dimension; ++k) {
        std::vector<SiteId> vertices;
        for (int i = 0; i <= k; ++i) vertices.push_back(SiteId(static_cast<std::uint32_t>((trial + 3 * i) % 13)));
        const Simplex sigma(vertices);
        INFO("dimension " << dimension << " trial " << trial << " k " << k);
        REQUIRE(filtered.weighted_circumcenter(sigma) == exact.weighted_circumcenter(sigma));
        const ExactPoint z = exact.weighted_circumcenter(sigma);
        for (const ExactPoint& x : {z, ExactPoint(sites.exact_point(SiteId(0)))}) {
          ExactPoint y = x;
          for (Rational& c : y) c += Rational(1, 97);
          const GeneralizedGradient g = exact.generalized_gradient(y);
          const Driver by_sites = filtered.driver_of_voronoi_face(g.closest_sites);
          const Driver by_projection = exact.closest_point_of_hull(g.closest_sites, y);
          REQUIRE(by_sites.face == by_projection.face);
          REQUIRE(by_sites.point == by_projection.point);
        }
        // z(σ) is equidistant to σ's vertices: the driver of σ's Voronoi face is d(σ)
        const Driver of_face = filtered.driver_of_voronoi_face(sigma.vertices());
        const Driver of_simplex = exact.closest_point_of_hull(sigma.vertices(), z);
        REQUIRE(of_face.face == of_simplex.face);
        REQUIRE(of_face.point == of_simplex.point);
      }
    }
  }
  // double input (the dyadic integer path): zeros, negative and extreme exponents
  for (double scale : {1.0, 1e-200, 1e200, -3.0e-5}) {
    PointSet doubles(3, false, ArithmeticMode::DoubleInput);
    doubles.add_double({0, 0, 0}, 0);
    doubles.add_double({2 * scale, 0, 0}, 0);
    doubles.add_double({0, 3 * scale, 0.1 * scale}, 0);
    doubles.add_double({0.7 * scale, 0, 0.5 * scale}, 0);
    const Kernel filtered(doubles), exact(doubles, Evaluation::ExactOnly);
    for (const Simplex& sigma : {Simplex{SiteId(0), SiteId(1)}, Simplex{SiteId(0), SiteId(2), SiteId(3)},
                                 Simplex{SiteId(0), SiteId(1), SiteId(2), SiteId(3)}}) {
      INFO("scale " << scale << " simplex of " << sigma.size());
      REQUIRE(filtered.weighted_circumcenter(sigma) == exact.weighted_circumcenter(sigma));
    }
  }
  const PointSet collinear = exact_points(3, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  REQUIRE_THROWS_AS(Kernel(collinear).weighted_circumcenter(Simplex{SiteId(0), SiteId(1), SiteId(2)}),
                    std::invalid_argument);
}

TEST_CASE("the circumcenter memo of double-input sites keeps planar and spatial simplices apart", "[kernel]") {
  // Kernel::weighted_circumcenter memoizes by coordinates: a triangle of the plane and the same
  // triangle at z = 0 in R³ share them, not their circumcenter's dimension (by hand: (1/2, 1/2)).
  PointSet plane(2, false, ArithmeticMode::DoubleInput), space(3, false, ArithmeticMode::DoubleInput);
  for (const auto& p : std::vector<std::array<double, 2>>{{0, 0}, {1, 0}, {0, 1}}) {
    plane.add_double({p[0], p[1]}, 0);
    space.add_double({p[0], p[1], -0.0}, 0);  // −0 equals +0 for the memo as for the coordinates
  }
  for (int round = 0; round < 2; ++round) {  // the second round reads the memo
    REQUIRE(Kernel(plane).weighted_circumcenter(triangle012) == ExactPoint{Rational(1, 2), Rational(1, 2)});
    REQUIRE(Kernel(space).weighted_circumcenter(triangle012) == ExactPoint{Rational(1, 2), Rational(1, 2), 0});
    // the eager-exact reference never reads the memo and agrees
    REQUIRE(Kernel(space, Evaluation::ExactOnly).weighted_circumcenter(triangle012) ==
            ExactPoint{Rational(1, 2), Rational(1, 2), 0});
  }
}
