// Critical points in space, on the shared DelaunayComplex (its cells, infinite cells and
// neighbours); CGAL's kernel predicates for the cospherical and coplanar tests.
#include "flowcert/algorithms/critical/internal/critical_classify.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/cgal_kernels.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace flowcert::detail {

namespace {

template <class K, bool Weighted>
void analyse(triangulation::KernelChoice<K, Weighted>, const PointSet& sites, const DelaunayComplex& complex,
             CriticalCollector& main_collect, CriticalAnalysis& out, PhaseTimer& timer, unsigned threads) {
  using Point = std::conditional_t<Weighted, typename K::Weighted_point_3, typename K::Point_3>;
  const std::vector<Point> input = triangulation::cgal_points<K, Weighted, 3>(sites);
  const Kernel& kernel = main_collect.kernel();  // the sequential region pass below
  // Epeck's lazy numbers share their exact DAG between points: the passes read the input
  // points, so exact-rational input stays on one worker. A small complex stays on one worker
  // too: starting the threads and their kernels costs more than its passes (the fuzz targets'
  // inputs of ≤ 24 sites started two threads each).
  const bool parallel = std::is_same_v<K, triangulation::DoubleKernel> && complex.cell_count() >= kParallelPassMinimumCells;
  ClassificationWorkers workers(main_collect, out, parallel ? threads : 1);

  // The flat cells of the complex: site ids (kInfinite for the infinite vertex), neighbours.
  constexpr std::uint32_t kInfinite = DelaunayComplex::kInfinite;
  const std::uint32_t cell_count = static_cast<std::uint32_t>(complex.cell_count());
  auto cell = [&](std::uint32_t ci) -> const DelaunayComplex::Cell& { return complex.cell(ci); };
  auto is_finite_cell = [&](std::uint32_t ci) { return complex.is_finite(ci); };
  auto neighbour = [&](std::uint32_t ci, int k) { return complex.neighbours(ci)[static_cast<std::size_t>(k)]; };
  auto mirror_index = [&](std::uint32_t ci, int k) { return complex.mirror_index(ci, k); };

  // Coplanar hull regions: hull facets (infinite cells) joined across hull edges whose two
  // facets are coplanar. Their triangulation is arbitrary (a sphere through infinity), so a site
  // of a region can lie on or inside the smallest sphere of one of its hull edges or facets
  // without sharing a cell with it: such sites are tested too (fuzz regression
  // coplanar_hull_site_on_facet_circle). Only degenerate regions (≥ 2 facets) are kept.
  std::vector<std::vector<SiteId>> region_sites;
  std::vector<std::vector<std::uint32_t>> regions_at(sites.size());  // site → its regions
  {
    std::vector<bool> seen(cell_count, false);
    for (std::uint32_t start = 0; start < cell_count; ++start) {
      if (is_finite_cell(start) || seen[start]) continue;
      std::vector<SiteId> plane;
      for (std::uint32_t v : cell(start))
        if (v != kInfinite) plane.emplace_back(v);
      std::vector<std::uint32_t> stack{start}, members;
      seen[start] = true;
      while (!stack.empty()) {
        const std::uint32_t ci = stack.back();
        stack.pop_back();
        members.push_back(ci);
        for (int k = 0; k < 4; ++k) {
          if (cell(ci)[k] == kInfinite) continue;  // across the hull facet itself
          const std::uint32_t nj = neighbour(ci, k);  // the hull facet across a hull edge
          if (seen[nj]) continue;
          const std::uint32_t extra = cell(nj)[static_cast<std::size_t>(mirror_index(ci, k))];
          if (!kernel.is_flat(Simplex{plane[0], plane[1], plane[2], SiteId(extra)})) continue;
          seen[nj] = true;
          stack.push_back(nj);
        }
      }
      if (members.size() < 2) continue;
      std::vector<SiteId> region;
      for (std::uint32_t ci : members)
        for (std::uint32_t v : cell(ci))
          if (v != kInfinite) region.emplace_back(v);
      std::sort(region.begin(), region.end());
      region.erase(std::unique(region.begin(), region.end()), region.end());
      for (SiteId v : region) regions_at[v.value()].push_back(static_cast<std::uint32_t>(region_sites.size()));
      region_sites.push_back(std::move(region));
    }
  }
  // Tests σ against the sites of each coplanar hull region holding all of σ's vertices.
  auto test_hull_regions = [&](CriticalCollector& collect, const Simplex& sigma, bool& regular,
                               std::optional<SiteId>& on_sphere) {
    for (std::uint32_t r : regions_at[sigma[0].value()]) {
      bool all = true;
      for (SiteId s : sigma)
        all = all && std::find(regions_at[s.value()].begin(), regions_at[s.value()].end(), r) != regions_at[s.value()].end();
      if (!all) continue;
      for (SiteId p : region_sites[r]) {
        if (sigma.contains(p)) continue;
        const CGAL::Bounded_side side = collect.link_side(sigma, p);
        if (side == CGAL::ON_BOUNDED_SIDE) {
          regular = true;
          return;
        }
        if (side == CGAL::ON_BOUNDARY && !on_sphere) on_sphere = p;
      }
    }
  };

  // Index 1: V(e) is bounded by the bisectors with the sites of the ring around e. Edges are
  // visited star by star from a flat copy of the finite cells and a site → cells index: each
  // finite cell containing edge vw (v < w) names two ring sites of vw, and every finite ring
  // site is named by some finite cell. This avoids CGAL's edge iterator and circulators, the
  // costliest part of the analysis otherwise; a non-Gabriel edge stops at its first conflict.
  workers.run(sites.size(), [&](unsigned, CriticalCollector& collect, std::size_t begin, std::size_t end) {
    struct EdgeState {
      std::uint32_t other;
      bool regular, on_boundary;
      std::optional<SiteId> on_sphere;
    };
    std::vector<EdgeState> around;
    // slot_of[w]: position of edge vw in `around` while visiting v (valid iff seen_by[w] == v+1).
    std::vector<std::uint32_t> slot_of(sites.size()), seen_by(sites.size(), 0);
    for (std::uint32_t v = static_cast<std::uint32_t>(begin); v < end; ++v) {
      around.clear();
      for (std::uint32_t star_cell : complex.star(SiteId(v))) {
        const auto& c = cell(star_cell);
        for (std::uint32_t w : c) {
          if (w <= v) continue;
          const Simplex edge{SiteId(v), SiteId(w)};
          if (seen_by[w] != v + 1) {
            EdgeState fresh{w, false, false, std::nullopt};
            // Unweighted: the midpoint is always inside the edge.
            if constexpr (Weighted) fresh.regular = !collect.circumcenter_in_simplex(edge, fresh.on_boundary);
            seen_by[w] = v + 1;
            slot_of[w] = static_cast<std::uint32_t>(around.size());
            around.push_back(fresh);
          }
          EdgeState* state = &around[slot_of[w]];
          if (state->regular) continue;
          for (std::uint32_t x : c) {
            if (x == v || x == w) continue;
            const CGAL::Bounded_side side = collect.link_side(edge, SiteId(x));
            if (side == CGAL::ON_BOUNDED_SIDE) {
              state->regular = true;
              break;
            }
            if (side == CGAL::ON_BOUNDARY && !state->on_sphere) state->on_sphere = SiteId(x);
          }
        }
      }
      for (EdgeState& e : around) {
        const Simplex edge{SiteId(v), SiteId(e.other)};
        collect.count_examined(edge);
        if (!e.regular) test_hull_regions(collect, edge, e.regular, e.on_sphere);
        if (!e.regular) collect.record(edge, e.on_boundary, e.on_sphere);
      }
    }
  });
  timer.lap("index 1");

  // Assumption 1.3: adjacent cells sharing their circumsphere (or orthogonal sphere), and
  // adjacent hull facets on a common plane — from the flat arrays, each adjacency once.
  // cospherical_neighbour[c] bit i: the mirror vertex across facet i lies on c's circumsphere.
  CosphericalGroups cospherical, coplanar_hull;
  std::vector<std::uint8_t> cospherical_neighbour(cell_count, 0);
  // per worker: its groups and the (cell, facet bit) marks, applied in range order after the pass
  std::vector<CosphericalGroups> cospherical_of(workers.size()), coplanar_hull_of(workers.size());
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> marks_of(workers.size());
  auto point_of = [&](std::uint32_t site) -> const Point& { return input[site]; };
  auto finite_sites = [&](std::uint32_t ci) {
    std::vector<SiteId> ids;
    for (std::uint32_t v : cell(ci))
      if (v != kInfinite) ids.emplace_back(v);
    return ids;
  };
  const K traits;
  workers.run(cell_count, [&](unsigned worker, CriticalCollector&, std::size_t begin, std::size_t end) {
  CosphericalGroups& worker_cospherical = cospherical_of[worker];
  CosphericalGroups& worker_coplanar_hull = coplanar_hull_of[worker];
  auto& marks = marks_of[worker];
  for (std::uint32_t ci = static_cast<std::uint32_t>(begin); ci < end; ++ci) {
    const auto& c = cell(ci);
    const bool finite = is_finite_cell(ci);
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t ni = neighbour(ci, i);
      if (ni < ci) continue;
      const int j = mirror_index(ci, i);
      const std::uint32_t mirror = cell(ni)[j];
      if (finite && is_finite_cell(ni)) {
        // The cell is positively oriented (CGAL's convention), so the oriented test applies.
        CGAL::Oriented_side side;
        if constexpr (Weighted)
          side = traits.power_side_of_oriented_power_sphere_3_object()(point_of(c[0]), point_of(c[1]), point_of(c[2]),
                                                                        point_of(c[3]), point_of(mirror));
        else
          side = traits.side_of_oriented_sphere_3_object()(point_of(c[0]), point_of(c[1]), point_of(c[2]),
                                                           point_of(c[3]), point_of(mirror));
        if (side == CGAL::ON_ORIENTED_BOUNDARY) {
          worker_cospherical.add_pair(finite_sites(ci), finite_sites(ni));
          marks.emplace_back(ci, static_cast<std::uint8_t>(1u << i));
          marks.emplace_back(ni, static_cast<std::uint8_t>(1u << j));
        }
      } else if (!finite && !is_finite_cell(ni) && c[i] != kInfinite && mirror != kInfinite) {
        // Two hull facets sharing an edge: coplanar hull sites (a sphere through infinity).
        std::vector<std::uint32_t> others;
        for (int k = 0; k < 4; ++k)
          if (k != i && c[k] != kInfinite) others.push_back(c[k]);
        if (CGAL::orientation(triangulation::bare<Weighted>(point_of(c[i])),
                              triangulation::bare<Weighted>(point_of(others[0])),
                              triangulation::bare<Weighted>(point_of(others[1])),
                              triangulation::bare<Weighted>(point_of(mirror))) == CGAL::COPLANAR)
          worker_coplanar_hull.add_pair(finite_sites(ci), finite_sites(ni));
      }
    }
  }
  });
  for (unsigned w = 0; w < workers.size(); ++w) {
    cospherical.append(cospherical_of[w]);
    coplanar_hull.append(coplanar_hull_of[w]);
    for (const auto& [ci, bit] : marks_of[w]) cospherical_neighbour[ci] |= bit;
  }
  cospherical.report(out, Weighted ? "sites with a common orthogonal sphere (a non-simplicial regular cell)"
                                   : "cospherical sites on an empty sphere (a non-simplicial Delaunay cell)");
  coplanar_hull.report(out, "coplanar sites on the convex hull (a sphere through infinity)");
  timer.lap("assumption 1.3");

