#include "flowcert/algorithms/complex/unstable_flow_complex.h"

#include "flowcert/algorithms/manifolds/unstable_geometry_3.h"

#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

using namespace unstable_detail;

namespace {

/// The exact points of the union's vertex pool, sorted by x (doubles only to narrow the search;
/// every decision is an exact test on the candidates).
class Pool {
 public:
  void add(const P3& p) { points_.insert(p); }
  void freeze() {
    sorted_.assign(points_.begin(), points_.end());
    std::sort(sorted_.begin(), sorted_.end(), [](const P3& a, const P3& b) { return a[0] < b[0]; });
  }
  /// Points strictly inside the finite segment [a, b], ordered from a to b.
  std::vector<P3> inside(const P3& a, const P3& b) const {
    const Rational lo = std::min(a[0], b[0]), hi = std::max(a[0], b[0]);
    auto first = std::lower_bound(sorted_.begin(), sorted_.end(), lo, [](const P3& p, const Rational& x) { return p[0] < x; });
    const P3 dir = sub(b, a);
    std::vector<std::pair<Rational, P3>> hits;
    const Rational lo1 = std::min(a[1], b[1]), hi1 = std::max(a[1], b[1]);
    const Rational lo2 = std::min(a[2], b[2]), hi2 = std::max(a[2], b[2]);
    for (auto it = first; it != sorted_.end() && (*it)[0] <= hi; ++it) {
      // a point of the segment lies in its bounding box (exact comparisons, cheaper than the cross product)
      if ((*it)[1] < lo1 || (*it)[1] > hi1 || (*it)[2] < lo2 || (*it)[2] > hi2) continue;
      const P3 rel = sub(*it, a);
      if (!is_zero(cross(rel, dir))) continue;
      const Rational t = dot(rel, dir) / dot(dir, dir);
      if (t > 0 && t < 1) hits.emplace_back(t, *it);
    }
    std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<P3> out;
    for (auto& h : hits) out.push_back(std::move(h.second));
    return out;
  }

 private:
  std::set<P3> points_;
  std::vector<P3> sorted_;
};

Labelled boxed(const std::vector<HomPoint>& v, const Rational& box, bool& clipped) {
  Labelled poly;
  poly.v = v;
  poly.label.assign(v.size(), kCut);
  if (std::all_of(v.begin(), v.end(), [](const HomPoint& p) { return p.finite; })) return poly;
  clipped = true;
  for (int a = 0; a < 3; ++a)
    for (int s : {-1, 1}) {
      P3 n{0, 0, 0};
      n[a] = -s;  // s·x_a ≤ box
      poly = clip(poly, Affine{n, box});
    }
  return poly;
}

/// y in the relative interior of the convex polygon v (exact: in its plane, strictly inside every side).
bool strictly_inside(const std::vector<P3>& v, const P3& y) {
  if (v.size() < 3) return false;
  P3 normal{0, 0, 0};
  for (std::size_t i = 2; is_zero(normal) && i < v.size(); ++i) normal = cross(sub(v[1], v[0]), sub(v[i], v[0]));
  if (is_zero(normal) || dot(normal, sub(y, v[0])) != 0) return false;
  int side = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P3 dir = sub(v[(i + 1) % v.size()], v[i]);
    if (is_zero(dir)) continue;
    const CGAL::Sign s = sign_of(line_function(normal, v[i], dir)(HomPoint{y, true}));
    if (s == CGAL::ZERO) return false;
    const int k = s > 0 ? 1 : -1;
    if (side != 0 && k != side) return false;
    side = k;
  }
  return side != 0;
}

}  // namespace

