// Ground truth of every family against dense brute force (issue [surfaces], item 6):
// s(x) and x̂ against the best point of a dense parameter grid, x̌ by the empty-ball property,
// "at infinity" by the separating tangent plane, f against a dense sample of the medial axis
// (and the torus's closed form), and the medial axes by equidistance.
//
// Tolerances are bounds, not epsilons: a grid of spacing hᵢ leaves every point of Σ within
// Δ = Σ sup|∂X/∂uᵢ|·hᵢ/2 of a grid point (hand-derived speed bounds in surface_fixtures.h); the
// extra 1e-12 covers the double rounding of *choosing* the best grid point, whose distance is
// then evaluated with certified intervals.
#include "flowcert/proofs/surfaces/ellipsoid.h"
#include "flowcert/proofs/surfaces/sample_index.h"
#include "flowcert/proofs/surfaces/segment_offset.h"
#include "flowcert/proofs/surfaces/torus.h"
#include "flowcert/proofs/surfaces/torus_in_sphere.h"
#include "surface_fixtures.h"

#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/io/point_io.h"

#include <catch2/catch.hpp>

using namespace flowcert;
using namespace flowcert::surfaces;
using namespace flowcert::surfaces::test;

namespace {

struct Grid {
  std::vector<int> patch;
  std::vector<std::array<double, 2>> u;
  std::vector<SamplePoint> x;
  double delta = 0;  ///< covering radius bound Δ
};

Grid parameter_grid(const Surface& s, const Family& family, int steps) {
  Grid g;
  for (const ParamBox& box : s.parameter_domain()) {
    const bool curve = s.parameter_dimension() == 1;
    const int n1 = curve ? steps * steps / 4 : steps;
    const double h0 = (box.hi[0] - box.lo[0]) / n1, h1 = curve ? 0 : (box.hi[1] - box.lo[1]) / steps;
    const auto& speed = family.speed.at(static_cast<std::size_t>(box.patch));
    g.delta = std::max(g.delta, speed[0] * h0 / 2 + speed[1] * h1 / 2);
    for (int i = 0; i <= n1; ++i)
      for (int j = 0; j <= (curve ? 0 : steps); ++j) {
        const std::array<double, 2> u{box.lo[0] + h0 * i, curve ? 0.0 : box.lo[1] + h1 * j};
        g.patch.push_back(box.patch);
        g.u.push_back(u);
        g.x.push_back(s.point_double(box.patch, u.data()));
      }
  }
  g.delta += 1e-12;
  return g;
}

// Certified distance from z to X(u) at the grid point minimising the double distance among
// those accepted by `keep`.
template <class Keep>
Ival best_grid_distance(const Surface& s, const Grid& g, const std::vector<Rational>& z, Keep keep,
                        std::size_t* which = nullptr) {
  std::vector<double> zd;
  for (const Rational& c : z) zd.push_back(c.get_d());
  double best = std::numeric_limits<double>::infinity();
  std::size_t arg = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    if (!keep(g.x[i])) continue;
    double d2 = 0;
    for (std::size_t a = 0; a < zd.size(); ++a) d2 += (g.x[i][a] - zd[a]) * (g.x[i][a] - zd[a]);
    if (d2 < best) best = d2, arg = i;
  }
  if (which) *which = arg;
  ParamBox at{g.patch[arg], {g.u[arg][0], g.u[arg][1]}, {g.u[arg][0], g.u[arg][1]}};
  return distance(s.point(at), z);
}

// Certified distance from an enclosure to the nearest point (in doubles) of the medial sample.
Ival distance_to_medial_sample(const Family& family, const std::vector<Ival>& y) {
  const std::size_t n = y.size();
  std::vector<double> yd;
  for (const Ival& c : y) yd.push_back(0.5 * (lower_double(c) + upper_double(c)));
  double best = 1e300;
  std::array<double, 3> arg{};
  for (const auto& m : family.medial_sample) {
    double d2 = 0;
    for (std::size_t i = 0; i < n; ++i) d2 += (m[i] - yd[i]) * (m[i] - yd[i]);
    if (d2 < best) best = d2, arg = m;
  }
  std::vector<Rational> mq;
  for (std::size_t i = 0; i < n; ++i) mq.emplace_back(arg[i]);
  return distance(y, mq);
}

