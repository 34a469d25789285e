// Critical points of h_P and h_Q: Morse relation, filter/exact agreement, brute-force
// completeness, hand-derived cases. Thesis Sec. 2.1; DESIGN.md "Critical simplex".
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "support/brute_force.h"

#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <iostream>

using namespace flowcert;
using flowcert::testing::exact_points;
using flowcert::testing::brute_force_critical_simplices;
using flowcert::testing::brute_force_is_critical;

namespace {


// Random input for the property tests; the seed is printed by Catch on failure via INFO.
PointSet random_input(int dimension, bool weighted, std::uint64_t seed) {
  SampleRandom random(seed);
  const std::size_t n = 8 + random.next() % 48;
  return random_cube_points(n, dimension, seed * 7919 + 1, weighted ? 0.05 : 0.0);
}

std::vector<std::uint64_t> counts(std::initializer_list<std::uint64_t> c) { return c; }

bool has_degeneracy(const CriticalAnalysis& a, Assumption assumption,
                    const std::vector<SiteId>& simplex) {
  for (const Degeneracy& d : a.degeneracies)
    if (d.assumption == assumption && d.simplex == simplex) return true;
  return false;
}

}  // namespace

TEST_CASE("Morse relation on random general-position inputs", "[algorithms][critical]") {
  for (int dimension : {2, 3}) {
    for (bool weighted : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 500; ++seed) {
        INFO("dimension " << dimension << " weighted " << weighted << " seed " << seed);
        const PointSet sites = random_input(dimension, weighted, seed);
        const CriticalAnalysis a = find_critical_points(sites);
        REQUIRE(a.general_position());
        REQUIRE(a.euler_sum() == 1);
      }
    }
  }
}

TEST_CASE("filtered and pure-rational evaluation agree on every classification",
          "[algorithms][critical][filter]") {
  for (int dimension : {2, 3}) {
    for (bool weighted : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 500; ++seed) {
        INFO("dimension " << dimension << " weighted " << weighted << " seed " << seed);
        const PointSet sites = random_input(dimension, weighted, seed);
        const CriticalAnalysis filtered = find_critical_points(sites, {Evaluation::Filtered});
        const CriticalAnalysis exact = find_critical_points(sites, {Evaluation::ExactOnly});
        REQUIRE(filtered.critical == exact.critical);
        REQUIRE(filtered.critical_counts == exact.critical_counts);
        REQUIRE(filtered.degeneracies.size() == exact.degeneracies.size());
        REQUIRE(filtered.hidden_sites == exact.hidden_sites);
        REQUIRE(exact.filter.evaluations == 0);
      }
    }
  }
}

TEST_CASE("critical simplices equal the brute-force set on small inputs", "[algorithms][critical]") {
  // Independent of the triangulation: all subsets of ≤ n+1 sites tried from the definition.
  for (int dimension : {2, 3}) {
    for (bool weighted : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        INFO("dimension " << dimension << " weighted " << weighted << " seed " << seed);
        SampleRandom random(seed);
        const PointSet sites =
            random_cube_points(5 + random.next() % 7, dimension, seed + 100, weighted ? 0.3 : 0.0);
        const CriticalAnalysis a = find_critical_points(sites);
        REQUIRE(a.general_position());
        const Kernel kernel(sites, Evaluation::ExactOnly);
        REQUIRE(a.critical == brute_force_critical_simplices(kernel));
      }
    }
  }
}

TEST_CASE("equilateral triangle: one maximum, at the centroid", "[algorithms][critical][hand]") {
  // Double input: (0,0), (1,0), (1/2, y) with y the double nearest √3/2. By hand the
  // circumcenter is (1/2, (y² − 1/4)/(2y)); for y = √3/2 that is the centroid (1/2, √3/6).
  PointSet sites(2, false, ArithmeticMode::DoubleInput);
  const double y = 0.8660254037844386;
  sites.add_double({0.0, 0.0}, 0);
  sites.add_double({1.0, 0.0}, 0);
  sites.add_double({0.5, y}, 0);
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE(a.general_position());
  REQUIRE(a.critical_counts == counts({3, 3, 1}));
  const Kernel kernel(sites);
  const Simplex triangle{SiteId(0), SiteId(1), SiteId(2)};
  const ExactPoint z = kernel.weighted_circumcenter(triangle);
  const Rational ry(y);
  REQUIRE(z[0] == Rational(1, 2));
  REQUIRE(z[1] == (ry * ry - Rational(1, 4)) / (2 * ry));

  // Exactly equilateral with rational vertices: (1,0,0), (0,1,0), (0,0,1) in R³; the
  // circumcenter is the centroid (1/3, 1/3, 1/3).
  const PointSet space = exact_points(3, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}});
  const Kernel space_kernel(space);
  const ExactPoint c = space_kernel.weighted_circumcenter(Simplex{SiteId(0), SiteId(1), SiteId(2)});
  REQUIRE(c == ExactPoint{Rational(1, 3), Rational(1, 3), Rational(1, 3)});
  REQUIRE(space_kernel.circumcenter_barycentric_signs(Simplex{SiteId(0), SiteId(1), SiteId(2)}).all_positive());
}

