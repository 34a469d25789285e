# flowcert_io: reading and writing points and meshes, and InputError, the one bad-input error.
add_library(flowcert_io
  point_io.cpp
  mesh_io.cpp
  decimal.cpp
)
flowcert_layer_headers(flowcert_io io)
target_link_libraries(flowcert_io PUBLIC flowcert_kernel flowcert_topology PRIVATE nlohmann_json::nlohmann_json)