bool overlap(const Ival& a, const Ival& b) { return !(a.upper() < b.lower() || b.upper() < a.lower()); }

std::vector<Rational> random_query(SampleRandom& random, int n, double extent) {
  std::vector<Rational> x;
  for (int i = 0; i < n; ++i) x.push_back(dyadic(random.uniform(-extent, extent)));
  return x;
}

}  // namespace

TEST_CASE("surface specs: canonical names and every out-of-range parameter rejected", "[surfaces]") {
  REQUIRE(make_surface("torus:R=2,r=0.7")->spec() == "torus:R=2,r=7/10");
  REQUIRE(make_surface("ellipsoid:a=2,b=1.5,c=1")->spec() == "ellipsoid:a=2,b=3/2,c=1");
  REQUIRE(make_surface("ellipse:a=2,b=1")->dimension() == 2);
  REQUIRE(make_surface("sphere:r=1")->dimension() == 3);
  REQUIRE(make_surface("stadium:a=1.5,r=0.7")->spec() == "stadium:a=3/2,r=7/10");
  REQUIRE(make_surface("stadium:a=1.5,r=0.7")->dimension() == 2);
  REQUIRE(make_surface("capsule:a=1,r=3/5")->spec() == "capsule:a=1,r=3/5");
  REQUIRE(make_surface("capsule:a=1,r=3/5")->dimension() == 3);
  REQUIRE(make_surface("torus-in-sphere:R=2,r=0.7,Rs=4")->spec() == "torus-in-sphere:R=2,r=7/10,Rs=4");
  for (const char* bad : {"torus:R=1,r=1", "torus:R=1,r=2", "torus:R=2", "torus:R=2,r=0.5,x=1",
                          "ellipse:a=1,b=2", "ellipse:a=1,b=1", "ellipsoid:a=2,b=2,c=1",
                          "ellipsoid:a=1,b=2,c=3", "sphere:r=0", "sphere:r=-1", "circle:r=abc",
                          "spheroid:a=1,c=1", "klein:a=1", "torus:R=2,R=3,r=1", "torus:R",
                          "stadium:a=0,r=1", "stadium:a=1", "stadium:a=1,r=1,b=2", "capsule:a=1,r=-1",
                          "capsule:r=1", "torus-in-sphere:R=2,r=0.7", "torus-in-sphere:R=2,r=0.7,Rs=2.7",
                          "torus-in-sphere:R=2,r=0.7,Rs=1", "torus-in-sphere:R=1,r=1,Rs=10",
                          "torus-in-sphere:R=1,r=2,Rs=10"}) {
    INFO(bad);
    REQUIRE_THROWS_AS(make_surface(bad), InputError);
  }
}

