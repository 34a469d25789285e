// The 3D stable flow complex (thesis Sec. 2.4.2, Prop. 2.20, Lemma 2.15): the poset of a regular
// tetrahedron by hand, and on random points: ind c < ind c′ for every incidence, Inflow's
// drivers are the critical points in the closures, and the 2-saddles below ∞ are exactly those
// with a flow line leaving them to infinity (the exact tracer, traced_saddle_ends_3). Streamed on
// worker threads, the manifolds are Inflow's own, and the complex built from them in the order the
// workers finish is the one built in list order.
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/manifolds/stable_manifold_stream_3.h"
#include "support/point_sets.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <map>
#include <set>

using namespace flowcert;
using flowcert::testing::exact_points;

TEST_CASE("3D stable flow complex of a regular tetrahedron", "[algorithms][stable3][poset]") {
  const PointSet sites = exact_points(3, {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  const CriticalAnalysis critical = find_critical_points(sites);
  REQUIRE(critical.critical_counts == std::vector<std::uint64_t>{4, 6, 4, 1});
  const FlowComplex3 fc = stable_flow_complex_3(kernel, complex, critical.critical);
  REQUIRE(fc.cells.size() == 16);
  std::size_t max_id = 0;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i)
    if (fc.cells[i].index == 3) max_id = i;
  // every finite critical point is on ∂Sm(max) (the tetrahedron's closure), and on ∂Sm(∞)
  // except the maximum: each face's outer side is uncovered
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    if (i == max_id) continue;
    INFO("cell " << i << " of index " << fc.cells[i].index);
    REQUIRE(fc.less(CriticalId(i), CriticalId(max_id)));
    REQUIRE(fc.less(CriticalId(i), fc.infinity()));
  }
  REQUIRE_FALSE(fc.less(CriticalId(max_id), fc.infinity()));
  // each 2-saddle: 3 edges and 3 sites below it; each 1-saddle: 2 sites
  std::map<std::size_t, std::size_t> below;
  for (const Incidence& inc : fc.incidences) ++below[inc.coface.value()];
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    const int k = fc.cells[i].index;
    REQUIRE(below[i] == (k == 3 ? 14u : k == 2 ? 6u : k == 1 ? 2u : 0u));
  }
  REQUIRE(fc.driver_incidences.size() >= 14);
  REQUIRE(fc.degeneracies.empty());
}

TEST_CASE("3D stable flow complex on random points: index order, drivers, and ∞ by the tracer",
          "[algorithms][stable3][poset][prop-2.20][lem-2.15]") {
  for (std::uint64_t seed : {5u}) {
    for (double weight : {0.0, 0.03}) {
      INFO("seed " << seed << " max weight " << weight);
      std::printf("stable3 flow complex seed %llu weight %g\n", static_cast<unsigned long long>(seed), weight);
      const PointSet sites = random_cube_points(25, 3, seed, weight);
      const Kernel kernel(sites);
      const DelaunayComplex complex(sites);
      const CriticalAnalysis critical = find_critical_points(sites);
      REQUIRE(critical.general_position());
      const FlowComplex3 fc = stable_flow_complex_3(kernel, complex, critical.critical);
      REQUIRE(fc.degeneracies.empty());
      for (const Incidence& inc : fc.incidences) REQUIRE(fc.cells[inc.face.value()].index < fc.cells[inc.coface.value()].index);
      // Lemma 2.15's proof: the critical points in cl Sm(c′) are drivers Inflow met
      const std::set<Incidence> drivers(fc.driver_incidences.begin(), fc.driver_incidences.end());
      for (const Incidence& inc : fc.incidences)
        if (!fc.cells[inc.coface.value()].at_infinity) REQUIRE(drivers.count(inc));
      // ∞ from coverage = ∞ from the traced unstable flow lines of the 2-saddles
      std::vector<std::string> notes;
      const std::vector<Incidence> traced = traced_saddle_ends_3(kernel, complex, fc.cells, notes);
      REQUIRE(notes.empty());
      std::set<std::size_t> to_infinity;
      for (const Incidence& inc : traced) {
        if (inc.coface == fc.infinity()) to_infinity.insert(inc.face.value());
        else REQUIRE(fc.less(inc.face, inc.coface));  // the branch's maximum covers the saddle
      }
      std::size_t saddles = 0;
      for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
        if (fc.cells[i].index != 2) continue;
        ++saddles;
        INFO("2-saddle " << i);
        REQUIRE(fc.less(CriticalId(i), fc.infinity()) == (to_infinity.count(i) > 0));
      }
      REQUIRE(saddles > 0);
      REQUIRE_FALSE(to_infinity.empty());
    }
  }
}

