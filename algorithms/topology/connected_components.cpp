#include "flowcert/algorithms/topology/connected_components.h"

#include <numeric>

namespace flowcert::topology {

ComponentLabels connected_components(const SimplicialComplex& complex) {
  const std::size_t n = complex.vertex_count();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
    return v;
  };
  for (std::size_t e = 0; e < complex.count(1); ++e) {
    const SimplexView edge = complex.simplex(1, e);
    const std::uint32_t a = find(edge[0].value()), b = find(edge[1].value());
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the smallest vertex
  }
  ComponentLabels labels;
  labels.of_vertex.assign(n, 0);
  std::vector<std::uint32_t> label_of_root(n, UINT32_MAX);
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t root = find(v);
    if (label_of_root[root] == UINT32_MAX) label_of_root[root] = static_cast<std::uint32_t>(labels.count++);
    labels.of_vertex[v] = label_of_root[root];
  }
  return labels;
}

}  // namespace flowcert::topology
