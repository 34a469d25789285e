// Kernel predicates and constructions on small degenerate site sets, and the driver d_Q(x) and
// v_Q(x) at arbitrary exact points x (sites, midpoints, circumcenters, ulp-perturbed
// circumcenters, lattice points, p/q points). Aborts unless:
//  - filtered and exact-only kernels answer identically (is_flat, barycentric signs, sphere
//    sides, angle signs, circumcenters, drivers, generalized gradients);
//  - each answer matches an independent exact recomputation from its definition: angle signs
//    are dot products, sphere sides compare powers at z(σ), z(σ) has equal power to σ's vertices
//    and the barycentric signs of z(σ) are those of barycentric_signs(σ, z(σ));
//  - the driver d(σ) lies in σ, is z(τ*(σ)), and is the closest point of σ to z(σ)
//    (⟨z − d, v − d⟩ ≤ 0 for every vertex v); likewise d_Q(x) for conv A_Q(x);
//  - A_Q(x) is exactly the set of minimisers of the power, h_Q(x) its minimum,
//    v_Q(x) = 2(x − d_Q(x)), and at x = z(σ) with an empty orthogonal sphere d_Q(x) = d(σ).
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/kernel/power_kernel.h"

#include <cmath>
#include <iostream>

using namespace flowcert;

namespace {

Rational dot_difference(const ExactPoint& a, const ExactPoint& o, const ExactPoint& b) {  // ⟨a − o, b − o⟩
  Rational s = 0;
  for (std::size_t i = 0; i < o.size(); ++i) s += (a[i] - o[i]) * (b[i] - o[i]);
  return s;
}

bool same_signs(const BarycentricSigns& a, const BarycentricSigns& b) {
  return a.size == b.size && std::equal(a.signs.begin(), a.signs.begin() + a.size, b.signs.begin());
}

// d is the closest point to x of conv(hull): d ∈ conv(face), face ⊆ hull, ⟨x − d, v − d⟩ ≤ 0 ∀ v.
void check_closest_point(const Kernel& kernel, const std::vector<SiteId>& hull, const Simplex& face,
                         const ExactPoint& d, const ExactPoint& x, const char* what) {
  const PointSet& sites = kernel.sites();
  FUZZ_CHECK(face.size() >= 1, what);
  for (SiteId v : face) FUZZ_CHECK(std::find(hull.begin(), hull.end(), v) != hull.end(), "face ⊆ hull");
  if (face.size() == 1) {
    FUZZ_CHECK(d == sites.exact_point(face[0]), "a vertex face: the point is that site");
  } else if (!kernel.is_flat(face)) {
    FUZZ_CHECK(kernel.barycentric_signs(face, d).all_positive(), "the point lies in rel int of its face");
  }
  for (SiteId v : hull) {
    const bool ok = dot_difference(x, d, sites.exact_point(v)) <= 0;
    if (!ok) std::cerr << "fuzz_kernel: " << what << " not closest\n" << fuzz::describe(sites);
    FUZZ_CHECK(ok, what);
  }
}

ExactPoint circumcenter_or_site(const Kernel& kernel, const Simplex& face) {
  return face.size() == 1 ? kernel.sites().exact_point(face[0]) : kernel.weighted_circumcenter(face);
}

void check_gradient(const Kernel& filtered, const Kernel& exact, const ExactPoint& x) {
  const PointSet& sites = exact.sites();
  const GeneralizedGradient g = filtered.generalized_gradient(x);
  const GeneralizedGradient e = exact.generalized_gradient(x);
  FUZZ_CHECK(g.closest_sites == e.closest_sites && g.h == e.h && g.driver == e.driver && g.vector == e.vector &&
                 g.driver_face == e.driver_face && g.affinely_independent == e.affinely_independent &&
                 g.voronoi_face_dimension == e.voronoi_face_dimension,
             "generalized_gradient: filtered == exact-only");
  Rational h = exact.power(SiteId(0), x);
  for (std::uint32_t i = 1; i < sites.size(); ++i) h = std::min(h, exact.power(SiteId(i), x));
  std::vector<SiteId> minimisers;
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (exact.power(SiteId(i), x) == h) minimisers.emplace_back(i);
  FUZZ_CHECK(g.h == h, "h_Q(x) is the least power");
  FUZZ_CHECK(g.closest_sites == minimisers, "A_Q(x) is the set of minimisers of the power");
  FUZZ_CHECK(g.vector.size() == x.size() && g.driver.size() == x.size(), "v_Q(x), d_Q(x) in R^n");
  bool zero = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    FUZZ_CHECK(g.vector[i] == 2 * (x[i] - g.driver[i]), "v_Q(x) = 2(x − d_Q(x))");
    zero = zero && g.vector[i] == 0;
  }
  FUZZ_CHECK(g.critical() == zero, "critical() iff v_Q(x) = 0");
  if (g.affinely_independent)
    FUZZ_CHECK(g.voronoi_face_dimension == sites.dimension() + 1 - static_cast<int>(minimisers.size()),
               "dim V_Q(x) = n + 1 − |A_Q(x)|");
  check_closest_point(exact, minimisers, g.driver_face, g.driver, x, "d_Q(x) is the closest point of conv A_Q(x)");
  const Driver hull = filtered.closest_point_of_hull(minimisers, x);
  FUZZ_CHECK(hull.point == g.driver, "closest_point_of_hull(A_Q(x), x) = d_Q(x)");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const int n = 2 + (in.byte() & 1);
  const PointSet sites = fuzz::decode_sites(in, n, 8);
  if (sites.size() < 2) return 0;
  const Kernel filtered(sites, Evaluation::Filtered), exact(sites, Evaluation::ExactOnly);
  const std::uint32_t m = static_cast<std::uint32_t>(sites.size());
  auto site = [&] { return SiteId(in.byte() % m); };

