# The proofs floor, three libraries:
#   flowcert_surfaces  analytic surfaces with certified ground truth, their certified samplers and
#                      the random source of the samplers; depends on kernel/ and io/ only, so the
#                      ground truth never depends on the algorithms it judges.
#   flowcert_claims    the certified numeric claims of the thesis (MPFI/MPFR only: compiles fast).
#   flowcert_checks    the theorem checks (checks/, one file per statement in chapter folders).
add_library(flowcert_surfaces
  surfaces/random_samples.cpp
  surfaces/surface.cpp
  surfaces/torus.cpp
  surfaces/ellipsoid.cpp
  surfaces/segment_offset.cpp
  surfaces/torus_in_sphere.cpp
  surfaces/rational_fibres.cpp
  surfaces/epsilon_certificate.cpp
  surfaces/samplers.cpp
)
flowcert_layer_headers(flowcert_surfaces proofs/surfaces)
target_link_libraries(flowcert_surfaces PUBLIC flowcert_kernel flowcert_io nlohmann_json::nlohmann_json)

add_library(flowcert_claims
  claims/prover.cpp
  claims/thesis_claims.cpp
  claims/corrected_claims.cpp
)
flowcert_layer_headers(flowcert_claims proofs/claims)
target_link_libraries(flowcert_claims PUBLIC flowcert_kernel nlohmann_json::nlohmann_json)

add_subdirectory(checks)
