# flowcert_topology: simplicial complexes from exact geometry or mesh files, and their
# invariants (Euler characteristic, Betti numbers over Z/p via GUDHI, surface tests).
find_path(FLOWCERT_GUDHI_INCLUDE_DIR gudhi/Simplex_tree.h REQUIRED)
add_library(flowcert_topology
  simplicial_complex.cpp
  connected_components.cpp
  betti_numbers.cpp
  surface_topology.cpp
  topology_summary.cpp
  convex_nerve_2.cpp
)
flowcert_layer_headers(flowcert_topology algorithms/topology)
target_link_libraries(flowcert_topology PUBLIC flowcert_kernel PRIVATE nlohmann_json::nlohmann_json)
# GUDHI (header-only, Debian ships no CMake config) is included by betti_numbers.cpp only, to
# keep its heavy headers out of every other translation unit.
