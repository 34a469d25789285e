// Reading meshes and complexes into a SimplicialComplex, with every coordinate read exactly.
//
// Formats (chosen by file extension; see docs/cli-homology.md):
//   .off   OFF / COFF / NOFF / CNOFF, ASCII (colours and normals are skipped)
//   .ply   ASCII PLY (binary PLY is rejected); vertex x, y, z; face list vertex_indices
//   .json  {"vertices": [[x, y, ...], ...], "simplices": [[i, j, ...], ...]}
// Coordinates are the rationals their text denotes (decimal or p/q); vertices with exactly equal
// coordinates are merged. Faces with more than three vertices are triangulated by a fan from
// their first vertex (counted in `polygons_fanned`). Malformed input throws InputError naming
// the file and line (for JSON: the line of a syntax error, or the element path).
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace flowcert::topology {

enum class MeshFormat { Off, Ply, Json };

std::string to_string(MeshFormat format);  // "off" | "ply" | "json"

struct MeshReadResult {
  SimplicialComplex complex;
  MeshFormat format = MeshFormat::Off;
  std::size_t file_vertices = 0;  ///< vertices listed in the file
  std::size_t file_faces = 0;     ///< faces (OFF, PLY) or simplices (JSON) listed in the file
  std::size_t duplicate_vertices_merged = 0;  ///< file vertices equal to an earlier one, exactly
  std::size_t polygons_fanned = 0;            ///< faces with > 3 vertices, fan-triangulated
  std::size_t duplicate_faces_merged = 0;     ///< faces with the same vertex set as an earlier one
  /// For each vertex of the complex, the 0-based index in the file of its first occurrence.
  std::vector<std::size_t> vertex_source;
};

/// The format named by the extension of `path` (InputError for an unknown one).
MeshFormat mesh_format_of(const std::string& path);

/// Reads `path` (format from its extension). Throws InputError on malformed input.
MeshReadResult read_mesh(const std::string& path);
/// Same, from text in memory; `name` is used in messages.
MeshReadResult parse_mesh(const std::string& text, const std::string& name, MeshFormat format);

// ---- writing (OFF and PLY vertex sections) -------------------------------------------------------
// Every mesh FlowCert writes reads back through read_mesh: coordinates are the shortest decimals
// that read back to the same doubles, 1-dimensional parts are 2-vertex OFF faces or PLY `edge`
// elements (vertex1, vertex2), which the readers above accept.

/// Writes one "x y z" line per vertex (shortest round-trip decimals). With `require_distinct`,
/// throws InputError if two vertices have the same three doubles: read back they would merge and
/// change the topology, so `what` (the output's name) must be written as .json (exact rationals)
/// instead. (A display mesh that repeats a vertex per face on purpose passes false.) A vertex
/// with a coordinate beyond the double range is refused the same way.
void write_double_vertices(std::ostream& out, const std::vector<std::array<double, 3>>& vertices,
                           const std::string& what, bool require_distinct = true);
/// The vertices' nearest doubles (z = 0 for planar points).
std::vector<std::array<double, 3>> nearest_doubles(const std::vector<ExactPoint>& vertices);

}  // namespace flowcert::topology