  for (int round = 0; round < 6 && !in.exhausted(); ++round) {
    // A simplex of 2..n+1 distinct sites.
    std::vector<SiteId> members;
    const int k = in.in_range(2, n + 1);
    for (int tries = 0; tries < 3 * k && static_cast<int>(members.size()) < k; ++tries) {
      const SiteId s = site();
      if (std::find(members.begin(), members.end(), s) == members.end()) members.push_back(s);
    }
    const SiteId a = site(), apex = site(), b = site();
    const CGAL::Sign angle = filtered.angle_sign(a, apex, b);
    FUZZ_CHECK(angle == exact.angle_sign(a, apex, b), "angle_sign: filtered == exact-only");
    FUZZ_CHECK(angle == sign_of(dot_difference(sites.exact_point(a), sites.exact_point(apex), sites.exact_point(b))),
               "angle_sign is the sign of the exact dot product");

    std::vector<ExactPoint> queries;
    if (members.size() >= 2) {
      const Simplex sigma(members);
      const bool flat = filtered.is_flat(sigma);
      FUZZ_CHECK(flat == exact.is_flat(sigma), "is_flat: filtered == exact-only");
      if (!flat) {
        const ExactPoint z = exact.weighted_circumcenter(sigma);
        FUZZ_CHECK(z == filtered.weighted_circumcenter(sigma), "weighted_circumcenter: filtered == exact-only");
        const Rational power = exact.circumcenter_power(sigma);
        for (SiteId v : sigma) {
          if (exact.power(v, z) != power) {
            std::cerr << fuzz::describe(sites) << "  simplex:";
            for (SiteId u : sigma) std::cerr << " " << u;
            std::cerr << "\n  z:";
            for (const Rational& c : z) std::cerr << " " << to_exact_string(c);
            std::cerr << "\n  power(" << v << ", z) = " << to_exact_string(exact.power(v, z))
                      << ", circumcenter_power = " << to_exact_string(power) << "\n";
          }
          FUZZ_CHECK(exact.power(v, z) == power, "z(σ) has equal power to σ's vertices");
        }
        const BarycentricSigns signs = filtered.circumcenter_barycentric_signs(sigma);
        FUZZ_CHECK(same_signs(signs, exact.circumcenter_barycentric_signs(sigma)),
                   "circumcenter_barycentric_signs: filtered == exact-only");
        FUZZ_CHECK(same_signs(signs, exact.barycentric_signs(sigma, z)),
                   "circumcenter_barycentric_signs = barycentric_signs(σ, z(σ))");
        bool empty = true;
        for (std::uint32_t p = 0; p < m; ++p) {
          if (sigma.contains(SiteId(p))) continue;
          const CGAL::Bounded_side side = filtered.side_of_orthogonal_sphere(sigma, SiteId(p));
          FUZZ_CHECK(side == exact.side_of_orthogonal_sphere(sigma, SiteId(p)),
                     "side_of_orthogonal_sphere: filtered == exact-only");
          const Rational gap = exact.power(SiteId(p), z) - power;
          const CGAL::Bounded_side expected =
              gap < 0 ? CGAL::ON_BOUNDED_SIDE : (gap == 0 ? CGAL::ON_BOUNDARY : CGAL::ON_UNBOUNDED_SIDE);
          FUZZ_CHECK(side == expected, "side_of_orthogonal_sphere compares π_p(z) with π_σ(z)");
          empty = empty && side == CGAL::ON_UNBOUNDED_SIDE;
        }
        const Driver d = filtered.driver(sigma);
        const Driver de = exact.driver(sigma);
        FUZZ_CHECK(d.face == de.face && d.point == de.point, "driver: filtered == exact-only");
        FUZZ_CHECK(d.point == circumcenter_or_site(exact, d.face), "d(σ) = z(τ*(σ))");
        check_closest_point(exact, members, d.face, d.point, z, "d(σ) is the closest point of σ to z(σ)");
        FUZZ_CHECK((d.face == sigma) == signs.all_positive(), "τ*(σ) = σ iff σ is centred");
        if (empty) {  // z(σ) ∈ rel int V(σ): A_Q(z) = σ, so d_Q(z) = d(σ)
          const GeneralizedGradient g = filtered.generalized_gradient(z);
          FUZZ_CHECK(g.closest_sites == sigma.vertices(), "A_Q(z(σ)) = σ when its sphere is empty");
          FUZZ_CHECK(g.driver == d.point, "d_Q(z(σ)) = d(σ) when its sphere is empty");
        }
        queries.push_back(z);
        ExactPoint nudged = z;  // a few ulps off z(σ)
        for (Rational& c : nudged) {
          const double near = fuzz::nearest_double(c);
          const double next = std::nextafter(near, (in.byte() & 1) ? HUGE_VAL : -HUGE_VAL);
          if (std::isfinite(next)) c = Rational(next);
        }
        queries.push_back(nudged);
      }
    }
    ExactPoint mid = sites.exact_point(a);
    for (int i = 0; i < n; ++i) mid[i] = (mid[i] + sites.exact(b, i)) / 2;
    queries.push_back(mid);
    queries.push_back(sites.exact_point(apex));
    ExactPoint arbitrary(static_cast<std::size_t>(n));
    for (Rational& c : arbitrary) c = fuzz::read_fraction(in, -40, 40, 9) * sites.exact(a, 0);
    queries.push_back(arbitrary);
    for (const ExactPoint& x : queries) check_gradient(filtered, exact, x);

    // closest_point_of_hull of an arbitrary subset, at an arbitrary query.
    std::vector<SiteId> subset;
    const std::uint8_t mask = in.byte();
    for (std::uint32_t i = 0; i < m && i < 8; ++i)
      if (mask & (1u << i)) subset.emplace_back(i);
    if (!subset.empty()) {
      const ExactPoint& x = queries[in.byte() % queries.size()];
      const Driver hull = filtered.closest_point_of_hull(subset, x);
      const Driver hull_exact = exact.closest_point_of_hull(subset, x);
      FUZZ_CHECK(hull.point == hull_exact.point && hull.face == hull_exact.face,
                 "closest_point_of_hull: filtered == exact-only");
      check_closest_point(exact, subset, hull.face, hull.point, x, "closest_point_of_hull is the closest point");
    }
  }
  return 0;
}
