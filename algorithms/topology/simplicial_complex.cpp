#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace flowcert::topology {

namespace {

// Facets stored flat: facet i is ids[offsets[i] .. offsets[i+1]).
struct FlatFacets {
  std::vector<VertexId> ids;
  std::vector<std::size_t> offsets{0};
  void add(const std::vector<VertexId>& facet) {
    ids.insert(ids.end(), facet.begin(), facet.end());
    offsets.push_back(ids.size());
  }
  std::size_t size() const { return offsets.size() - 1; }
};

// Sorts the rows of `flat` (each `width` ids) lexicographically and removes repeated rows.
template <std::size_t Width>
void sort_unique_fixed(std::vector<VertexId>& flat) {
  std::vector<std::array<std::uint32_t, Width>> rows(flat.size() / Width);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t i = 0; i < Width; ++i) rows[r][i] = flat[r * Width + i].value();
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  flat.resize(rows.size() * Width);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t i = 0; i < Width; ++i) flat[r * Width + i] = VertexId(rows[r][i]);
}

void sort_unique_any(std::vector<VertexId>& flat, std::size_t width) {
  std::vector<std::size_t> order(flat.size() / width);
  std::iota(order.begin(), order.end(), 0);
  auto row = [&](std::size_t r) { return flat.begin() + static_cast<std::ptrdiff_t>(r * width); };
  auto less = [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(row(a), row(a) + static_cast<std::ptrdiff_t>(width), row(b),
                                        row(b) + static_cast<std::ptrdiff_t>(width));
  };
  auto equal = [&](std::size_t a, std::size_t b) {
    return std::equal(row(a), row(a) + static_cast<std::ptrdiff_t>(width), row(b));
  };
  std::sort(order.begin(), order.end(), less);
  order.erase(std::unique(order.begin(), order.end(), equal), order.end());
  std::vector<VertexId> sorted;
  sorted.reserve(order.size() * width);
  for (std::size_t r : order) sorted.insert(sorted.end(), row(r), row(r) + static_cast<std::ptrdiff_t>(width));
  flat = std::move(sorted);
}

void sort_unique(std::vector<VertexId>& flat, std::size_t width) {
  switch (width) {
    case 1: return sort_unique_fixed<1>(flat);
    case 2: return sort_unique_fixed<2>(flat);
    case 3: return sort_unique_fixed<3>(flat);
    case 4: return sort_unique_fixed<4>(flat);
    default: return sort_unique_any(flat, width);
  }
}

// rows[d] of the closure: every non-empty subset of every facet, sorted, without repeats.
std::vector<std::vector<VertexId>> close_under_faces(std::size_t vertex_count, const FlatFacets& facets) {
  std::size_t max_size = vertex_count > 0 ? 1 : 0;
  for (std::size_t f = 0; f < facets.size(); ++f)
    max_size = std::max(max_size, facets.offsets[f + 1] - facets.offsets[f]);
  std::vector<std::vector<VertexId>> rows(max_size);
  std::vector<VertexId> facet;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    facet.assign(facets.ids.begin() + static_cast<std::ptrdiff_t>(facets.offsets[f]),
                 facets.ids.begin() + static_cast<std::ptrdiff_t>(facets.offsets[f + 1]));
    const std::string where = "facet " + std::to_string(f);
    if (facet.empty()) throw std::invalid_argument(where + " is empty");
    if (facet.size() > kMaxFacetVertices)
      throw std::invalid_argument(where + " has " + std::to_string(facet.size()) + " vertices; at most " +
                                  std::to_string(kMaxFacetVertices) + " are supported");
    std::sort(facet.begin(), facet.end());
    for (std::size_t i = 0; i < facet.size(); ++i) {
      if (facet[i].value() >= vertex_count)
        throw std::invalid_argument(where + ": vertex " + std::to_string(facet[i].value()) +
                                    " out of range (" + std::to_string(vertex_count) + " vertices)");
      if (i > 0 && facet[i] == facet[i - 1])
        throw std::invalid_argument(where + " repeats vertex " + std::to_string(facet[i].value()));
    }
    // Vertices are added below, all at once; enumerate faces of dimension >= 1 by bit mask.
    const std::uint32_t full = (std::uint32_t{1} << facet.size()) - 1;
    for (std::uint32_t mask = 1; mask <= full; ++mask) {
      const int bits = __builtin_popcount(mask);
      if (bits < 2) continue;
      std::vector<VertexId>& row = rows[static_cast<std::size_t>(bits - 1)];
      for (std::size_t i = 0; i < facet.size(); ++i)
        if (mask & (std::uint32_t{1} << i)) row.push_back(facet[i]);
    }
  }
  if (!rows.empty()) {
    rows[0].resize(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v) rows[0][v] = VertexId(static_cast<std::uint32_t>(v));
  }
  for (std::size_t d = 1; d < rows.size(); ++d) sort_unique(rows[d], d + 1);
  return rows;
}

}  // namespace

