// Writing a simplicial complex with exact vertex positions (Reconstruct's Σ̃ and S̃, the core) by
// the extension of the output path:
//   .json  {"vertices": [[exact rational strings]], "simplices": [[ids]]} — the format
//          `flowcert homology` reads, so every output can be re-checked independently;
//   .off   triangles (and, for a complex without triangles, its edges as 2-gons), z = 0 in 2D;
//   .ply   vertices, triangles as faces, edges outside triangles as PLY `edge` elements;
//   .svg   planar complexes only: triangles filled, edges drawn, vertices dotted.
// Written all-or-nothing (apps/output.h). An unknown extension is an InputError.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <string>

namespace flowcert::app {

/// InputError unless `path` ends in one of the extensions above (`what` names the option).
void require_complex_extension(const std::string& path, const std::string& what);

void write_complex(const std::string& path, const topology::SimplicialComplex& complex, const std::string& title);

}  // namespace flowcert::app
