// Structural invariants of a mesh read by the topology front end (fuzz_mesh, fuzz_homology).
#pragma once

#include "flowcert/io/mesh_io.h"

namespace flowcert::fuzz {

/// Aborts unless the complex is closed under faces (checked when it has ≤ `closure_limit`
/// simplices), its simplices have sorted in-range vertices, and the read counts are consistent.
void check_mesh(const topology::MeshReadResult& mesh, std::size_t closure_limit);

/// The format chosen by a byte (off, ply, json).
topology::MeshFormat mesh_format_from(std::uint8_t byte);

}  // namespace flowcert::fuzz
