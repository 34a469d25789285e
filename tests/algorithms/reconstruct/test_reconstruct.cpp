// Reconstruct (Fig. 4.1) and the medial-axis core (Ch. 5) in the plane: the poset rule on hand-made
// posets, the three complexes on hand-made pieces (expected values worked out by hand), and on
// certified ellipse samples with Separate run on the sample alone, where the expected topology is
// that of the ellipse (a circle) and its disk — from the surface, not from the code.
#include "flowcert/algorithms/reconstruct/medial_core.h"
#include "flowcert/algorithms/reconstruct/reconstruct.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/proofs/checks/separate.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include <catch2/catch.hpp>

#include <set>

using namespace flowcert;

namespace {

Incidence below(std::uint32_t face, std::uint32_t coface) { return {CriticalId(face), CriticalId(coface)}; }

/// β_0..β_2 over Z/prime (zeros above the complex's dimension).
std::vector<int> betti(const topology::SimplicialComplex& k, int prime = 2) {
  std::vector<int> b = topology::summarize(k, {prime}).betti.front().values;
  b.resize(3, 0);
  return b;
}

ExactPoint pt(long x, long y) { return {Rational(x), Rational(y)}; }

checks::SampleOptions options() {
  checks::SampleOptions o;
  o.probes = 0;
  o.boundary_probes = 0;
  o.traced_lines = 0;
  o.seed = 5;
  return o;
}

}  // namespace

TEST_CASE("reconstruct_cells: closure, interior and boundary from the poset", "[reconstruct]") {
  // cells: 0, 1 sites; 2 the saddle between them; 3, 4 maxima on its two sides; 5 = ∞
  const std::vector<Incidence> poset{below(0, 2), below(1, 2), below(0, 3), below(1, 3), below(2, 3),
                                     below(0, 4), below(1, 4), below(2, 4), below(0, 5)};
  SECTION("one maximum selected: the saddle and the sites are on the boundary") {
    const ReconstructCells c = reconstruct_cells(6, poset, {false, false, false, true, false, false}, 5);
    CHECK(c.in_closure == std::vector<bool>{true, true, true, true, false, false});
    CHECK(c.on_boundary == std::vector<bool>{true, true, true, false, false, false});
  }
  SECTION("both maxima and the saddle selected: the saddle is interior") {
    const ReconstructCells c = reconstruct_cells(6, poset, {false, false, true, true, true, false}, 5);
    CHECK(c.on_boundary == std::vector<bool>{true, true, false, false, false, false});
  }
  SECTION("the saddle below ∞ too: boundary however much else is selected") {
    std::vector<Incidence> open_side = poset;
    open_side.push_back(below(2, 5));
    const ReconstructCells c = reconstruct_cells(6, open_side, {false, false, true, true, true, false}, 5);
    CHECK(c.on_boundary[2]);
  }
  SECTION("both maxima but not the saddle: a slit, still boundary") {
    const ReconstructCells c = reconstruct_cells(6, poset, {false, false, false, true, true, false}, 5);
    CHECK(c.on_boundary[2]);
  }
  CHECK_THROWS_AS(reconstruct_cells(6, poset, {false, false, false, false, false, true}, 5), std::invalid_argument);
  CHECK_THROWS_AS(reconstruct_cells(6, {below(0, 9)}, std::vector<bool>(6, false), 5), std::invalid_argument);
}

TEST_CASE("reconstruct_from_pieces: a triangle whose edges are other cells", "[reconstruct]") {
  // Cell 0..2: the vertices; 3..5: the open edges; 6: the open triangle (selected); 7 = ∞.
  const ExactPoint a = pt(0, 0), b = pt(4, 0), c = pt(0, 4);
  std::vector<CellPieces> pieces{{{a}}, {{b}}, {{c}}, {{a, b}}, {{b, c}}, {{c, a}}, {{a, b, c}}, {}};
  std::vector<Incidence> poset;
  for (std::uint32_t v : {0u, 1u, 2u}) poset.push_back(below(v, 6));
  for (std::uint32_t e : {3u, 4u, 5u}) poset.push_back(below(e, 6));
  for (auto [v, e] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 3}, {1, 3}, {1, 4}, {2, 4}, {2, 5}, {0, 5}})
    poset.push_back(below(v, e));
  const std::vector<int> index{0, 0, 0, 1, 1, 1, 2, 3};
  SECTION("only the open triangle: S̃ is an open disk, Σ̃ its boundary circle") {
    std::vector<bool> selected(8, false);
    selected[6] = true;
    const Reconstruction r = reconstruct_from_pieces(index, poset, selected, 7, pieces);
    CHECK(r.inconsistencies.empty());
    CHECK(betti(r.volume) == std::vector<int>{1, 0, 0});
    CHECK(betti(r.open_volume_model) == std::vector<int>{1, 0, 0});
    CHECK(betti(r.surface) == std::vector<int>{1, 1, 0});
    CHECK(is_closed_curve(r.surface));
  }
  SECTION("the open triangle and two of its vertices: contractible though not closed") {
    // S̃ = open triangle ∪ {a, b}: contractible (a star-shaped set), though not closed
    std::vector<bool> selected(8, false);
    selected[6] = selected[0] = selected[1] = true;
    const Reconstruction r = reconstruct_from_pieces(index, poset, selected, 7, pieces);
    CHECK(betti(r.open_volume_model) == std::vector<int>{1, 0, 0});
  }
  SECTION("only the three edges: S̃ is three disjoint open segments") {
    std::vector<bool> selected(8, false);
    selected[3] = selected[4] = selected[5] = true;
    const Reconstruction r = reconstruct_from_pieces(index, poset, selected, 7, pieces);
    CHECK(betti(r.volume) == std::vector<int>{1, 1, 0});          // the closed circle
    CHECK(betti(r.open_volume_model) == std::vector<int>{3, 0, 0});  // the open segments
  }
  SECTION("two cells of one index claiming one edge are reported") {
    std::vector<CellPieces> doubled = pieces;
    doubled.push_back({{a, b, pt(2, -3)}});  // a second triangle below ab, with no cell for ab in common
    std::vector<int> index2 = index;
    index2.push_back(2);
    std::vector<Incidence> poset2 = poset;
    poset2.push_back(below(3, 8));
    std::vector<bool> selected(9, false);
    selected[6] = selected[8] = true;
    doubled[3].clear();  // ab's own piece gone: nothing of lower index owns it
    const Reconstruction r = reconstruct_from_pieces(index2, poset2, selected, 7, doubled);
    CHECK_FALSE(r.inconsistencies.empty());
  }
}

