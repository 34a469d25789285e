#include "flowcert/algorithms/reconstruct/medial_core.h"

#include "flowcert/algorithms/reconstruct/medial_core_3.h"
#include "flowcert/algorithms/complex/unstable_flow_complex.h"
#include "flowcert/algorithms/manifolds/unstable_geometry_3.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

Rational squared_distance(const ExactPoint& a, const ExactPoint& b) {
  Rational s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

void note(std::vector<std::string>& list, const std::string& what) {
  if (std::find(list.begin(), list.end(), what) == list.end()) list.push_back(what);
}

/// The exact polyline of a traced branch (its last breakpoint ends an unbounded one).
std::vector<ExactPoint> polyline_of(const UnstableBranch& branch, std::size_t& truncated) {
  if (branch.ray) ++truncated;
  return branch.points;
}

/// The exact flow line from x as a polyline through its breakpoints; `unbounded` when the last
/// piece goes to infinity (the polyline stops at its start). Degeneracies are noted.
struct TracedPolyline {
  std::vector<ExactPoint> points;
  bool unbounded = false;
  FlowLine line;
};

TracedPolyline traced_polyline(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                               std::vector<std::string>& degeneracies) {
  TracedPolyline out;
  out.line = trace_flow(kernel, complex, x);
  for (const std::string& d : out.line.degeneracies) note(degeneracies, d);
  if (out.line.end == FlowEnd::PieceLimit) note(degeneracies, "a flow line of W reached the piece limit");
  out.points.push_back(x);
  for (const FlowPiece& piece : out.line.pieces) {
    if (piece.end.empty()) out.unbounded = true;
    else out.points.push_back(piece.end);
  }
  return out;
}

enum class Filter { Selected, Rejected, Undecided };

Filter filter_edge(const ExactPoint& p, const ExactPoint& q, const std::vector<ExactPoint>& vertices,
                   const CoreExtension& extension) {
  bool undecided = false;
  if (extension.ratio) {
    Rational farthest = 0;
    for (const ExactPoint& v : vertices) farthest = std::max(farthest, squared_distance(v, p));
    if (squared_distance(p, q) > *extension.ratio * *extension.ratio * farthest) return Filter::Selected;
  }
  if (extension.angle_cosine) {
    for (const ExactPoint& v : vertices) {
      Rational dot = 0;
      for (std::size_t k = 0; k < p.size(); ++k) dot += (p[k] - v[k]) * (q[k] - v[k]);
      const Rational cosine = dot / squared_distance(v, p);  // ‖v − p‖ = ‖v − q‖
      if (cosine < extension.angle_cosine->first) return Filter::Selected;
      if (cosine < extension.angle_cosine->second) undecided = true;
    }
  }
  return undecided ? Filter::Undecided : Filter::Rejected;
}

}  // namespace

