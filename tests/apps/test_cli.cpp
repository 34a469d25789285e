// The `flowcert critical` program end to end: outputs, exact listing re-verified, every
// bad-input case (exit 2, one message naming the line, nothing written).
#include "flowcert/io/point_io.h"
#include "support/brute_force.h"
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace flowcert;
namespace fs = std::filesystem;

using namespace flowcert::testing;

TEST_CASE("critical --json on the built-in torus: Morse relation and general position", "[apps][cli]") {
  const Run run = run_flowcert("critical --builtin torus --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["points"] == 20000);
  REQUIRE(doc["dimension"] == 3);
  REQUIRE(doc["euler_sum"] == 1);
  REQUIRE(doc["general_position"] == true);
  REQUIRE(doc["arithmetic"] == "double-input");
  REQUIRE(doc["critical_counts"].size() == 4);
  REQUIRE(doc["critical_counts"][0] == 20000);
  REQUIRE(doc.contains("filter_failures"));
  REQUIRE(doc["degeneracies"].empty());
}

TEST_CASE("critical on a 10×10 integer grid file names the Assumption 1.3 groups", "[apps][cli]") {
  std::string text = "# 10x10 grid\n";
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) text += std::to_string(i) + ", " + std::to_string(j) + "\n";
  const fs::path file = write_file("grid.csv", text);
  const Run run = run_flowcert("critical " + file.string() + " --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["general_position"] == false);
  std::size_t squares = 0;
  for (const auto& d : doc["degeneracies"])
    if (d["assumption"] == "1.3" && d["simplex"].size() == 4) ++squares;
  REQUIRE(squares == 81);
}

TEST_CASE("critical --list re-verifies exactly from each simplex", "[apps][cli]") {
  for (const bool exact_input : {false, true}) {
    INFO("exact input " << exact_input);
    std::string text;
    unsigned state = 12345;
    auto next = [&] { return (state = state * 1103515245u + 12345u) % 20001u; };
    for (int i = 0; i < 150; ++i)
      text += std::to_string(int(next()) - 10000) + "e-4 " + std::to_string(int(next()) - 10000) + "e-4 " +
              std::to_string(int(next()) - 10000) + "e-4\n";
    const fs::path file = write_file("cloud.xyz", text), list = scratch_dir() / "list.tsv";
    const Run run = run_flowcert("critical " + file.string() + (exact_input ? " --exact-input" : "") +
                             " --list " + list.string());
    REQUIRE(run.status == 0);
    PointReadOptions options;
    options.mode = exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
    const PointReadResult input = read_points(file.string(), options);
    const Kernel kernel(input.sites, Evaluation::ExactOnly);
    std::ifstream in(list);
    std::string line;
    std::size_t checked = 0;
    std::vector<std::size_t> by_index(4, 0);
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string index, vertices, coordinates, h;
      std::getline(fields, index, '\t');
      std::getline(fields, vertices, '\t');
      std::getline(fields, coordinates, '\t');
      std::getline(fields, h, '\t');
      std::vector<SiteId> ids;
      std::istringstream v(vertices);
      for (std::string id; std::getline(v, id, ',');) ids.emplace_back(static_cast<std::uint32_t>(std::stoul(id)));
      const Simplex sigma(ids);
      REQUIRE(sigma.dimension() == std::stoi(index));
      // Recompute z(σ) from the simplex alone, exactly, and compare with the listed p/q.
      ExactPoint z = sigma.dimension() == 0 ? input.sites.exact_point(sigma[0]) : kernel.weighted_circumcenter(sigma);
      std::istringstream c(coordinates);
      for (std::size_t axis = 0; axis < 3; ++axis) {
        std::string value;
        c >> value;
        REQUIRE(Rational(value) == z[axis]);
      }
      REQUIRE(Rational(h) == kernel.power(sigma[0], z));
      REQUIRE(testing::brute_force_is_critical(kernel, sigma));
      ++by_index[static_cast<std::size_t>(sigma.dimension())];
      ++checked;
    }
    REQUIRE(by_index[0] == 150);
    REQUIRE(checked > 150);
    REQUIRE(static_cast<long>(by_index[0]) - static_cast<long>(by_index[1]) + static_cast<long>(by_index[2]) -
                static_cast<long>(by_index[3]) == 1);
  }
}

TEST_CASE("critical: duplicates are rejected, or merged with --dedupe", "[apps][cli][errors]") {
  const fs::path file = write_file("dup.xy", "0 0\n1 0\n0 1\n1 0\n");
  const fs::path json = scratch_dir() / "dup.json";
  fs::remove(json);
  Run run = run_flowcert("critical " + file.string() + " --json " + json.string());
  REQUIRE(run.status == 2);
  REQUIRE(run.err.find(":4:") != std::string::npos);
  REQUIRE(run.err.find("duplicate") != std::string::npos);
  REQUIRE_FALSE(fs::exists(json));
  run = run_flowcert("critical " + file.string() + " --dedupe --json " + json.string());
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["points"] == 3);
  REQUIRE(doc["duplicates_merged"] == 1);
}

