#include "flowcert/io/point_io.h"

#include <catch2/catch.hpp>

using namespace flowcert;

TEST_CASE("point files: separators, comments, exact and double modes", "[kernel][io]") {
  const std::string text = "# header comment\n0.1, 0.2\n\n 3/4\t-1e-2  # trailing comment\n5 6\n";
  PointReadOptions exact;
  exact.mode = ArithmeticMode::ExactRational;
  const PointReadResult e = parse_points(text, "t", exact);
  REQUIRE(e.sites.size() == 3);
  REQUIRE(e.sites.dimension() == 2);
  REQUIRE(e.sites.exact(SiteId(0), 0) == Rational(1, 10));
  REQUIRE(e.sites.exact(SiteId(1), 0) == Rational(3, 4));
  REQUIRE(e.sites.exact(SiteId(1), 1) == Rational(-1, 100));
  REQUIRE(e.source_line == std::vector<std::size_t>{2, 4, 5});
  const PointReadResult d = parse_points(text, "t", PointReadOptions{});
  REQUIRE(d.sites.mode() == ArithmeticMode::DoubleInput);
  REQUIRE(d.sites.approx(SiteId(0), 0) == 0.1);
  REQUIRE(d.sites.exact(SiteId(0), 0) == Rational(0.1));
  REQUIRE(d.sites.exact(SiteId(0), 0) != Rational(1, 10));  // the nearest double, stated
  REQUIRE(d.sites.approx(SiteId(1), 0) == 0.75);
}

TEST_CASE("point files: weights, OFF, duplicates", "[kernel][io]") {
  PointReadOptions weighted;
  weighted.weighted = true;
  const PointReadResult w = parse_points("0 0 1\n1 0 2\n0 1 0.5\n", "w", weighted);
  REQUIRE(w.sites.dimension() == 2);
  REQUIRE(w.sites.weighted());
  REQUIRE(w.sites.approx_weight(SiteId(2)) == 0.5);
  // Same coordinates, different weights: not duplicates (the lighter is hidden).
  REQUIRE(parse_points("0 0 1\n0 0 2\n1 0 0\n", "w", weighted).sites.size() == 3);

  const PointReadResult off = parse_points("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 1\n3 0 1 2\n", "o", PointReadOptions{});
  REQUIRE(off.format == "off");
  REQUIRE(off.sites.size() == 3);
  REQUIRE(off.sites.dimension() == 3);

  REQUIRE_THROWS_AS(parse_points("0 0\n1 1\n0 0\n", "dup", PointReadOptions{}), InputError);
  PointReadOptions dedupe;
  dedupe.dedupe = true;
  const PointReadResult merged = parse_points("0 0\n1 1\n0 0\n0 0\n2 5\n", "dup", dedupe);
  REQUIRE(merged.sites.size() == 3);
  REQUIRE(merged.duplicates_merged == 2);
  REQUIRE(merged.source_line == std::vector<std::size_t>{1, 2, 5});
  // In double mode 0.1 and 0.10000000000000001 are the same double: duplicates.
  REQUIRE_THROWS_AS(parse_points("0.1 0\n0.10000000000000001 0\n0 1\n", "d", PointReadOptions{}), InputError);
  PointReadOptions exact;
  exact.mode = ArithmeticMode::ExactRational;
  REQUIRE(parse_points("0.1 0\n0.10000000000000001 0\n0 1\n", "d", exact).sites.size() == 3);
}

TEST_CASE("affine rank", "[kernel][io]") {
  REQUIRE(affine_rank(parse_points("0 0\n1 1\n2 2\n", "c", PointReadOptions{}).sites) == 1);
  REQUIRE(affine_rank(parse_points("0 0\n1 1\n2 3\n", "c", PointReadOptions{}).sites) == 2);
  REQUIRE(affine_rank(parse_points("0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "c", PointReadOptions{}).sites) == 2);
}

TEST_CASE("point files with normals: x y z nx ny nz, the normals ignored", "[kernel][io]") {
  const PointReadResult pwn = parse_points("0 0 0 0 0 1\n1 0 0 1 0 0\n0 1 0.5 0 1 0\n", "n.pwn", PointReadOptions{});
  REQUIRE(pwn.format == "xyz+normals");
  REQUIRE(pwn.sites.size() == 3);
  REQUIRE(pwn.sites.dimension() == 3);
  REQUIRE(pwn.sites.exact(SiteId(2), 2) == Rational(1, 2));
  // Every line must carry six numbers once the first did, and the normals must be numbers.
  REQUIRE_THROWS_AS(parse_points("0 0 0 0 0 1\n1 0 0\n", "n", PointReadOptions{}), InputError);
  REQUIRE_THROWS_AS(parse_points("0 0 0 0 0 1\n1 0 0 nan 0 0\n", "n", PointReadOptions{}), InputError);
  // Six columns are a weighted 3D point plus two extras, not normals, when --weighted is given.
  PointReadOptions weighted;
  weighted.weighted = true;
  REQUIRE_THROWS_AS(parse_points("0 0 0 0 0 1\n", "n", weighted), InputError);
  // --dim 2 with six columns stays an error.
  PointReadOptions planar;
  planar.dimension = 2;
  REQUIRE_THROWS_AS(parse_points("0 0 0 0 0 1\n", "n", planar), InputError);
}
