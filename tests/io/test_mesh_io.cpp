// Reading OFF, ASCII PLY and FlowCert's JSON complexes exactly, and rejecting malformed ones
// with a message that names the file and line.
#include "flowcert/io/mesh_io.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/io/point_io.h"

#include <catch2/catch.hpp>

using namespace flowcert::topology;
using flowcert::InputError;
using flowcert::Rational;

namespace {

const char* kCubeOff = R"(OFF
# the unit cube, six quads
8 6 12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
)";

// Parsing must fail with InputError whose message contains `expected`.
void require_rejected(const std::string& text, MeshFormat format, const std::string& expected) {
  INFO(text);
  try {
    parse_mesh(text, "m", format);
    FAIL("accepted malformed input; expected: " << expected);
  } catch (const InputError& e) {
    REQUIRE_THAT(e.what(), Catch::Contains(expected));
  }
}

}  // namespace

TEST_CASE("OFF: quads are fan-triangulated — the cube is a sphere", "[topology][mesh_io]") {
  const MeshReadResult mesh = parse_mesh(kCubeOff, "cube.off", MeshFormat::Off);
  REQUIRE(mesh.file_vertices == 8);
  REQUIRE(mesh.file_faces == 6);
  REQUIRE(mesh.polygons_fanned == 6);
  REQUIRE(mesh.complex.f_vector() == std::vector<std::size_t>{8, 18, 12});
  const TopologySummary s = summarize(mesh.complex);
  REQUIRE(s.euler_characteristic == 2);
  REQUIRE(s.surface->is_closed);
  REQUIRE(s.surface->genus == 0);
  REQUIRE(mesh.complex.position(VertexId(6)) == flowcert::ExactPoint{1, 1, 1});
}

TEST_CASE("OFF: coordinates are read exactly — equal rationals are one vertex", "[topology][mesh_io]") {
  // 0.1 and 1/10 are the same rational: merged. 0.1000000000000000055511151231257827 (the double
  // nearest to 0.1, written exactly) is a different rational: not merged.
  const std::string off = "OFF\n5 2 0\n0.1 0 0\n1 0 0\n0 1 0\n1/10 0 0\n0.1000000000000000055511151231257827 0 0\n"
                          "3 0 1 2\n3 3 2 4\n";
  const MeshReadResult mesh = parse_mesh(off, "m.off", MeshFormat::Off);
  REQUIRE(mesh.duplicate_vertices_merged == 1);
  REQUIRE(mesh.complex.vertex_count() == 4);
  REQUIRE(mesh.complex.position(VertexId(0))[0] == Rational(1, 10));
  REQUIRE(mesh.complex.position(VertexId(3))[0] != Rational(1, 10));
  REQUIRE(mesh.vertex_source == std::vector<std::size_t>{0, 1, 2, 4});
  REQUIRE(summarize(mesh.complex).components == 1);  // the triangles share the edge {0.1, (0,1,0)}
}

TEST_CASE("OFF variants: header counts on the header line, COFF colours, CRLF, comments", "[topology][mesh_io]") {
  const std::string coff = "COFF 4 4 6\r\n0 0 0 255 0 0 255\r\n1 0 0 0 255 0\r\n0 1 0 1 1 1 1\r\n0 0 1 0 0 0 0\r\n"
                           "3 0 1 2 # a comment\r\n3 0 1 3 1 0 0\r\n3 0 2 3\r\n3 1 2 3\r\n\r\n";
  const MeshReadResult mesh = parse_mesh(coff, "m.off", MeshFormat::Off);
  REQUIRE(mesh.complex.f_vector() == std::vector<std::size_t>{4, 6, 4});
  REQUIRE(mesh.duplicate_faces_merged == 0);
}

TEST_CASE("duplicate faces are counted and merged", "[topology][mesh_io]") {
  const MeshReadResult mesh = parse_mesh("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n", "m.off", MeshFormat::Off);
  REQUIRE(mesh.duplicate_faces_merged == 1);
  REQUIRE(mesh.complex.count(2) == 1);
}