TEST_CASE("ground truth: closest point, s, x̌, µ, m against dense brute force, every family",
          "[surfaces]") {
  const std::uint64_t seed = 20261212;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (const Family& family : all_families()) {
    INFO(family.spec);
    const auto s = make_surface(family.spec);
    const Grid grid = parameter_grid(*s, family, 400);
    const int n = s->dimension();
    const std::vector<ParamBox> domain = s->parameter_domain();
    for (int q = 0; q < 12 + family.near_queries; ++q) {
      // 12 queries in a cube around Σ, the others within 0.6 (per coordinate) of a random point
      // of Σ: these reach the thin regions (inside a tube, just outside a component).
      std::vector<Rational> x = random_query(random, n, family.query_extent);
      if (q >= 12) {
        const ParamBox& dom = domain[static_cast<std::size_t>(q) % domain.size()];
        const std::array<double, 2> u{random.uniform(dom.lo[0], dom.hi[0]), random.uniform(dom.lo[1], dom.hi[1])};
        const SamplePoint y = s->point_double(dom.patch, u.data());
        for (int i = 0; i < n; ++i) x[i] = dyadic(y[i] + random.uniform(-0.6, 0.6));
      }
      const GroundTruth g = s->ground_truth(x);
      INFO("query " << x[0].get_d() << " " << x[1].get_d() << " " << (n == 3 ? x[2].get_d() : 0.0));
      REQUIRE(g.closest_status == GroundTruth::Closest::Unique);  // a random point is off M
      REQUIRE(g.side == s->side(x));
      // x̂ is on Σ: F(x̂) ∋ 0.
      std::vector<Ad> xa;
      for (int i = 0; i < n; ++i) xa.push_back(Ad(g.closest[i]));
      const Ival F = s->implicit_ad(xa).value;
      REQUIRE(F.lower() <= 0);
      REQUIRE(F.upper() >= 0);
      // s = ‖x − x̂‖ and s ≤ every grid distance, ≥ the best one − Δ.
      REQUIRE(overlap(g.distance, distance(g.closest, x)));
      const Ival best = best_grid_distance(*s, grid, x, [](const SamplePoint&) { return true; });
      REQUIRE(g.distance.lower() <= best.upper());
      REQUIRE(best.lower() <= g.distance.upper() + Rational(grid.delta));
      if (g.centre_at_infinity) {
        // The tangent plane at x̂ separates x from Σ: n·(y − x̂) ≤ 0 on every grid point.
        std::vector<Ad> v;
        for (int i = 0; i < n; ++i) v.push_back(Ad::variable(g.closest[i], i, n));
        const Ad G = s->implicit_ad(v);
        std::vector<double> normal, hat;
        for (int i = 0; i < n; ++i) {
          normal.push_back(0.5 * (lower_double(G.gradient[i]) + upper_double(G.gradient[i])));
          hat.push_back(0.5 * (lower_double(g.closest[i]) + upper_double(g.closest[i])));
        }
        double worst = -1e300;
        for (const SamplePoint& y : grid.x) {
          double dot = 0;
          for (int i = 0; i < n; ++i) dot += normal[i] * (y[i] - hat[i]);
          worst = std::max(worst, dot);
        }
        REQUIRE(worst <= 1e-9);
        REQUIRE(g.side == CGAL::ON_POSITIVE_SIDE);
        continue;
      }
      // x̌: µ = ‖x̂ − x̌‖ = s + m, m = ‖x − x̌‖, and the medial ball B(x̌, µ) is empty and
      // touches Σ (its distance to the grid is µ up to Δ).
      std::vector<Rational> centre_mid = midpoint(g.centre);
      REQUIRE(overlap(g.mu, norm([&] {
                std::vector<Ival> d;
                for (int i = 0; i < n; ++i) d.push_back(g.closest[i] - g.centre[i]);
                return d;
              }())));
      REQUIRE(overlap(g.m, distance(g.centre, x)));
      REQUIRE(overlap(g.mu, g.distance + g.m));
      const Ival ball = best_grid_distance(*s, grid, centre_mid, [](const SamplePoint&) { return true; });
      const Rational centre_slack = distance(g.centre, centre_mid).upper();
      REQUIRE(ball.upper() + centre_slack >= g.mu.lower());
      REQUIRE(ball.lower() - centre_slack <= g.mu.upper() + Rational(grid.delta));
      // x̌ lies on cl M: within the sample's covering radius of the independent medial sample.
      if (family.centre_in_medial_sample)
        REQUIRE(distance_to_medial_sample(family, g.centre).lower() <= Rational(family.medial_spacing));
    }
  }
}

