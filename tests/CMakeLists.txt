find_package(Catch2 2.13 REQUIRED)
include(Catch)
add_executable(flowcert_tests
  main.cpp
  kernel/test_arithmetic.cpp
)
target_link_libraries(flowcert_tests PRIVATE flowcert_apps Catch2::Catch2)
catch_discover_tests(flowcert_tests)