TEST_CASE("Reconstruct and the core on certified ellipse samples, Separate from the sample alone", "[reconstruct][core]") {
  for (double eps : {0.1, 0.05}) {
    auto s = checks::SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), eps, 0, options());
    INFO("ellipse sample, target ε " << eps << ", " << s->points().size() << " points");
    const checks::Separation sep = checks::separate(*s);
    REQUIRE(sep.undecided == 0);
    // Separate agrees with the certified classes (Thm 3.12 as corrected, Lemmas 3.20/3.21)
    const auto& truth = s->critical_truth();
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (truth[i].kind != checks::CriticalClass::Undecided)
        CHECK((sep.side[i] == MedialSide::Inner) == (truth[i].kind == checks::CriticalClass::InnerMedial));
    const Reconstruction r = reconstruct_2(s->kernel(), s->flow_complex(), sep.inner(),
                                           [&](const Simplex& x) -> const StableManifold2& { return s->stable_manifold(x); });
    CHECK(r.inconsistencies.empty());
    CHECK(is_closed_curve(r.surface));                      // Σ̃ ≅ a circle, like the ellipse
    CHECK(betti(r.surface) == std::vector<int>{1, 1, 0});
    CHECK(betti(r.surface, 3) == std::vector<int>{1, 1, 0});
    CHECK(betti(r.open_volume_model) == std::vector<int>{1, 0, 0});  // S̃ ≃ the disk
    // every sample point is a vertex of Σ̃ (it is a closed polygon through the sample)
    CHECK(r.surface.count(0) == 2 * s->points().size());
    const MedialCore core = medial_core_2(s->kernel(), s->complex(), s->flow_complex(), sep.inner());
    CHECK(betti(core.complex) == std::vector<int>{1, 0, 0});  // C_P ≃ the disk
    CoreExtension filter;
    filter.angle_cosine = std::make_pair(Rational(-1, 2), Rational(-1, 2));  // θ = 120°
    const MedialCore extended = medial_core_2(s->kernel(), s->complex(), s->flow_complex(), sep.inner(), filter);
    CHECK(extended.extension_edges.size() > 0);
    CHECK(betti(extended.complex) == std::vector<int>{1, 0, 0});
  }
}

TEST_CASE("Reconstruct still answers on a sample far too sparse for the guarantees", "[reconstruct]") {
  auto s = checks::SampleContext::sample_surface(surfaces::make_surface("ellipse:a=2,b=1"), 0.45, 0, options());
  const checks::Separation sep = checks::separate(*s);
  const Reconstruction r = reconstruct_2(s->kernel(), s->flow_complex(), sep.inner(),
                                         [&](const Simplex& x) -> const StableManifold2& { return s->stable_manifold(x); });
  CHECK(r.inconsistencies.empty());
  // whatever its topology, Σ̃ is made of halves of Gabriel edges: one end a sample point, the other
  // the midpoint of a Delaunay edge
  std::set<ExactPoint> sites;
  for (std::uint32_t i = 0; i < s->points().size(); ++i) sites.insert(s->points().exact_point(SiteId(i)));
  REQUIRE(r.surface.count(1) > 0);
  for (std::size_t e = 0; e < r.surface.count(1); ++e) {
    const auto edge = r.surface.simplex(1, e);
    CHECK(sites.count(r.surface.position(edge[0])) + sites.count(r.surface.position(edge[1])) == 1);
  }
  CHECK_NOTHROW(medial_core_2(s->kernel(), s->complex(), s->flow_complex(), sep.inner()));
}