SimplicialComplex SimplicialComplex::from_facets(std::size_t vertex_count,
                                                 const std::vector<std::vector<VertexId>>& facets) {
  if (vertex_count > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("too many vertices for 32-bit vertex ids");
  FlatFacets flat;
  for (const auto& facet : facets) flat.add(facet);
  SimplicialComplex complex;
  complex.rows_ = close_under_faces(vertex_count, flat);
  return complex;
}

std::size_t SimplicialComplex::count(int d) const {
  if (d < 0 || d > dimension()) return 0;
  return rows_[static_cast<std::size_t>(d)].size() / (static_cast<std::size_t>(d) + 1);
}

std::size_t SimplicialComplex::size() const {
  std::size_t total = 0;
  for (int d = 0; d <= dimension(); ++d) total += count(d);
  return total;
}

std::vector<std::size_t> SimplicialComplex::f_vector() const {
  std::vector<std::size_t> f;
  for (int d = 0; d <= dimension(); ++d) f.push_back(count(d));
  return f;
}

std::size_t SimplicialComplex::index_of(const VertexId* sorted_vertices, std::size_t size) const {
  if (size == 0 || static_cast<int>(size) - 1 > dimension()) return npos;
  const int d = static_cast<int>(size) - 1;
  std::size_t low = 0, high = count(d);  // binary search over the sorted rows
  while (low < high) {
    const std::size_t mid = low + (high - low) / 2;
    const SimplexView s = simplex(d, mid);
    if (std::lexicographical_compare(s.begin(), s.end(), sorted_vertices, sorted_vertices + size))
      low = mid + 1;
    else
      high = mid;
  }
  if (low < count(d) && std::equal(sorted_vertices, sorted_vertices + size, simplex(d, low).begin()))
    return low;
  return npos;
}

VertexId ComplexBuilder::vertex(const ExactPoint& p) {
  if (!positions_.empty() && p.size() != positions_.front().size())
    throw std::invalid_argument("point of dimension " + std::to_string(p.size()) + " among points of dimension " +
                                std::to_string(positions_.front().size()));
  const auto [it, inserted] = index_.emplace(p, VertexId(static_cast<std::uint32_t>(positions_.size())));
  if (inserted) positions_.push_back(p);
  return it->second;
}

void ComplexBuilder::add_simplex(const std::vector<VertexId>& vertices) {
  if (vertices.empty()) throw std::invalid_argument("empty simplex");
  std::vector<VertexId> sorted = vertices;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw std::invalid_argument("simplex repeats a vertex (two of its points are equal)");
  facets_.push_back(std::move(sorted));
}

void ComplexBuilder::add_simplex(const std::vector<ExactPoint>& points) {
  std::vector<VertexId> ids;
  for (const ExactPoint& p : points) ids.push_back(vertex(p));
  add_simplex(ids);
}

SimplicialComplex ComplexBuilder::build() const {
  SimplicialComplex complex = SimplicialComplex::from_facets(positions_.size(), facets_);
  complex.positions_ = positions_;
  return complex;
}

std::vector<std::vector<VertexId>> fan_triangles(const std::vector<VertexId>& polygon) {
  if (polygon.size() < 3)
    throw std::invalid_argument("a polygon needs at least 3 vertices, not " + std::to_string(polygon.size()));
  std::vector<std::vector<VertexId>> triangles;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) triangles.push_back({polygon[0], polygon[i], polygon[i + 1]});
  return triangles;
}

SimplicialComplex complex_from_simplices(const std::vector<std::vector<ExactPoint>>& simplices) {
  ComplexBuilder builder;
  for (const auto& points : simplices) builder.add_simplex(points);
  return builder.build();
}

SimplicialComplex complex_from_polygons(const std::vector<std::vector<ExactPoint>>& polygons) {
  ComplexBuilder builder;
  for (const auto& polygon : polygons) {
    std::vector<VertexId> ids;
    for (const ExactPoint& p : polygon) ids.push_back(builder.vertex(p));
    std::vector<VertexId> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw std::invalid_argument("polygon repeats a vertex (two of its points are equal)");
    for (const auto& triangle : fan_triangles(ids)) builder.add_simplex(triangle);
  }
  return builder.build();
}

}  // namespace flowcert::topology
