#include "flowcert/io/mesh_io.h"

#include "flowcert/io/decimal.h"

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <fstream>
#include <sstream>

namespace flowcert::topology {

namespace {

// ---- shared: exact vertices, checked faces --------------------------------------------------

// Collects the file's vertices and faces, checks them, and builds the complex. `where` strings
// locate an item for messages ("mesh.off:12", "mesh.json: simplices[3]").
class MeshAssembler {
 public:
  explicit MeshAssembler(MeshFormat format) { result_.format = format; }

  // `where` locates the vertex in messages about it, `label` in messages about faces using it.
  void add_vertex(const ExactPoint& p, const std::string& where, const std::string& label) {
    if (!file_to_vertex_.empty() && p.size() != builder_.position(VertexId(0)).size())
      throw InputError(where + ": vertex has " + std::to_string(p.size()) + " coordinates, earlier ones " +
                       std::to_string(builder_.position(VertexId(0)).size()));
    const std::size_t before = builder_.vertex_count();
    const VertexId id = builder_.vertex(p);
    if (builder_.vertex_count() == before)
      ++result_.duplicate_vertices_merged;
    else
      result_.vertex_source.push_back(file_to_vertex_.size());
    file_to_vertex_.push_back(id);
    vertex_where_.push_back(label);
  }

  std::size_t file_vertices() const { return file_to_vertex_.size(); }

  // A face (polygon = true: ≥ 3 vertices, fanned if more) or a simplex (JSON) given by file
  // vertex indices.
  void add_face(const std::vector<long long>& indices, const std::string& where, bool polygon) {
    ++result_.file_faces;
    if (indices.empty()) throw InputError(where + ": empty face");
    if (polygon && indices.size() < 2)
      throw InputError(where + ": a face needs at least 2 vertices (2: an edge), this one has " +
                       std::to_string(indices.size()));
    if (!polygon && indices.size() > kMaxFacetVertices)
      throw InputError(where + ": a simplex has at most " + std::to_string(kMaxFacetVertices) + " vertices, this one " +
                       std::to_string(indices.size()));
    std::vector<VertexId> ids;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      const long long index = indices[i];
      if (index < 0 || static_cast<std::size_t>(index) >= file_to_vertex_.size())
        throw InputError(where + ": vertex index " + std::to_string(index) + " out of range (the file has " +
                         std::to_string(file_to_vertex_.size()) + " vertices, numbered from 0)");
      for (std::size_t j = 0; j < i; ++j) {
        if (indices[j] == index) throw InputError(where + ": degenerate face: vertex " + std::to_string(index) + " is repeated");
        if (file_to_vertex_[static_cast<std::size_t>(indices[j])] == file_to_vertex_[static_cast<std::size_t>(index)])
          throw InputError(where + ": degenerate face: vertices " + std::to_string(indices[j]) + " (" +
                           vertex_where_[static_cast<std::size_t>(indices[j])] + ") and " + std::to_string(index) +
                           " (" + vertex_where_[static_cast<std::size_t>(index)] + ") have identical coordinates");
      }
      ids.push_back(file_to_vertex_[static_cast<std::size_t>(index)]);
    }
    std::vector<VertexId> key = ids;
    std::sort(key.begin(), key.end());
    face_keys_.push_back(std::move(key));
    if (polygon && ids.size() > 3) {
      ++result_.polygons_fanned;
      for (const auto& triangle : fan_triangles(ids)) builder_.add_simplex(triangle);
    } else {
      builder_.add_simplex(ids);
    }
  }

  MeshReadResult finish(const std::string& name) {
    if (file_to_vertex_.empty()) throw InputError(name + ": empty mesh: no vertices");
    std::sort(face_keys_.begin(), face_keys_.end());
    result_.duplicate_faces_merged = static_cast<std::size_t>(
        face_keys_.end() - std::unique(face_keys_.begin(), face_keys_.end()));
    result_.file_vertices = file_to_vertex_.size();
    result_.complex = builder_.build();
    return std::move(result_);
  }