TEST_CASE("torus closed forms: f = min(r, ρ), x̌ on the core circle or the axis, normal, area",
          "[surfaces]") {
  const std::uint64_t seed = 7;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (const auto& [R, r] : std::vector<std::pair<int, int>>{{20, 7}, {10, 7}}) {
    const Torus t(Rational(R, 10), Rational(r, 10));
    for (int k = 0; k < 50; ++k) {
      const double th = random.uniform(0, 6.28), ph = random.uniform(0, 6.28);
      const ParamBox at{0, {th, ph}, {th, ph}};
      const Ival c = cos(ival(ph));
      const Ival f_closed = ival_min(Ival(Rational(r, 10)), Ival(Rational(R, 10)) + Ival(Rational(r, 10)) * c);
      REQUIRE(overlap(t.feature_size_over(at), f_closed));
      // The generic Lipschitz enclosure (distance to core circle ∪ axis) agrees too.
      REQUIRE(overlap(t.Surface::feature_size_over(at), f_closed));
      // Normal (cos φ cos θ, cos φ sin θ, sin φ) and area element r(R + r cos φ).
      const std::vector<Ival> nrm = t.normal(at);
      REQUIRE(overlap(nrm[0], c * cos(ival(th))));
      REQUIRE(overlap(nrm[2], sin(ival(ph))));
      REQUIRE(overlap(t.area_element(at), Ival(Rational(r, 10)) * (Ival(Rational(R, 10)) + Ival(Rational(r, 10)) * c)));
    }
    REQUIRE(t.min_feature_size().exact() == std::min(Rational(r, 10), Rational(R - r, 10)));
    REQUIRE(t.betti_surface() == Betti{1, 2, 1});
    REQUIRE(t.betti_inner_shape() == Betti{1, 1, 0});
  }
  // Exact decisions on the medial axis: core circle and axis points; x̌ = x, m = 0.
  const Torus t(2, Rational(7, 10));
  for (const std::vector<Rational>& m : std::vector<std::vector<Rational>>{
           {Rational(6, 5), Rational(8, 5), 0}, {0, 0, Rational(1, 3)}, {0, 0, 0}}) {
    const GroundTruth g = t.ground_truth(m);
    REQUIRE(g.closest_status == GroundTruth::Closest::OnMedialAxis);
    REQUIRE(g.m.exact() == Rational(0));
    REQUIRE(overlap(g.mu, g.distance));
  }
  // A point just off the core circle is not on M; x̌ is the core point, µ = r.
  const GroundTruth g = t.ground_truth({Rational(6, 5), Rational(8, 5), Rational(1, 1000)});
  REQUIRE(g.closest_status == GroundTruth::Closest::Unique);
  REQUIRE(g.mu.exact() == Rational(7, 10));
  REQUIRE(overlap(g.distance, Ival(Rational(7, 10) - Rational(1, 1000))));
}

TEST_CASE("feature size against a dense sample of the medial axis, and f0 is the minimum",
          "[surfaces]") {
  const std::uint64_t seed = 99;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (const Family& family : all_families()) {
    INFO(family.spec);
    const auto s = make_surface(family.spec);
    const int n = s->dimension();
    const Ival f0 = s->min_feature_size();
    double smallest = 1e300;
    const std::vector<ParamBox> domain = s->parameter_domain();
    for (int k = 0; k < 40; ++k) {
      const ParamBox& dom = domain[static_cast<std::size_t>(k) % domain.size()];
      const double u0 = random.uniform(dom.lo[0], dom.hi[0]);
      const double u1 = n == 3 ? random.uniform(dom.lo[1], dom.hi[1]) : 0.0;
      const ParamBox at{dom.patch, {u0, u1}, {u0, u1}};
      const Ival f = s->feature_size_over(at);
      const std::vector<Ival> y = s->point(at);
      // Brute force: min over the medial sample; its point nearest in doubles, certified.
      const Ival bf = distance_to_medial_sample(family, y);
      REQUIRE(f.lower() <= bf.upper());  // f = dist(y, M) ≤ distance to any sampled point of M
      REQUIRE(bf.lower() <= f.upper() + Rational(family.medial_spacing) + Rational(1e-9));
      REQUIRE(f.upper() >= f0.lower());  // f₀ is a lower bound of f
      smallest = std::min(smallest, upper_double(f));
    }
    REQUIRE(smallest >= lower_double(f0));
  }
  // f₀ is attained: at the end of the longest axis for the ellipsoid family.
  const auto e = make_surface("ellipsoid:a=2,b=1.5,c=1");
  const ParamBox vertex{0, {0, 0}, {0, 0}};
  REQUIRE(overlap(e->feature_size_over(vertex), e->min_feature_size()));
  REQUIRE(e->min_feature_size().exact() == Rational(1, 2));  // c²/a
}

