// Exact planar helpers for power cells V(p) of weighted or unweighted sites (shared by Inflow,
// algorithms/manifolds/stable_manifold_2.cpp, and Outflow, algorithms/manifolds/unstable_manifold_2.cpp): signed areas,
// the power difference that bounds a cell, and convex polygons clipped to a cell.
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/point_set.h"

#include <optional>
#include <vector>

namespace flowcert::planar {

/// (a − o) × (b − o): positive when o, a, b turn counter-clockwise.
inline Rational cross(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
/// ⟨a − o, b − o⟩.
inline Rational dot(const ExactPoint& o, const ExactPoint& a, const ExactPoint& b) {
  return (a[0] - o[0]) * (b[0] - o[0]) + (a[1] - o[1]) * (b[1] - o[1]);
}

/// π_p(x) − π_s(x) = 2⟨x, s − p⟩ − (‖s‖² − ‖p‖² − w_s + w_p): x ∈ V(p) needs ≤ 0 for every s.
inline Rational power_difference(const PointSet& sites, SiteId p, SiteId s, const ExactPoint& x) {
  const ExactPoint a = sites.exact_point(p), b = sites.exact_point(s);
  return 2 * ((b[0] - a[0]) * x[0] + (b[1] - a[1]) * x[1]) -
         (b[0] * b[0] + b[1] * b[1] - a[0] * a[0] - a[1] * a[1] - sites.exact_weight(s) + sites.exact_weight(p));
}

/// The part of a convex polygon where the affine function f is ≤ 0 (one Sutherland-Hodgman step,
/// exact); `f` is evaluated at the polygon's vertices only.
template <class AffineFunction>
std::vector<ExactPoint> clip_polygon(const std::vector<ExactPoint>& polygon, const AffineFunction& f) {
  std::vector<ExactPoint> kept;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const ExactPoint& a = polygon[i];
    const ExactPoint& b = polygon[(i + 1) % polygon.size()];
    const Rational fa = f(a), fb = f(b);
    if (fa <= 0) kept.push_back(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const Rational t = fa / (fa - fb);
      kept.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return kept;
}

/// A convex polygon clipped to the power cell V(p) (halfplanes π_p ≤ π_s over the link of p); an
/// empty result when it misses the cell.
inline std::vector<ExactPoint> clip_to_cell(const PointSet& sites, const DelaunayComplex& complex, SiteId p,
                                            std::vector<ExactPoint> polygon) {
  const std::optional<std::vector<SiteId>> link = complex.link({p});
  if (!link) return {};
  for (SiteId s : *link) {
    if (polygon.empty()) break;
    polygon = clip_polygon(polygon, [&](const ExactPoint& x) { return power_difference(sites, p, s, x); });
  }
  return polygon;
}

}  // namespace flowcert::planar
