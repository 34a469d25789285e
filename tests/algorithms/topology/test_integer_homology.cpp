// Cross-check: GUDHI's Betti numbers over Z/2 and Z/3 against an independent Smith-normal-form
// computation of integral homology (universal coefficient theorem), on small complexes.
#include "flowcert/algorithms/topology/topology_summary.h"
#include "tests/algorithms/topology/integer_homology.h"
#include "tests/algorithms/topology/standard_complexes.h"

#include <catch2/catch.hpp>

#include <random>

using namespace flowcert::topology;
using namespace flowcert::topology::test;

namespace {

void require_gudhi_matches_smith(const SimplicialComplex& complex) {
  const IntegerHomology h = integer_homology(complex);
  const TopologySummary s = summarize(complex, {2, 3, 5});
  REQUIRE(s.betti_over(2) == h.betti_mod(2));
  REQUIRE(s.betti_over(3) == h.betti_mod(3));
  REQUIRE(s.betti_over(5) == h.betti_mod(5));
}

}  // namespace

TEST_CASE("Smith normal form of known integer matrices", "[topology][smith]") {
  using M = std::vector<std::vector<mpz_class>>;
  // diag(2, 3) ~ diag(1, 6): the invariant factors must divide each other.
  REQUIRE(smith_invariant_factors(M{{2, 0}, {0, 3}}) == std::vector<mpz_class>{1, 6});
  REQUIRE(smith_invariant_factors(M{{2, 4, 4}, {-6, 6, 12}, {10, -4, -16}}) == std::vector<mpz_class>{2, 6, 12});
  REQUIRE(smith_invariant_factors(M{{0, 0}, {0, 0}}).empty());
  REQUIRE(smith_invariant_factors(M{{4, 6}}) == std::vector<mpz_class>{2});
}

TEST_CASE("integral homology of the standard surfaces (Smith normal form)", "[topology][smith]") {
  using Z = std::vector<mpz_class>;
  SECTION("RP^2: H = (Z, Z/2, 0)") {
    const IntegerHomology h = integer_homology(projective_plane().complex());
    REQUIRE(h.free_rank == std::vector<int>{1, 0, 0});
    REQUIRE(h.torsion[1] == Z{2});
    REQUIRE(h.betti_mod(2) == std::vector<int>{1, 1, 1});
    REQUIRE(h.betti_mod(3) == std::vector<int>{1, 0, 0});
    // ... and GUDHI agrees: the Z/2 and Z/3 Betti numbers differ because of the Z/2 torsion.
    const TopologySummary s = summarize(projective_plane().complex());
    REQUIRE(s.betti_over(2) == std::vector<int>{1, 1, 1});
    REQUIRE(s.betti_over(3) == std::vector<int>{1, 0, 0});
    REQUIRE(s.betti_over(2) != s.betti_over(3));
  }
  SECTION("Klein bottle: H = (Z, Z + Z/2, 0)") {
    const IntegerHomology h = integer_homology(klein_bottle(4, 4).complex());
    REQUIRE(h.free_rank == std::vector<int>{1, 1, 0});
    REQUIRE(h.torsion[1] == Z{2});
    REQUIRE(h.torsion[2].empty());
  }
  SECTION("torus: H = (Z, Z^2, Z), torsion-free") {
    const IntegerHomology h = integer_homology(torus(3, 3).complex());
    REQUIRE(h.free_rank == std::vector<int>{1, 2, 1});
    for (const auto& t : h.torsion) REQUIRE(t.empty());
  }
  SECTION("solid torus: H = (Z, Z, 0, 0)") {
    const IntegerHomology h = integer_homology(solid_torus(3).complex());
    REQUIRE(h.free_rank == std::vector<int>{1, 1, 0, 0});
  }
}

TEST_CASE("GUDHI Betti numbers over Z/2, Z/3, Z/5 equal those from Smith normal form",
          "[topology][smith]") {
  require_gudhi_matches_smith(tetrahedron_boundary().complex());
  require_gudhi_matches_smith(torus(3, 4).complex());
  require_gudhi_matches_smith(klein_bottle(4, 3).complex());
  require_gudhi_matches_smith(projective_plane().complex());
  require_gudhi_matches_smith(mobius_strip(3).complex());
  require_gudhi_matches_smith(connected_sum(torus(3, 3), projective_plane()).complex());
  require_gudhi_matches_smith(solid_torus(3).complex());
  require_gudhi_matches_smith(disjoint_union(projective_plane(), klein_bottle(4, 4)).complex());

  const std::uint32_t seed = std::random_device{}();
  INFO("seed " << seed);
  std::mt19937 random(seed);
  for (int trial = 0; trial < 25; ++trial) {
    INFO("trial " << trial);
    require_gudhi_matches_smith(random_complex(static_cast<std::uint32_t>(random()), 6 + static_cast<int>(random() % 3),
                                               2 + static_cast<int>(random() % 10), 1 + static_cast<int>(random() % 3))
                                    .complex());
  }
}
