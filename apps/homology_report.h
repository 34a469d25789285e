// Presentation of the topology of a complex: human summary and JSON document of
// `flowcert homology` (keys documented in docs/cli-homology.md).
#pragma once

#include "flowcert/io/mesh_io.h"
#include "flowcert/algorithms/topology/topology_summary.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace flowcert::app {

/// The JSON document of `flowcert homology --json`. Vertex ids in witnesses are the file's
/// vertex indices (`mesh.vertex_source`).
nlohmann::json homology_to_json(const topology::TopologySummary& summary, const topology::MeshReadResult& mesh,
                                const std::string& input_name);

void print_homology_summary(std::ostream& out, const topology::TopologySummary& summary,
                            const topology::MeshReadResult& mesh, const std::string& input_name);

}  // namespace flowcert::app
