// The stable-manifold checks on 3D samples (Prop. 2.14, Prop. 2.20, Lemma 2.15, Lemma 2.18): they
// hold on random and weighted points and on a torus surface sample, and say `violated` when
// Inflow's 3D output is tampered with (SampleContext::tamper_stable_manifold). The streamed Inflow
// sweep (worker threads, manifolds dropped after their visit) gives the in-memory sweep's result.
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/inflow_sweep.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

namespace {

SampleOptions options() {
  SampleOptions o;
  o.probes = 60;
  o.boundary_probes = 20;
  o.traced_lines = 5;
  o.seed = 3;
  return o;
}

Verdict run_check(const std::string& id, SampleContext& sample) {
  const Check* c = find_check(id);
  REQUIRE(c != nullptr);
  const Verdict v = c->run(sample);
  UNSCOPED_INFO(id << " on " << sample.label() << ": " << to_string(v.status) << " (" << v.detail << ")");
  return v;
}

Status status_of(const std::string& id, SampleContext& sample) { return run_check(id, sample).status; }

std::vector<Simplex> of_index(SampleContext& s, int index) {
  std::vector<Simplex> out;
  for (const CriticalPoint& c : s.critical_points())
    if (c.index == index) out.push_back(c.simplex);
  return out;
}

}  // namespace

TEST_CASE("stable-manifold checks hold on 3D random and weighted points", "[checks][stable3]") {
  for (double weight : {0.0, 0.04}) {
    const std::uint64_t seed = 21;
    std::printf("stable3 checks seed %llu weight %g\n", static_cast<unsigned long long>(seed), weight);
    auto s = SampleContext::from_points("cube", random_cube_points(22, 3, seed, weight), nullptr, options());
    for (const char* id : {"prop-2.14", "prop-2.20", "lem-2.15", "lem-2.18"}) CHECK(status_of(id, *s) == Status::Holds);
    const Verdict v = run_check("prop-2.20", *s);
    CHECK(v.measured["tiling_probes"]["instances"].get<std::size_t>() > 30);
  }
}

TEST_CASE("stable-manifold checks hold on a torus surface sample", "[checks][stable3][surface]") {
  auto s = SampleContext::from_points("torus", random_torus_points(50, 2, 0.7, 4), nullptr, options());
  REQUIRE(s->points().dimension() == 3);
  for (const char* id : {"prop-2.14", "prop-2.20", "lem-2.15", "lem-2.18"}) CHECK(status_of(id, *s) == Status::Holds);
}

TEST_CASE("stable-manifold checks say violated on tampered 3D manifolds", "[checks][stable3][violated]") {
  auto fresh = [] { return SampleContext::from_points("cube", random_cube_points(30, 3, 21), nullptr, options()); };
  auto s = fresh();
  const std::vector<Simplex> maxima = of_index(*s, 3), saddles = of_index(*s, 2);
  REQUIRE(maxima.size() >= 2);
  REQUIRE(!saddles.empty());
  SECTION("prop-2.14 and prop-2.20: a maximum's manifold swapped for another's") {
    StableManifold3 other = s->stable_manifold_3(maxima[1]);
    other.critical = maxima[0];
    SampleDoctor::tamper_stable_manifold(*s, maxima[0], other);
    CHECK(status_of("prop-2.14", *s) == Status::Violated);
    CHECK(status_of("prop-2.20", *s) == Status::Violated);  // probes in two closures / in the wrong one
  }
  SECTION("lem-2.15: a 2-saddle's manifold holding critical points of index ≥ 2") {
    StableManifold3 big = s->stable_manifold_3(maxima[0]);  // closure holds 2-saddles
    big.critical = saddles[0];
    big.index = 2;
    SampleDoctor::tamper_stable_manifold(*s, saddles[0], big);
    CHECK(status_of("lem-2.15", *s) == Status::Violated);
  }
  SECTION("lem-2.18: a piece whose boundary flows to a critical point outside the closure") {
    // graft onto Sm(maxima[0]) a cone of another maximum that does not hold that maximum
    StableManifold3 sm = s->stable_manifold_3(maxima[0]);
    bool grafted = false;
    for (std::size_t m = 1; m < maxima.size() && !grafted; ++m) {
      const StableManifold3& other = s->stable_manifold_3(maxima[m]);
      for (const StablePiece3& piece : other.pieces)
        if (!piece_contains(piece, other.location) && !stable_manifold_contains(sm, other.location)) {
          sm.pieces.insert(sm.pieces.begin(), piece);  // first: the check samples the first pieces
          grafted = true;
          break;
        }
    }
    REQUIRE(grafted);
    index_pieces(sm);
    SampleDoctor::tamper_stable_manifold(*s, maxima[0], sm);
    CHECK(status_of("lem-2.18", *s) == Status::Violated);
  }
}