UnstableUnion union_of_unstable_manifolds(const std::vector<UnstableManifold3>& manifolds) {
  UnstableUnion out;
  // The box: 1 + the largest |coordinate| of a finite vertex, an integer.
  Rational extent = 0;
  auto grow = [&](const HomPoint& p) {
    if (!p.finite) return;
    for (const Rational& c : p.x) extent = std::max(extent, Rational(abs(c)));
  };
  for (const UnstableManifold3& um : manifolds) {
    if (um.index == 0) throw std::invalid_argument("union_of_unstable_manifolds: Um of a site has a 3D piece (not triangulated)");
    grow({um.location, true});
    for (const UnstablePolygon& p : um.polygons)
      for (const HomPoint& q : p.vertices) grow(q);
    for (const UnstableSegment& s : um.segments) {
      grow(s.a);
      grow(s.b);
    }
    for (const UnstableBranch& b : um.flow_lines)
      for (const ExactPoint& p : b.points) grow({p, true});
  }
  mpz_class ceiling;
  mpz_cdiv_q(ceiling.get_mpz_t(), extent.get_num_mpz_t(), extent.get_den_mpz_t());
  out.box = Rational(ceiling) + 1;

  // 2D pieces by facet, boxed; in-facet lines; 1D pieces.
  // Equal pieces of several manifolds (overlapping flow closures repeat the same polygons, lines
  // and segments) are kept once, with the set of manifolds holding them.
  std::map<Simplex, std::map<std::vector<P3>, std::set<std::uint32_t>>> polygons;
  std::map<std::pair<P3, P3>, std::set<std::uint32_t>> segments;  // finite ends, the smaller first
  std::map<Simplex, std::set<std::pair<P3, P3>>> facet_lines;  // (origin, direction) in the facet
  std::vector<P3> points;
  for (std::uint32_t m = 0; m < manifolds.size(); ++m) {
    const UnstableManifold3& um = manifolds[m];
    if (um.index == 3) points.push_back(um.location);
    for (const UnstablePolygon& p : um.polygons) {
      const Labelled poly = boxed(p.vertices, out.box, out.clipped);
      std::vector<P3> v;
      for (const HomPoint& q : poly.v) v.push_back(q.x);
      if (v.size() < 3) continue;
      polygons[p.face][v].insert(m);
      for (std::size_t i = 0; i < v.size(); ++i) facet_lines[p.face].emplace(v[i], sub(v[(i + 1) % v.size()], v[i]));
    }
    auto add_segment = [&](const HomPoint& a, const HomPoint& b, const std::vector<SiteId>* face) {
      Labelled s = boxed({a, b}, out.box, out.clipped);
      if (s.v.size() < 2 || s.v[0] == s.v[1]) return;
      segments[s.v[0].x < s.v[1].x ? std::make_pair(s.v[0].x, s.v[1].x) : std::make_pair(s.v[1].x, s.v[0].x)].insert(m);
      if (face && face->size() == 2) facet_lines[Simplex(*face)].emplace(s.v[0].x, sub(s.v[1].x, s.v[0].x));
    };
    for (const UnstableSegment& s : um.segments) add_segment(s.a, s.b, nullptr);
    for (const UnstableBranch& b : um.flow_lines) {
      if (b.points.size() >= 2 && !b.line.pieces.empty() && b.points[0] != b.line.pieces.front().start)
        add_segment({b.points[0], true}, {b.line.pieces.front().start, true}, nullptr);  // a saddle's first stretch
      for (const FlowPiece& piece : b.line.pieces) {
        if (!piece.end.empty()) add_segment({piece.start, true}, {piece.end, true}, &piece.voronoi_face);
        else add_segment({piece.start, true}, {sub(piece.start, piece.driver), false}, &piece.voronoi_face);
      }
      if (b.points.size() == 1 && b.line.pieces.empty()) points.push_back(b.points[0]);
    }
  }

  // A point of the union strictly inside a polygon must become a vertex of the complex (else a
  // segment ending there, or the point itself, would miss the triangles around it). Flow lines
  // end at critical points; only a 1-saddle z(pq) lies in the relative interior of a facet,
  // V(pq) (maxima are Voronoi vertices, 2-saddles lie on Voronoi edges): a line ending there,
  // or one of no piece starting there (a W point at the saddle). The polygons of V(pq) holding it
  // strictly inside are cut by a line through it (the union is unchanged; the pool then
  // subdivides the cut sides at the point). A line landing on a facet from a 3-cell continues in
  // the facet, so that piece's own line already cuts there.
  {
    std::set<std::pair<Simplex, P3>> cut;
    for (const UnstableManifold3& um : manifolds)
      for (const UnstableBranch& b : um.flow_lines) {
        if (b.points.empty() || b.line.end != FlowEnd::CriticalPoint || b.line.critical.size() != 2) continue;
        const P3& y = b.points.back();
        const auto found = polygons.find(b.line.critical);
        if (found == polygons.end()) continue;
        for (const auto& entry : found->second) {
          if (!strictly_inside(entry.first, y)) continue;
          if (cut.insert({b.line.critical, y}).second) facet_lines[b.line.critical].emplace(y, sub(entry.first[0], y));
          break;
        }
      }
  }

  // The refinement in each facet: every piece split by every line of the facet; equal cells once.
  struct Cell {
    std::vector<P3> v;
    std::set<std::uint32_t> manifolds;
  };
  std::vector<Cell> cells;
  for (const auto& [facet, list] : polygons) {
    const auto& lines = facet_lines[facet];
    P3 normal;
    {
      const std::vector<P3>& v = list.begin()->first;
      normal = cross(sub(v[1], v[0]), sub(v[2], v[0]));
      for (std::size_t i = 3; is_zero(normal) && i < v.size(); ++i) normal = cross(sub(v[1], v[0]), sub(v[i], v[0]));
    }
    std::map<std::set<P3>, std::size_t> seen;
    for (const auto& [poly, ms] : list) {
      std::vector<Labelled> parts(1);
      for (const P3& q : poly) parts[0].v.push_back({q, true});
      parts[0].label.assign(poly.size(), kCut);
      for (const auto& [origin, dir] : lines) {
        if (is_zero(dir)) continue;
        const Affine f = line_function(normal, origin, dir);
        const Affine g{scale(-1, f.normal), -f.c};
        std::vector<Labelled> next;
        for (const Labelled& part : parts) {
          bool pos = false, neg = false;
          for (const HomPoint& q : part.v) {
            const CGAL::Sign s = sign_of(f(q));
            pos |= s > 0;
            neg |= s < 0;
          }
          if (!(pos && neg)) {
            next.push_back(part);
            continue;
          }
          for (const Affine* h : {&f, &g}) {
            Labelled piece = clip(part, *h);
            if (has_area(piece.v, normal)) next.push_back(std::move(piece));
          }
        }
        parts = std::move(next);
      }
      for (const Labelled& part : parts) {
        std::set<P3> key;
        for (const HomPoint& q : part.v) key.insert(q.x);
        const auto [it, fresh] = seen.emplace(key, cells.size());
        if (fresh) {
          Cell c;
          for (const HomPoint& q : part.v) c.v.push_back(q.x);
          cells.push_back(std::move(c));
        }
        cells[it->second].manifolds.insert(ms.begin(), ms.end());
      }
    }
  }
  out.refined_cells = cells.size();

  // Vertex pool: every cell vertex, every segment end, every point.
  Pool pool;
  for (const Cell& c : cells)
    for (const P3& q : c.v) pool.add(q);
  for (const auto& [s, ms] : segments) {
    pool.add(s.first);
    pool.add(s.second);
  }
  for (const P3& p : points) pool.add(p);
  pool.freeze();

  topology::ComplexBuilder builder;
  auto label = [&](std::vector<ExactPoint> simplex, const std::set<std::uint32_t>& ms) {
    out.simplices.push_back({std::move(simplex), std::vector<std::uint32_t>(ms.begin(), ms.end())});
  };
  std::vector<std::size_t> cell_first;  // each convex piece's first triangle in out.simplices
  for (const Cell& c : cells) {
    cell_first.push_back(out.simplices.size());
    std::vector<P3> boundary;
    for (std::size_t i = 0; i < c.v.size(); ++i) {
      boundary.push_back(c.v[i]);
      for (P3& q : pool.inside(c.v[i], c.v[(i + 1) % c.v.size()])) boundary.push_back(std::move(q));
    }
    P3 centre{0, 0, 0};
    for (const P3& q : c.v) centre = add(centre, q);
    centre = scale(Rational(1, static_cast<long>(c.v.size())), centre);
    for (std::size_t i = 0; i < boundary.size(); ++i) {
      std::vector<ExactPoint> t{centre, boundary[i], boundary[(i + 1) % boundary.size()]};
      builder.add_simplex(t);
      label(t, c.manifolds);
    }
  }
  const std::size_t triangles_end = out.simplices.size();
  // 1D pieces, subdivided at the pool points on them (merged with the cells' sides where they meet).
  std::map<std::pair<P3, P3>, std::set<std::uint32_t>> edges;
  for (const auto& [s, ms] : segments) {
    std::vector<P3> chain{s.first};
    for (P3& q : pool.inside(s.first, s.second)) chain.push_back(std::move(q));
    chain.push_back(s.second);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      auto key = chain[i] < chain[i + 1] ? std::make_pair(chain[i], chain[i + 1]) : std::make_pair(chain[i + 1], chain[i]);
      edges[key].insert(ms.begin(), ms.end());
    }
  }
  for (const auto& [e, ms] : edges) {
    builder.add_simplex(std::vector<ExactPoint>{e.first, e.second});
    label({e.first, e.second}, ms);
  }
  for (const P3& p : points) builder.add_simplex(std::vector<ExactPoint>{p});
  out.complex = builder.build();

  // 2-cells: union-find over the convex pieces (their triangles are consecutive in `simplices`).
  std::vector<std::size_t> parent(cells.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::pair<P3, P3>, std::vector<std::size_t>> side_cells;  // boundary edge → pieces
  std::vector<std::pair<std::size_t, std::size_t>> triangle_range(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::size_t last = i + 1 < cells.size() ? cell_first[i + 1] : cell_first.empty() ? 0 : triangles_end;
    triangle_range[i] = {cell_first[i], last};
    for (std::size_t t = cell_first[i]; t < last; ++t) {
      const P3& x = out.simplices[t].simplex[1];
      const P3& y = out.simplices[t].simplex[2];
      side_cells[x < y ? std::make_pair(x, y) : std::make_pair(y, x)].push_back(i);
    }
  }
  for (const auto& [side, list] : side_cells) {
    if (list.size() != 2) continue;
    const Cell& a = cells[list[0]];
    const Cell& b = cells[list[1]];
    if (a.manifolds != b.manifolds) continue;
    const auto e = edges.find(side);
    if (e != edges.end() && !std::includes(a.manifolds.begin(), a.manifolds.end(), e->second.begin(), e->second.end()))
      continue;  // the side lies in a further manifold: a 1-cell between them
    parent[find(list[0])] = find(list[1]);
  }
  std::map<std::size_t, std::size_t> cell_of_root;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::size_t r = find(i);
    auto [it, fresh] = cell_of_root.emplace(r, out.cells.size());
    if (fresh) out.cells.push_back({{}, std::vector<std::uint32_t>(cells[i].manifolds.begin(), cells[i].manifolds.end())});
    for (std::size_t t = triangle_range[i].first; t < triangle_range[i].second; ++t) out.cells[it->second].triangles.push_back(t);
  }
  if (out.clipped) out.notes.push_back("unbounded pieces cut by the box [-" + to_exact_string(out.box) + ", " + to_exact_string(out.box) + "]^3");
  return out;
}

}  // namespace flowcert
