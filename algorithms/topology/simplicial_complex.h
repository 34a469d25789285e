// A finite abstract simplicial complex, closed under faces, optionally with exact vertex positions.
//
// The topological guarantees of the thesis (homeomorphism, Thm 4.19; homotopy equivalence,
// Thms 4.23, 5.3, 5.4, 6.15) are checked through invariants of the computed sets; this is the
// common representation those sets are turned into. Vertices are keyed by their exact rational
// coordinates: two input vertices with equal coordinates are one vertex (no tolerance).
#pragma once

#include "flowcert/kernel/ids.h"
#include "flowcert/kernel/point_set.h"

#include <cstddef>
#include <map>
#include <vector>

namespace flowcert::topology {

struct VertexTag {};
/// Index of a vertex of a simplicial complex (0-based, contiguous).
using VertexId = StrongId<VertexTag>;

/// A simplex of a complex: its vertex ids in increasing order (a view into the complex).
class SimplexView {
 public:
  SimplexView(const VertexId* first, std::size_t size) : first_(first), size_(size) {}
  std::size_t size() const { return size_; }
  int dimension() const { return static_cast<int>(size_) - 1; }
  VertexId operator[](std::size_t i) const { return first_[i]; }
  const VertexId* begin() const { return first_; }
  const VertexId* end() const { return first_ + size_; }
  std::vector<VertexId> vertices() const { return {begin(), end()}; }

 private:
  const VertexId* first_;
  std::size_t size_;
};

/// Largest number of vertices of a facet given to a complex (its closure has 2^k − 1 faces).
constexpr std::size_t kMaxFacetVertices = 16;

/// A simplicial complex: every face of every simplex is present exactly once. Simplices of
/// dimension d are stored in lexicographic order of their sorted vertex ids and numbered
/// 0..count(d)−1 in that order; the vertices are exactly 0..vertex_count()−1.
class SimplicialComplex {
 public:
  /// The empty complex.
  SimplicialComplex() = default;

  /// The closure of `facets` on the vertices 0..vertex_count−1 (vertices in no facet are
  /// isolated). Each facet is a set of distinct ids in any order, at most kMaxFacetVertices of
  /// them. Throws std::invalid_argument on a repeated or out-of-range id, or an empty facet.
  static SimplicialComplex from_facets(std::size_t vertex_count,
                                       const std::vector<std::vector<VertexId>>& facets);

  /// Dimension (largest simplex dimension); −1 for the empty complex.
  int dimension() const { return static_cast<int>(rows_.size()) - 1; }
  std::size_t vertex_count() const { return rows_.empty() ? 0 : rows_[0].size(); }
  /// Number of simplices of dimension d (0 outside 0..dimension()).
  std::size_t count(int d) const;
  /// Total number of simplices.
  std::size_t size() const;
  /// (f_0, ..., f_dim): the number of simplices of each dimension.
  std::vector<std::size_t> f_vector() const;

  /// The index-th simplex of dimension d.
  SimplexView simplex(int d, std::size_t index) const {
    const std::size_t width = static_cast<std::size_t>(d) + 1;
    return {rows_[static_cast<std::size_t>(d)].data() + index * width, width};
  }
  /// The index of the simplex with these vertices (sorted increasingly) among the simplices of
  /// its dimension, or `npos` when it is not in the complex.
  std::size_t index_of(const VertexId* sorted_vertices, std::size_t size) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Whether the vertices carry exact positions (complexes built from geometry).
  bool has_positions() const { return !positions_.empty(); }
  /// Exact position of a vertex; only when has_positions().
  const ExactPoint& position(VertexId v) const { return positions_[v.value()]; }

 private:
  friend class ComplexBuilder;
  // rows_[d]: the d-simplices, flat, d+1 ids each, lexicographically sorted, no repeats.
  std::vector<std::vector<VertexId>> rows_;
  std::vector<ExactPoint> positions_;
};

/// Builds a complex from geometric simplices with exact vertex deduplication: `vertex(p)`
/// returns the same id for exactly equal points, in order of first appearance.
class ComplexBuilder {
 public:
  /// The id of the vertex at `p` (a new one if no earlier vertex has exactly these
  /// coordinates). Throws std::invalid_argument if p's dimension differs from earlier points'.
  VertexId vertex(const ExactPoint& p);
  /// Adds the simplex spanned by these distinct vertices (and, in build(), all its faces).
  /// Throws std::invalid_argument on a repeated vertex or an empty list.
  void add_simplex(const std::vector<VertexId>& vertices);
  /// Adds the simplex spanned by these points (deduplicated exactly).
  void add_simplex(const std::vector<ExactPoint>& points);

  std::size_t vertex_count() const { return positions_.size(); }
  const ExactPoint& position(VertexId v) const { return positions_[v.value()]; }
  /// The closure of everything added, with the vertex positions.
  SimplicialComplex build() const;

 private:
  std::map<ExactPoint, VertexId> index_;
  std::vector<ExactPoint> positions_;
  std::vector<std::vector<VertexId>> facets_;
};

/// The triangles (v0, v_i, v_{i+1}), i = 1..n−2, of the fan from the first vertex of a polygon
/// given as a cyclic list of n ≥ 3 vertices. Abstractly this is always a disk; geometrically it
/// is the polygon's triangulation when the polygon is convex (or star-shaped from v0).
std::vector<std::vector<VertexId>> fan_triangles(const std::vector<VertexId>& polygon);

/// The closure of simplices each given by its exact vertex positions (triangle soups,
/// Delaunay subcomplexes, stable-manifold patches). Equal positions are one vertex.
SimplicialComplex complex_from_simplices(const std::vector<std::vector<ExactPoint>>& simplices);

/// The closure of polygons, each a cyclic list of exact vertex positions, fan-triangulated from
/// their first vertex (see fan_triangles). Equal positions are one vertex.
SimplicialComplex complex_from_polygons(const std::vector<std::vector<ExactPoint>>& polygons);

}  // namespace flowcert::topology
