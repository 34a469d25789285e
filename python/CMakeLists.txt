# The `flowcert` Python package (FLOWCERT_PYTHON): the _flowcert extension module and the pure-
# Python part, assembled in <build>/python/flowcert so that PYTHONPATH=<build>/python imports it.
# `pip install ./python` (python/setup.py) runs this build and installs the same two parts.
set(FLOWCERT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/flowcert)

# The module links the libraries into a shared object, so they are compiled position independent
# (their thread_local variables rule out anything else). -fno-semantic-interposition: -fPIC alone
# would let any global function be interposed and so block inlining; FlowCert interposes nothing.
# The programs (flowcert, tests, benchmarks) keep their flags.
foreach(library flowcert_kernel flowcert_topology flowcert_io flowcert_algorithms flowcert_surfaces
                flowcert_claims flowcert_checks flowcert_apps)
  set_property(TARGET ${library} PROPERTY POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

pybind11_add_module(flowcert_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/points.cpp
  src/critical.cpp
  src/checks.cpp
  src/complexes.cpp
)
target_link_libraries(flowcert_python PRIVATE flowcert_apps flowcert_settings)
# The libraries are linked statically: keep their symbols out of the module's dynamic table.
target_link_options(flowcert_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(flowcert_python PROPERTIES
  OUTPUT_NAME _flowcert
  LIBRARY_OUTPUT_DIRECTORY ${FLOWCERT_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied beside the module (re-copied when it changes: configure_file
# makes it a configure dependency).
file(GLOB FLOWCERT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flowcert/*.py)
foreach(source IN LISTS FLOWCERT_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${FLOWCERT_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

if(FLOWCERT_BUILD_TESTS)
  # pytest, run by ctest: the tests compare with the CLI's JSON, so they need the program too.
  file(GLOB FLOWCERT_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS FLOWCERT_PYTHON_TESTS)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FLOWCERT_CLI=$<TARGET_FILE:flowcert>;FLOWCERT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      TIMEOUT 120 LABELS python)
  endforeach()
endif()

if(FLOWCERT_BUILD_TESTS)
  # The notebook-style example runs as a test too (it skips its plot without matplotlib).
  add_test(NAME python.example_critical_points
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/critical_points.py)
  set_tests_properties(python.example_critical_points PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg"
    PASS_REGULAR_EXPRESSION "Morse relation holds: True" TIMEOUT 60 LABELS python)
endif()
