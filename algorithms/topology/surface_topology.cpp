#include "flowcert/algorithms/topology/surface_topology.h"

#include "flowcert/algorithms/topology/connected_components.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

namespace flowcert::topology {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// The triangles on an edge, each with the position (0, 1, 2) of the vertex opposite the edge.
struct EdgeStar {
  std::uint32_t count = 0;
  std::array<std::uint32_t, 2> triangle{kNone, kNone};
  std::array<std::uint8_t, 2> opposite{0, 0};
};

// For each edge, the triangles containing it (the first two, and how many there are).
std::vector<EdgeStar> edge_stars(const SimplicialComplex& complex) {
  std::vector<EdgeStar> stars(complex.count(1));
  for (std::size_t t = 0; t < complex.count(2); ++t) {
    const SimplexView tri = complex.simplex(2, t);
    for (std::uint8_t i = 0; i < 3; ++i) {
      std::array<VertexId, 2> edge;
      for (std::size_t j = 0, k = 0; j < 3; ++j)
        if (j != i) edge[k++] = tri[j];
      EdgeStar& star = stars[complex.index_of(edge.data(), 2)];
      if (star.count < 2) {
        star.triangle[star.count] = static_cast<std::uint32_t>(t);
        star.opposite[star.count] = i;
      }
      ++star.count;
    }
  }
  return stars;
}

// Vertex -> triangles containing it, in compressed rows.
struct VertexStars {
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> triangles;
  std::size_t size(std::uint32_t v) const { return offsets[v + 1] - offsets[v]; }
};

VertexStars vertex_stars(const SimplicialComplex& complex) {
  VertexStars stars;
  stars.offsets.assign(complex.vertex_count() + 1, 0);
  for (std::size_t t = 0; t < complex.count(2); ++t)
    for (VertexId v : complex.simplex(2, t)) ++stars.offsets[v.value() + 1];
  std::partial_sum(stars.offsets.begin(), stars.offsets.end(), stars.offsets.begin());
  stars.triangles.resize(stars.offsets.back());
  std::vector<std::size_t> next(stars.offsets.begin(), stars.offsets.end() - 1);
  for (std::size_t t = 0; t < complex.count(2); ++t)
    for (VertexId v : complex.simplex(2, t)) stars.triangles[next[v.value()]++] = static_cast<std::uint32_t>(t);
  return stars;
}

// Empty when the link of v (the edges opposite v in its triangles) is one cycle or one path;
// otherwise why not. Assumes every edge is in at most two triangles (checked before).
std::string link_defect(const SimplicialComplex& complex, const VertexStars& stars, std::uint32_t v,
                        std::vector<std::array<std::uint32_t, 2>>& link) {
  link.clear();
  for (std::size_t k = stars.offsets[v]; k < stars.offsets[v + 1]; ++k) {
    const SimplexView tri = complex.simplex(2, stars.triangles[k]);
    std::array<std::uint32_t, 2> edge{};
    for (std::size_t j = 0, i = 0; j < 3; ++j)
      if (tri[j].value() != v) edge[i++] = tri[j].value();
    link.push_back(edge);
  }
  // Link vertices with their degree in the link graph.
  std::vector<std::uint32_t> ends;
  for (const auto& e : link) ends.insert(ends.end(), e.begin(), e.end());
  std::sort(ends.begin(), ends.end());
  std::size_t degree_one = 0;
  std::vector<std::uint32_t> nodes;
  for (std::size_t i = 0; i < ends.size();) {
    std::size_t j = i;
    while (j < ends.size() && ends[j] == ends[i]) ++j;
    if (j - i > 2) return "vertex link has a vertex of degree " + std::to_string(j - i);
    if (j - i == 1) ++degree_one;
    nodes.push_back(ends[i]);
    i = j;
  }
  if (degree_one != 0 && degree_one != 2)
    return "vertex link has " + std::to_string(degree_one) + " path ends";
  // Connected? Union-find over the link's nodes (few: the star of one vertex).
  std::vector<std::size_t> parent(nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto id = [&](std::uint32_t x) {
    return static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), x) - nodes.begin());
  };
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t pieces = nodes.size();
  for (const auto& e : link) {
    const std::size_t a = find(id(e[0])), b = find(id(e[1]));
    if (a != b) {
      parent[a] = b;
      --pieces;
    }
  }
  if (pieces != 1) return "vertex link has " + std::to_string(pieces) + " components";
  return {};
}

}  // namespace

