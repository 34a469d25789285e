# flowcert_kernel: number types, exact + filtered predicates and constructions, and certified
# enclosures (certified/: MPFI intervals, forward-mode autodiff on them, certified logarithms).
add_library(flowcert_kernel
  arithmetic.cpp
  point_set.cpp
  power_kernel.cpp
  filtered_geometry_3.cpp
  nearest_point_index.cpp
  certified/certified_log.cpp
  certified/interval.cpp
)
flowcert_layer_headers(flowcert_kernel kernel)
target_link_libraries(flowcert_kernel PUBLIC flowcert_settings CGAL::CGAL
  ${FLOWCERT_MPFI_LIBRARY} ${FLOWCERT_GMPXX_LIBRARY} ${FLOWCERT_MPFR_LIBRARY} ${FLOWCERT_GMP_LIBRARY})