MedialCore medial_core_2(const Kernel& kernel, const DelaunayComplex& complex, const FlowComplex2& fc,
                         const std::vector<bool>& inner, const std::optional<CoreExtension>& extension) {
  if (kernel.sites().dimension() != 2 || kernel.sites().weighted())
    throw std::invalid_argument("medial_core_2: unweighted planar sites only");
  if (inner.size() != fc.cells.size()) throw std::invalid_argument("medial_core_2: one flag per cell");
  if (inner[fc.infinity().value()]) throw std::invalid_argument("medial_core_2: ∞ is not an inner critical point");
  MedialCore core;
  topology::ComplexBuilder builder;
  auto add_polyline = [&](const std::vector<ExactPoint>& line) {
    if (line.size() == 1) builder.add_simplex(std::vector<ExactPoint>{line[0]});
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      if (line[i] != line[i + 1]) builder.add_simplex(std::vector<ExactPoint>{line[i], line[i + 1]});
  };
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    if (!inner[i]) continue;
    const FlowCell& cell = fc.cells[i];
    if (cell.index == 0) throw std::invalid_argument("medial_core_2: a site cannot be an inner medial axis critical point");
    if (cell.index == 2) {
      core.points.push_back(cell.location);
      builder.add_simplex(std::vector<ExactPoint>{cell.location});
      continue;
    }
    const UnstableManifold2 um = saddle_unstable_manifold_2(kernel, complex, cell.simplex);
    for (const std::string& d : um.degeneracies) note(core.degeneracies, d);
    for (const UnstableBranch& b : um.branches) {
      core.polylines.push_back(polyline_of(b, core.truncated_rays));
      add_polyline(core.polylines.back());
    }
  }
  if (extension) {
    for (const ExactPoint& x : extension->points) {
      TracedPolyline traced = traced_polyline(kernel, complex, x, core.degeneracies);
      core.truncated_rays += traced.unbounded;
      std::vector<ExactPoint>& points = traced.points;
      add_polyline(points);
      core.extension_lines.push_back(std::move(points));
    }
  }
  if (extension && (extension->ratio || extension->angle_cosine)) {
    std::map<Simplex, std::size_t> cell_of;
    for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) cell_of[fc.cells[i].simplex] = i;
    // Every bounded Voronoi edge V(l): l a Delaunay edge with two triangles.
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (const DelaunayComplex::Cell& t : complex.finite_cells()) {
      for (int a = 0; a < 3; ++a) {
        const std::uint32_t u = std::min(t[a], t[(a + 1) % 3]), w = std::max(t[a], t[(a + 1) % 3]);
        if (!seen.insert({u, w}).second) continue;
        const std::optional<std::vector<SiteId>> link = complex.link({SiteId(u), SiteId(w)});
        if (!link || link->size() != 2) continue;
        std::vector<ExactPoint> vertices;
        for (SiteId o : *link) vertices.push_back(kernel.weighted_circumcenter(Simplex{SiteId(u), SiteId(w), o}));
        if (vertices[0] == vertices[1]) continue;  // four cocircular sites: V(l) is a point
        const ExactPoint p = kernel.sites().exact_point(SiteId(u)), q = kernel.sites().exact_point(SiteId(w));
        const Filter f = filter_edge(p, q, vertices, *extension);
        if (f == Filter::Undecided) ++core.undecided_filters;
        if (f != Filter::Selected) continue;
        // W is meant to lie in the reduced shape (Thm 5.4: W ⊂ S_{2ε²}), whose points all flow
        // into C_P: keep an edge only if both its Voronoi vertices flow to inner critical points.
        std::vector<std::vector<ExactPoint>> lines;
        bool inside = true;
        for (const ExactPoint& v : vertices) {
          TracedPolyline traced = traced_polyline(kernel, complex, v, core.degeneracies);
          const FlowLine& line = traced.line;
          std::vector<ExactPoint>& points = traced.points;
          const auto cell = line.end == FlowEnd::CriticalPoint ? cell_of.find(line.critical) : cell_of.end();
          if (traced.unbounded || cell == cell_of.end() || !inner[cell->second]) inside = false;
          lines.push_back(std::move(points));
        }
        if (!inside) {
          ++core.outside_filters;
          continue;
        }
        core.extension_edges.push_back({vertices[0], vertices[1]});
        // A Gabriel l has its saddle z(l) inside V(l), where Um(z(l)) starts: split V(l) there
        // so that the two share their vertices (no spurious cycle through a T-junction).
        const ExactPoint m{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2};
        Rational along = 0;
        for (int k = 0; k < 2; ++k) along += (vertices[0][k] - m[k]) * (vertices[1][k] - m[k]);
        if (along < 0) {
          add_polyline({vertices[0], m, vertices[1]});
        } else {
          add_polyline({vertices[0], vertices[1]});
        }
        for (auto& points : lines) {
          add_polyline(points);
          core.extension_lines.push_back(std::move(points));
        }
      }
    }
  }
  core.complex = builder.build();
  return core;
}

namespace {

void count_inner(MedialCore3& core, const std::vector<UnstableManifold3>& inner) {
  for (const UnstableManifold3& um : inner) {
    const int index = um.critical.dimension();
    if (index == 0) throw std::invalid_argument("medial_core_3: a site is no medial axis critical point");
    core.maxima += index == 3;
    core.saddles_2 += index == 2;
    core.saddles_1 += index == 1;
    core.incomplete += um.piece_limit;
  }
}

}  // namespace