TEST_CASE("streamed stable manifolds: Inflow's own, on any number of workers — the poset does not depend on the order",
          "[algorithms][stable3][stream][prop-2.20]") {
  const PointSet sites = random_cube_points(25, 3, 5, 0.03);
  const Kernel kernel(sites);
  const DelaunayComplex complex(sites);
  const CriticalAnalysis critical = find_critical_points(sites);
  REQUIRE(critical.general_position());
  std::vector<Simplex> positive;
  for (const Simplex& s : critical.critical)
    if (s.dimension() > 0) positive.push_back(s);
  const FlowComplex3 in_order = stable_flow_complex_3(kernel, complex, critical.critical);
  for (unsigned threads : {1u, 2u, 3u}) {
    INFO(threads << " workers");
    std::vector<int> visits(positive.size(), 0);
    std::vector<std::size_t> order;
    StableComplexBuilder3 builder(kernel, critical.critical);
    std::size_t last_progress = 0;
    for_each_stable_manifold_3(
        sites, complex, positive, threads,
        [&](std::size_t k, const StableManifold3& sm) {
          ++visits[k];
          order.push_back(k);
          const StableManifold3 alone = stable_manifold_3(kernel, complex, positive[k]);
          REQUIRE(sm.critical == positive[k]);
          REQUIRE(sm.pieces.size() == alone.pieces.size());
          REQUIRE(sm.by_cell == alone.by_cell);
          for (std::size_t p = 0; p < sm.pieces.size(); ++p) REQUIRE(sm.pieces[p].vertices == alone.pieces[p].vertices);
          const auto at = std::find(critical.critical.begin(), critical.critical.end(), positive[k]);
          builder.add(static_cast<std::size_t>(at - critical.critical.begin()), sm);
        },
        [&](std::size_t done) { last_progress = done; });
    for (int v : visits) CHECK(v == 1);
    CHECK(last_progress == positive.size());
    const FlowComplex3 streamed = builder.finish();
    CHECK(streamed.incidences == in_order.incidences);
    CHECK(streamed.driver_incidences == in_order.driver_incidences);
  }
  // the builder in reverse list order
  StableComplexBuilder3 reverse(kernel, critical.critical);
  for (std::size_t j = critical.critical.size(); j-- > 0;)
    if (critical.critical[j].dimension() > 0) reverse.add(j, stable_manifold_3(kernel, complex, critical.critical[j]));
  CHECK(reverse.finish().incidences == in_order.incidences);
}

TEST_CASE("streamed stable manifolds: an error in a worker reaches the caller", "[algorithms][stable3][stream]") {
  const PointSet sites = random_cube_points(20, 3, 7);
  const DelaunayComplex complex(sites);
  const CriticalAnalysis critical = find_critical_points(sites);
  std::vector<Simplex> list;
  for (const Simplex& s : critical.critical)
    if (s.dimension() == 3) list.push_back(s);
  REQUIRE(!list.empty());
  // a Delaunay edge that is no critical simplex (not every edge is Gabriel) among the maxima
  const Kernel kernel(sites);
  std::optional<Simplex> not_critical;
  for (const Simplex& t : list)
    for (int a = 0; a < 4 && !not_critical; ++a)
      for (int b = a + 1; b < 4 && !not_critical; ++b) {
        const Simplex e{t[a], t[b]};
        if (std::find(critical.critical.begin(), critical.critical.end(), e) == critical.critical.end()) not_critical = e;
      }
  REQUIRE(not_critical);
  list.insert(list.begin() + static_cast<std::ptrdiff_t>(list.size() / 2), *not_critical);
  std::size_t visited = 0;
  CHECK_THROWS_AS(for_each_stable_manifold_3(sites, complex, list, 2, [&](std::size_t, const StableManifold3&) { ++visited; }),
                  std::invalid_argument);
  CHECK(visited < list.size());
  CHECK_THROWS_AS(for_each_stable_manifold_3(sites, complex, list, 2,
                                             [&](std::size_t, const StableManifold3&) { throw std::runtime_error("visitor"); }),
                  std::runtime_error);
}

TEST_CASE("the streamed stable flow complex is the same on any number of workers, notes in order",
          "[algorithms][stable3][stream][prop-2.20]") {
  // stable_flow_complex_3 drops each manifold after reducing it to the builder's contribution and
  // adds the contributions in list order: incidences, drivers and the degeneracy notes (whose
  // order follows the adds) must not depend on the workers. Weighted sites meet Assumption 2.17
  // events, so there are notes to order.
  for (std::uint64_t seed : {5u, 8u}) {
    const PointSet sites = random_cube_points(40, 3, seed, 0.03);
    const Kernel kernel(sites);
    const DelaunayComplex complex(sites);
    const CriticalAnalysis critical = find_critical_points(sites);
    const FlowComplex3 one = stable_flow_complex_3(kernel, complex, critical.critical, 1);
    REQUIRE(!one.incidences.empty());
    for (unsigned threads : {2u, 3u}) {
      INFO("seed " << seed << ", " << threads << " workers");
      const FlowComplex3 many = stable_flow_complex_3(kernel, complex, critical.critical, threads);
      REQUIRE(many.cells.size() == one.cells.size());
      REQUIRE(many.incidences == one.incidences);
      REQUIRE(many.driver_incidences == one.driver_incidences);
      REQUIRE(many.degeneracies == one.degeneracies);
    }
  }
}
