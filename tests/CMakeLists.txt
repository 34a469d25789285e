find_package(Catch2 2.13 REQUIRED)
# the figure and report tests parse SVG/HTML with libxml2 and read Chromium screenshots with libpng
find_package(LibXml2 REQUIRED)
find_package(PNG REQUIRED)
include(Catch)
add_executable(flowcert_tests
  main.cpp
  kernel/test_arithmetic.cpp
  kernel/test_power_kernel.cpp
  io/test_point_io.cpp
  io/test_decimal.cpp
  kernel/test_nearest_double.cpp
  kernel/test_filtered_geometry_3.cpp
  algorithms/critical/test_critical_points.cpp
  algorithms/flow/test_flow.cpp
  algorithms/geometry/test_triangle_union.cpp
  algorithms/wrap/test_wrap.cpp
  algorithms/wrap/test_wrap_surfaces.cpp
  proofs/checks/test_wrap_chapter6_checks.cpp
  apps/test_wrap_cli.cpp
  algorithms/manifolds/test_stable_manifold_2.cpp
  algorithms/manifolds/test_unstable_manifold_2.cpp
  algorithms/complex/test_flow_complex_2.cpp
  algorithms/reconstruct/test_reconstruct.cpp
  algorithms/manifolds/test_stable_manifold_3.cpp
  algorithms/complex/test_flow_complex_3.cpp
  algorithms/manifolds/test_unstable_manifold_3.cpp
  algorithms/manifolds/test_unstable_weighted_3.cpp
  algorithms/reconstruct/test_medial_core_3.cpp
  apps/test_cli.cpp
  apps/test_hostile_usage.cpp
  apps/test_flow_complex_command.cpp
  apps/test_reconstruct_command.cpp
  apps/test_diagnose_command.cpp
  proofs/checks/test_sampling_diagnosis.cpp
  kernel/certified/test_interval.cpp
  proofs/claims/test_prover.cpp
  proofs/claims/test_thesis_claims.cpp
  proofs/test_thesis_citations.cpp
  algorithms/topology/standard_complexes.cpp
  algorithms/topology/integer_homology.cpp
  algorithms/topology/test_surfaces.cpp
  algorithms/topology/test_complexes.cpp
  algorithms/topology/test_integer_homology.cpp
  io/test_mesh_io.cpp
  algorithms/topology/test_convex_nerve_2.cpp
  apps/test_homology_command.cpp
  proofs/surfaces/test_ground_truth.cpp
  proofs/surfaces/test_sampling.cpp
  proofs/surfaces/test_exact_samples.cpp
  apps/test_surface_commands.cpp
  proofs/checks/test_checks.cpp
  proofs/checks/test_exact_sample_checks.cpp
  proofs/checks/test_flow_complex_checks.cpp
  proofs/checks/test_chapter45_checks.cpp
  proofs/checks/test_cone_envelope_checks.cpp
  proofs/checks/test_reconstruction_checks.cpp
  proofs/checks/test_stable_3_checks.cpp
  proofs/checks/test_unstable_checks.cpp
  apps/test_check_command.cpp
  apps/test_figure_command.cpp
  apps/test_report_command.cpp
  apps/test_merge_command.cpp
  proofs/checks/test_shards.cpp
)
target_include_directories(flowcert_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(flowcert_tests PRIVATE flowcert_apps Catch2::Catch2 LibXml2::LibXml2 PNG::PNG)
# The CLI tests run the real program; the homology tests also read the small meshes in data/.
target_compile_definitions(flowcert_tests PRIVATE FLOWCERT_BINARY="$<TARGET_FILE:flowcert>"
  FLOWCERT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The citation test reads the thesis beside the checkout (it is not part of the repository).
set_property(SOURCE proofs/test_thesis_citations.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FLOWCERT_THESIS_PATH="${PROJECT_SOURCE_DIR}/../shared/thesis/thesis.txt")
add_dependencies(flowcert_tests flowcert)
catch_discover_tests(flowcert_tests)
# Hidden [chromium] test: a headless Chromium renders the HTML report; skipped without chromium.
add_test(NAME report_chromium_render COMMAND flowcert_tests "[chromium]")
set_tests_properties(report_chromium_render PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: chromium")
# Hidden [thesis-citations] tests: the cited thesis lines hold the statements; skipped without
# ../shared/thesis/thesis.txt.
add_test(NAME thesis_citations COMMAND flowcert_tests "[thesis-citations]")
set_tests_properties(thesis_citations PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: thesis.txt not found")
# A test name with ';' is split by catch_discover_tests and silently never run: fail instead.
add_test(NAME test_names_are_ctest_safe
         COMMAND ${CMAKE_COMMAND} -DTESTS=$<TARGET_FILE:flowcert_tests> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)
add_subdirectory(install)
