# flowcert_proofs: surfaces, theorem checks and certified claims (issues [surfaces], [claims],
# [ch3-checks]). It has no sources yet; the target exists so the layout is one library per folder.
add_library(flowcert_proofs INTERFACE)
target_link_libraries(flowcert_proofs INTERFACE flowcert_algorithms)
