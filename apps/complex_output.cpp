#include "flowcert/apps/complex_output.h"

#include "flowcert/apps/output.h"
#include "flowcert/apps/svg_canvas.h"
#include "flowcert/io/mesh_io.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace flowcert::app {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The edges that are no side of a triangle (they carry the 1-dimensional parts).
std::vector<topology::SimplexView> free_edges(const topology::SimplicialComplex& k) {
  std::vector<bool> in_triangle(k.count(1), false);
  for (std::size_t t = 0; t < k.count(2); ++t) {
    const auto s = k.simplex(2, t);
    for (int skip = 0; skip < 3; ++skip) {
      topology::VertexId e[2];
      int n = 0;
      for (int i = 0; i < 3; ++i)
        if (i != skip) e[n++] = s[i];
      in_triangle[k.index_of(e, 2)] = true;
    }
  }
  std::vector<topology::SimplexView> out;
  for (std::size_t e = 0; e < k.count(1); ++e)
    if (!in_triangle[e]) out.push_back(k.simplex(1, e));
  return out;
}

/// The vertex lines (shortest round-trip doubles, z = 0 in the plane) and "3 i j k" triangle
/// lines that OFF and PLY share.
void write_vertices_and_triangles(std::ostream& out, const topology::SimplicialComplex& k, const std::string& title) {
  std::vector<ExactPoint> positions;
  for (std::size_t v = 0; v < k.vertex_count(); ++v)
    positions.push_back(k.position(topology::VertexId(static_cast<std::uint32_t>(v))));
  topology::write_double_vertices(out, topology::nearest_doubles(positions), title);
  for (std::size_t t = 0; t < k.count(2); ++t) {
    const auto s = k.simplex(2, t);
    out << "3 " << s[0].value() << " " << s[1].value() << " " << s[2].value() << "\n";
  }
}

void write_json(std::ostream& out, const topology::SimplicialComplex& k, const std::string& title) {
  nlohmann::json doc;
  doc["comment"] = title;
  doc["vertices"] = nlohmann::json::array();
  for (std::size_t v = 0; v < k.vertex_count(); ++v) {
    nlohmann::json p = nlohmann::json::array();
    for (const Rational& x : k.position(topology::VertexId(static_cast<std::uint32_t>(v)))) p.push_back(to_exact_string(x));
    doc["vertices"].push_back(p);
  }
  // Maximal simplices are enough (the reader takes the closure); listing all is simpler and exact.
  doc["simplices"] = nlohmann::json::array();
  for (int d = 0; d <= k.dimension(); ++d)
    for (std::size_t i = 0; i < k.count(d); ++i) {
      nlohmann::json s = nlohmann::json::array();
      for (topology::VertexId v : k.simplex(d, i)) s.push_back(v.value());
      doc["simplices"].push_back(s);
    }
  out << doc.dump(1) << "\n";
}

// The edges that are no side of a triangle are 2-vertex faces (the 1-dimensional parts).
void write_off(std::ostream& out, const topology::SimplicialComplex& k, const std::string& title) {
  const auto edges = free_edges(k);
  out << "OFF\n" << k.vertex_count() << " " << k.count(2) + edges.size() << " 0\n";
  write_vertices_and_triangles(out, k, title);
  for (const auto& e : edges) out << "2 " << e[0].value() << " " << e[1].value() << "\n";
}

void write_ply(std::ostream& out, const topology::SimplicialComplex& k, const std::string& title) {
  const auto edges = free_edges(k);
  out << "ply\nformat ascii 1.0\ncomment " << title << " (exact coordinates: write .json)\n"
      << "element vertex " << k.vertex_count() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << k.count(2) << "\nproperty list uchar int vertex_indices\n"
      << "element edge " << edges.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  write_vertices_and_triangles(out, k, title);
  for (const auto& e : edges) out << e[0].value() << " " << e[1].value() << "\n";
}

