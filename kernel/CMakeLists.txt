# flowcert_kernel: number types, exact + filtered predicates and constructions.
add_library(flowcert_kernel
  arithmetic.cpp
  point_set.cpp
  power_kernel.cpp
  point_io.cpp
  filtered_geometry_3.cpp
  certified_log.cpp
)
target_link_libraries(flowcert_kernel PUBLIC flowcert_settings CGAL::CGAL
  ${FLOWCERT_GMPXX_LIBRARY} ${FLOWCERT_MPFR_LIBRARY} ${FLOWCERT_GMP_LIBRARY})
