# Benchmarks: each prints a ratio against a baseline measured in the same run. Not run by ctest.
add_executable(bench_critical bench_critical.cpp)
target_link_libraries(bench_critical PRIVATE flowcert_algorithms)