TEST_CASE("the streamed Inflow sweep gives the in-memory sweep's result", "[checks][stable3][stream]") {
  for (double weight : {0.0, 0.04}) {
    std::printf("streamed sweep weight %g\n", weight);
    SampleOptions o = options();
    o.probes = 400;  // most probes of the padded box flow to ∞; enough must land in finite closures
    auto in_memory = SampleContext::from_points("cube", random_cube_points(22, 3, 21, weight), nullptr, o);
    o.stream_inflow = true;
    o.threads = 2;
    std::vector<std::string> stages;  // the sweep's reports for the progress line
    o.activity = [&stages](const std::string& stage) { stages.push_back(stage); };
    auto streamed = SampleContext::from_points("cube", random_cube_points(22, 3, 21, weight), nullptr, o);
    const InflowSweep3& a = inflow_sweep_3(*in_memory);
    const InflowSweep3& b = inflow_sweep_3(*streamed);
    // one report per 100 probes, then one per manifold visited, ending at all of them
    REQUIRE(stages.size() == 4 + b.manifolds);
    CHECK(stages.front() == "Inflow sweep: flow line 0/400 of the probes");
    CHECK(stages.back() == "Inflow sweep: " + std::to_string(b.manifolds) + "/" + std::to_string(b.manifolds) + " stable manifolds");
    CHECK_FALSE(a.streamed);
    CHECK(b.streamed);
    CHECK(b.threads == 2);
    CHECK(a.manifolds == b.manifolds);
    CHECK(a.pieces == b.pieces);
    CHECK(a.complex.incidences.size() > 50);
    CHECK(a.complex.incidences == b.complex.incidences);  // ∞'s included
    CHECK(a.probe_cell == b.probe_cell);
    CHECK(a.holders == b.holders);
    REQUIRE(a.centroids.size() == b.centroids.size());
    CHECK(!a.centroids.empty());
    for (std::size_t i = 0; i < a.centroids.size(); ++i) {
      CHECK(a.centroids[i].cell == b.centroids[i].cell);
      CHECK(a.centroids[i].centroid == b.centroids[i].centroid);
    }
    std::size_t held = 0;
    for (const auto& h : b.holders) held += !h.empty();
    CHECK(held > 10);
    for (const char* id : {"prop-2.14", "prop-2.20"}) CHECK(status_of(id, *streamed) == Status::Holds);
  }
}

TEST_CASE("streamed sweep: prop-2.14 and prop-2.20 say violated when A(x) names the wrong cell", "[checks][stable3][stream][violated]") {
  SampleOptions o = options();
  o.stream_inflow = true;
  o.threads = 2;
  auto s = SampleContext::from_points("cube", random_cube_points(30, 3, 21), nullptr, o);
  const Kernel& kernel = s->kernel();
  const std::uint32_t n = static_cast<std::uint32_t>(s->points().size());
  // a doctored generalized gradient: A(x) is the next site, whose cell does not hold x, so no
  // closure is found holding a probe that flows to a finite maximum
  SampleDoctor::tamper_gradient(*s, [&kernel, n](const ExactPoint& x) {
    GeneralizedGradient g = kernel.generalized_gradient(x);
    g.closest_sites = {SiteId((g.closest_sites.front().value() + 1) % n)};
    return g;
  });
  CHECK(status_of("prop-2.14", *s) == Status::Violated);
  CHECK(status_of("prop-2.20", *s) == Status::Violated);
}

TEST_CASE("prop-2.14 and prop-2.20 name --inflow-budget past it", "[checks][stable3][stream]") {
  auto s = SampleContext::from_points("cube", random_cube_points(450, 3, 5), nullptr, options());
  for (const char* id : {"prop-2.14", "prop-2.20"}) {
    const Verdict v = run_check(id, *s);
    CHECK(v.status == Status::HypothesisUnmet);
    bool named = false;
    for (const Hypothesis& h : v.hypotheses) named = named || (!h.met && h.required.find("--inflow-budget 400") != std::string::npos);
    CHECK(named);
  }
}