TEST_CASE("medial axes by equidistance: points of M have two closest points", "[surfaces]") {
  const std::uint64_t seed = 4242;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (const Family& family : all_families()) {
    INFO(family.spec);
    const auto s = make_surface(family.spec);
    const Grid grid = parameter_grid(*s, family, 400);
    for (int q = 0; q < 6; ++q) {
      const MedialProbe probe = family.medial_probe(random.uniform(), random.uniform());
      REQUIRE(!probe.m.empty());
      const std::vector<Rational>& m = probe.m;
      INFO("medial point " << m[0].get_d() << " " << m[1].get_d() << " " << (m.size() == 3 ? m[2].get_d() : 0.0));
      const GroundTruth g = s->ground_truth(m);
      REQUIRE(g.closest_status == GroundTruth::Closest::OnMedialAxis);
      REQUIRE(g.m.exact() == Rational(0));
      // Both classes of Σ (e.g. {x_k > 0} and {x_k < 0}) come within s + Δ of m, and no grid
      // point is closer than s.
      std::array<std::size_t, 2> arg{};
      for (int part : {0, 1}) {
        const Ival half = best_grid_distance(
            *s, grid, m, [&](const SamplePoint& y) { return probe.part(y) == part; }, &arg[part]);
        REQUIRE(half.lower() <= g.distance.upper() + Rational(grid.delta));
        REQUIRE(half.upper() >= g.distance.lower());
      }
      // Two distinct closest points, not one point on the boundary of the classes.
      REQUIRE(SampleIndex::squared(grid.x[arg[0]], grid.x[arg[1]], s->dimension()) > 1e-4);
      // The points of M are exactly where x̂ is not unique: nudging m off M makes it unique.
      std::vector<Rational> off = m;
      off[probe.nudge_axis] += Rational(1, 1024);
      REQUIRE(s->ground_truth(off).closest_status == GroundTruth::Closest::Unique);
    }
  }
}