TEST_CASE("critical: every bad input exits 2 with one message naming the line", "[apps][cli][errors]") {
  struct Case {
    std::string name, text, flags, message;
  };
  const std::vector<Case> cases{
      {"malformed.xy", "0 0\n1 0\n1 x\n", "", ":3:"},
      {"mixed.xy", "0 0\n1 0\n1 1 1\n", "", "expected 2 columns"},
      {"nan.xy", "0 0\n1 nan\n0 1\n", "", ":2:"},
      {"inf.xy", "0 0\n1 0\n-inf 1\n", "", "not a finite number"},
      {"overflow.xy", "0 0\n1e400 0\n0 1\n", "", "overflows a double"},
      {"underflow.xy", "0 0\n1e-400 1\n0 1\n", "", "underflows"},
      {"empty.xy", "# nothing here\n\n", "", "no points"},
      {"collinear.xy", "0 0\n1 1\n2 2\n3 3\n", "", "affinely independent"},
      {"coplanar.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "", "affinely independent"},
      {"single.xy", "0 0\n", "", "affinely independent"},
      {"weightless.xy", "0 0\n1 0\n0 1\n", "--weighted", "columns"},
      {"dimension.xy", "0 0\n1 0\n0 1\n", "--dim 3", "expected 3 columns"},
      {"zero-denominator.xy", "0 0\n1/0 0\n0 1\n", "--exact-input", "zero denominator"},
      {"bad-off.off", "OFF\n4 x 0\n", "", "face count"},
      {"bad-off-vertices.off", "OFF\n-4 1 0\n", "", "vertex count"},
      {"short-off.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "", "header promised"},
      {"wide-first.xy", "0 0 0 0 0\n", "", "columns"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const fs::path file = write_file(c.name, c.text);
    const fs::path json = scratch_dir() / (c.name + ".json");
    fs::remove(json);
    const Run run = run_flowcert("critical " + file.string() + " " + c.flags + " --json " + json.string());
    REQUIRE(run.status == 2);
    REQUIRE(run.err.find(c.message) != std::string::npos);
    REQUIRE(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    REQUIRE_FALSE(fs::exists(json));
  }
  SECTION("missing file") {
    const Run run = run_flowcert("critical /nonexistent/points.xy");
    REQUIRE(run.status == 2);
    REQUIRE(run.err.find("cannot open") != std::string::npos);
  }
  SECTION("usage errors") {
    REQUIRE(run_flowcert("critical --no-such-flag x").status == 2);
    REQUIRE(run_flowcert("critical a.xy --dim 4").status == 2);
    REQUIRE(run_flowcert("").status == 2);
    REQUIRE(run_flowcert("critical").status == 2);
    REQUIRE(run_flowcert("critical --builtin nosuch").status == 2);
  }
  SECTION("exact input accepts what doubles cannot hold") {
    const fs::path file = write_file("huge.xy", "0 0\n1e400 0\n1 1e-400\n");
    const Run run = run_flowcert("critical " + file.string() + " --exact-input --json -");
    REQUIRE(run.status == 0);
    const auto doc = nlohmann::json::parse(run.out);
    REQUIRE(doc["arithmetic"] == "exact-rational");
    REQUIRE(doc["critical_counts"] == nlohmann::json::array({3, 2, 0}));  // obtuse at (1, 1e-400)
  }
}

TEST_CASE("critical reads OFF vertices", "[apps][cli]") {
  const fs::path file = write_file(
      "tetra.off", "OFF\n# regular tetrahedron\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n");
  const Run run = run_flowcert("critical " + file.string() + " --exact-input --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["critical_counts"] == nlohmann::json::array({4, 6, 4, 1}));
}

TEST_CASE("flow: the hand-traced path as JSON, and bad start points", "[apps][cli][flow]") {
  const fs::path file = write_file("flow.xy", "0 0\n2 0\n-1 8\n");
  const Run run = run_flowcert("flow " + file.string() + " --exact-input --from 1/2,1/10 --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["end"] == "infinity");
  REQUIRE(doc["pieces"].size() == 3);
  REQUIRE(doc["pieces"][1]["end"] == nlohmann::json::array({"1", "67/16"}));
  REQUIRE(doc["pieces"][2]["end"].is_null());
  REQUIRE(run_flowcert("flow " + file.string() + " --from 1").status == 2);
  REQUIRE(run_flowcert("flow " + file.string() + " --from 1,nan").status == 2);
  REQUIRE(run_flowcert("flow " + file.string()).status == 2);
}

TEST_CASE("stable: JSON with exact triangles, SVG well-formed, bad usage exits 2", "[apps][cli][stable]") {
  const fs::path file = write_file("acute.xy", "0 0\n4 0\n2 3\n");
  Run run = run_flowcert("stable " + file.string() + " --exact-input -o -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["stable_manifolds"].size() == 1);  // the one maximum
  REQUIRE(doc["stable_manifolds"][0]["triangles"].size() == 6);
  REQUIRE(doc["stable_manifolds"][0]["triangles"][0][2] == nlohmann::json::array({"2", "5/6"}));  // circumcenter
  const fs::path svg = scratch_dir() / "acute.svg";
  run = run_flowcert("stable " + file.string() + " -o " + svg.string());
  REQUIRE(run.status == 0);
  const std::string text = slurp(svg);
  REQUIRE(text.rfind("<?xml", 0) == 0);
  REQUIRE(std::count(text.begin(), text.end(), '<') == std::count(text.begin(), text.end(), '>'));
  REQUIRE(text.find("</svg>") != std::string::npos);
  // meshes for viewers: the six triangles, shared vertices, per-face manifold and index
  const fs::path ply = scratch_dir() / "acute.ply", off = scratch_dir() / "acute.off";
  REQUIRE(run_flowcert("stable " + file.string() + " --exact-input -o " + ply.string()).status == 0);
  const std::string mesh = slurp(ply);
  REQUIRE(mesh.rfind("ply\nformat ascii 1.0\n", 0) == 0);
  REQUIRE(mesh.find("element face 6\n") != std::string::npos);
  REQUIRE(mesh.find("element vertex 7\n") != std::string::npos);  // 3 sites, 3 edge midpoints, the circumcenter
  REQUIRE(mesh.find("3 0 1 2 0 2\n") != std::string::npos);       // first face: manifold 0, index 2
  REQUIRE(run_flowcert("stable " + file.string() + " --exact-input -o " + off.string()).status == 0);
  REQUIRE(slurp(off).find("\n7 6 0\n") != std::string::npos);
  REQUIRE(run_flowcert("stable " + file.string() + " -o out.txt").status == 2);
  REQUIRE(run_flowcert("stable " + file.string() + " --critical 99 -o -").status == 2);
  REQUIRE(run_flowcert("stable " + file.string() + " --index 3 -o -").status == 2);
}

TEST_CASE("stable in 3D: exact JSON cones, PLY/OFF meshes, SVG and bad usage exit 2", "[apps][cli][stable][stable3]") {
  const fs::path file = write_file("regular-tetrahedron.xyz", "1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n");
  Run run = run_flowcert("stable " + file.string() + " --exact-input -o -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["dimension"] == 3);
  REQUIRE(doc["stable_manifolds"].size() == 1);  // the one maximum, at the origin
  const auto& sm = doc["stable_manifolds"][0];
  REQUIRE(sm["index"] == 3);
  REQUIRE(sm["location"] == nlohmann::json::array({"0", "0", "0"}));
  REQUIRE(!sm["pieces"].empty());
  for (const auto& piece : sm["pieces"]) {
    REQUIRE(piece["dimension"] == 3);
    REQUIRE(piece.contains("cone_apex"));  // unweighted: a cone over a facet polygon with apex the site
  }
  run = run_flowcert("stable " + file.string() + " --exact-input --index 2 -o -");
  REQUIRE(run.status == 0);
  REQUIRE(nlohmann::json::parse(run.out)["stable_manifolds"].size() == 4);
  const fs::path ply = scratch_dir() / "tetra.ply", off = scratch_dir() / "tetra.off";
  REQUIRE(run_flowcert("stable " + file.string() + " --exact-input -o " + ply.string()).status == 0);
  const std::string mesh = slurp(ply);
  REQUIRE(mesh.rfind("ply\nformat ascii 1.0\n", 0) == 0);
  REQUIRE(mesh.find("property int manifold\nproperty int index\n") != std::string::npos);
  REQUIRE(run_flowcert("stable " + file.string() + " -o " + off.string()).status == 0);
  REQUIRE(slurp(off).rfind("OFF\n", 0) == 0);
  REQUIRE(run_flowcert("stable " + file.string() + " -o " + (scratch_dir() / "tetra.svg").string()).status == 2);
  REQUIRE_FALSE(fs::exists(scratch_dir() / "tetra.svg"));
  REQUIRE(run_flowcert("stable " + file.string() + " --index 4 -o -").status == 2);
  const fs::path flat = write_file("flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  REQUIRE(run_flowcert("stable " + flat.string() + " -o -").status == 2);
}