 private:
  MeshReadResult result_;
  ComplexBuilder builder_;
  std::vector<VertexId> file_to_vertex_;
  std::vector<std::string> vertex_where_;
  std::vector<std::vector<VertexId>> face_keys_;
};

Rational parse_coordinate(const std::string& text, const std::string& where) {
  Rational value;
  std::string error;
  if (!parse_exact_rational(text, value, error)) throw InputError(where + ": bad coordinate '" + text + "': " + error);
  return value;
}

// A non-negative decimal integer, strictly (no sign, no fraction).
bool parse_count(const std::string& text, long long& out) {
  if (text.empty() || text.size() > 18) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoll(text);
  return true;
}

// A signed decimal integer (vertex indices: negative ones are reported as out of range).
bool parse_index(const std::string& text, long long& out) {
  if (!text.empty() && text[0] == '-') {
    if (!parse_count(text.substr(1), out)) return false;
    out = -out;
    return true;
  }
  return parse_count(text, out);
}

// Lines split into whitespace-separated fields, with their 1-based numbers; blank lines and
// `#` comments (OFF only) are dropped.
struct Line {
  std::size_t number;
  std::vector<std::string> fields;
};

std::vector<Line> data_lines(const std::string& text, bool hash_comments) {
  std::vector<Line> lines;
  std::istringstream in(text);
  std::string raw;
  std::size_t number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (hash_comments) raw = raw.substr(0, raw.find('#'));
    std::istringstream fields(raw);
    Line line{number, {}};
    for (std::string field; fields >> field;) line.fields.push_back(field);
    if (!line.fields.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

// ---- OFF ------------------------------------------------------------------------------------

MeshReadResult parse_off(const std::string& text, const std::string& name) {
  const std::vector<Line> lines = data_lines(text, true);
  auto at = [&](std::size_t line) { return name + ":" + std::to_string(line); };
  if (lines.empty()) throw InputError(name + ": empty file");
  std::size_t next = 0;
  const Line& header = lines[next++];
  const std::string& keyword = header.fields[0];
  // Extra per-vertex fields after x y z: normals (N) and colours (C, 3 or 4 components).
  std::size_t normals = 0;
  bool colours = false;
  if (keyword == "OFF") {
  } else if (keyword == "COFF") {
    colours = true;
  } else if (keyword == "NOFF") {
    normals = 3;
  } else if (keyword == "CNOFF") {
    colours = true;
    normals = 3;
  } else if (keyword.find("OFF") != std::string::npos) {
    throw InputError(at(header.number) + ": unsupported OFF variant '" + keyword + "' (supported: OFF, COFF, NOFF, CNOFF)");
  } else {
    throw InputError(at(header.number) + ": not an OFF file: expected the header 'OFF', found '" + keyword + "'");
  }
  std::vector<std::string> counts(header.fields.begin() + 1, header.fields.end());
  std::size_t counts_line = header.number;
  if (!counts.empty() && (counts[0] == "BINARY" || counts[0] == "binary"))
    throw InputError(at(header.number) + ": binary OFF is not supported");
  if (counts.empty()) {
    if (next == lines.size()) throw InputError(at(header.number) + ": OFF header without vertex and face counts");
    counts = lines[next].fields;
    counts_line = lines[next++].number;
  }
  long long nv = 0, nf = 0, ne = 0;
  if (counts.size() < 2 || counts.size() > 3 || !parse_count(counts[0], nv) || !parse_count(counts[1], nf) ||
      (counts.size() == 3 && !parse_count(counts[2], ne)))
    throw InputError(at(counts_line) + ": OFF counts must be 'vertices faces [edges]' (non-negative integers)");
  if (nv == 0) throw InputError(at(counts_line) + ": empty mesh: the header announces 0 vertices");

  MeshAssembler mesh(MeshFormat::Off);
  const std::size_t fixed = 3 + normals;
  for (long long v = 0; v < nv; ++v, ++next) {
    if (next == lines.size())
      throw InputError(name + ": file ends after " + std::to_string(v) + " of the " + std::to_string(nv) +
                       " vertices the header announces (line " + std::to_string(counts_line) + ")");
    const Line& line = lines[next];
    const std::size_t n = line.fields.size();
    const bool ok = n == fixed || (colours && (n == fixed + 3 || n == fixed + 4));
    if (!ok)
      throw InputError(at(line.number) + ": vertex " + std::to_string(v) + " has " + std::to_string(n) +
                       " fields, expected " + std::to_string(fixed) + (colours ? " plus 3 or 4 colour components" : "") +
                       " (or the vertex count in the header is wrong)");
    ExactPoint p;
    for (std::size_t i = 0; i < 3; ++i) p.push_back(parse_coordinate(line.fields[i], at(line.number)));
    for (std::size_t i = 3; i < n; ++i) parse_coordinate(line.fields[i], at(line.number));  // finite numbers only
    mesh.add_vertex(p, at(line.number), "line " + std::to_string(line.number));
  }
  for (long long f = 0; f < nf; ++f, ++next) {
    if (next == lines.size())
      throw InputError(name + ": file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
                       " faces the header announces (line " + std::to_string(counts_line) + ")");
    const Line& line = lines[next];
    long long size = 0;
    if (!parse_count(line.fields[0], size))
      throw InputError(at(line.number) + ": face " + std::to_string(f) + " must start with its vertex count, found '" +
                       line.fields[0] + "'");
    const std::size_t given = line.fields.size() - 1;
    if (given < static_cast<std::size_t>(size))
      throw InputError(at(line.number) + ": face " + std::to_string(f) + " announces " + std::to_string(size) +
                       " vertices but lists " + std::to_string(given));
    if (given > static_cast<std::size_t>(size) + 4)
      throw InputError(at(line.number) + ": face " + std::to_string(f) + " has " +
                       std::to_string(given - static_cast<std::size_t>(size)) +
                       " fields after its vertices (at most 4 colour components)");
    std::vector<long long> indices;
    for (std::size_t i = 1; i <= static_cast<std::size_t>(size); ++i) {
      long long index = 0;
      if (!parse_index(line.fields[i], index))
        throw InputError(at(line.number) + ": bad vertex index '" + line.fields[i] + "'");
      indices.push_back(index);
    }
    for (std::size_t i = static_cast<std::size_t>(size) + 1; i < line.fields.size(); ++i)
      parse_coordinate(line.fields[i], at(line.number));  // a colour component: a finite number
    mesh.add_face(indices, at(line.number), true);
  }
  if (next < lines.size())
    throw InputError(at(lines[next].number) + ": data after the " + std::to_string(nf) +
                     " faces the header announces (line " + std::to_string(counts_line) + ")");
  return mesh.finish(name);
}

// ---- PLY (ASCII) ----------------------------------------------------------------------------

struct PlyProperty {
  std::string name;
  bool list = false;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;
};

MeshReadResult parse_ply(const std::string& text, const std::string& name) {
  const std::vector<Line> lines = data_lines(text, false);
  auto at = [&](std::size_t line) { return name + ":" + std::to_string(line); };
  if (lines.empty()) throw InputError(name + ": empty file");
  if (lines[0].fields != std::vector<std::string>{"ply"})
    throw InputError(at(lines[0].number) + ": not a PLY file: the first line must be 'ply'");
  std::vector<PlyElement> elements;
  std::size_t next = 1;
  bool format_seen = false, header_done = false;
  for (; next < lines.size() && !header_done; ++next) {
    const Line& line = lines[next];
    const std::string& key = line.fields[0];
    if (key == "format") {
      if (line.fields.size() != 3) throw InputError(at(line.number) + ": malformed format line");
      if (line.fields[1] != "ascii")
        throw InputError(at(line.number) + ": PLY format '" + line.fields[1] + "' is not supported; only ascii");
      format_seen = true;
    } else if (key == "comment" || key == "obj_info") {
    } else if (key == "element") {
      long long count = 0;
      if (line.fields.size() != 3 || !parse_count(line.fields[2], count))
        throw InputError(at(line.number) + ": element line must be 'element NAME COUNT'");
      elements.push_back({line.fields[1], count, line.number, {}});
    } else if (key == "property") {
      if (elements.empty()) throw InputError(at(line.number) + ": property before any element");
      const bool list = line.fields.size() >= 2 && line.fields[1] == "list";
      if (line.fields.size() != (list ? 5u : 3u))
        throw InputError(at(line.number) + ": property line must be 'property TYPE NAME' or "
                                           "'property list COUNT_TYPE TYPE NAME'");
      elements.back().properties.push_back({line.fields.back(), list});
    } else if (key == "end_header") {
      header_done = true;
    } else {
      throw InputError(at(line.number) + ": unknown PLY header keyword '" + key + "'");
    }
  }
  if (!header_done) throw InputError(name + ": PLY header has no end_header");
  if (!format_seen) throw InputError(name + ": PLY header has no format line");

  MeshAssembler mesh(MeshFormat::Ply);
  bool vertices_seen = false;
  for (const PlyElement& element : elements) {
    int x = -1, y = -1, z = -1, indices = -1, vertex1 = -1, vertex2 = -1;
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& p = element.properties[i];
      const int at_i = static_cast<int>(i);
      if (element.name == "vertex" && !p.list) {
        if (p.name == "x") x = at_i;
        if (p.name == "y") y = at_i;
        if (p.name == "z") z = at_i;
      }
      if (element.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = at_i;
      if (element.name == "edge" && !p.list) {
        if (p.name == "vertex1") vertex1 = at_i;
        if (p.name == "vertex2") vertex2 = at_i;
      }
    }
    if (element.name == "vertex") {
      if (x < 0 || y < 0 || z < 0)
        throw InputError(at(element.line) + ": the vertex element needs scalar properties x, y and z");
      if (element.count == 0) throw InputError(at(element.line) + ": empty mesh: 0 vertices");
      vertices_seen = true;
    }
    if (element.name == "face") {
      if (indices < 0) throw InputError(at(element.line) + ": the face element needs a list property vertex_indices");
      if (!vertices_seen) throw InputError(at(element.line) + ": the face element comes before the vertex element");
    }
    if (element.name == "edge") {
      if (vertex1 < 0 || vertex2 < 0)
        throw InputError(at(element.line) + ": the edge element needs scalar properties vertex1 and vertex2");
      if (!vertices_seen) throw InputError(at(element.line) + ": the edge element comes before the vertex element");
    }
    for (long long k = 0; k < element.count; ++k, ++next) {
      if (next == lines.size())
        throw InputError(name + ": file ends after " + std::to_string(k) + " of the " + std::to_string(element.count) +
                         " '" + element.name + "' elements the header announces (line " +
                         std::to_string(element.line) + ")");
      const Line& line = lines[next];
      // Walk the properties: a scalar takes one field, a list its count and then its items.
      std::vector<std::vector<std::string>> values;
      std::size_t field = 0;
      for (const PlyProperty& p : element.properties) {
        std::size_t take = 1;
        if (p.list) {
          long long n = 0;
          if (field >= line.fields.size() || !parse_count(line.fields[field], n))
            throw InputError(at(line.number) + ": list '" + p.name + "' must start with its length");
          take = static_cast<std::size_t>(n) + 1;
        }
        if (field + take > line.fields.size())
          throw InputError(at(line.number) + ": " + element.name + " " + std::to_string(k) + " has " +
                           std::to_string(line.fields.size()) + " fields, fewer than its properties need");
        values.emplace_back(line.fields.begin() + static_cast<std::ptrdiff_t>(field),
                            line.fields.begin() + static_cast<std::ptrdiff_t>(field + take));
        field += take;
      }
      if (field != line.fields.size())
        throw InputError(at(line.number) + ": " + element.name + " " + std::to_string(k) + " has " +
                         std::to_string(line.fields.size()) + " fields, its properties need " + std::to_string(field) +
                         " (or an element count in the header is wrong)");
      if (element.name == "vertex") {
        ExactPoint p;
        for (int axis : {x, y, z}) p.push_back(parse_coordinate(values[static_cast<std::size_t>(axis)][0], at(line.number)));
        mesh.add_vertex(p, at(line.number), "line " + std::to_string(line.number));
      } else if (element.name == "face") {
        const std::vector<std::string>& list = values[static_cast<std::size_t>(indices)];
        std::vector<long long> face;
        for (std::size_t i = 1; i < list.size(); ++i) {
          long long index = 0;
          if (!parse_index(list[i], index)) throw InputError(at(line.number) + ": bad vertex index '" + list[i] + "'");
          face.push_back(index);
        }
        mesh.add_face(face, at(line.number), true);
      } else if (element.name == "edge") {
        std::vector<long long> edge;
        for (int end : {vertex1, vertex2}) {
          const std::string& field_text = values[static_cast<std::size_t>(end)][0];
          long long index = 0;
          if (!parse_index(field_text, index)) throw InputError(at(line.number) + ": bad vertex index '" + field_text + "'");
          edge.push_back(index);
        }
        mesh.add_face(edge, at(line.number), true);
      }
    }
  }
  if (!vertices_seen) throw InputError(name + ": PLY file has no vertex element");
  if (next < lines.size())
    throw InputError(at(lines[next].number) + ": data after the elements the header announces");
  return mesh.finish(name);
}

// ---- JSON -----------------------------------------------------------------------------------

using Json = nlohmann::json;

// nlohmann's DOM parser, except that a floating-point literal is kept as its exact text (a
// string), so that 0.1 is read as 1/10 and not as the double nearest to it.
// Nesting is bounded (a complex needs depth 3): deeper input is refused before it is built, so that
// no adversarial file can exhaust the stack.
class ExactNumberParser : public nlohmann::detail::json_sax_dom_parser<Json> {
 public:
  static constexpr std::size_t kMaxDepth = 32;
  ExactNumberParser(Json& root, std::string name) : json_sax_dom_parser(root, true), name_(std::move(name)) {}
  bool number_float(number_float_t, const string_t& text) {
    string_t copy = text;
    return string(copy);
  }
  bool start_object(std::size_t elements) {
    enter();
    return json_sax_dom_parser::start_object(elements);
  }
  bool end_object() {
    --depth_;
    return json_sax_dom_parser::end_object();
  }
  bool start_array(std::size_t elements) {
    enter();
    return json_sax_dom_parser::start_array(elements);
  }
  bool end_array() {
    --depth_;
    return json_sax_dom_parser::end_array();
  }

 private:
  void enter() {
    if (++depth_ > kMaxDepth)
      throw InputError(name_ + ": JSON nested deeper than " + std::to_string(kMaxDepth) +
                       " levels (a complex needs 3): refused");
  }
  std::string name_;
  std::size_t depth_ = 0;
};

Json parse_json_exact(const std::string& text, const std::string& name) {
  Json document;
  ExactNumberParser parser(document, name);
  try {
    Json::sax_parse(text, &parser);
  } catch (const Json::exception& e) {
    throw InputError(name + ": invalid JSON: " + e.what());
  }
  return document;
}

MeshReadResult parse_json_complex(const std::string& text, const std::string& name) {
  const Json document = parse_json_exact(text, name);
  if (!document.is_object()) throw InputError(name + ": expected a JSON object with \"vertices\" and \"simplices\"");
  for (const auto& item : document.items())
    if (item.key() != "vertices" && item.key() != "simplices" && item.key() != "comment")
      throw InputError(name + ": unknown key \"" + item.key() + "\" (expected vertices, simplices, comment)");
  if (!document.contains("vertices") || !document["vertices"].is_array())
    throw InputError(name + ": \"vertices\" must be an array of coordinate arrays");
  if (document.contains("simplices") && !document["simplices"].is_array())
    throw InputError(name + ": \"simplices\" must be an array of vertex-index arrays");
  MeshAssembler mesh(MeshFormat::Json);
  const Json& vertices = document["vertices"];
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const std::string where = name + ": vertices[" + std::to_string(v) + "]";
    if (!vertices[v].is_array() || vertices[v].empty())
      throw InputError(where + ": a vertex is a non-empty array of coordinates");
    ExactPoint p;
    for (const Json& c : vertices[v]) {
      if (c.is_string())
        p.push_back(parse_coordinate(c.get<std::string>(), where));
      else if (c.is_number_integer())
        p.push_back(parse_coordinate(c.dump(), where));
      else
        throw InputError(where + ": a coordinate is a number or a string such as \"1/3\", not " + c.dump());
    }
    mesh.add_vertex(p, where, "vertices[" + std::to_string(v) + "]");
  }
  if (document.contains("simplices")) {
    const Json& simplices = document["simplices"];
    for (std::size_t s = 0; s < simplices.size(); ++s) {
      const std::string where = name + ": simplices[" + std::to_string(s) + "]";
      if (!simplices[s].is_array()) throw InputError(where + ": a simplex is an array of vertex indices");
      std::vector<long long> indices;
      for (const Json& i : simplices[s]) {
        if (!i.is_number_integer()) throw InputError(where + ": a vertex index is an integer, not " + i.dump());
        indices.push_back(i.get<long long>());
      }
      mesh.add_face(indices, where, false);
    }
  }
  return mesh.finish(name);
}

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

std::string to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::Off: return "off";
    case MeshFormat::Ply: return "ply";
    case MeshFormat::Json: return "json";
  }
  return "?";
}