TEST_CASE("stadium and capsule closed forms: f ≡ r, x̌ the nearest core point, normal, element",
          "[surfaces]") {
  const std::uint64_t seed = 11;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (const auto& [n, a, r] : std::vector<std::tuple<int, Rational, Rational>>{
           {2, Rational(3, 2), Rational(7, 10)}, {3, Rational(1), Rational(3, 5)}, {2, Rational(1, 3), Rational(2)}}) {
    const SegmentOffset s(n, a, r);
    INFO(s.spec());
    const Ival A(a), Rr(r);
    for (const ParamBox& dom : s.parameter_domain())
      for (int k = 0; k < 25; ++k) {
        const double u0 = random.uniform(dom.lo[0], dom.hi[0]);
        const double u1 = n == 3 ? random.uniform(dom.lo[1], dom.hi[1]) : 0.0;
        const ParamBox at{dom.patch, {u0, u1}, {u0, u1}};
        // f ≡ r: the override is exact, and the generic Lipschitz enclosure (distance to the
        // core segment) contains r.
        REQUIRE(s.feature_size_over(at).exact() == r);
        REQUIRE(s.Surface::feature_size_over(at).contains(r));
        // X(u) is on Σ, and the normal is (X − k)/r with k the patch's core point.
        const std::vector<Ival> X = s.point(at);
        std::vector<Ival> core(static_cast<std::size_t>(n), Ival(0));
        const bool side_patch = n == 2 ? dom.patch % 2 == 0 : dom.patch == 0;
        core[0] = side_patch ? X[0] : (dom.patch == 1 ? A : -A);
        std::vector<Ad> xa(X.begin(), X.end());
        REQUIRE(s.implicit_ad(xa).value.contains(Rational(0)));
        const std::vector<Ival> nrm = s.normal(at);
        for (int i = 0; i < n; ++i) REQUIRE(overlap(nrm[i], (X[i] - core[i]) / Rr));
        // Length / area element: sides a (stadium) or a·r (cylinder); caps 2r/(1 + t²) and
        // r²·s(t)·2/(1 + t²), s(t) = 2t/(1 + t²).
        const Ival t = ival(n == 2 ? u0 : u1);
        const Ival dphi = Ival(2) / (Ival(1) + sqr(t));
        const Ival expected = n == 2 ? (side_patch ? A : Rr * dphi)
                                     : (side_patch ? A * Rr : sqr(Rr) * (Ival(2) * t / (Ival(1) + sqr(t))) * dphi);
        REQUIRE(overlap(s.area_element(at), expected));
      }
    REQUIRE(s.min_feature_size().exact() == r);
    REQUIRE(s.betti_surface() == (n == 2 ? Betti{1, 1, 0} : Betti{1, 0, 1}));
    REQUIRE(s.betti_inner_shape() == Betti{1, 0, 0});
    // Exact decisions. Points of K, ends included, are on M with x̌ = x and s = r.
    auto point = [n](Rational x0, Rational x1) {
      std::vector<Rational> p{x0, x1};
      if (n == 3) p.emplace_back(0);
      return p;
    };
    for (const Rational& x0 : std::vector<Rational>{-a, 0, a / 3, a}) {
      const GroundTruth g = s.ground_truth(point(x0, 0));
      REQUIRE(g.closest_status == GroundTruth::Closest::OnMedialAxis);
      REQUIRE(g.distance.exact() == r);
      REQUIRE(g.m.exact() == Rational(0));
    }
    // Just beyond an end: inside, unique closest point, x̌ = (a, 0) exactly, µ = r.
    const GroundTruth beyond = s.ground_truth(point(a + Rational(1, 1000), 0));
    REQUIRE(beyond.closest_status == GroundTruth::Closest::Unique);
    REQUIRE(beyond.side == CGAL::ON_NEGATIVE_SIDE);
    REQUIRE(beyond.centre[0].exact() == a);
    REQUIRE(beyond.mu.exact() == r);
    REQUIRE(overlap(beyond.distance, Ival(r - Rational(1, 1000))));
    // Rational points of Σ: on a side, and on a cap at the 3-4-5 direction.
    REQUIRE(s.side(point(a / 2, r)) == CGAL::ON_ORIENTED_BOUNDARY);
    REQUIRE(s.side(point(a + 3 * r / 5, 4 * r / 5)) == CGAL::ON_ORIENTED_BOUNDARY);
    REQUIRE(s.side(point(a + 3 * r / 5, 4 * r / 5 + Rational(1, 1000000))) == CGAL::ON_POSITIVE_SIDE);
    REQUIRE(s.side(point(a, r - Rational(1, 1000000))) == CGAL::ON_NEGATIVE_SIDE);
    // Outside: S is convex, x̌ at infinity; f(x̂) = r.
    const GroundTruth out = s.ground_truth(point(a + r, r));
    REQUIRE(out.centre_at_infinity);
    REQUIRE(out.feature_size.exact() == r);
  }
}