SurfaceTopology surface_topology(const SimplicialComplex& complex) {
  if (complex.dimension() != 2)
    throw std::invalid_argument("surface tests need a 2-complex, not dimension " +
                                std::to_string(complex.dimension()));
  SurfaceTopology result;
  const std::vector<EdgeStar> stars = edge_stars(complex);
  auto fail = [&](std::string reason, std::vector<VertexId> simplex) {
    if (!result.witness) result.witness = NonManifoldWitness{std::move(reason), std::move(simplex)};
  };
  for (std::size_t e = 0; e < stars.size(); ++e) {
    if (stars[e].count == 1) ++result.boundary_edges;
    if (stars[e].count == 0 || stars[e].count > 2)
      fail("edge in " + std::to_string(stars[e].count) + " triangles", complex.simplex(1, e).vertices());
  }
  if (!result.witness) {
    const VertexStars vstars = vertex_stars(complex);
    std::vector<std::array<std::uint32_t, 2>> link;
    for (std::uint32_t v = 0; v < complex.vertex_count() && !result.witness; ++v) {
      if (vstars.size(v) == 0) {
        fail("isolated vertex", {VertexId(v)});
        break;
      }
      const std::string defect = link_defect(complex, vstars, v, link);
      if (!defect.empty()) fail(defect, {VertexId(v)});
    }
  }
  if (result.witness) return result;
  result.is_manifold = true;
  result.is_closed = result.boundary_edges == 0;

  // Per component: counts, boundary circles, orientation (breadth-first over shared edges).
  const ComponentLabels labels = connected_components(complex);
  result.components.resize(labels.count);
  for (std::uint32_t v = 0; v < complex.vertex_count(); ++v) ++result.components[labels.of_vertex[v]].vertices;
  auto component_of = [&](int d, std::size_t i) { return labels.of_vertex[complex.simplex(d, i)[0].value()]; };
  for (std::size_t e = 0; e < complex.count(1); ++e) ++result.components[component_of(1, e)].edges;
  for (std::size_t t = 0; t < complex.count(2); ++t) ++result.components[component_of(2, t)].triangles;

  // Boundary circles: in a manifold every boundary vertex has exactly two boundary edges, so
  // the boundary is a disjoint union of cycles; count them with union-find on their vertices.
  std::vector<std::uint32_t> parent(complex.vertex_count());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<bool> on_boundary(complex.vertex_count(), false);
  for (std::size_t e = 0; e < stars.size(); ++e) {
    if (stars[e].count != 1) continue;
    const SimplexView edge = complex.simplex(1, e);
    on_boundary[edge[0].value()] = on_boundary[edge[1].value()] = true;
    parent[find(edge[0].value())] = find(edge[1].value());
  }
  for (std::uint32_t v = 0; v < complex.vertex_count(); ++v)
    if (on_boundary[v] && find(v) == v) ++result.components[labels.of_vertex[v]].boundary_components;

  // Orientation sign of each triangle relative to its sorted vertex order. The edge opposite
  // position i gets induced sign s·(−1)^i (boundary formula); two triangles on an edge are
  // coherent iff they induce opposite signs, i.e. s2 = −s1·(−1)^(i1+i2).
  std::vector<std::int8_t> sign(complex.count(2), 0);
  std::vector<bool> orientable(labels.count, true);
  std::vector<std::uint32_t> queue;
  for (std::size_t seed = 0; seed < complex.count(2); ++seed) {
    if (sign[seed] != 0) continue;
    sign[seed] = 1;
    queue.assign(1, static_cast<std::uint32_t>(seed));
    while (!queue.empty()) {
      const std::uint32_t t = queue.back();
      queue.pop_back();
      const SimplexView tri = complex.simplex(2, t);
      for (std::uint8_t i = 0; i < 3; ++i) {
        std::array<VertexId, 2> edge;
        for (std::size_t j = 0, k = 0; j < 3; ++j)
          if (j != i) edge[k++] = tri[j];
        const EdgeStar& star = stars[complex.index_of(edge.data(), 2)];
        if (star.count != 2) continue;
        const int side = star.triangle[0] == t ? 1 : 0;  // the other triangle's slot
        const std::uint32_t u = star.triangle[static_cast<std::size_t>(side)];
        const int parity = (i + star.opposite[static_cast<std::size_t>(side)]) % 2 == 0 ? 1 : -1;
        const std::int8_t wanted = static_cast<std::int8_t>(-sign[t] * parity);
        if (sign[u] == 0) {
          sign[u] = wanted;
          queue.push_back(u);
        } else if (sign[u] != wanted) {
          orientable[component_of(2, t)] = false;
        }
      }
    }
  }

  for (std::size_t c = 0; c < labels.count; ++c) {
    SurfaceComponent& s = result.components[c];
    s.orientable = orientable[c];
    s.euler_characteristic = static_cast<long long>(s.vertices) - static_cast<long long>(s.edges) +
                             static_cast<long long>(s.triangles);
    const long long deficit = 2 - s.euler_characteristic - static_cast<long long>(s.boundary_components);
    // The classification theorem guarantees these; a failure would be a bug here, not input.
    if (deficit < 0 || (s.orientable && deficit % 2 != 0) || (!s.orientable && deficit < 1))
      throw std::logic_error("surface classification failed: component " + std::to_string(c) +
                             " has chi = " + std::to_string(s.euler_characteristic) + ", b = " +
                             std::to_string(s.boundary_components));
    s.genus = s.orientable ? deficit / 2 : deficit;
    result.boundary_components += s.boundary_components;
  }
  result.orientable = std::all_of(orientable.begin(), orientable.end(), [](bool o) { return o; });
  if (labels.count == 1) {
    if (result.components[0].orientable)
      result.genus = result.components[0].genus;
    else
      result.crosscaps = result.components[0].genus;
  }
  return result;
}

}  // namespace flowcert::topology
