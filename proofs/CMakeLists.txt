# flowcert_proofs: surfaces, theorem checks and certified claims (issues [surfaces], [claims],
# [ch3-checks]). claims/ holds only MPFI/MPFR code (no triangulation headers): it compiles fast.
add_library(flowcert_proofs
  claims/interval.cpp
  claims/prover.cpp
  claims/thesis_claims.cpp
  surfaces/surface.cpp
  surfaces/torus.cpp
  surfaces/ellipsoid.cpp
  surfaces/segment_offset.cpp
  surfaces/torus_in_sphere.cpp
  surfaces/rational_fibres.cpp
  surfaces/epsilon_certificate.cpp
  surfaces/samplers.cpp
)
target_link_libraries(flowcert_proofs PUBLIC flowcert_algorithms nlohmann_json::nlohmann_json
  ${FLOWCERT_MPFI_LIBRARY} ${FLOWCERT_MPFR_LIBRARY})
add_subdirectory(checks)