TEST_CASE("obtuse triangle: no maximum, the long edge is not Gabriel", "[algorithms][critical][hand]") {
  // (0,0), (4,0), (1,1): the angle at (1,1) is obtuse (⟨(−1,−1),(3,−1)⟩ = −2 < 0), so the
  // circumcenter is outside and (1,1) lies inside the diametral circle of the long edge.
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {1, 1}});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE(a.general_position());
  REQUIRE(a.critical_counts == counts({3, 2, 0}));
  const Kernel kernel(sites);
  REQUIRE(kernel.side_of_orthogonal_sphere(Simplex{SiteId(0), SiteId(1)}, SiteId(2)) == CGAL::ON_BOUNDED_SIDE);
  REQUIRE(std::find(a.critical.begin(), a.critical.end(), Simplex{SiteId(0), SiteId(1)}) == a.critical.end());
  REQUIRE(kernel.circumcenter_barycentric_signs(Simplex{SiteId(0), SiteId(1), SiteId(2)}).any_negative());
}

TEST_CASE("regular tetrahedron: every face critical, one maximum at the centre", "[algorithms][critical][hand]") {
  // Vertices (1,1,1), (1,−1,−1), (−1,1,−1), (−1,−1,1); by hand: all 6 edges Gabriel (midpoint
  // radius² 2 < 6), all 4 faces Gabriel (radius² 24/9 < 48/9), the circumcenter is the origin.
  const PointSet sites = exact_points(3, {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  const CriticalAnalysis a = find_critical_points(sites);
  // The 4 sites are cospherical but n + 2 = 5 are needed for Assumption 1.3 in R³.
  REQUIRE(a.general_position());
  REQUIRE(a.critical_counts == counts({4, 6, 4, 1}));
  const Kernel kernel(sites);
  REQUIRE(kernel.weighted_circumcenter(Simplex{SiteId(0), SiteId(1), SiteId(2), SiteId(3)}) ==
          ExactPoint{0, 0, 0});
}

TEST_CASE("weighted: a heavy triangle hides a light site", "[algorithms][critical][hand][weighted]") {
  // A(0,0), B(4,0), C(1,3) weight 20; l = (1,1) weight 0. The lifted plane through A, B, C is
  // z = −20 + 4x + 2y, −14 at l, below l's lift 2: l is hidden. ABC is acute with equal
  // weights, so its circumcenter is a maximum; every edge is Gabriel (checked by hand).
  const PointSet sites = exact_points(2, {{0, 0}, {4, 0}, {1, 3}, {1, 1}}, {20, 20, 20, 0});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE(a.hidden_sites == std::vector<SiteId>{SiteId(3)});
  REQUIRE(a.general_position());
  REQUIRE(a.critical_counts == counts({3, 3, 1}));
  REQUIRE(a.euler_sum() == 1);
}

TEST_CASE("weighted: a site outside its own cell is not a minimum", "[algorithms][critical][hand][weighted]") {
  // A(0,0) w 0 next to B(1,0) w 10: π_B(A) = 1 − 10 < 0 = π_A(A), so A ∉ V_A, but V_A ≠ ∅
  // (it is x₁ ≤ −4.5 near A's side). C(0,20) w 0 is far.
  const PointSet sites = exact_points(2, {{0, 0}, {1, 0}, {0, 20}}, {0, 10, 0});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE(a.hidden_sites.empty());
  REQUIRE(std::find(a.critical.begin(), a.critical.end(), Simplex{SiteId(0)}) == a.critical.end());
  REQUIRE(a.critical_counts[0] == 2);
  if (a.general_position()) REQUIRE(a.euler_sum() == 1);
}

TEST_CASE("degenerate: four cocircular points", "[algorithms][critical][degenerate]") {
  const PointSet sites = exact_points(2, {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {5, -3}});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE_FALSE(a.general_position());
  REQUIRE(has_degeneracy(a, Assumption::VoronoiGeneralPosition, {SiteId(0), SiteId(1), SiteId(2), SiteId(3)}));
}

TEST_CASE("degenerate: a 10×10 grid names every unit square", "[algorithms][critical][degenerate]") {
  const PointSet grid = integer_grid_points(10);  // site i*10 + j is (i, j)
  const CriticalAnalysis a = find_critical_points(grid);
  REQUIRE_FALSE(a.general_position());
  std::size_t squares = 0, hull_sides = 0;
  for (const Degeneracy& d : a.degeneracies) {
    if (d.assumption != Assumption::VoronoiGeneralPosition) continue;
    if (d.simplex.size() == 4) {
      const std::uint32_t base = d.simplex[0].value();
      REQUIRE(d.simplex == std::vector<SiteId>{SiteId(base), SiteId(base + 1), SiteId(base + 10), SiteId(base + 11)});
      ++squares;
    } else {
      REQUIRE(d.simplex.size() == 10);  // one side of the hull
      ++hull_sides;
    }
  }
  REQUIRE(squares == 81);
  REQUIRE(hull_sides == 4);
}

TEST_CASE("degenerate: five cospherical points", "[algorithms][critical][degenerate]") {
  const PointSet sites = exact_points(3, {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE_FALSE(a.general_position());
  REQUIRE(has_degeneracy(a, Assumption::VoronoiGeneralPosition, {SiteId(0), SiteId(1), SiteId(2), SiteId(3), SiteId(4)}));
}

TEST_CASE("degenerate: rational points exactly on a circle and a sphere", "[algorithms][critical][degenerate]") {
  // Pythagorean points: (3/5, 4/5), (−4/5, 3/5), (5/13, −12/13), (−1, 0) on the unit circle.
  const std::vector<std::vector<Rational>> circle{
      {Rational(3, 5), Rational(4, 5)}, {Rational(-4, 5), Rational(3, 5)}, {Rational(5, 13), Rational(-12, 13)}, {-1, 0}};
  const CriticalAnalysis exact = find_critical_points(exact_points(2, circle));
  REQUIRE(has_degeneracy(exact, Assumption::VoronoiGeneralPosition, {SiteId(0), SiteId(1), SiteId(2), SiteId(3)}));
  REQUIRE(exact.arithmetic == ArithmeticMode::ExactRational);

  // Five rational points of norm 1 on the unit sphere, and (0,0,5) outside it: the unit sphere
  // is empty, so the five form one non-simplicial Delaunay cell.
  const std::vector<std::vector<Rational>> sphere{
      {Rational(1, 3), Rational(2, 3), Rational(2, 3)},   {Rational(2, 3), Rational(-1, 3), Rational(-2, 3)},
      {Rational(2, 7), Rational(-3, 7), Rational(6, 7)},  {Rational(-6, 7), Rational(2, 7), Rational(3, 7)},
      {Rational(-2, 3), Rational(-2, 3), Rational(1, 3)}, {0, 0, 5}};
  for (std::size_t i = 0; i < 5; ++i)
    REQUIRE(sphere[i][0] * sphere[i][0] + sphere[i][1] * sphere[i][1] + sphere[i][2] * sphere[i][2] == 1);
  const CriticalAnalysis on_sphere = find_critical_points(exact_points(3, sphere));
  REQUIRE_FALSE(on_sphere.general_position());
  REQUIRE(has_degeneracy(on_sphere, Assumption::VoronoiGeneralPosition, {SiteId(0), SiteId(1), SiteId(2), SiteId(3), SiteId(4)}));
}

TEST_CASE("degenerate: right triangle, circumcenter on the hypotenuse", "[algorithms][critical][degenerate]") {
  const PointSet sites = exact_points(2, {{0, 0}, {1, 0}, {0, 1}});
  const CriticalAnalysis a = find_critical_points(sites);
  REQUIRE_FALSE(a.general_position());
  // The triangle's z lies on its edge {1,2}; that edge's diametral circle passes through 0.
  REQUIRE(has_degeneracy(a, Assumption::CriticalGeneralPosition, {SiteId(0), SiteId(1), SiteId(2)}));
  REQUIRE(has_degeneracy(a, Assumption::CriticalGeneralPosition, {SiteId(1), SiteId(2)}));
  REQUIRE(a.critical_counts == counts({3, 2, 0}));  // degenerate ones are not counted
}

TEST_CASE("collinear and coplanar subsets of larger sets", "[algorithms][critical][degenerate]") {
  SampleRandom random(42);
  SECTION("interior collinear points in the plane: no misclassification") {
    PointSet sites(2, false, ArithmeticMode::ExactRational);
    for (int i = 0; i < 30; ++i) sites.add_exact({Rational(random.uniform(-1, 1)), Rational(random.uniform(-1, 1))}, 0);
    for (int k = -3; k <= 3; ++k) sites.add_exact({Rational(k, 7), Rational(1, 3) + Rational(k, 11)}, 0);
    const CriticalAnalysis a = find_critical_points(sites);
    const Kernel kernel(sites, Evaluation::ExactOnly);
    for (const Simplex& s : a.critical) REQUIRE(brute_force_is_critical(kernel, s));
    if (a.general_position()) REQUIRE(a.euler_sum() == 1);
  }
  SECTION("collinear hull points in the plane are reported") {
    PointSet sites(2, false, ArithmeticMode::ExactRational);
    for (int i = 0; i < 30; ++i) sites.add_exact({Rational(random.uniform(-1, 1)), Rational(random.uniform(-1, 1))}, 0);
    for (int k = -3; k <= 3; ++k) sites.add_exact({Rational(k, 2), Rational(-2)}, 0);  // ids 30..36
    const CriticalAnalysis a = find_critical_points(sites);
    bool found = false;
    for (const Degeneracy& d : a.degeneracies)
      found = found || (d.assumption == Assumption::VoronoiGeneralPosition && d.simplex.size() == 7 && d.simplex.front() == SiteId(30));
    REQUIRE(found);
  }
  SECTION("coplanar hull points in space are reported") {
    PointSet sites(3, false, ArithmeticMode::ExactRational);
    for (int i = 0; i < 40; ++i)
      sites.add_exact({Rational(random.uniform(-1, 1)), Rational(random.uniform(-1, 1)), Rational(random.uniform(-1, 1))}, 0);
    for (int k = 0; k < 5; ++k) sites.add_exact({Rational(k * k, 5) - 2, Rational(k, 3) - 1, Rational(-3)}, 0);
    const CriticalAnalysis a = find_critical_points(sites);
    bool found = false;
    for (const Degeneracy& d : a.degeneracies)
      found = found || (d.assumption == Assumption::VoronoiGeneralPosition && d.simplex.front() == SiteId(40));
    REQUIRE(found);
    const Kernel kernel(sites, Evaluation::ExactOnly);
    for (const Simplex& s : a.critical) REQUIRE(brute_force_is_critical(kernel, s));
  }
}

TEST_CASE("the classification passes give the same analysis on any number of workers", "[critical][threads]") {
  // CriticalOptions::threads cuts each pass into ranges merged in range order: the simplices,
  // the degeneracies (Assumption 1.3 groups, 2.2 witnesses) and their order must not change.
  std::vector<std::pair<std::string, PointSet>> inputs;
  inputs.emplace_back("torus", random_torus_points(3000, 2.0, 0.7, 5));
  inputs.emplace_back("weighted cube", random_cube_points(1500, 3, 9, 0.05));
  // Every unit cube cospherical, hull faces coplanar; large enough (≥ kParallelPassMinimumCells
  // cells) for the passes to run on several workers at all.
  std::vector<std::vector<double>> lattice;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 10; ++k) lattice.push_back({double(i), double(j), double(k)});
  PointSet grid(3, false, ArithmeticMode::DoubleInput);
  for (const auto& p : lattice) grid.add_double(p, 0.0);
  inputs.emplace_back("lattice", grid);
  for (const auto& [name, sites] : inputs) {
    INFO(name);
    CriticalOptions sequential;
    sequential.threads = 1;
    const CriticalAnalysis one = find_critical_points(sites, sequential);
    REQUIRE(one.critical.size() > 0);
    REQUIRE(DelaunayComplex(sites).cell_count() >= 4096);  // kParallelPassMinimumCells
    for (unsigned threads : {2u, 3u, 7u}) {
      CriticalOptions options;
      options.threads = threads;
      const CriticalAnalysis many = find_critical_points(sites, options);
      INFO("threads " << threads);
      REQUIRE(many.critical == one.critical);
      REQUIRE(many.critical_counts == one.critical_counts);
      REQUIRE(many.delaunay_simplices == one.delaunay_simplices);
      REQUIRE(many.filter.evaluations == one.filter.evaluations);
      REQUIRE(many.degeneracies.size() == one.degeneracies.size());
      for (std::size_t i = 0; i < one.degeneracies.size(); ++i) {
        REQUIRE(many.degeneracies[i].assumption == one.degeneracies[i].assumption);
        REQUIRE(many.degeneracies[i].simplex == one.degeneracies[i].simplex);
        REQUIRE(many.degeneracies[i].detail == one.degeneracies[i].detail);
        REQUIRE(many.degeneracies[i].witness == one.degeneracies[i].witness);
      }
    }
    if (name == "lattice") REQUIRE(!one.degeneracies.empty());
  }
}
