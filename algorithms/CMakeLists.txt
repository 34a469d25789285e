# flowcert_algorithms: triangulation adaptors and the algorithms built on the kernel.
add_library(flowcert_algorithms
  critical_points.cpp
  critical_points_2.cpp
  critical_points_3.cpp
  random_samples.cpp
  delaunay_complex.cpp
  delaunay_complex_build.cpp
  flow.cpp
  stable_manifold_2.cpp
  unstable_manifold_2.cpp
  flow_complex_2.cpp
  stable_manifold_3.cpp
  stable_manifold_stream_3.cpp
  flow_complex_3.cpp
  saddle_poset_3.cpp
  unstable_manifold_3.cpp
  unstable_weighted_3.cpp
  unstable_flow_complex.cpp
  medial_separation.cpp
  reconstruct.cpp
  medial_core.cpp
  wrap_flow.cpp
  wrap_flow_trace.cpp
  exact_convex.cpp
  wrap_unstable.cpp
  wrap_unstable_nerve.cpp
  triangle_union.cpp
  wrap.cpp
)
target_link_libraries(flowcert_algorithms PUBLIC flowcert_kernel Threads::Threads)

# Topology of outputs (Euler characteristic, homology, surface tests): its own target so later
# algorithms (Reconstruct, Wrap) and the apps can use it.
add_subdirectory(topology)
target_link_libraries(flowcert_algorithms PUBLIC flowcert_topology)
