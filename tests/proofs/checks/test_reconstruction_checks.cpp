// thm-4.1 and thm-4.19 (Reconstruct's Σ̃ in R³): the exact fibres lie on Σ along its normal; the
// judgements hold on an octahedron inscribed in the unit sphere and say `violated` on doctored
// complexes (a doubled sheet: fibres crossed twice; a missing triangle: boundary, fibres crossed
// never; a vertex moved off: Σ̃ ⊄ Σ_{3ε²}); on a torus sample at ε ≤ 0.3 the conclusions are
// measured and hold (every fibre crossed once, genus 1) while the verdict is hypothesis-unmet
// (ε < 0.01 is not feasible), and the same Σ̃ judged against a sphere is `violated`.
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/reconstruction_guarantees.h"
#include "flowcert/proofs/surfaces/ellipsoid.h"
#include "flowcert/proofs/surfaces/rational_fibres.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

using topology::SimplicialComplex;
using Triangle = std::array<ExactPoint, 3>;

SimplicialComplex complex_of(const std::vector<Triangle>& triangles) {
  topology::ComplexBuilder b;
  for (const Triangle& t : triangles) b.add_simplex(std::vector<ExactPoint>{t[0], t[1], t[2]});
  return b.build();
}

/// The eight faces of the octahedron with vertices ±s·e_i (inscribed in the sphere of radius s).
std::vector<Triangle> octahedron(const Rational& s) {
  std::vector<Triangle> out;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        out.push_back({ExactPoint{s * sx, 0, 0}, ExactPoint{0, s * sy, 0}, ExactPoint{0, 0, s * sz}});
  return out;
}

std::vector<SiteNormal> octahedron_sites() {
  std::vector<SiteNormal> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      ExactPoint p(3, Rational(0));
      p[axis] = sign;
      out.push_back({p, to_ival(p)});
    }
  return out;
}

Verdict named(const std::string& id) {
  Verdict v;
  v.id = id;
  return v;
}

ReconstructionEvidence evidence(const SimplicialComplex& surface, const surfaces::Surface& truth, const Rational& eps) {
  ReconstructionEvidence e;
  e.surface = &surface;
  e.truth = &truth;
  e.eps = eps;
  e.sites = octahedron_sites();
  e.fibres = 400;
  return e;
}

SampleOptions options() {
  SampleOptions o;
  o.probes = 50;
  o.boundary_probes = 10;
  o.traced_lines = 2;
  o.seed = 11;
  return o;
}

}  // namespace

TEST_CASE("exact normal fibres lie on Σ and point along ∇F", "[checks][thm-4.19][surfaces]") {
  for (double angle : {0.1, 1.0, 2.0, 3.1, 4.0, 5.5, -0.7}) {
    const auto [c, s] = surfaces::rational_unit_circle_point(angle);
    REQUIRE(c * c + s * s == 1);
    CHECK((c > 0) == (std::cos(angle) > 0));
    CHECK((s > 0) == (std::sin(angle) > 0));
  }
  const auto torus = surfaces::make_surface("torus:R=2,r=0.7");
  const Rational R(2), r(7, 10);
  const auto fibres = surfaces::rational_normal_fibres(*torus, 300);
  REQUIRE(fibres.size() == 300);
  for (const surfaces::ExactFibre& f : fibres) {
    REQUIRE(torus->implicit(f.y) == 0);
    // ∇F = 4 S x − 8R² (x, y, 0), S = ‖x‖² + R² − r²: parallel to n exactly
    const Rational S = f.y[0] * f.y[0] + f.y[1] * f.y[1] + f.y[2] * f.y[2] + R * R - r * r;
    const ExactPoint grad{4 * S * f.y[0] - 8 * R * R * f.y[0], 4 * S * f.y[1] - 8 * R * R * f.y[1], 4 * S * f.y[2]};
    REQUIRE(grad[1] * f.normal[2] - grad[2] * f.normal[1] == 0);
    REQUIRE(grad[2] * f.normal[0] - grad[0] * f.normal[2] == 0);
    REQUIRE(grad[0] * f.normal[1] - grad[1] * f.normal[0] == 0);
  }
  for (const char* spec : {"sphere:r=2", "spheroid:a=2,c=1", "ellipsoid:a=2,b=1.5,c=1"}) {
    const auto e = surfaces::make_surface(spec);
    const auto list = surfaces::rational_normal_fibres(*e, 200);
    REQUIRE(list.size() == 200);
    const auto& axes = dynamic_cast<const surfaces::Ellipsoid&>(*e).semi_axes();
    for (const surfaces::ExactFibre& f : list) {
      REQUIRE(e->implicit(f.y) == 0);
      for (int i = 0; i < 3; ++i) REQUIRE(f.normal[i] == f.y[i] / (axes[i] * axes[i]));  // ∇F/2
    }
  }
  const auto two = surfaces::make_surface("torus-in-sphere:R=2,r=0.7,Rs=8");
  const auto list = surfaces::rational_normal_fibres(*two, 200);
  REQUIRE(list.size() == 200);
  for (const surfaces::ExactFibre& f : list) REQUIRE(two->implicit(f.y) == 0);
  for (std::size_t k = 100; k < list.size(); ++k) {  // the sphere's half: n ∥ y
    const ExactPoint &y = list[k].y, &n = list[k].normal;
    REQUIRE(y[0] * n[1] - y[1] * n[0] == 0);
    REQUIRE(y[1] * n[2] - y[2] * n[1] == 0);
    REQUIRE(y[2] * n[0] - y[0] * n[2] == 0);
  }
  CHECK(surfaces::rational_normal_fibres(*surfaces::make_surface("capsule:a=1,r=0.5"), 100).empty());
  CHECK(surfaces::rational_normal_fibres(*surfaces::make_surface("ellipse:a=2,b=1"), 100).empty());
}

