# flowcert_algorithms: the algorithms built on the kernel, one room per part of the thesis:
#   delaunay/    the one triangulation of the sites (cells, neighbours, site -> cells)
#   analysis/    the one pipeline: sites -> Kernel -> DelaunayComplex -> critical points (+ shared results)
#   critical/    critical points of the (power) distance function (Ch. 1.4, 2.1)
#   flow/        the flow of the generalized gradient, traced exactly (Ch. 2.2)
#   manifolds/   stable (Inflow) and unstable (Outflow) manifolds, 2D and 3D (Ch. 2.3, 2.4)
#   complex/     flow complexes and their posets; the saddle poset (Ch. 2.5, 3.5)
#   reconstruct/ Separate, Reconstruct, the medial-axis core (Ch. 4, 5)
#   wrap/        original and modified Wrap (Ch. 6)
#   geometry/    exact convex helpers and polygon unions
#   topology/    simplicial complexes and their invariants (its own library, below this one)
# A room's internal/ holds what no other room includes.
add_subdirectory(topology)
add_library(flowcert_algorithms
  delaunay/delaunay_complex.cpp
  delaunay/delaunay_complex_build.cpp
  analysis/site_analysis.cpp
  critical/critical_points.cpp
  critical/critical_points_2.cpp
  critical/critical_points_3.cpp
  flow/flow.cpp
  manifolds/stable_manifold_2.cpp
  manifolds/unstable_manifold_2.cpp
  manifolds/stable_manifold_3.cpp
  manifolds/stable_manifold_stream_3.cpp
  manifolds/unstable_manifold_3.cpp
  manifolds/unstable_weighted_3.cpp
  complex/flow_complex_2.cpp
  complex/flow_complex_3.cpp
  complex/saddle_poset_3.cpp
  complex/unstable_flow_complex.cpp
  reconstruct/medial_separation.cpp
  reconstruct/reconstruct.cpp
  reconstruct/medial_core.cpp
  wrap/wrap_flow.cpp
  wrap/wrap_flow_trace.cpp
  wrap/wrap_unstable.cpp
  wrap/wrap_unstable_union_betti.cpp
  wrap/wrap.cpp
  geometry/exact_convex.cpp
  geometry/triangle_union.cpp
)
flowcert_layer_headers(flowcert_algorithms algorithms)
target_link_libraries(flowcert_algorithms PUBLIC flowcert_kernel flowcert_topology Threads::Threads)
