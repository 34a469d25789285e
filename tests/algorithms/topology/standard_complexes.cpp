#include "tests/algorithms/topology/standard_complexes.h"

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>

namespace flowcert::topology::test {

namespace {

VertexId id(int v) { return VertexId(static_cast<std::uint32_t>(v)); }

Facets from_triples(std::size_t vertex_count, const std::vector<std::array<int, 3>>& triples) {
  Facets f{vertex_count, {}};
  for (const auto& t : triples) f.facets.push_back({id(t[0]), id(t[1]), id(t[2])});
  return f;
}

// A grid of (columns × rows) squares on vertices `vertex(i, j)`, each square split along the
// diagonal (i, j)–(i+1, j+1).
template <class VertexOf>
void add_grid(Facets& f, int columns, int rows, VertexOf vertex) {
  for (int i = 0; i < columns; ++i)
    for (int j = 0; j < rows; ++j) {
      const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i, j + 1), d = vertex(i + 1, j + 1);
      f.facets.push_back({id(a), id(b), id(d)});
      f.facets.push_back({id(a), id(c), id(d)});
    }
}

}  // namespace

Facets tetrahedron_boundary() { return from_triples(4, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}); }

Facets octahedron_boundary() {
  // Poles 0 (top), 5 (bottom); equator 1, 2, 3, 4.
  return from_triples(6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 1, 2}, {5, 2, 3}, {5, 3, 4}, {5, 4, 1}});
}

Facets torus(int n, int m) {
  Facets f{static_cast<std::size_t>(n * m), {}};
  add_grid(f, n, m, [&](int i, int j) { return (i % n) * m + (j % m); });
  return f;
}

Facets klein_bottle(int n, int m) {
  Facets f{static_cast<std::size_t>(n * m), {}};
  // Crossing the seam i = n → 0 reflects the other coordinate: (n, j) ~ (0, −j mod m).
  add_grid(f, n, m, [&](int i, int j) {
    j %= m;
    if (i == n) return (m - j) % m;
    return i * m + j;
  });
  return f;
}

Facets projective_plane() {
  return from_triples(6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                          {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}});
}

Facets mobius_strip(int n) {
  Facets f{static_cast<std::size_t>(3 * n), {}};
  // Rows r = 0, 1, 2; the gluing column n → 0 maps row r to 2 − r.
  add_grid(f, n, 2, [&](int i, int r) { return i == n ? 0 * 3 + (2 - r) : i * 3 + r; });
  return f;
}

Facets annulus(int n) {
  Facets f{static_cast<std::size_t>(2 * n), {}};
  add_grid(f, n, 1, [&](int i, int r) { return (i % n) * 2 + r; });
  return f;
}

Facets connected_sum(const Facets& a, const Facets& b) {
  // Remove a's first and b's first triangle; identify b's triangle (x0, x1, x2) with a's
  // (y0, y1, y2) in order, and shift b's other vertices after a's.
  const std::vector<VertexId>& ta = a.facets.front();
  const std::vector<VertexId>& tb = b.facets.front();
  std::vector<int> map_b(b.vertex_count, -1);
  for (std::size_t k = 0; k < 3; ++k) map_b[tb[k].value()] = static_cast<int>(ta[k].value());
  int next = static_cast<int>(a.vertex_count);
  for (int& v : map_b)
    if (v < 0) v = next++;
  Facets f{static_cast<std::size_t>(next), {}};
  f.facets.assign(a.facets.begin() + 1, a.facets.end());
  for (std::size_t t = 1; t < b.facets.size(); ++t) {
    std::vector<VertexId> facet;
    for (VertexId v : b.facets[t]) facet.push_back(id(map_b[v.value()]));
    f.facets.push_back(facet);
  }
  return f;
}

Facets disjoint_union(const Facets& a, const Facets& b) {
  Facets f = a;
  f.vertex_count += b.vertex_count;
  for (const auto& facet : b.facets) {
    std::vector<VertexId> shifted;
    for (VertexId v : facet) shifted.push_back(VertexId(v.value() + static_cast<std::uint32_t>(a.vertex_count)));
    f.facets.push_back(shifted);
  }
  return f;
}

Facets solid_torus(int n) {
  // Vertex (i mod n, y, z), y, z ∈ {0, 1}. Freudenthal: for each permutation of the axes, the
  // monotone path from corner (0,0,0) to (1,1,1) adding one unit vector at a time.
  auto vertex = [&](int i, int y, int z) { return ((i % n) * 2 + y) * 2 + z; };
  Facets f{static_cast<std::size_t>(4 * n), {}};
  std::array<int, 3> axes{0, 1, 2};
  for (int i = 0; i < n; ++i) {
    std::sort(axes.begin(), axes.end());
    do {
      std::array<int, 3> corner{0, 0, 0};
      std::vector<VertexId> tet{id(vertex(i, 0, 0))};
      for (int axis : axes) {
        corner[static_cast<std::size_t>(axis)] = 1;
        tet.push_back(id(vertex(i + corner[0], corner[1], corner[2])));
      }
      f.facets.push_back(tet);
    } while (std::next_permutation(axes.begin(), axes.end()));
  }
  return f;
}

Facets random_complex(std::uint32_t seed, int vertices, int facets, int max_dimension) {
  std::mt19937 random(seed);
  Facets f{static_cast<std::size_t>(vertices), {}};
  std::vector<int> all(static_cast<std::size_t>(vertices));
  for (int v = 0; v < vertices; ++v) all[static_cast<std::size_t>(v)] = v;
  std::uniform_int_distribution<int> size(1, max_dimension + 1);
  for (int k = 0; k < facets; ++k) {
    std::shuffle(all.begin(), all.end(), random);
    std::vector<VertexId> facet;
    const int s = size(random);
    for (int i = 0; i < s; ++i) facet.push_back(id(all[static_cast<std::size_t>(i)]));
    f.facets.push_back(facet);
  }
  return f;
}

}  // namespace flowcert::topology::test