TEST_CASE("Thms 4.1, 4.19 hold on an octahedron inscribed in the unit sphere", "[checks][thm-4.19]") {
  const auto sphere = surfaces::make_surface("sphere:r=1");
  const SimplicialComplex octa = complex_of(octahedron(1));
  const Rational eps(1, 2);  // 3ε² = 3/4 > 1 − 1/√3, the faces' depth
  const Verdict homeo = judge_theorem_4_19(named("thm-4.19"), evidence(octa, *sphere, eps));
  INFO(homeo.detail);
  REQUIRE(homeo.status == Status::Holds);
  CHECK(homeo.measured["Sigma_tilde"]["genus"] == 0);
  CHECK(homeo.measured["zeta_fibres"]["instances_violated"] == 0);
  CHECK(homeo.measured["zeta_fibres"]["instances"].get<int>() > 300);
  for (const auto& count : homeo.measured["zeta_fibres"]["crossing_counts"].items()) CHECK(count.key() == "1");
  const Verdict recon = judge_theorem_4_1(named("thm-4.1"), evidence(octa, *sphere, eps));
  INFO(recon.detail);
  REQUIRE(recon.status == Status::Holds);
  CHECK(recon.measured["instances"] == 6 + 12 + 8);  // vertices, edge midpoints, centroids
  CHECK(recon.measured["part2_normals"]["decided"] == false);
  CHECK(recon.measured["part2_normals"]["triangles_with_a_site"] == 8);
  CHECK(recon.measured["part2_normals"]["max_angle_degrees"].get<double>() > 54);  // arccos(1/√3) ≈ 54.7°
}

