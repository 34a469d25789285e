# Fuzz targets (issue 8). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and is built
#  - as the libFuzzer binary fuzz_<name> when FLOWCERT_FUZZ=ON (clang; `fuzz/run <name> SECONDS`);
#  - as the plain program fuzz_<name>_replay (replay_main.cpp, any compiler) when
#    FLOWCERT_BUILD_TESTS=ON, which ctest runs on fuzz/corpus/<name> and fuzz/regressions/<name>.
set(FLOWCERT_FUZZ_TARGETS points mesh homology kernel critical_2d critical_3d flow stable stable_3d unstable
    certify reconstruct wrap theorem_check)

# Generators and invariant checks shared by the targets (brute_force.h lives in tests/support).
add_library(flowcert_fuzz_support STATIC
  degenerate_sites.cpp
  critical_invariants.cpp
  mesh_invariants.cpp
)
target_link_libraries(flowcert_fuzz_support PUBLIC flowcert_algorithms flowcert_surfaces flowcert_io)
target_include_directories(flowcert_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
# The targets that run the commands' own code paths (apps/complex_run.h) and the check registry.
add_library(flowcert_fuzz_apps_support STATIC complex_round_trip.cpp)
target_link_libraries(flowcert_fuzz_apps_support PUBLIC flowcert_fuzz_support flowcert_apps)
set(fuzz_apps_targets reconstruct wrap theorem_check)

foreach(name IN LISTS FLOWCERT_FUZZ_TARGETS)
  set(support flowcert_fuzz_support)
  if(name IN_LIST fuzz_apps_targets)
    set(support flowcert_fuzz_apps_support)
  endif()
  if(FLOWCERT_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${support})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  if(FLOWCERT_BUILD_TESTS)
    add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${support})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${inputs})
  endif()
endforeach()