  // Index 3: V(σ) is the Voronoi vertex z(σ) itself, critical iff z(σ) ∈ rel int σ. The signs
  // are kept per cell: the barycentric coordinate of z(σ) at vertex v has the sign of
  // π_v(z(F)) − π_F(z(F)), F the facet opposite v (both are sign(h), h the signed height of
  // z(σ) over F toward v, since π_F(x) − |x − z(σ)|² + π_σ(z(σ)) is affine and vanishes on
  // aff F). So they are also the link tests of every facet, done once here.
  std::vector<std::array<CGAL::Sign, 4>> circumcenter_signs(cell_count);
  workers.run(cell_count, [&](unsigned, CriticalCollector& collect, std::size_t begin, std::size_t end) {
  for (std::uint32_t ci = static_cast<std::uint32_t>(begin); ci < end; ++ci) {
    if (!is_finite_cell(ci)) continue;
    const auto& c = cell(ci);
    const Simplex tet{SiteId(c[0]), SiteId(c[1]), SiteId(c[2]), SiteId(c[3])};
    collect.count_examined(tet);
    const BarycentricSigns sorted = collect.kernel().circumcenter_barycentric_signs(tet);
    for (int i = 0; i < 4; ++i)  // back from the simplex's sorted order to the cell's order
      circumcenter_signs[ci][i] = sorted.signs[std::find(tet.begin(), tet.end(), SiteId(c[i])) - tet.begin()];
    if (sorted.any_negative()) continue;
    // A site on the circumsphere (the mirror vertex of a cospherical neighbour cell) puts z(σ)
    // off rel int V(σ): an Assumption 2.2 witness, not a critical point (the sites of a
    // non-simplicial Delaunay cell all lie on its sphere, and at least one is such a mirror).
    // The exact insphere tests of the Assumption 1.3 pass above already tell which.
    std::optional<SiteId> on_sphere;
    for (int i = 0; i < 4 && !on_sphere; ++i) {
      if (!(cospherical_neighbour[ci] & (1u << i))) continue;
      const std::uint32_t ni = neighbour(ci, i);
      const auto j = mirror_index(ci, i);
      on_sphere = SiteId(cell(ni)[static_cast<std::size_t>(j)]);
    }
    collect.record(tet, sorted.any_zero(), on_sphere);
  }
  });
  timer.lap("index 3");

