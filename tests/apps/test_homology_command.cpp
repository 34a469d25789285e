// `flowcert homology`: through the command's callback and through the installed binary
// (exit codes, messages, the JSON document, nothing written on failure).
#include "flowcert/apps/commands.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/point_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() / ("flowcert-homology-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Parses `args` as the command line after "flowcert" and runs the homology callback.
int run_homology(std::vector<std::string> args) {
  CLI::App app;
  const flowcert::app::Command command = flowcert::app::register_homology(app);
  args.insert(args.begin(), "flowcert");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  // as main does: outputs are staged by the command and committed when it returns
  try {
    const int code = command();
    flowcert::app::commit_outputs();
    return code;
  } catch (...) {
    flowcert::app::discard_outputs();
    throw;
  }
}

struct Run {
  int exit_code;
  std::string err;
};

// Runs the flowcert binary with `args` (shell-quoted by the caller), capturing stderr.
Run run_binary(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string command = std::string("'") + FLOWCERT_BINARY + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(err)};
}

const std::string kData = FLOWCERT_TEST_DATA_DIR;

}  // namespace

TEST_CASE("homology of eight.off (CGAL data): closed, orientable, genus 2", "[apps][homology]") {
  // The file lists V = 315 vertices and F = 634 triangles; a closed triangulated surface has
  // E = 3F/2 = 951, so chi = 315 - 951 + 634 = -2 and the genus is (2 - chi)/2 = 2.
  const fs::path dir = scratch_dir();
  const fs::path json = dir / "eight.json";
  REQUIRE(run_homology({"homology", kData + "/eight.off", "--json", json.string(), "--quiet"}) == 0);
  const nlohmann::json doc = nlohmann::json::parse(read_text(json));
  REQUIRE(doc["f_vector"] == nlohmann::json({315, 951, 634}));
  REQUIRE(doc["euler_characteristic"] == -2);
  REQUIRE(doc["betti"]["Z2"] == nlohmann::json({1, 4, 1}));
  REQUIRE(doc["betti"]["Z3"] == nlohmann::json({1, 4, 1}));
  REQUIRE(doc["betti_differ_in_dimensions"].empty());
  REQUIRE(doc["components"] == 1);
  REQUIRE(doc["is_manifold"] == true);
  REQUIRE(doc["is_closed"] == true);
  REQUIRE(doc["orientable"] == true);
  REQUIRE(doc["genus"] == 2);
  REQUIRE(doc["crosscaps"].is_null());
  REQUIRE(doc["boundary_edges"] == 0);
  fs::remove_all(dir);
}

TEST_CASE("homology of mpi.off (CGAL data, polygons): fan-triangulated torus", "[apps][homology]") {
  // 90 vertices and 52 polygons with 284 corners in all: E = 284/2 = 142, chi = 90 - 142 + 52
  // = 0: a torus. Fanning an n-gon gives n - 2 triangles: 284 - 2*52 = 180 triangles.
  const fs::path dir = scratch_dir();
  const fs::path json = dir / "mpi.json";
  REQUIRE(run_homology({"homology", kData + "/mpi.off", "--json", json.string(), "--quiet"}) == 0);
  const nlohmann::json doc = nlohmann::json::parse(read_text(json));
  REQUIRE(doc["f_vector"] == nlohmann::json({90, 270, 180}));
  REQUIRE(doc["euler_characteristic"] == 0);
  REQUIRE(doc["polygons_fan_triangulated"].get<int>() > 0);
  REQUIRE(doc["is_closed"] == true);
  REQUIRE(doc["orientable"] == true);
  REQUIRE(doc["genus"] == 1);
  fs::remove_all(dir);
}

TEST_CASE("homology of a JSON projective plane reports where Z/2 and Z/3 differ", "[apps][homology]") {
  const fs::path dir = scratch_dir();
  const fs::path input = write_file(dir / "rp2.json", R"({"vertices": [[0],[1],[2],[3],[4],[5]],
    "simplices": [[0,1,2],[0,2,3],[0,3,4],[0,4,5],[0,5,1],[1,2,4],[2,3,5],[3,4,1],[4,5,2],[5,1,3]]})");
  const fs::path json = dir / "rp2.out.json";
  REQUIRE(run_homology({"homology", input.string(), "--json", json.string(), "--quiet"}) == 0);
  const nlohmann::json doc = nlohmann::json::parse(read_text(json));
  REQUIRE(doc["betti"]["Z2"] == nlohmann::json({1, 1, 1}));
  REQUIRE(doc["betti"]["Z3"] == nlohmann::json({1, 0, 0}));
  REQUIRE(doc["betti_differ_in_dimensions"] == nlohmann::json({1, 2}));
  REQUIRE(doc["orientable"] == false);
  REQUIRE(doc["genus"].is_null());
  REQUIRE(doc["crosscaps"] == 1);
  fs::remove_all(dir);
}

TEST_CASE("homology: malformed input throws InputError naming file and line", "[apps][homology]") {
  const fs::path dir = scratch_dir();
  const fs::path bad = write_file(dir / "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const fs::path json = dir / "out.json";
  REQUIRE_THROWS_WITH(run_homology({"homology", bad.string(), "--json", json.string()}),
                      Catch::Contains("bad.off:6: vertex index 7 out of range"));
  REQUIRE_FALSE(fs::exists(json));  // nothing half-written
  REQUIRE_THROWS_AS(run_homology({"homology", (dir / "mesh.stl").string()}), flowcert::InputError);
  fs::remove_all(dir);
}

TEST_CASE("flowcert homology binary: exit codes 0 and 2, one clear message", "[apps][homology][binary]") {
  const fs::path dir = scratch_dir();
  const fs::path json = dir / "out.json";
  const Run ok = run_binary("homology '" + kData + "/eight.off' --json '" + json.string() + "'", dir);
  REQUIRE(ok.exit_code == 0);
  REQUIRE(nlohmann::json::parse(read_text(json))["genus"] == 2);

  fs::remove(json);
  const fs::path nan = write_file(dir / "nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  const Run bad = run_binary("homology '" + nan.string() + "' --json '" + json.string() + "'", dir);
  REQUIRE(bad.exit_code == 2);
  REQUIRE_THAT(bad.err, Catch::Contains("nan.off:4: bad coordinate 'nan'"));
  REQUIRE(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);  // one line
  REQUIRE_FALSE(fs::exists(json));

  const fs::path empty = write_file(dir / "empty.ply", "");
  REQUIRE(run_binary("homology '" + empty.string() + "'", dir).exit_code == 2);
  REQUIRE(run_binary("homology", dir).exit_code == 2);  // FILE is required
  REQUIRE(run_binary("homology '" + (dir / "missing.off").string() + "'", dir).exit_code == 2);
  fs::remove_all(dir);
}
