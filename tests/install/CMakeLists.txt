# The installed package, used as a consumer would: install this build into a prefix, then
# configure, build and run examples/consumer against it with find_package(FlowCert).
set(prefix ${CMAKE_BINARY_DIR}/test-install)
add_test(NAME install_to_prefix
         COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
set_tests_properties(install_to_prefix PROPERTIES FIXTURES_SETUP flowcert_installed)
add_test(NAME example_consumer_builds_against_install
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${PROJECT_SOURCE_DIR}/examples/consumer ${CMAKE_BINARY_DIR}/example-consumer
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 --test-command critical_and_check ${PROJECT_SOURCE_DIR}/examples/consumer/points.xy 0.2)
set_tests_properties(example_consumer_builds_against_install PROPERTIES
  FIXTURES_REQUIRED flowcert_installed
  PASS_REGULAR_EXPRESSION "critical points by index: [0-9 ]+.*thm-3.3 on .*: holds")