void write_svg(std::ostream& out, const topology::SimplicialComplex& k, const std::string& title) {
  Frame frame;
  for (std::size_t v = 0; v < k.vertex_count(); ++v) {
    const ExactPoint& p = k.position(topology::VertexId(static_cast<std::uint32_t>(v)));
    frame.include(nearest_double(p[0]), nearest_double(p[1]));
  }
  if (frame.empty()) frame.include(0, 0);
  SvgCanvas canvas(frame.padded(0.05), 800, title);
  auto X = [&](topology::VertexId v) { return canvas.x(nearest_double(k.position(v)[0])); };
  auto Y = [&](topology::VertexId v) { return canvas.y(nearest_double(k.position(v)[1])); };
  for (std::size_t t = 0; t < k.count(2); ++t) {
    const auto s = k.simplex(2, t);
    canvas.plot() << "<polygon class=\"triangle\" points=\"" << X(s[0]) << "," << Y(s[0]) << " " << X(s[1]) << ","
                  << Y(s[1]) << " " << X(s[2]) << "," << Y(s[2]) << "\" fill=\"#9ecae1\" stroke=\"#9ecae1\" stroke-width=\"0.3\"/>\n";
  }
  for (const auto& e : free_edges(k))
    canvas.plot() << "<line class=\"edge\" x1=\"" << X(e[0]) << "\" y1=\"" << Y(e[0]) << "\" x2=\"" << X(e[1]) << "\" y2=\""
                  << Y(e[1]) << "\" stroke=\"#08519c\" stroke-width=\"1.5\"/>\n";
  for (std::size_t v = 0; v < k.vertex_count(); ++v) {
    const topology::VertexId id(static_cast<std::uint32_t>(v));
    canvas.plot() << "<circle class=\"vertex\" cx=\"" << X(id) << "\" cy=\"" << Y(id) << "\" r=\"1\" fill=\"black\"/>\n";
  }
  if (k.count(2)) canvas.legend_patch("#9ecae1", 1, "triangles");
  canvas.legend_line("#08519c", 1.5, "", "edges");
  canvas.caption("computed exactly; drawn in doubles");
  out << canvas.document();
}

}  // namespace

void require_complex_extension(const std::string& path, const std::string& what) {
  for (const char* ext : {".json", ".off", ".ply", ".svg"})
    if (ends_with(path, ext)) return;
  if (path == "-") return;
  throw InputError(what + " " + path + ": the output must end in .json, .off, .ply or .svg ('-' = JSON on stdout)");
}

void write_complex(const std::string& path, const topology::SimplicialComplex& complex, const std::string& title) {
  require_complex_extension(path, "output");
  // An empty mesh is no mesh: FlowCert's readers refuse one (an empty input is an error), so a
  // written one would not read back (fuzz_reconstruct: an empty Σ̃ written as .off).
  if (complex.vertex_count() == 0 && !ends_with(path, ".svg"))
    throw InputError(path + ": nothing to write: the complex is empty (" + title +
                     "); run without this output to see the summary, which reports it");
  if (ends_with(path, ".svg") && complex.vertex_count() && complex.position(topology::VertexId(0)).size() != 2)
    throw InputError(path + ": SVG output is for planar complexes; write .off, .ply or .json");
  if ((ends_with(path, ".off") || ends_with(path, ".ply")) && complex.dimension() > 2)
    throw InputError(path + ": OFF and PLY hold triangles and edges, and this complex has " +
                     std::to_string(complex.count(3)) + " tetrahedra: write .json (exact, every simplex)");
  write_output(path, [&](std::ostream& out) {
    if (ends_with(path, ".off")) write_off(out, complex, title);
    else if (ends_with(path, ".ply")) write_ply(out, complex, title);
    else if (ends_with(path, ".svg")) write_svg(out, complex, title);
    else write_json(out, complex, title);
  });
}

}  // namespace flowcert::app
