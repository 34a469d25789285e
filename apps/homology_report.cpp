#include "flowcert/apps/homology_report.h"

namespace flowcert::app {

namespace {

using topology::TopologySummary;

std::string field_name(int prime) { return "Z" + std::to_string(prime); }

// Dimensions in which the Betti numbers of some two fields differ.
std::vector<int> differing_dimensions(const TopologySummary& s) {
  std::vector<int> dims;
  for (int k = 0; k <= s.dimension; ++k)
    for (const auto& field : s.betti)
      if (field.values[static_cast<std::size_t>(k)] != s.betti.front().values[static_cast<std::size_t>(k)]) {
        dims.push_back(k);
        break;
      }
  return dims;
}

std::vector<std::size_t> file_indices(const std::vector<topology::VertexId>& vertices,
                                      const topology::MeshReadResult& mesh) {
  std::vector<std::size_t> out;
  for (topology::VertexId v : vertices) out.push_back(mesh.vertex_source[v.value()]);
  return out;
}

template <class T>
std::string joined(const std::vector<T>& values, const char* separator) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? separator : "") + std::to_string(values[i]);
  return s;
}

}  // namespace

nlohmann::json homology_to_json(const TopologySummary& s, const topology::MeshReadResult& mesh,
                                const std::string& input_name) {
  nlohmann::json doc;
  doc["input"] = input_name;
  doc["format"] = topology::to_string(mesh.format);
  doc["input_vertices"] = mesh.file_vertices;
  doc["input_faces"] = mesh.file_faces;
  doc["duplicate_vertices_merged"] = mesh.duplicate_vertices_merged;
  doc["duplicate_faces_merged"] = mesh.duplicate_faces_merged;
  doc["polygons_fan_triangulated"] = mesh.polygons_fanned;
  doc["dimension"] = s.dimension;
  doc["f_vector"] = s.f_vector;
  doc["euler_characteristic"] = s.euler_characteristic;
  nlohmann::json betti = nlohmann::json::object();
  for (const auto& field : s.betti) betti[field_name(field.prime)] = field.values;
  doc["betti"] = betti;
  doc["betti_differ_in_dimensions"] = differing_dimensions(s);
  doc["components"] = s.components;
  if (!s.surface) return doc;
  const topology::SurfaceTopology& surface = *s.surface;
  doc["is_manifold"] = surface.is_manifold;
  doc["is_closed"] = surface.is_closed;
  doc["boundary_edges"] = surface.boundary_edges;
  auto optional = [](const auto& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); };
  doc["orientable"] = optional(surface.orientable);
  doc["genus"] = optional(surface.genus);
  doc["crosscaps"] = optional(surface.crosscaps);
  if (surface.is_manifold) {
    doc["boundary_components"] = surface.boundary_components;
    nlohmann::json components = nlohmann::json::array();
    for (const auto& c : surface.components) {
      nlohmann::json item{{"vertices", c.vertices},
                          {"edges", c.edges},
                          {"triangles", c.triangles},
                          {"euler_characteristic", c.euler_characteristic},
                          {"orientable", c.orientable},
                          {"boundary_components", c.boundary_components}};
      item[c.orientable ? "genus" : "crosscaps"] = c.genus;
      components.push_back(item);
    }
    doc["surface_components"] = components;
  }
  if (surface.witness)
    doc["non_manifold_witness"] = {{"reason", surface.witness->reason},
                                   {"vertices", file_indices(surface.witness->simplex, mesh)}};
  return doc;
}

void print_homology_summary(std::ostream& out, const TopologySummary& s, const topology::MeshReadResult& mesh,
                            const std::string& input_name) {
  out << "flowcert homology: " << input_name << "\n";
  out << "  " << topology::to_string(mesh.format) << ": " << mesh.file_vertices << " vertices, " << mesh.file_faces
      << (mesh.format == topology::MeshFormat::Json ? " simplices" : " faces") << ", coordinates read exactly\n";
  if (mesh.duplicate_vertices_merged > 0)
    out << "  merged " << mesh.duplicate_vertices_merged << " vertices with exactly equal coordinates\n";
  if (mesh.polygons_fanned > 0)
    out << "  " << mesh.polygons_fanned << " polygons with more than 3 vertices triangulated by a fan from their first vertex\n";
  if (mesh.duplicate_faces_merged > 0)
    out << "  WARNING: " << mesh.duplicate_faces_merged << " faces repeat the vertex set of an earlier face; counted once\n";
  out << "  complex: dimension " << s.dimension << ", f-vector (" << joined(s.f_vector, ", ") << ")\n";
  out << "  Euler characteristic: " << s.euler_characteristic << "\n";
  out << "  connected components: " << s.components << "\n";
  for (const auto& field : s.betti) out << "  Betti numbers over Z/" << field.prime << ": " << joined(field.values, " ") << "\n";
  const std::vector<int> differ = differing_dimensions(s);
  if (!differ.empty())
    out << "  the fields' Betti numbers differ in dimension(s) " << joined(differ, ", ")
        << ": the integral homology has torsion\n";
  if (!s.surface) return;
  const topology::SurfaceTopology& surface = *s.surface;
  if (!surface.is_manifold) {
    out << "  surface: NOT a 2-manifold: " << surface.witness->reason << " at {"
        << joined(file_indices(surface.witness->simplex, mesh), ",") << "} (file vertex indices); "
        << surface.boundary_edges << " edges in exactly one triangle\n";
    return;
  }
  out << "  surface: 2-manifold, " << (surface.is_closed ? "closed" : "with boundary") << ", "
      << (*surface.orientable ? "orientable" : "non-orientable");
  if (!surface.is_closed)
    out << ", " << surface.boundary_edges << " boundary edges in " << surface.boundary_components << " boundary circle(s)";
  out << "\n";
  if (surface.genus) out << "  genus: " << *surface.genus << "\n";
  if (surface.crosscaps) out << "  crosscap number (non-orientable genus): " << *surface.crosscaps << "\n";
  if (surface.components.size() > 1) {
    out << "  per component:\n";
    const std::size_t shown = std::min<std::size_t>(surface.components.size(), 20);
    for (std::size_t i = 0; i < shown; ++i) {
      const auto& c = surface.components[i];
      out << "    #" << i << ": chi " << c.euler_characteristic << ", " << c.boundary_components << " boundary circle(s), "
          << (c.orientable ? "orientable, genus " : "non-orientable, crosscaps ") << c.genus << "\n";
    }
    if (surface.components.size() > shown) out << "    ... " << surface.components.size() - shown << " more\n";
  }
}

}  // namespace flowcert::app
