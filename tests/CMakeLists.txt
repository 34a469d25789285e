find_package(Catch2 2.13 REQUIRED)
include(Catch)
add_executable(flowcert_tests
  main.cpp
  kernel/test_arithmetic.cpp
  kernel/test_power_kernel.cpp
  kernel/test_point_io.cpp
  algorithms/test_critical_points.cpp
  apps/test_cli.cpp
  proofs/claims/test_interval.cpp
  proofs/claims/test_prover.cpp
  proofs/claims/test_thesis_claims.cpp
)
target_include_directories(flowcert_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flowcert_tests PRIVATE flowcert_apps Catch2::Catch2)
target_compile_definitions(flowcert_tests PRIVATE FLOWCERT_BINARY="$<TARGET_FILE:flowcert>")
add_dependencies(flowcert_tests flowcert)
catch_discover_tests(flowcert_tests)