TEST_CASE("malformed OFF files are rejected naming the line", "[topology][mesh_io]") {
  const MeshFormat off = MeshFormat::Off;
  require_rejected("", off, "m: empty file");
  require_rejected("PLY\n", off, "m:1: not an OFF file");
  require_rejected("4OFF\n1 0 0\n", off, "m:1: unsupported OFF variant");
  require_rejected("OFF\n3 x 0\n", off, "m:2: OFF counts");
  require_rejected("OFF\n", off, "m:1: OFF header without vertex and face counts");
  require_rejected("OFF\n0 0 0\n", off, "m:2: empty mesh");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n", off, "file ends after 2 of the 3 vertices");
  require_rejected("OFF\n2 0 0\n0 0 0\n1 0\n", off, "m:4: vertex 1 has 2 fields, expected 3");
  require_rejected("OFF\n2 0 0\n0 0 0\n1 0 0 7\n", off, "m:4: vertex 1 has 4 fields");
  require_rejected("OFF\n1 0 0\nnan 0 0\n", off, "m:3: bad coordinate 'nan'");
  require_rejected("OFF\n1 0 0\n0 -inf 0\n", off, "m:3: bad coordinate '-inf'");
  require_rejected("OFF\n1 0 0\n0 1e 0\n", off, "m:3: bad coordinate '1e'");
  require_rejected("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", off, "file ends after 1 of the 2 faces");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", off, "m:7: data after the 1 faces");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", off, "m:6: vertex index 3 out of range");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", off, "m:6: vertex index -1 out of range");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", off, "m:6: bad vertex index '1.5'");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", off, "m:6: face 0 announces 3 vertices but lists 2");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1 0\n", off, "m:6: a face needs at least 2 vertices");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", off, "m:6: degenerate face: vertex 1 is repeated");
  require_rejected("OFF\n3 1 0\n0 0 0\n1 0 0\n1/1 0 0\n3 0 1 2\n", off,
                   "m:6: degenerate face: vertices 1 (line 4) and 2 (line 5) have identical coordinates");
}

TEST_CASE("1-dimensional parts: OFF 2-vertex faces and PLY edge elements are edges", "[topology][mesh_io]") {
  // a triangle with a tail: β = (1, 0), and the tail edge {2, 3} is kept
  const MeshReadResult off = parse_mesh("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 2 0\n3 0 1 2\n2 2 3\n", "t.off", MeshFormat::Off);
  REQUIRE(off.complex.f_vector() == std::vector<std::size_t>{4, 4, 1});
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                          "element face 0\nproperty list uchar int vertex_indices\nelement edge 3\nproperty int vertex1\n"
                          "property int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 1\n1 2\n2 0\n";
  const MeshReadResult circle = parse_mesh(ply, "c.ply", MeshFormat::Ply);
  REQUIRE(circle.complex.f_vector() == std::vector<std::size_t>{3, 3});
  REQUIRE(summarize(circle.complex).betti_over(2) == std::vector<int>{1, 1});
  require_rejected("ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                   "element edge 1\nproperty int vertex1\nend_header\n0 0 0\n1 0 0\n0\n",
                   MeshFormat::Ply, "the edge element needs scalar properties vertex1 and vertex2");
}

TEST_CASE("the vertex writer refuses distinct vertices with equal doubles", "[topology][mesh_io]") {
  std::ostringstream out;
  write_double_vertices(out, {{0.1, 0.2, 0.3}, {1, 2, 3}}, "w");
  REQUIRE(out.str() == "0.1 0.2 0.3\n1 2 3\n");
  // two exact points 10^-30 apart share their nearest doubles: read back they would merge
  const std::vector<flowcert::ExactPoint> close = {{Rational(1), Rational(0)}, {Rational(1) + Rational(1, 1000000) * Rational(1, 1000000) * Rational(1, 1000000), Rational(0)}};
  std::ostringstream refused;
  REQUIRE_THROWS_WITH(write_double_vertices(refused, nearest_doubles(close), "w.off"),
                      Catch::Contains("same nearest doubles") && Catch::Contains(".json"));
}

TEST_CASE("the vertex writer refuses a coordinate beyond the range of doubles", "[topology][mesh_io]") {
  // exact input near 2^1024 has no finite nearest double: written as "inf", no reader takes it back
  const Rational huge = Rational(mpz_class(1) << 1100);
  std::ostringstream refused;
  REQUIRE_THROWS_WITH(write_double_vertices(refused, nearest_doubles({{Rational(0), Rational(0)}, {huge, Rational(1)}}), "w.ply"),
                      Catch::Contains("vertex 1") && Catch::Contains("beyond the range of doubles") && Catch::Contains(".json"));
}

TEST_CASE("JSON nesting is bounded", "[topology][mesh_io]") {
  require_rejected(std::string(100, '[') + std::string(100, ']'), MeshFormat::Json, "nested deeper than 32");
  require_rejected(R"({"vertices": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]})", MeshFormat::Json,
                   "nested deeper");
}

TEST_CASE("ASCII PLY: vertex and face elements, other elements and properties skipped", "[topology][mesh_io]") {
  const std::string ply = R"(ply
format ascii 1.0
comment a tetrahedron with extra properties
element vertex 4
property double x
property double y
property double z
property uchar red
element face 4
property list uchar int vertex_indices
property int label
element edge 1
property int vertex1
property int vertex2
end_header
0 0 0 1
1 0 0 2
0 1 0 3
0 0 1/3 4
3 0 1 2 7
3 0 1 3 7
3 0 2 3 7
3 1 2 3 7
0 1
)";
  const MeshReadResult mesh = parse_mesh(ply, "t.ply", MeshFormat::Ply);
  REQUIRE(mesh.format == MeshFormat::Ply);
  REQUIRE(mesh.complex.f_vector() == std::vector<std::size_t>{4, 6, 4});
  REQUIRE(mesh.complex.position(VertexId(3))[2] == Rational(1, 3));
  REQUIRE(summarize(mesh.complex).surface->genus == 0);
}

