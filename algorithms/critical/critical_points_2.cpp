// Critical points in the plane, on the shared DelaunayComplex (its triangles, infinite triangles
// and neighbours); CGAL's kernel predicates for the cocircular and collinear tests.
#include "flowcert/algorithms/critical/internal/critical_classify.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/cgal_kernels.h"

#include <stdexcept>
#include <type_traits>

namespace flowcert::detail {

namespace {

// CGAL's vertex numbering of a triangle: the edge opposite vertex i runs from cw(i) to ccw(i).
int ccw(int i) { return (i + 1) % 3; }
int cw(int i) { return (i + 2) % 3; }

template <class K, bool Weighted>
void analyse(triangulation::KernelChoice<K, Weighted>, const PointSet& sites, const DelaunayComplex& complex,
             CriticalCollector& collect, CriticalAnalysis& out, PhaseTimer& timer) {
  using Point = std::conditional_t<Weighted, typename K::Weighted_point_2, typename K::Point_2>;
  constexpr std::uint32_t kInfinite = DelaunayComplex::kInfinite;
  const std::vector<Point> input = triangulation::cgal_points<K, Weighted, 2>(sites);
  const std::uint32_t cell_count = static_cast<std::uint32_t>(complex.cell_count());
  auto face_sites = [&](std::uint32_t f) {
    std::vector<SiteId> ids;
    for (int i = 0; i < 3; ++i)
      if (complex.cell(f)[i] != kInfinite) ids.emplace_back(complex.cell(f)[i]);
    return ids;
  };


  std::vector<SiteId> link;
  // Index 1: edges, each once (from the triangle of lower index, or the finite one); V(e) is
  // bounded by the bisectors with the two opposite vertices.
  for (std::uint32_t f = 0; f < cell_count; ++f) {
    const auto& face = complex.cell(f);
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = face[cw(i)], b = face[ccw(i)];
      if (a == kInfinite || b == kInfinite) continue;  // an edge to the vertex at infinity
      const std::uint32_t g = complex.neighbours(f)[i];
      if (g < f) continue;
      const std::uint32_t opposite = complex.cell(g)[complex.mirror_index(f, i)];
      const Simplex edge{SiteId(a), SiteId(b)};
      link.clear();
      if (face[i] != kInfinite) link.emplace_back(face[i]);
      if (opposite != kInfinite) link.emplace_back(opposite);
      // Unweighted: the midpoint is always inside the edge.
      collect.classify_streaming(
          edge,
          [&](auto&& visit) {
            for (SiteId p : link)
              if (!visit(p)) return;
            // Weighted: a site collinear with the edge (on a hull side or inside, as when a
            // site's power cell has empty interior) shares no triangle with it yet can lie on its
            // orthogonal circle (fuzz regressions collinear_*_site_on_orthogonal_circle). The
            // nearest such site along the line is a neighbour of an endpoint, so the neighbours
            // of both endpoints are tested too — lazily, only once the link found no conflict.
            if constexpr (Weighted) {
              for (const std::uint32_t endpoint : {a, b})
                for (SiteId p : complex.adjacent_sites(SiteId(endpoint)))
                  if (!visit(p)) return;
            }
          },
          !Weighted);
    }
  }
  timer.lap("index 1");

  // Index 2: triangles; V(σ) is the Voronoi vertex itself. The link is the mirror vertices of
  // the finite neighbours: one on the circumcircle (a cocircular neighbour) is an Assumption 2.2
  // witness. Each triangle of a non-simplicial Delaunay cell (≥ 4 sites on one empty circle) has
  // an inner edge, so such a mirror exists.
  CosphericalGroups cocircular, collinear_hull;
  const K traits;
  for (std::uint32_t f = 0; f < cell_count; ++f) {
    const auto& face = complex.cell(f);
    const bool finite = complex.is_finite(f);
    if (finite) {
      link.clear();
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t g = complex.neighbours(f)[i];
        if (complex.is_finite(g)) link.emplace_back(complex.cell(g)[complex.mirror_index(f, i)]);
      }
      collect.classify(Simplex{SiteId(face[0]), SiteId(face[1]), SiteId(face[2])}, link);
    }
    // Assumption 1.3: each adjacency once (by index order).
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t g = complex.neighbours(f)[i];
      if (g < f) continue;
      const std::uint32_t mirror = complex.cell(g)[complex.mirror_index(f, i)];
      if (finite && complex.is_finite(g)) {
        CGAL::Oriented_side side;
        if constexpr (Weighted)
          side = traits.power_side_of_oriented_power_circle_2_object()(input[face[0]], input[face[1]], input[face[2]],
                                                                        input[mirror]);
        else
          side = traits.side_of_oriented_circle_2_object()(input[face[0]], input[face[1]], input[face[2]],
                                                           input[mirror]);
        if (side == CGAL::ON_ORIENTED_BOUNDARY) cocircular.add_pair(face_sites(f), face_sites(g));
      } else if (!finite && !complex.is_finite(g) && face[i] != kInfinite && mirror != kInfinite) {
        // Two hull edges: collinear hull sites (a circle through infinity).
        // f = (∞, a, b) and g = (∞, b, c) with a = f's vertex i, c = the mirror vertex.
        int inf = 0;
        while (face[inf] != kInfinite) ++inf;
        const std::uint32_t a = face[i], b = face[3 - inf - i];
        if (CGAL::orientation(triangulation::bare<Weighted>(input[a]), triangulation::bare<Weighted>(input[b]),
                              triangulation::bare<Weighted>(input[mirror])) == CGAL::COLLINEAR)
          collinear_hull.add_pair(face_sites(f), face_sites(g));
      }
    }
  }
  cocircular.report(out, Weighted ? "sites with a common orthogonal circle (a non-simplicial regular cell)"
                                  : "cocircular sites on an empty circle (a non-simplicial Delaunay cell)");
  collinear_hull.report(out, "collinear sites on the convex hull (a circle through infinity)");
  timer.lap("index 2 + assumption 1.3");
}

}  // namespace

void classify_simplices_2(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                         CriticalAnalysis& out, PhaseTimer& timer) {
  triangulation::with_kernel_of(sites, [&](auto choice) { analyse(choice, sites, complex, collect, out, timer); });
}

}  // namespace flowcert::detail