MeshFormat mesh_format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "off") return MeshFormat::Off;
  if (ext == "ply") return MeshFormat::Ply;
  if (ext == "json") return MeshFormat::Json;
  throw InputError(path + ": unknown mesh format '." + ext + "' (expected .off, .ply or .json)");
}

MeshReadResult parse_mesh(const std::string& text, const std::string& name, MeshFormat format) {
  switch (format) {
    case MeshFormat::Off: return parse_off(text, name);
    case MeshFormat::Ply: return parse_ply(text, name);
    case MeshFormat::Json: return parse_json_complex(text, name);
  }
  throw std::logic_error("unknown mesh format");
}

void write_double_vertices(std::ostream& out, const std::vector<std::array<double, 3>>& vertices,
                           const std::string& what, bool require_distinct) {
  // A coordinate beyond the double range (exact input near 2^1024) would be written as "inf",
  // which no reader accepts (fuzz_wrap).
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (double c : vertices[i])
      if (!std::isfinite(c))
        throw InputError(what + ": vertex " + std::to_string(i) +
                         " has a coordinate beyond the range of doubles. Write .json (exact coordinates) instead");
  std::vector<std::size_t> order(require_distinct ? vertices.size() : 0);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return vertices[a] < vertices[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (vertices[order[k]] == vertices[order[k - 1]])
      throw InputError(what + ": vertices " + std::to_string(std::min(order[k], order[k - 1])) + " and " +
                       std::to_string(std::max(order[k], order[k - 1])) +
                       " are distinct but have the same nearest doubles; read back they would merge. Write .json "
                       "(exact coordinates) instead");
  for (const auto& v : vertices)
    out << shortest_decimal(v[0]) << " " << shortest_decimal(v[1]) << " " << shortest_decimal(v[2]) << "\n";
}

std::vector<std::array<double, 3>> nearest_doubles(const std::vector<ExactPoint>& vertices) {
  std::vector<std::array<double, 3>> out;
  out.reserve(vertices.size());
  for (const ExactPoint& p : vertices) {
    std::array<double, 3> v{0, 0, 0};
    for (std::size_t a = 0; a < p.size() && a < 3; ++a) v[a] = nearest_double(p[a]);
    out.push_back(v);
  }
  return out;
}

MeshReadResult read_mesh(const std::string& path) {
  const MeshFormat format = mesh_format_of(path);
  return parse_mesh(read_text_file(path), path, format);
}

}  // namespace flowcert::topology
