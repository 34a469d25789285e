# flowcert_checks: the theorem checks, one file per thesis statement in the chapter folders
# ch2/ ... ch6/; the shared measuring machinery (SampleContext, verdicts, suites, the Chapter 4-6
# helpers) at this folder's root. The registry's table is generated from the chapter folders
# (cmake/check_table.cmake): a new check is its file and nothing else.
file(GLOB statement_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ch[0-9]/*.cpp)
list(SORT statement_sources)
set(check_table ${CMAKE_CURRENT_BINARY_DIR}/check_table.cpp)
add_custom_command(OUTPUT ${check_table}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${check_table}" "-DSOURCES=${statement_sources}"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_table.cmake
  DEPENDS ${statement_sources} ${PROJECT_SOURCE_DIR}/cmake/check_table.cmake
  COMMENT "Generating the table of theorem checks" VERBATIM)
add_library(flowcert_checks
  verdict.cpp
  sample_context.cpp
  registry.cpp
  suite.cpp
  shards.cpp
  inflow_sweep.cpp
  bound_sweep.cpp
  pole_classifier.cpp
  separate.cpp
  sampling_diagnosis.cpp
  oriented_separation.cpp
  cone_envelope.cpp
  reconstruction_guarantees.cpp
  wrap_common.cpp
  ${statement_sources}
  ${check_table}
)
flowcert_layer_headers(flowcert_checks proofs/checks)
target_link_libraries(flowcert_checks PUBLIC flowcert_algorithms flowcert_surfaces flowcert_claims flowcert_io)
