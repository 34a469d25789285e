// Shared by the 3D unstable-manifold checks (Prop. 2.19, Lemma 2.21 in 3D, Cor. 2.22): which
// samples they run on, which critical points they examine, exact points of V(c).
#pragma once

#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "flowcert/proofs/checks/chapter2_common.h"

#include <functional>

namespace flowcert {
struct WeightedUnstableManifold3;
}

namespace flowcert::checks {

/// Unweighted sites in R² or R³: the unstable manifolds are implemented there.
/// Sites in R³ up to which the checks compute 3D unstable manifolds: Outflow is exact but slow
/// on surface samples (docs/flow.md: Um(site) ≈ 31 s, Um(1-saddle) ≈ 3 s on a 20k torus), so a
/// larger 3D sample gets `hypothesis-unmet` naming this budget.
constexpr std::size_t kSpatialUnstableBudget = 400;


inline bool unstable_supported(SampleContext& sample) {
  return !sample.points().weighted() &&
         (sample.points().dimension() == 2 || sample.points().size() <= kSpatialUnstableBudget);
}

inline Hypothesis unstable_manifolds_implemented(SampleContext& sample) {
  return {"unstable manifolds implemented for Q",
          "unweighted points in R² (flow_complex_2.h) or R³ up to " + std::to_string(kSpatialUnstableBudget) +
              " sites (Outflow's cost, docs/flow.md); weighted: not implemented",
          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ", unweighted") +
              ", " + std::to_string(sample.points().size()) + " sites",
          unstable_supported(sample)};
}

/// The critical points examined: all of them up to `cap`, else an even spread over each index
/// (the same on every run: by position in the list).
inline std::vector<std::size_t> examined_critical_points(SampleContext& sample, std::size_t cap) {
  const auto& all = sample.critical_points();
  std::vector<std::size_t> out;
  if (all.size() <= cap) {
    for (std::size_t i = 0; i < all.size(); ++i) out.push_back(i);
    return out;
  }
  for (int k = 0; k <= 3; ++k) {
    std::vector<std::size_t> of_index;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].index == k) of_index.push_back(i);
    const std::size_t take = std::min(of_index.size(), cap / 4);
    for (std::size_t j = 0; j < take; ++j) out.push_back(of_index[j * of_index.size() / take]);
  }
  return out;
}

/// Exact points of the Voronoi face V(c) of the critical simplex c, read off the Voronoi diagram
/// (not off Um(c), so that a wrong manifold cannot choose its own probes): vertices of V(c) and
/// rational convex combinations of them (with c for the cell V_p, strictly inside it); for a
/// 2-saddle, points of V(c) between c and each end.
inline std::vector<ExactPoint> points_of_voronoi_face(VoronoiGeometry3& geometry, const Simplex& c,
                                                      const ExactPoint& location, std::size_t per_polygon) {
  std::vector<ExactPoint> out;
  auto from_polygon = [&](const UnstablePolygon& p, bool with_centre) {
    std::vector<ExactPoint> verts;
    for (const HomPoint& v : p.vertices)
      if (v.finite) verts.push_back(v.x);
    if (verts.empty()) return;
    for (std::size_t k = 0; k < per_polygon; ++k) {
      ExactPoint x(3, Rational(0));
      Rational total = 0;
      std::vector<Rational> w;
      for (std::size_t i = 0; i < verts.size(); ++i) {
        w.emplace_back(static_cast<long>((i * 7 + k * 3) % 5 + 1));
        total += w.back();
      }
      for (std::size_t i = 0; i < verts.size(); ++i)
        for (int a = 0; a < 3; ++a) x[a] += w[i] / total * verts[i][a];
      if (with_centre)
        for (int a = 0; a < 3; ++a) x[a] = (x[a] + location[a]) / 2;
      out.push_back(x);
    }
    out.push_back(verts.front());
  };
  if (geometry.kernel().sites().dimension() != 3) return out;
  if (c.size() == 1) {
    const auto link = geometry.complex().link({c[0]});
    if (link)
      for (SiteId q : *link) from_polygon(geometry.facet(Simplex{c[0], q}).polygon, true);
  } else if (c.size() == 2) {
    from_polygon(geometry.facet(c).polygon, false);
  } else if (c.size() == 3) {
    const auto [e0, e1] = geometry.edge(c);
    for (const HomPoint& e : {e0, e1}) {
      ExactPoint x(3);
      for (int a = 0; a < 3; ++a) x[a] = e.finite ? Rational((location[a] + e.x[a]) / 2) : Rational(location[a] + e.x[a]);
      out.push_back(x);
    }
  }
  return out;
}

/// The planar analogue: V_p's vertices and convex combinations with p; for a saddle, points of
/// the Voronoi edge between z(l) and each end (from the traced branches' first breakpoints).
inline std::vector<ExactPoint> points_of_voronoi_face_2(const Kernel& kernel, const DelaunayComplex& complex,
                                                        const Simplex& c, std::size_t per_polygon) {
  std::vector<ExactPoint> out;
  if (c.size() == 1) {
    const SiteUnstableManifold2 s = site_unstable_manifold_2(kernel, complex, c[0]);
    const ExactPoint p = kernel.sites().exact_point(c[0]);
    for (std::size_t i = 0; i < s.cell.size(); ++i) {
      out.push_back(s.cell[i]);
      for (std::size_t k = 1; k <= per_polygon; ++k) {
        const ExactPoint& a = s.cell[i];
        const ExactPoint& b = s.cell[(i + 1) % s.cell.size()];
        const Rational t(static_cast<long>(k), static_cast<long>(per_polygon + 1));
        out.push_back({(p[0] + a[0] * t + b[0] * (1 - t)) / 2, (p[1] + a[1] * t + b[1] * (1 - t)) / 2});
      }
    }
  } else if (c.size() == 2) {
    const UnstableManifold2 m = saddle_unstable_manifold_2(kernel, complex, c);
    for (const UnstableBranch& b : m.branches) {
      if (b.points.size() >= 2) out.push_back({(b.points[0][0] + b.points[1][0]) / 2, (b.points[0][1] + b.points[1][1]) / 2});
      else if (b.ray) out.push_back({b.points[0][0] + (*b.ray)[0], b.points[0][1] + (*b.ray)[1]});
    }
  }
  return out;
}

}  // namespace flowcert::checks
