// Modified Wrap on certified samples of known surfaces, the Chapter 6 checks (thm-6.11, thm-6.15):
// they hold or are measured where the thesis claims them, say `hypothesis-unmet` outside the
// hypotheses, and `violated` on a constructed counterexample (a doctored Wrap output).
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "support/doctored_surface.h"
#include "support/wrap_checks.h"

#include <catch2/catch.hpp>

#include <iostream>

using namespace flowcert;
using namespace flowcert::checks;
using namespace flowcert::checks::testing;

namespace {

SampleOptions options() { return flowcert::test::wrap_options(); }

std::vector<int> betti4(const topology::TopologySummary& t, int prime) {
  std::vector<int> b = t.betti_over(prime);
  b.resize(4, 0);
  return b;
}

std::vector<int> solid_betti(const Surface& s) {
  const surfaces::Betti b = s.betti_inner_shape();
  return {b[0], b[1], b[2], 0};
}

Verdict run(const std::string& id, SampleContext& sample) { return flowcert::test::run_wrap_check(id, sample); }

}  // namespace

TEST_CASE("modified Wrap on an ellipse sample keeps a disk", "[wrap]") {
  auto sample = SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), 0.05, 0, options());
  std::cout << "[wrap] " << sample->label() << ": " << sample->points().size() << " points\n";
  REQUIRE(sample->analysis().general_position());
  WrapRun run = run_modified_wrap(*sample);
  REQUIRE(run.undecided == 0);
  REQUIRE(run.result.closed);
  REQUIRE(betti4(run.topology, 2) == solid_betti(*sample->surface()));
  REQUIRE(betti4(run.topology, 3) == solid_betti(*sample->surface()));
  // A convex curve: every sample point is a hull vertex, Del P fills the polygon, the outer
  // medial axis is empty, and nothing but ω is a source: nothing of dimension 2 is removed.
  REQUIRE(run.outer.empty());
  REQUIRE(run.result.kept_per_dimension[0] == sample->points().size());
  REQUIRE(run.result.removed_per_dimension[2] == 0);
}

namespace {
void wrap_solid(const char* spec) {
  // ε = 0.2 keeps the ctest case short; the thesis's ε < 0.03 is a measured CLI run (docs/wrap.md).
  auto sample = SampleContext::sample_surface(surfaces::make_surface(spec), 0.2, 0, options());
  std::cout << "[wrap] " << sample->label() << ": " << sample->points().size() << " points, general position "
            << sample->analysis().general_position() << "\n";
  WrapRun wrapped = run_modified_wrap(*sample);
  INFO(spec << ": classes undecided " << wrapped.undecided);
  REQUIRE(wrapped.result.closed);
  REQUIRE(betti4(wrapped.topology, 2) == solid_betti(*sample->surface()));
  REQUIRE(betti4(wrapped.topology, 3) == solid_betti(*sample->surface()));
  const Verdict v = run("thm-6.15", *sample);
  // Outside the hypothesis ε < 0.03: hypothesis-unmet, with the Betti numbers still measured.
  REQUIRE(v.status == Status::HypothesisUnmet);
  REQUIRE(v.measured["betti_S"] == solid_betti(*sample->surface()));
}
}  // namespace

TEST_CASE("modified Wrap on a torus sample: Betti numbers of the solid torus", "[wrap]") { wrap_solid("torus:R=2,r=0.7"); }

TEST_CASE("modified Wrap on an ellipsoid sample: Betti numbers of the ball", "[wrap]") {
  wrap_solid("ellipsoid:a=1.5,b=1,c=0.8");
}

TEST_CASE("thm-6.15 and thm-6.11 say violated on a doctored Wrap output", "[wrap]") {
  // A torus sample at ε = 0.2 presented with f inflated tenfold: its certified ε is then below
  // 0.03, so the hypotheses are met formally; the doctored Wrap removes every tetrahedron, which
  // leaves a hollow I (Betti numbers of Σ, not of S) and removes simplices deep inside S.
  const std::shared_ptr<const Surface> real = surfaces::make_surface("torus:R=2,r=0.7");
  auto coarse = SampleContext::sample_surface(real, 0.2, 0, options());
  const auto inflated = std::make_shared<flowcert::test::InflatedFeature>(real, 10);
  auto sample = SampleContext::from_points("torus eps 0.2, f x10", coarse->points(), inflated, options());
  REQUIRE(sample->epsilon()->upper < 0.03);
  tamper_wrap([](WrapRun& run) {
    const WrapFlow& flow = *run.flow;
    for (std::uint32_t i = flow.first(3); i < flow.first(4); ++i) run.result.removed[i] = true;
  });
  const Verdict v15 = run("thm-6.15", *sample);
  const Verdict v11 = run("thm-6.11", *sample);
  tamper_wrap({});
  if (sample->analysis().general_position()) {
    REQUIRE(v15.status == Status::Violated);
    REQUIRE(v11.status == Status::Violated);
    REQUIRE(v15.witness["betti_S"] == std::vector<int>{1, 1, 0, 0});
  } else {
    REQUIRE(v15.status == Status::Degenerate);
  }
}

TEST_CASE("prop-6.2: the Delaunay ball minimises the power among empty balls — violated when doctored", "[wrap]") {
  for (int dim : {2, 3}) {
    auto sample = SampleContext::from_points("cube", random_cube_points(dim == 2 ? 300 : 150, dim, 9), nullptr, options());
    const Verdict holds = run("prop-6.2", *sample);
    REQUIRE(holds.status == Status::Holds);
    REQUIRE(holds.measured["instances"].get<std::size_t>() > 40);
    // B taken from a neighbouring cell: τ's own (empty) circumball has smaller power at x.
    const DelaunayComplex& complex = sample->complex();
    tamper_prop_6_2_ball([&](const Simplex& tau) {
      for (std::uint32_t ci : complex.star(tau[0])) {
        std::vector<SiteId> s;
        for (int k = 0; k <= dim; ++k) s.emplace_back(complex.finite_cells()[ci][static_cast<std::size_t>(k)]);
        if (!(Simplex(s) == tau)) return Simplex(s);
      }
      return tau;
    });
    const Verdict doctored = run("prop-6.2", *sample);
    tamper_prop_6_2_ball({});
    REQUIRE(doctored.status == Status::Violated);
  }
}

TEST_CASE("lem-6.4: circumcentres of cells at ∂Σ_δ lie on x's side — violated when doctored", "[wrap]") {
  auto sample = SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), 0.05, 0, options());
  const Verdict v = run("lem-6.4", *sample);
  REQUIRE(v.hypotheses_met());
  REQUIRE(v.measured["instances"].get<std::size_t>() > 20);
  const bool held = v.status == Status::Holds;
  std::cout << "[wrap] lem-6.4 undoctored: " << to_string(v.status) << "\n";
  REQUIRE((held || v.status == Status::Violated));  // a violation here is a finding (docs/errata.md)
  // The "circumcentre" replaced by the mirror image of x through x̂, on the other side of Σ.
  tamper_lemma_6_4_centre([](const ExactPoint&, const ExactPoint& x, const ExactPoint& xhat) {
    ExactPoint r(x.size());
    for (std::size_t a = 0; a < x.size(); ++a) r[a] = 2 * xhat[a] - x[a];
    return r;
  });
  const Verdict doctored = run("lem-6.4", *sample);
  tamper_lemma_6_4_centre({});
  REQUIRE(doctored.status == Status::Violated);
}
