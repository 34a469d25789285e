#include "fuzz/mesh_invariants.h"

#include "fuzz/fuzz_check.h"

#include <algorithm>

namespace flowcert::fuzz {

topology::MeshFormat mesh_format_from(std::uint8_t byte) {
  static const topology::MeshFormat kFormats[] = {topology::MeshFormat::Off, topology::MeshFormat::Ply,
                                                  topology::MeshFormat::Json};
  return kFormats[byte % 3];
}

void check_mesh(const topology::MeshReadResult& mesh, std::size_t closure_limit) {
  const topology::SimplicialComplex& k = mesh.complex;
  const std::vector<std::size_t> f = k.f_vector();
  FUZZ_CHECK(f.size() == static_cast<std::size_t>(k.dimension() + 1), "one f_k per dimension");
  std::size_t total = 0;
  for (int d = 0; d <= k.dimension(); ++d) {
    FUZZ_CHECK(f[static_cast<std::size_t>(d)] == k.count(d), "f_k = count(k)");
    FUZZ_CHECK(k.count(d) > 0, "no empty dimension below the top");
    total += k.count(d);
  }
  FUZZ_CHECK(total == k.size(), "size() = Σ f_k");
  FUZZ_CHECK(mesh.vertex_source.size() == k.vertex_count(), "a file index per vertex");
  FUZZ_CHECK(k.vertex_count() + mesh.duplicate_vertices_merged <= mesh.file_vertices,
             "vertices = file vertices − merged duplicates (at most)");
  for (std::size_t v = 0; v < mesh.vertex_source.size(); ++v)
    FUZZ_CHECK(mesh.vertex_source[v] < mesh.file_vertices,
               "vertex sources index the file's vertices");
  if (k.has_positions())
    for (std::size_t v = 0; v < k.vertex_count(); ++v)
      FUZZ_CHECK(k.position(topology::VertexId(static_cast<std::uint32_t>(v))).size() ==
                     k.position(topology::VertexId(0)).size(),
                 "all positions have one dimension");
  if (k.size() > closure_limit) return;
  std::vector<topology::VertexId> face;
  for (int d = 1; d <= k.dimension(); ++d) {
    for (std::size_t i = 0; i < k.count(d); ++i) {
      const topology::SimplexView s = k.simplex(d, i);
      for (std::size_t j = 0; j < s.size(); ++j) {
        FUZZ_CHECK(s[j].value() < k.vertex_count(), "vertex ids in range");
        if (j > 0) FUZZ_CHECK(s[j - 1] < s[j], "vertices of a simplex increase");
      }
      if (i > 0) {
        const topology::SimplexView prev = k.simplex(d, i - 1);
        FUZZ_CHECK(std::lexicographical_compare(prev.begin(), prev.end(), s.begin(), s.end()),
                   "simplices of a dimension are sorted and distinct");
      }
      for (std::size_t drop = 0; drop < s.size(); ++drop) {
        face.clear();
        for (std::size_t j = 0; j < s.size(); ++j)
          if (j != drop) face.push_back(s[j]);
        FUZZ_CHECK(k.index_of(face.data(), face.size()) != topology::SimplicialComplex::npos,
                   "closed under faces");
      }
    }
  }
}

}  // namespace flowcert::fuzz
