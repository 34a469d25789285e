# Benchmarks: each prints a ratio against a baseline measured in the same run. Not run by ctest.
add_executable(bench_critical bench_critical.cpp)
target_link_libraries(bench_critical PRIVATE flowcert_algorithms)
add_executable(bench_homology bench_homology.cpp)
target_link_libraries(bench_homology PRIVATE flowcert_algorithms)
add_executable(bench_surfaces bench_surfaces.cpp)
target_link_libraries(bench_surfaces PRIVATE flowcert_proofs)
add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE flowcert_algorithms)
