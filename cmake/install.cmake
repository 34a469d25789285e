# The installable library: `cmake --install build --prefix P` puts the libraries, the program and
# the public headers (include/flowcert/<layer>/..., no internal/ folders) under P, with the CMake
# package FlowCert, so that a consumer writes
#   find_package(FlowCert REQUIRED)
#   target_link_libraries(app PRIVATE FlowCert::checks)      # or FlowCert::algorithms, ...
# (examples/consumer, built against an installed tree by ctest: tests/install/).
include(CMakePackageConfigHelpers)
set(flowcert_libraries flowcert_settings flowcert_kernel flowcert_topology flowcert_io flowcert_algorithms
    flowcert_surfaces flowcert_claims flowcert_checks flowcert_apps)
foreach(library IN LISTS flowcert_libraries)
  string(REPLACE "flowcert_" "" short ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${flowcert_libraries} flowcert EXPORT FlowCertTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(FLOWCERT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FlowCert)
install(EXPORT FlowCertTargets NAMESPACE FlowCert:: DESTINATION ${FLOWCERT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlowCertConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FlowCertConfig.cmake INSTALL_DESTINATION ${FLOWCERT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlowCertConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FlowCertConfig.cmake ${PROJECT_BINARY_DIR}/FlowCertConfigVersion.cmake
  DESTINATION ${FLOWCERT_CMAKE_DIR})
