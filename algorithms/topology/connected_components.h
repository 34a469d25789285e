// Connected components of a simplicial complex (those of its 1-skeleton), by union-find.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <cstdint>
#include <vector>

namespace flowcert::topology {

struct ComponentLabels {
  std::size_t count = 0;               ///< number of connected components (= β_0 over any field)
  std::vector<std::uint32_t> of_vertex;  ///< component of each vertex, 0..count−1, numbered in
                                         ///< order of each component's smallest vertex
};

/// The connected components of `complex`.
ComponentLabels connected_components(const SimplicialComplex& complex);

}  // namespace flowcert::topology