TEST_CASE("malformed PLY files are rejected naming the line", "[topology][mesh_io]") {
  const MeshFormat ply = MeshFormat::Ply;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  require_rejected("off\n", ply, "m:1: not a PLY file");
  require_rejected("ply\nformat binary_little_endian 1.0\nend_header\n", ply, "m:2: PLY format 'binary_little_endian'");
  require_rejected("ply\nformat ascii 1.0\nelement vertex 3\n", ply, "no end_header");
  require_rejected("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", ply,
                   "m:3: the vertex element needs scalar properties x, y and z");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 0\n", ply, "file ends after 0 of the 1 'face' elements");
  require_rejected(head + "0 0 0\n1 0 0\n0 1\n3 0 1 2\n", ply, "m:12: vertex 2 has 2 fields");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 NaN\n3 0 1 2\n", ply, "m:12: bad coordinate 'NaN'");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", ply, "m:13: vertex index 5 out of range");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 9\n", ply, "m:13: face 0 has 5 fields, its properties need 4");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 0 0\n", ply, "m:14: data after the elements");
  require_rejected(head + "0 0 0\n1 0 0\n0 1 0\n3 2 1 2\n", ply, "m:13: degenerate face: vertex 2 is repeated");
}

TEST_CASE("JSON complexes: exact coordinates (numbers and strings), simplices of any dimension",
          "[topology][mesh_io]") {
  // A solid tetrahedron plus a separate edge; 0.5 (a JSON number) and "1/2" are one vertex.
  const std::string json = R"({"comment": "test",
    "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, "1/3"], [0.5, 5, 5], ["1/2", 5, 5], [2, 5, 5]],
    "simplices": [[0, 1, 2, 3], [4, 6], [5, 6]]})";
  const MeshReadResult mesh = parse_mesh(json, "k.json", MeshFormat::Json);
  REQUIRE(mesh.duplicate_vertices_merged == 1);
  REQUIRE(mesh.duplicate_faces_merged == 1);  // [4,6] and [5,6] are the same edge
  REQUIRE(mesh.complex.f_vector() == std::vector<std::size_t>{6, 7, 4, 1});
  const TopologySummary s = summarize(mesh.complex);
  REQUIRE(s.components == 2);
  REQUIRE(s.betti_over(2) == std::vector<int>{2, 0, 0, 0});
  // 0.1 as a JSON number is the rational 1/10, not the double nearest to it.
  const MeshReadResult tenth = parse_mesh(R"({"vertices": [[0.1]]})", "p.json", MeshFormat::Json);
  REQUIRE(tenth.complex.position(VertexId(0))[0] == Rational(1, 10));
}

TEST_CASE("malformed JSON complexes are rejected with the line or element", "[topology][mesh_io]") {
  const MeshFormat json = MeshFormat::Json;
  require_rejected("{\"vertices\": [[0, 0]],\n \"simplices\": [[0, 1]}", json, "line 2");
  require_rejected("[]", json, "expected a JSON object");
  require_rejected(R"({"vertices": []})", json, "empty mesh");
  require_rejected(R"({"vertex": [[0]]})", json, "unknown key \"vertex\"");
  require_rejected(R"({"vertices": [[0, 0], [1]]})", json, "vertices[1]: vertex has 1 coordinates");
  require_rejected(R"({"vertices": [[0, "nan"]]})", json, "vertices[0]: bad coordinate 'nan'");
  require_rejected(R"({"vertices": [[0, true]]})", json, "vertices[0]: a coordinate is a number or a string");
  require_rejected(R"({"vertices": [[0], [1]], "simplices": [[0, 2]]})", json, "simplices[0]: vertex index 2 out of range");
  require_rejected(R"({"vertices": [[0], [1]], "simplices": [[0, 0]]})", json, "simplices[0]: degenerate face");
  require_rejected(R"({"vertices": [[0], [1]], "simplices": [[0, 1.0]]})", json, "simplices[0]: a vertex index is an integer");
  require_rejected(R"({"vertices": [[0], [1]], "simplices": [[]]})", json, "simplices[0]: empty face");
}

TEST_CASE("mesh format comes from the extension", "[topology][mesh_io]") {
  REQUIRE(mesh_format_of("a/b.OFF") == MeshFormat::Off);
  REQUIRE(mesh_format_of("x.ply") == MeshFormat::Ply);
  REQUIRE(mesh_format_of("x.json") == MeshFormat::Json);
  REQUIRE_THROWS_AS(mesh_format_of("x.stl"), InputError);
  REQUIRE_THROWS_AS(mesh_format_of("dir.off/file"), InputError);
  REQUIRE_THROWS_WITH(read_mesh("/nonexistent/none.off"), Catch::Contains("cannot open"));
}
