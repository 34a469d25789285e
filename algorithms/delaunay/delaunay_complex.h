// The Delaunay (regular) complex of a site set as flat arrays: cells as site ids, and a
// site → finite cells index, so that the link of any simplex is a local query.
//
// Thesis Sec. 1.4.3: conv S ∈ Del Q iff the Voronoi cells of S share a point; the facets of the
// Voronoi face V(σ) are the faces V(σ ∪ {p}) for the sites p of the link of σ. In general
// position every Delaunay simplex is a face of a finite cell of the triangulation.
#pragma once

#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/simplex.h"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace flowcert {

/// The one triangulation of a site set (Sec. 1.4.3): built once, then shared by the critical-point
/// analysis, the flows, the manifolds and the complexes (algorithms/analysis/site_analysis.h).
class DelaunayComplex {
 public:
  static constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max();
  using Cell = std::array<std::uint32_t, kMaxDimension + 1>;  ///< first n+1 entries used
  using CellIndex = std::uint32_t;

  /// Triangulates `sites` (CGAL Delaunay or regular triangulation, by sites.weighted(); exact
  /// predicates; Epeck in exact-rational mode). Throws std::invalid_argument if the non-hidden
  /// sites do not span R^n.
  explicit DelaunayComplex(const PointSet& sites);

  int dimension() const { return dimension_; }
  std::size_t site_count() const { return star_begin_.empty() ? 0 : star_begin_.size() - 1; }
  const std::vector<Cell>& finite_cells() const { return cells_; }
  const std::vector<SiteId>& hidden_sites() const { return hidden_; }

  // The whole triangulation, as CGAL has it: finite cells (indices 0 .. finite_cells().size() − 1,
  // positively oriented) then the infinite cells (kInfinite for the vertex at infinity), and for
  // each cell the cell across the facet opposite each vertex.
  std::size_t cell_count() const { return cells_.size() + infinite_cells_.size(); }
  bool is_finite(CellIndex c) const { return c < cells_.size(); }
  const Cell& cell(CellIndex c) const { return is_finite(c) ? cells_[c] : infinite_cells_[c - cells_.size()]; }
  /// neighbours(c)[i]: the cell sharing the facet of c opposite its vertex i.
  const Cell& neighbours(CellIndex c) const { return neighbours_[c]; }
  /// The index of c among the neighbours of its neighbour across facet i (CGAL's mirror index).
  int mirror_index(CellIndex c, int i) const;

  /// The finite cells having site v as a vertex, as indices into finite_cells(); empty when v is
  /// hidden (no vertex of the triangulation).
  struct Star {
    const std::uint32_t* first;
    const std::uint32_t* last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
  };
  Star star(SiteId v) const {
    if (v.value() + 1 >= star_begin_.size()) return Star{nullptr, nullptr};
    return Star{star_.data() + star_begin_[v.value()], star_.data() + star_begin_[v.value() + 1]};
  }
  /// The sites sharing an edge with v (sorted; empty when v is hidden).
  std::vector<SiteId> adjacent_sites(SiteId v) const;

  /// Sites p ∉ σ such that σ ∪ {p} is a Delaunay simplex; nullopt if σ is not a face of any
  /// finite cell (σ is no Delaunay simplex, or the complex is not simplicial there).
  std::optional<std::vector<SiteId>> link(const std::vector<SiteId>& sigma) const;

  /// How many DelaunayComplex triangulations this process has built (for the pipeline's
  /// one-triangulation promise; `flowcert check --json` reports it).
  static std::uint64_t triangulations_built();

 private:
  int dimension_;
  std::vector<Cell> cells_;                // finite cells
  std::vector<Cell> infinite_cells_;       // cells with the vertex at infinity
  std::vector<Cell> neighbours_;           // per cell (finite then infinite): the cell across each facet
  std::vector<std::size_t> star_begin_;    // site → range in star_
  std::vector<std::uint32_t> star_;        // indices into cells_
  std::vector<SiteId> hidden_;
};

namespace detail {
/// The CGAL triangulation of `sites` (dimension 2 or 3) as flat arrays: finite cells, infinite
/// cells, neighbours (over the finite-then-infinite numbering) and hidden sites.
struct FlatTriangulation {
  std::vector<DelaunayComplex::Cell> finite, infinite, neighbours;
  std::vector<SiteId> hidden;
};
FlatTriangulation triangulate(const PointSet& sites);
}  // namespace detail

}  // namespace flowcert
