# ctest guard: catch_discover_tests splits a test name at ';' (a CMake list separator), and the two
# halves match no test, so ctest would report such a test as passed without running it.
# Usage: cmake -DTESTS=<flowcert_tests> -P check_test_names.cmake
execute_process(COMMAND "${TESTS}" --list-test-names-only OUTPUT_VARIABLE names RESULT_VARIABLE status)
string(FIND "${names}" ";" semicolon)
if(NOT semicolon EQUAL -1)
  string(SUBSTRING "${names}" ${semicolon} 80 near)
  message(FATAL_ERROR "a Catch test name contains ';' (ctest would never run it), near: ${near}")
endif()
string(LENGTH "${names}" length)
if(length LESS 1000)
  message(FATAL_ERROR "flowcert_tests --list-test-names-only printed too little (status ${status})")
endif()
