// Unstable-manifold checks (Prop. 2.19, Lemma 2.21 in 3D, Cor. 2.22): hold on random points in
// the plane and in a cube and on a torus sample, and say `violated` when Outflow's output is
// tampered with (SampleContext::tamper_unstable_manifold).
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/unstable_common.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <catch2/catch.hpp>

#include <iostream>
#include <optional>
#include <set>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 50;
  o.boundary_probes = 20;
  o.traced_lines = 24;
  o.seed = 7;
  return o;
}

Verdict run(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  Verdict v = c->run(sample);
  UNSCOPED_INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " (" << v.detail << ") "
                   << v.measured.dump().substr(0, 600));
  return v;
}

std::unique_ptr<SampleContext> cube(std::uint64_t seed, std::size_t examined = 24, std::size_t points = 40) {
  std::cout << "unstable checks: random_cube_points(" << points << ", 3, " << seed << ")" << std::endl;
  SampleOptions o = options();
  o.traced_lines = examined;
  return SampleContext::from_points("random cube", random_cube_points(points, 3, seed), nullptr, o);
}

const CriticalPoint& first_of_index(SampleContext& s, int index) {
  for (const CriticalPoint& c : s.critical_points())
    if (c.index == index) return c;
  FAIL("no critical point of index " << index);
  return s.critical_points().front();
}

}  // namespace

TEST_CASE("Prop. 2.19, Lemma 2.21 and Cor. 2.22 hold on random points in a cube and a square", "[checks][unstable3]") {
  for (std::uint64_t seed : {1u, 2u}) {
    auto s = cube(seed);
    CHECK(run("prop-2.19", *s).status == Status::Holds);
    CHECK(run("lem-2.21", *s).status == Status::Holds);
    CHECK(run("cor-2.22", *s).status == Status::Holds);
  }
  std::cout << "unstable checks: random_cube_points(150, 2, 3)" << std::endl;
  auto square = SampleContext::from_points("random square", random_cube_points(150, 2, 3), nullptr, options());
  CHECK(run("prop-2.19", *square).status == Status::Holds);
  CHECK(run("cor-2.22", *square).status == Status::Holds);
  auto weighted = SampleContext::from_points("weighted cube", random_cube_points(30, 3, 1, 0.01), nullptr, options());
  CHECK(run("lem-2.21", *weighted).status == Status::HypothesisUnmet);  // the unstable poset: unweighted only
}

TEST_CASE("Prop. 2.19 on weighted planar sites by the planar Outflow — violated when Um keeps its regions only",
          "[checks][unstable][weighted][violated]") {
  SampleOptions o = options();
  o.traced_lines = 400;  // every critical point
  auto s = SampleContext::from_points("weighted square", random_cube_points(80, 2, 4, 0.06), nullptr, o);
  const Verdict v = run("prop-2.19", *s);
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured.at("transversal_sweeps").get<std::size_t>() > 0);
  // Breakpoints lie on edges and flow lines, not inside the swept regions: without the edge
  // pieces and the vertices' flow lines, lines from V(c) leave the doctored Um(c).
  tamper_proposition_2_19_planar([](PlanarUnstableManifold& um) {
    um.segments.clear();
    um.lines.clear();
  });
  const Verdict doctored = run("prop-2.19", *s);
  tamper_proposition_2_19_planar({});
  CHECK(doctored.status == Status::Violated);
}

TEST_CASE("Prop. 2.19 on weighted sites in R³ by the weighted Outflow — violated when Um keeps its root only",
          "[checks][unstable][weighted][violated]") {
  auto s = SampleContext::from_points("weighted cube", random_cube_points(30, 3, 62, 0.5), nullptr, options());
  const Verdict v = run("prop-2.19", *s);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.status == Status::Holds);
  REQUIRE(v.measured.at("flow_lines_traced").get<std::size_t>() >= 50);
  // V(c) alone: the lines from V(c) leave it
  tamper_proposition_2_19_weighted_3([](WeightedUnstableManifold3& um) { um.pieces.resize(1); });
  const Verdict doctored = run("prop-2.19", *s);
  tamper_proposition_2_19_weighted_3({});
  CHECK(doctored.status == Status::Violated);
}

TEST_CASE("Prop. 2.19 and Lemma 2.21 say violated when a 1-saddle's outflow is dropped", "[checks][unstable3][violated]") {
  auto s = cube(1);
  const CriticalPoint& saddle = first_of_index(*s, 1);
  UnstableManifold3 doctored = s->unstable_manifold(saddle.simplex);
  REQUIRE(doctored.polygons.size() >= 1);
  doctored.polygons.resize(1);  // the facet alone: its boundary's flow is missing
  doctored.polygon_step.resize(1);
  doctored.segments.clear();
  doctored.flow_lines.clear();
  doctored.flow_line_step.clear();
  doctored.flow_line_preimage.clear();
  doctored.segment_step.clear();
  doctored.contains = {saddle.simplex};
  doctored.contains_infinity = false;
  SampleDoctor::tamper_unstable_manifold(*s, saddle.simplex, doctored);
  CHECK(run("prop-2.19", *s).status == Status::Violated);
  CHECK(run("lem-2.21", *s).status == Status::Violated);
}

TEST_CASE("Cor. 2.22 says violated when a 2-saddle's manifold is given a spurious piece at a 1-saddle", "[checks][unstable3][violated]") {
  auto s = cube(2, 100000, 25);  // every critical point examined
  // a 2-saddle z(abc) whose edge ab carries a 1-saddle m(ab)
  std::optional<std::pair<Simplex, Simplex>> chosen;
  std::set<Simplex> saddles1;
  for (const CriticalPoint& c : s->critical_points())
    if (c.index == 1) saddles1.insert(c.simplex);
  for (const CriticalPoint& c : s->critical_points()) {
    if (c.index != 2 || chosen) continue;
    for (int i = 0; i < 3 && !chosen; ++i)
      for (int j = i + 1; j < 3 && !chosen; ++j)
        if (saddles1.count(Simplex{c.simplex[i], c.simplex[j]})) chosen = std::make_pair(c.simplex, Simplex{c.simplex[i], c.simplex[j]});
  }
  REQUIRE(chosen.has_value());
  const auto& [triangle, edge] = *chosen;
  UnstableManifold3 doctored = s->unstable_manifold(triangle);
  const ExactPoint m = s->kernel().weighted_circumcenter(edge);
  const ExactPoint a = s->points().exact_point(edge[0]);
  // a segment from m(ab) towards the site a: off the facet V(ab), so off Um(m(ab))
  const ExactPoint z = s->kernel().weighted_circumcenter(triangle);
  // a triangle (m(ab), midpoint of m(ab) and a, z(abc)), claimed to lie in V(ab): it leaves the
  // facet's plane at m(ab), so it is not in Um(m(ab)) near m(ab)
  doctored.polygons.push_back(
      {edge, {{m, true}, {ExactPoint{(m[0] + a[0]) / 2, (m[1] + a[1]) / 2, (m[2] + a[2]) / 2}, true}, {z, true}}});
  doctored.polygon_step.push_back(-1);
  doctored.polygon_driver.push_back(m);
  SampleDoctor::tamper_unstable_manifold(*s, triangle, doctored);
  // the examined set must include the tampered 2-saddle: examine everything
  const Verdict v = run("cor-2.22", *s);
  CHECK(v.status == Status::Violated);
}

