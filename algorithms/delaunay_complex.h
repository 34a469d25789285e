// The Delaunay (regular) complex of a site set as flat arrays: cells as site ids, and a
// site → finite cells index, so that the link of any simplex is a local query.
//
// Thesis Sec. 1.4.3: conv S ∈ Del Q iff the Voronoi cells of S share a point; the facets of the
// Voronoi face V(σ) are the faces V(σ ∪ {p}) for the sites p of the link of σ. In general
// position every Delaunay simplex is a face of a finite cell of the triangulation.
#pragma once

#include "kernel/point_set.h"
#include "kernel/simplex.h"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace flowcert {

class DelaunayComplex {
 public:
  static constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max();
  using Cell = std::array<std::uint32_t, kMaxDimension + 1>;  ///< first n+1 entries used

  /// Triangulates `sites` (CGAL Delaunay or regular triangulation, by sites.weighted(); exact
  /// predicates; Epeck in exact-rational mode). Throws std::invalid_argument if the non-hidden
  /// sites do not span R^n.
  explicit DelaunayComplex(const PointSet& sites);

  int dimension() const { return dimension_; }
  const std::vector<Cell>& finite_cells() const { return cells_; }
  const std::vector<SiteId>& hidden_sites() const { return hidden_; }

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

  /// Sites p ∉ σ such that σ ∪ {p} is a Delaunay simplex; nullopt if σ is not a face of any
  /// finite cell (σ is no Delaunay simplex, or the complex is not simplicial there).
  std::optional<std::vector<SiteId>> link(const std::vector<SiteId>& sigma) const;

 private:
  int dimension_;
  std::vector<Cell> cells_;                // finite cells
  std::vector<std::size_t> star_begin_;    // site → range in star_
  std::vector<std::uint32_t> star_;        // indices into cells_
  std::vector<SiteId> hidden_;

  friend struct DelaunayComplexBuilder;
};

namespace detail {
/// Finite cells (site ids) and hidden sites of the triangulation of `sites` (dimension 2 or 3).
void triangulate_2(const PointSet& sites, std::vector<DelaunayComplex::Cell>& cells, std::vector<SiteId>& hidden);
void triangulate_3(const PointSet& sites, std::vector<DelaunayComplex::Cell>& cells, std::vector<SiteId>& hidden);
}  // namespace detail

}  // namespace flowcert
