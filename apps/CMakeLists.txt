# flowcert_apps: the subcommands (a library so tests can drive them); `flowcert`: the program.
add_library(flowcert_apps
  output.cpp
  progress.cpp
  sample_input.cpp
  svg_canvas.cpp
  critical_report.cpp
  critical_command.cpp
  prove_command.cpp
  homology_report.cpp
  homology_command.cpp
  flow_report.cpp
  flow_command.cpp
  stable_command.cpp
  flow_complex_command.cpp
  unstable_3_command.cpp
  surface_commands.cpp
  check_command.cpp
  figures.cpp
  figure_command.cpp
  report_html.cpp
  report_grid.cpp
  report_command.cpp
  check_document.cpp
  shard_merge.cpp
  merge_command.cpp
  complex_output.cpp
  reconstruct_command.cpp
  diagnose_command.cpp
  wrap_command.cpp
)
# the version the program and its reports print
target_compile_definitions(flowcert_apps PUBLIC FLOWCERT_VERSION="${PROJECT_VERSION}")
flowcert_layer_headers(flowcert_apps apps)
target_link_libraries(flowcert_apps PUBLIC flowcert_checks flowcert_claims flowcert_io nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(flowcert main.cpp)
target_link_libraries(flowcert PRIVATE flowcert_apps)