TEST_CASE("torus-in-sphere: inner shape is the region between, exact medial decisions, f0",
          "[surfaces]") {
  const TorusInSphere t(2, Rational(7, 10), 4);
  // Parity convention (thesis line 4443): between the torus and the sphere is S.
  REQUIRE(t.side({3, 0, 0}) == CGAL::ON_NEGATIVE_SIDE);
  REQUIRE(t.side({0, 0, 0}) == CGAL::ON_NEGATIVE_SIDE);
  REQUIRE(t.side({2, 0, 0}) == CGAL::ON_POSITIVE_SIDE);  // inside the solid torus: S*
  REQUIRE(t.side({5, 0, 0}) == CGAL::ON_POSITIVE_SIDE);
  REQUIRE(t.side({Rational(27, 10), 0, 0}) == CGAL::ON_ORIENTED_BOUNDARY);
  REQUIRE(t.side({0, 4, 0}) == CGAL::ON_ORIENTED_BOUNDARY);
  REQUIRE(t.betti_surface() == Betti{2, 2, 2});
  REQUIRE(t.betti_inner_shape() == Betti{1, 1, 1});
  // The normal points towards S*: into the solid torus, out of the sphere.
  const ParamBox torus_outer{0, {0, 0}, {0, 0}}, sphere_equator{1, {0, 0}, {0, 0}};
  REQUIRE(overlap(t.normal(torus_outer)[0], Ival(-1)));
  REQUIRE(overlap(t.normal(sphere_equator)[0], Ival(1)));
  // f₀ = min(r, R − r, (Rs − R − r)/2) = 13/20, attained on both components at the ellipse's
  // far vertex (R/2 + a, 0, 0) = (67/20, 0, 0), which is on M with s = 13/20.
  REQUIRE(t.min_feature_size().exact() == Rational(13, 20));
  REQUIRE(overlap(t.feature_size_over(torus_outer), t.min_feature_size()));
  REQUIRE(overlap(t.feature_size_over(sphere_equator), t.min_feature_size()));
  const GroundTruth vertex = t.ground_truth({Rational(67, 20), 0, 0});
  REQUIRE(vertex.closest_status == GroundTruth::Closest::OnMedialAxis);
  REQUIRE(overlap(vertex.distance, Ival(Rational(13, 20))));
  // The poles (0, 0, ±z*), z* = b²/a = 1809/940, are on M; just above, the sphere is the unique
  // closest point and x̌ is the pole; just below, on the axis segment, the torus is closest.
  const Rational zs = t.pole_height();
  REQUIRE(zs == Rational(1809, 940));
  for (const Rational& z : std::vector<Rational>{zs, -zs, zs - Rational(1, 1000), 0}) {
    INFO("z = " << z.get_d());
    REQUIRE(t.ground_truth({0, 0, z}).closest_status == GroundTruth::Closest::OnMedialAxis);
  }
  const GroundTruth above = t.ground_truth({0, 0, zs + Rational(1, 1000)});
  REQUIRE(above.closest_status == GroundTruth::Closest::Unique);
  REQUIRE(overlap(above.closest[2], Ival(4)));
  REQUIRE(overlap(above.centre[2], Ival(zs)));
  REQUIRE(overlap(above.m, Ival(Rational(1, 1000))));
  // Inside the solid torus: the core point, µ = r (as for the torus alone).
  const GroundTruth in_tube = t.ground_truth({2, 0, Rational(1, 10)});
  REQUIRE(in_tube.side == CGAL::ON_POSITIVE_SIDE);
  REQUIRE(in_tube.mu.exact() == Rational(7, 10));
  REQUIRE(overlap(in_tube.centre[0], Ival(2)));
  // Outside the sphere: x̌ at infinity.
  REQUIRE(t.ground_truth({3, 3, 3}).centre_at_infinity);
  // Thesis Sec. 6.2: a large enough enclosing sphere leaves the torus's f unchanged,
  // f = min(r, ρ) (here Rs = 20: the ellipse and the axis segment stay far from the torus).
  const TorusInSphere far(2, Rational(7, 10), 20);
  const std::uint64_t seed = 5;
  INFO("seed " << seed);
  SampleRandom random(seed);
  for (int k = 0; k < 30; ++k) {
    const double th = random.uniform(0, 6.28), ph = random.uniform(0, 6.28);
    const ParamBox at{0, {th, ph}, {th, ph}};
    const Ival closed = ival_min(Ival(Rational(7, 10)), Ival(2) + Ival(Rational(7, 10)) * cos(ival(ph)));
    REQUIRE(overlap(far.feature_size_over(at), closed));
  }
}
