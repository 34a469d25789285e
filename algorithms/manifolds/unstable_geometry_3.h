// Internal to the unstable-manifold code (unstable_manifold_3.cpp, unstable_flow_complex.cpp):
// exact homogeneous convex polygons in planes of R³ — points and directions, affine functions,
// Sutherland–Hodgman clipping, closed containment. Not a public interface.
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace flowcert::unstable_detail {

using P3 = ExactPoint;

inline P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline P3 add(const P3& a, const P3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline P3 scale(const Rational& s, const P3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Rational dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline bool is_zero(const P3& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0; }
inline P3 midpoint(const P3& a, const P3& b) { return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}; }

inline void require_unweighted_3(const Kernel& kernel, const char* what) {
  if (kernel.sites().dimension() != 3 || kernel.sites().weighted())
    throw std::invalid_argument(std::string(what) + ": unweighted sites in R^3 only");
}

inline std::string sites_text(const Simplex& s) {
  std::string out;
  for (SiteId v : s) out += (out.empty() ? "" : ",") + std::to_string(v.value());
  return "{" + out + "}";
}

inline void add_event(std::vector<Degeneracy>& events, Assumption assumption, const Simplex& sites,
               const std::string& detail) {
  for (const Degeneracy& d : events)
    if (d.assumption == assumption && d.simplex == sites.vertices() && d.detail == detail) return;
  events.push_back({assumption, sites.vertices(), detail, std::nullopt});
}

/// An affine function on homogeneous points: f(X) = ⟨N, X⟩ + c·w (w = 1 finite, 0 direction).
struct Affine {
  P3 normal;
  Rational c;
  Rational operator()(const HomPoint& x) const { return dot(normal, x.x) + (x.finite ? c : Rational(0)); }
};

/// The affine function that vanishes on the line through `origin` (finite) with direction `dir`,
/// inside the plane with normal `plane_normal`, positive on `inside`'s side (0 on the line).
inline Affine line_function(const P3& plane_normal, const P3& origin, const P3& dir) {
  const P3 n = cross(plane_normal, dir);
  return {n, -dot(n, origin)};
}

/// The line of the side X → Y of a homogeneous polygon: a finite point on it and its direction.
/// Returns false for a side at infinity (both directions).
inline bool side_line(const HomPoint& x, const HomPoint& y, P3& origin, P3& dir) {
  if (x.finite && y.finite) {
    origin = x.x;
    dir = sub(y.x, x.x);
  } else if (x.finite) {
    origin = x.x;
    dir = y.x;
  } else if (y.finite) {
    origin = y.x;
    dir = scale(-1, x.x);
  } else {
    return false;
  }
  return true;
}

/// Intersection of side X → Y with f = 0 when f(X), f(Y) have strictly opposite signs:
/// f(X)·Y − f(Y)·X in homogeneous coordinates.
inline HomPoint intersect(const HomPoint& x, const Rational& fx, const HomPoint& y, const Rational& fy) {
  const Rational wx = x.finite ? 1 : 0, wy = y.finite ? 1 : 0;
  P3 v = sub(scale(fx, y.x), scale(fy, x.x));
  Rational w = fx * wy - fy * wx;
  // Oriented: the point is fx·Y + |fy|·X with both coefficients ≥ 0 when X is inside (fx > 0);
  // for X outside negate — for two directions (a side at infinity) w = 0 and only this sign
  // picks the right one of the two antipodal directions.
  if (fx < 0) {
    v = scale(-1, v);
    w = -w;
  }
  if (w == 0) {
    // a direction: scale it so that its largest |component| is 1 (keeps the numbers small)
    Rational m = 0;
    for (const Rational& c : v) m = std::max(m, Rational(abs(c)));
    if (m != 0) v = scale(1 / m, v);
    return {v, false};
  }
  return {scale(1 / w, v), true};
}

inline constexpr std::int64_t kCut = -1, kInfinity = -2;

/// A convex polygon with a label per side (a Voronoi edge's third site, kCut, kInfinity).
struct Labelled {
  std::vector<HomPoint> v;
  std::vector<std::int64_t> label;  ///< side i: v[i] → v[i+1]
};

/// Sutherland–Hodgman on homogeneous vertices: keeps f ≥ 0.
inline Labelled clip(const Labelled& poly, const Affine& f) {
  Labelled out;
  const std::size_t k = poly.v.size();
  std::vector<Rational> value(k);
  for (std::size_t i = 0; i < k; ++i) value[i] = f(poly.v[i]);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    const HomPoint& x = poly.v[i];
    const HomPoint& y = poly.v[j];
    const CGAL::Sign sx = sign_of(value[i]), sy = sign_of(value[j]);
    if (sx >= 0) {
      if (sy >= 0) {
        out.v.push_back(x);
        out.label.push_back(poly.label[i]);
      } else if (sx > 0) {
        out.v.push_back(x);
        out.label.push_back(poly.label[i]);
        out.v.push_back(intersect(x, value[i], y, value[j]));
        out.label.push_back(kCut);
      } else {
        out.v.push_back(x);
        out.label.push_back(kCut);
      }
    } else if (sy > 0) {
      out.v.push_back(intersect(x, value[i], y, value[j]));
      out.label.push_back(poly.label[i]);
    }
  }
  // Consecutive duplicates (a clipping line through a vertex): keep the later side's label.
  Labelled clean;
  for (std::size_t i = 0; i < out.v.size(); ++i) {
    const std::size_t j = (i + 1) % out.v.size();
    if (out.v.size() > 1 && out.v[i] == out.v[j]) continue;
    clean.v.push_back(out.v[i]);
    clean.label.push_back(out.label[i]);
  }
  return clean;
}

/// A finite point in the relative interior of a non-degenerate convex homogeneous polygon.
inline P3 interior_point(const std::vector<HomPoint>& v) {
  P3 sum{0, 0, 0}, dirs{0, 0, 0};
  int finite = 0;
  for (const HomPoint& p : v) {
    if (p.finite) {
      sum = add(sum, p.x);
      ++finite;
    } else {
      dirs = add(dirs, p.x);
    }
  }
  return add(scale(Rational(1, finite), sum), dirs);
}

/// True iff the polygon spans a 2D region (three non-collinear homogeneous vertices).
inline bool has_area(const std::vector<HomPoint>& v, const P3& plane_normal) {
  if (v.size() < 3) return false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    P3 origin, dir;
    if (!side_line(v[i], v[(i + 1) % v.size()], origin, dir)) continue;
    if (is_zero(dir)) continue;
    const Affine f = line_function(plane_normal, origin, dir);
    for (const HomPoint& w : v)
      if (f(w) != 0) return true;
  }
  return false;
}