TEST_CASE("Thm 4.19 says violated for a doubled sheet and a missing triangle", "[checks][thm-4.19][violated]") {
  const auto sphere = surfaces::make_surface("sphere:r=1");
  const Rational eps(1, 2);
  std::vector<Triangle> doubled = octahedron(1);
  for (const Triangle& t : octahedron(Rational(1, 2))) doubled.push_back(t);
  const SimplicialComplex two_sheets = complex_of(doubled);
  const Verdict v = judge_theorem_4_19(named("thm-4.19"), evidence(two_sheets, *sphere, eps));
  CHECK(v.status == Status::Violated);
  CHECK(v.witness["betti"] == nlohmann::json::array({2, 0, 2}));  // two spheres where Σ has one
  CHECK(v.measured["zeta_fibres"]["instances_violated"].get<int>() > 300);
  CHECK(v.measured["zeta_fibres"]["worst_instance"]["crossings"] == 2);  // ζ not one-to-one
  // Thm 4.1: (1) still holds (the inner sheet is within 3ε² = 3/4), (3) does not
  const Verdict r = judge_theorem_4_1(named("thm-4.1"), evidence(two_sheets, *sphere, eps));
  CHECK(r.status == Status::Violated);
  CHECK(r.measured["instances_violated"] == 0);
  CHECK(r.measured["part3_zeta_fibres"]["instances_violated"].get<int>() > 0);

  std::vector<Triangle> open = octahedron(1);
  open.pop_back();
  const SimplicialComplex holed = complex_of(open);
  const Verdict h = judge_theorem_4_19(named("thm-4.19"), evidence(holed, *sphere, eps));
  CHECK(h.status == Status::Violated);
  CHECK(h.measured["Sigma_tilde"]["closed"] == false);
  CHECK(h.measured["Sigma_tilde"]["boundary_edges"] == 3);
  CHECK(h.measured["zeta_fibres"]["crossing_counts"]["0"].get<int>() > 0);  // ζ not onto
}

TEST_CASE("Thm 4.1 (1) says violated when a vertex is moved off Σ_{3ε²}", "[checks][thm-4.19][violated]") {
  const auto sphere = surfaces::make_surface("sphere:r=1");
  std::vector<Triangle> moved = octahedron(1);
  for (Triangle& t : moved)
    if (t[0][0] == 1) t[0][0] = 3;  // s = 2 > 3ε² f = 3/4
  const SimplicialComplex complex = complex_of(moved);
  const Verdict v = judge_theorem_4_1(named("thm-4.1"), evidence(complex, *sphere, Rational(1, 2)));
  CHECK(v.status == Status::Violated);
  CHECK(v.witness["where"] == "vertex");
  CHECK(v.measured["part3_topology"]["instances_violated"] == 0);  // still a sphere
}

TEST_CASE("thm-4.1, thm-4.19 on a torus sample: conclusions measured and hold, hypotheses unmet", "[checks][thm-4.19][3d]") {
  auto s = SampleContext::sample_surface(surfaces::make_surface("torus:R=2,r=0.7"), 0.3, 0, options());
  for (const char* id : {"thm-4.19", "thm-4.1"}) {
    const Check* c = find_check(id);
    REQUIRE(c != nullptr);
    const Verdict v = c->run(*s);
    INFO(id << ": " << to_string(v.status) << " - " << v.detail);
    CHECK(v.status == Status::HypothesisUnmet);
    const nlohmann::json& top = v.measured[id == std::string("thm-4.19") ? "Sigma_tilde" : "part3_topology"];
    CHECK(top["genus"] == 1);
    CHECK(top["closed"] == true);
    CHECK(top["orientable"] == true);
    const nlohmann::json& zeta = v.measured[id == std::string("thm-4.19") ? "zeta_fibres" : "part3_zeta_fibres"];
    CHECK(zeta["instances_violated"] == 0);
    CHECK(zeta["instances"].get<int>() > 1500);
    for (const auto& count : zeta["crossing_counts"].items()) CHECK(count.key() == "1");
    if (id == std::string("thm-4.1")) {
      CHECK(v.measured["instances_violated"] == 0);
      CHECK(v.measured["instances_undecided"] == 0);
      CHECK(*v.worst <= 3);
      CHECK(v.measured["part2_normals"]["triangles_with_a_site"].get<int>() > 0);
    }
  }
  // the same Σ̃ judged against a sphere: wrong topology, and far from Σ
  const SampleSigmaTilde& tilde = sample_sigma_tilde_3(*s);
  REQUIRE(tilde.surface);
  const auto sphere = surfaces::make_surface("sphere:r=2");
  ReconstructionEvidence e;
  e.surface = &*tilde.surface;
  e.truth = sphere.get();
  e.eps = s->epsilon_rational();
  const Verdict wrong = judge_theorem_4_19(named("thm-4.19"), e);
  CHECK(wrong.status == Status::Violated);
  CHECK(wrong.witness["betti_of_S"] == nlohmann::json::array({1, 0, 1}));
  CHECK(judge_theorem_4_1(named("thm-4.1"), e).status == Status::Violated);
}