MedialCore3 medial_core_3(const std::vector<UnstableManifold3>& inner) {
  MedialCore3 core;
  count_inner(core, inner);
  if (inner.empty()) return core;
  UnstableUnion u = union_of_unstable_manifolds(inner);
  core.complex = std::move(u.complex);
  core.clipped = u.clipped;
  core.notes = std::move(u.notes);
  return core;
}


ExtendedCore3 medial_core_3(VoronoiGeometry3& geometry, const std::vector<UnstableManifold3>& inner,
                            const std::vector<Simplex>& critical, const CoreExtension& extension,
                            const UnstableOptions& options) {
  const Kernel& kernel = geometry.kernel();
  unstable_detail::require_unweighted_3(kernel, "medial_core_3");
  ExtendedCore3 out;
  count_inner(out.core, inner);
  std::vector<UnstableManifold3> manifolds = inner;
  std::set<Simplex> inner_set;
  for (const UnstableManifold3& um : inner) inner_set.insert(um.critical);
  // W's points: their exact flow lines, gathered in one flow-line-only piece (index 2: lines only).
  if (!extension.points.empty()) {
    UnstableManifold3 lines;
    lines.index = 2;
    lines.location = extension.points.front();
    for (const ExactPoint& x : extension.points) {
      if (x.size() != 3) throw std::invalid_argument("medial_core_3: W's points must lie in R^3");
      UnstableBranch b;
      b.line = trace_flow(kernel, geometry.complex(), x);
      for (const std::string& d : b.line.degeneracies) note(out.degeneracies, "a flow line of W: " + d);
      b.points.push_back(x);
      for (const FlowPiece& piece : b.line.pieces) {
        if (!piece.end.empty()) b.points.push_back(piece.end);
        else b.ray = unstable_detail::sub(piece.start, piece.driver);
      }
      out.lines_unbounded += b.line.end == FlowEnd::Infinity;
      if (b.line.end == FlowEnd::PieceLimit) {
        ++out.lines_at_piece_limit;
        note(out.degeneracies, "a flow line of W reached the tracer's piece limit (kept as traced)");
      }
      lines.flow_lines.push_back(std::move(b));
    }
    out.points = extension.points.size();
    manifolds.push_back(std::move(lines));
  }
  if (extension.ratio || extension.angle_cosine) {
    std::set<Simplex> edges;
    for (const DelaunayComplex::Cell& t : geometry.complex().finite_cells())
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) edges.insert(Simplex{SiteId(t[a]), SiteId(t[b])});
    for (const Simplex& pq : edges) {
      const VoronoiGeometry3::Facet& f = geometry.facet(pq);
      if (f.polygon.unbounded()) continue;  // never selected
      ++out.facets_bounded;
      std::vector<ExactPoint> vertices;
      for (const HomPoint& v : f.polygon.vertices) vertices.push_back(v.x);
      const ExactPoint p = kernel.sites().exact_point(pq[0]), q = kernel.sites().exact_point(pq[1]);
      const Filter decision = filter_edge(p, q, vertices, extension);
      if (decision == Filter::Undecided) ++out.undecided_filters;
      if (decision != Filter::Selected) continue;
      UnstableManifold3 closure = facet_flow_closure_3(geometry, pq, critical, options);
      for (const Degeneracy& d : closure.events)
        note(out.degeneracies, "Assumption " + to_string(d.assumption) + " at " + unstable_detail::sites_text(Simplex(d.simplex)) + ": " + d.detail);
      if (closure.piece_limit) {
        ++out.incomplete_facets;
        continue;
      }
      // W ⊂ S_{2ε²} flows into C_P (Thm 5.4's proof): a closure reaching an outer critical point
      // or ∞ leaves the reduced shape, so its facet is no part of such a W.
      bool inside = !closure.contains_infinity;
      for (const Simplex& c : closure.contains) inside &= inner_set.count(c) > 0;
      if (!inside) {
        ++out.outside_filters;
        continue;
      }
      ++out.facets_selected;
      out.selected.push_back(pq);
      manifolds.push_back(std::move(closure));
    }
  }
  if (!manifolds.empty()) {
    UnstableUnion u = union_of_unstable_manifolds(manifolds);
    out.core.complex = std::move(u.complex);
    out.core.clipped = u.clipped;
    out.core.notes = std::move(u.notes);
  }
  return out;
}

}  // namespace flowcert