  // Index 2: V(t) is bounded by the bisectors with the two opposite sites, whose tests are the
  // cached signs above; only then is z(t) ∈ t tested.
  workers.run(cell_count, [&](unsigned, CriticalCollector& collect, std::size_t begin, std::size_t end) {
  for (std::uint32_t ci = static_cast<std::uint32_t>(begin); ci < end; ++ci) {
    if (!is_finite_cell(ci)) continue;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t ni = neighbour(ci, i);
      const bool neighbour_finite = is_finite_cell(ni);
      if (neighbour_finite && ni < ci) continue;  // each facet once
      const auto& c = cell(ci);
      const Simplex facet{SiteId(c[(i + 1) % 4]), SiteId(c[(i + 2) % 4]), SiteId(c[(i + 3) % 4])};
      collect.count_examined(facet);
      CGAL::Sign near = circumcenter_signs[ci][i], far = CGAL::POSITIVE;
      std::uint32_t mirror = kInfinite;
      if (neighbour_finite) {
        const int j = mirror_index(ci, i);
        far = circumcenter_signs[ni][j];
        mirror = cell(ni)[j];
      }
      if (near == CGAL::NEGATIVE || far == CGAL::NEGATIVE) continue;  // z(t) ∉ V(t)
      bool on_boundary = false;
      if (!collect.circumcenter_in_simplex(facet, on_boundary)) continue;
      std::optional<SiteId> on_sphere;
      if (near == CGAL::ZERO) on_sphere = SiteId(cell(ci)[i]);
      else if (far == CGAL::ZERO) on_sphere = SiteId(mirror);
      bool regular = false;
      if (!neighbour_finite) test_hull_regions(collect, facet, regular, on_sphere);
      if (!regular) collect.record(facet, on_boundary, on_sphere);
    }
  }
  });
  timer.lap("index 2");
}

}  // namespace

void classify_simplices_3(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                         CriticalAnalysis& out, PhaseTimer& timer, unsigned threads) {
  triangulation::with_kernel_of(sites,
                                [&](auto choice) { analyse(choice, sites, complex, collect, out, timer, threads); });
}

}  // namespace flowcert::detail