inline bool polygon_contains(const std::vector<HomPoint>& v, const P3& x) {
  const HomPoint hx{x, true};
  P3 normal;
  // The plane normal from the polygon itself.
  bool positive = false, negative = false;
  std::vector<std::pair<P3, P3>> lines;
  for (std::size_t i = 0; i < v.size(); ++i) {
    P3 origin, dir;
    if (!side_line(v[i], v[(i + 1) % v.size()], origin, dir) || is_zero(dir)) continue;
    lines.emplace_back(origin, dir);
  }
  if (lines.size() < 2) return false;
  normal = cross(lines[0].second, lines[1].second);
  for (std::size_t i = 2; is_zero(normal) && i < lines.size(); ++i) normal = cross(lines[0].second, lines[i].second);
  if (is_zero(normal)) return false;
  if (dot(normal, sub(x, lines[0].first)) != 0) return false;  // off the plane
  // Each side's line keeps the polygon on the side of an interior point: the centroid of the
  // finite vertices moved along the sum of the directions (the recession cone). Without it
  // "no two sides disagree" also accepted the opposite wedge of an unbounded polygon with two
  // sides (fuzz finding unstable/witness_flows_to_infinity: a Voronoi facet's shadow "held" the
  // midpoint m(pq) of another facet that lay, by coincidence, in its plane).
  P3 inside{Rational(0), Rational(0), Rational(0)}, recession{Rational(0), Rational(0), Rational(0)};
  int finite = 0;
  for (const HomPoint& vertex : v) {
    if (vertex.finite) {
      inside = add(inside, vertex.x);
      ++finite;
    } else {
      recession = add(recession, vertex.x);
    }
  }
  if (finite > 0) inside = add(scale(Rational(1) / finite, inside), recession);
  bool reference = finite > 0;
  for (const auto& [origin, dir] : lines) reference = reference && sign_of(line_function(normal, origin, dir)(HomPoint{inside, true})) != 0;
  for (const auto& [origin, dir] : lines) {
    const Affine f = line_function(normal, origin, dir);
    const CGAL::Sign s = sign_of(f(hx));
    if (reference && s != 0 && s != sign_of(f(HomPoint{inside, true}))) return false;
    positive |= s > 0;
    negative |= s < 0;
  }
  return !(positive && negative);  // (a degenerate polygon without an interior reference point)
}

inline bool segment_contains(const HomPoint& a_in, const HomPoint& b_in, const P3& x) {
  const bool swap = !a_in.finite;
  const HomPoint& a = swap ? b_in : a_in;
  const HomPoint& b = swap ? a_in : b_in;
  P3 origin, dir;
  if (!side_line(a, b, origin, dir)) return false;
  const P3 rel = sub(x, origin);
  if (!is_zero(cross(rel, dir))) return false;
  if (dot(rel, dir) < 0) return false;
  if (a.finite && b.finite) return dot(sub(x, b.x), dir) <= 0;
  return true;
}

/// The point of the line through a, b (homogeneous; coplanar with d, y) on the line through d, y.
inline P3 line_meet(const P3& d, const P3& y, const HomPoint& a, const HomPoint& b) {
  P3 origin, dir;
  side_line(a, b, origin, dir);
  const P3 w = sub(y, d);
  const P3 n = cross(dir, w);
  const Rational nn = dot(n, n);
  if (nn == 0) return origin;  // parallel (degenerate, reported by the sweep)
  const Rational t = dot(cross(sub(d, origin), w), n) / nn;
  return add(origin, scale(t, dir));
}


}  // namespace flowcert::unstable_detail
