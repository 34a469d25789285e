cmake_minimum_required(VERSION 3.16)
project(FlowCert VERSION 0.1.0 LANGUAGES CXX)

# ---- options (all prefixed FLOWCERT_, printed below) ------------------------------------------
set(FLOWCERT_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")
option(FLOWCERT_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FLOWCERT_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(FLOWCERT_USE_CCACHE "Use ccache when it is installed" ON)
option(FLOWCERT_WERROR "Treat warnings as errors" OFF)
option(FLOWCERT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments everything with ASan+UBSan)" OFF)
set(FLOWCERT_FUZZ_SANITIZERS "address,undefined" CACHE STRING
    "Sanitizers of the FLOWCERT_FUZZ build (fuzz/run's campaigns use \"undefined\": see fuzz/README.md)")

# The Python module (python/) needs pybind11 and a Python 3 with its headers; Debian's interpreter
# (the one with python3-numpy) is preferred over any other python3 on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the flowcert module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python3 found above
  find_package(pybind11 CONFIG QUIET)
endif()
if(FLOWCERT_SANITIZE OR FLOWCERT_FUZZ)
  # an instrumented module loads only into an interpreter started with the sanitizer runtime
  set(FLOWCERT_PYTHON_DEFAULT OFF)
  set(FLOWCERT_PYTHON_NOTE " (off by default with sanitizers)")
elseif(Python3_FOUND AND pybind11_FOUND)
  set(FLOWCERT_PYTHON_DEFAULT ON)
else()
  set(FLOWCERT_PYTHON_DEFAULT OFF)
  set(FLOWCERT_PYTHON_NOTE " (pybind11 or the Python 3 headers not found)")
endif()
option(FLOWCERT_PYTHON "Build the flowcert Python module (python/; needs pybind11, Python 3 headers)" ${FLOWCERT_PYTHON_DEFAULT})
if(FLOWCERT_PYTHON)
  set(FLOWCERT_PYTHON_NOTE " (Python ${Python3_VERSION}: ${Python3_EXECUTABLE}; libraries position independent)")
elseif(FLOWCERT_PYTHON_DEFAULT)
  set(FLOWCERT_PYTHON_NOTE "")
endif()
if(FLOWCERT_PYTHON AND NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "FLOWCERT_PYTHON=ON needs Python 3 (Interpreter, Development.Module) and pybind11 "
                      "(scripts/install-deps.sh installs python3-dev and pybind11-dev)")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

message(STATUS "FlowCert options:")
message(STATUS "  CMAKE_BUILD_TYPE      = ${CMAKE_BUILD_TYPE}")
message(STATUS "  FLOWCERT_SANITIZE     = '${FLOWCERT_SANITIZE}'")
message(STATUS "  FLOWCERT_BUILD_TESTS  = ${FLOWCERT_BUILD_TESTS}")
message(STATUS "  FLOWCERT_BUILD_BENCH  = ${FLOWCERT_BUILD_BENCH}")
message(STATUS "  FLOWCERT_USE_CCACHE   = ${FLOWCERT_USE_CCACHE}")
message(STATUS "  FLOWCERT_WERROR       = ${FLOWCERT_WERROR}")
message(STATUS "  FLOWCERT_FUZZ         = ${FLOWCERT_FUZZ}")
message(STATUS "  FLOWCERT_PYTHON       = ${FLOWCERT_PYTHON}${FLOWCERT_PYTHON_NOTE}")

if(FLOWCERT_USE_CCACHE)
  find_program(FLOWCERT_CCACHE ccache)
  if(FLOWCERT_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${FLOWCERT_CCACHE}")
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ---- dependencies: Debian packages only (scripts/install-deps.sh) -----------------------------
find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_library(FLOWCERT_MPFI_LIBRARY mpfi REQUIRED)
find_library(FLOWCERT_MPFR_LIBRARY mpfr REQUIRED)
find_library(FLOWCERT_GMPXX_LIBRARY gmpxx REQUIRED)
find_library(FLOWCERT_GMP_LIBRARY gmp REQUIRED)

# Common compile settings, attached to every FlowCert target (no global add_definitions).
add_library(flowcert_settings INTERFACE)
target_compile_options(flowcert_settings INTERFACE -Wall -Wextra
  $<$<BOOL:${FLOWCERT_WERROR}>:-Werror>)
# CGAL's interval filters need the FPU to honour rounding modes.
target_compile_options(flowcert_settings INTERFACE -frounding-math)
# The layers, bottom up: kernel <- topology <- io, algorithms <- surfaces, claims <- checks <- apps.
# Each library sees the headers of its own layer and the layers it links, and nothing above: its
# include root (flowcert_layer_headers) holds only flowcert/<its folder>, so an upward include
# (say "flowcert/proofs/..." from algorithms/) fails to compile. Installed, all headers sit under
# include/flowcert/ and the same #include lines work.
include(GNUInstallDirs)
function(flowcert_layer_headers target)
  set(root ${PROJECT_BINARY_DIR}/layers/${target})
  foreach(folder IN LISTS ARGN)
    get_filename_component(parent ${root}/flowcert/${folder} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${root}/flowcert/${folder})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/flowcert/${folder} SYMBOLIC)
    endif()
    # public headers only: internal/ (a room's own) and testing/ (test seams) are not installed
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flowcert/${folder}
            FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE PATTERN "testing" EXCLUDE)
  endforeach()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()
if(FLOWCERT_SANITIZE)
  target_compile_options(flowcert_settings INTERFACE -fsanitize=${FLOWCERT_SANITIZE}
    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(flowcert_settings INTERFACE -fsanitize=${FLOWCERT_SANITIZE})
endif()

if(FLOWCERT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLOWCERT_FUZZ=ON needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif()
  # Coverage feedback and sanitizers for the libraries under test too, not only the harnesses.
  # Optimised (-O2) but with assertions (no NDEBUG, so CGAL's and ours stay on) and debug info:
  # unoptimised GMP-heavy code under ASan ran at 9-23 executions per second.
  target_compile_options(flowcert_settings INTERFACE -fsanitize=fuzzer-no-link,${FLOWCERT_FUZZ_SANITIZERS}
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O2 -g)
  target_link_options(flowcert_settings INTERFACE -fsanitize=${FLOWCERT_FUZZ_SANITIZERS})
endif()

add_subdirectory(kernel)
add_subdirectory(algorithms)
add_subdirectory(io)
add_subdirectory(proofs)
add_subdirectory(apps)
include(cmake/install.cmake)

if(FLOWCERT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOWCERT_PYTHON)
  add_subdirectory(python)
endif()
if(FLOWCERT_BUILD_TESTS OR FLOWCERT_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FLOWCERT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
