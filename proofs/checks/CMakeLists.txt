# flowcert_checks: the theorem-check registry (issue [ch3-checks]); one file per statement.
add_library(flowcert_checks
  verdict.cpp
  sample_context.cpp
  registry.cpp
  suite.cpp
  bound_sweep.cpp
  lem_3_1_infinite_medial_ball.cpp
  lem_3_2_sample_region.cpp
  thm_3_3_separation.cpp
  cor_3_4_separation.cpp
  lem_3_5_voronoi_normal.cpp
  cor_3_6_pole_normal.cpp
  lem_3_7_pole_ball.cpp
  lem_3_8_surface_critical_distance.cpp
  cor_3_9_surface_angles.cpp
  lem_3_10_medial_distance.cpp
  cor_3_11_medial_angles.cpp
  thm_3_12_classification.cpp
  lem_3_16_boundary_angle.cpp
  lem_3_17_flow_tight.cpp
  pole_classifier.cpp
)
target_link_libraries(flowcert_checks PUBLIC flowcert_proofs)
