// flowcert diagnose on a certified torus sample: the coloured PLY map reads back through
// `flowcert homology` with every sample point at its coordinates; the certified necessary ε is at
// most the certificate's; reconstruct --separate oriented-poles gives the poset rule's genus-1
// surface there; exit 2 with a clear message for planar input, writing nothing.
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace flowcert::testing;

namespace {

fs::path torus_sample() {
  const fs::path file = scratch_dir() / "diagnose-torus.xyz";
  if (!fs::exists(file))
    REQUIRE(run_flowcert("sample --surface torus:R=2,r=0.7 --eps 0.2 -o " + file.string()).status == 0);
  return file;
}

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

}  // namespace

TEST_CASE("diagnose: the map of a torus sample reads back with every point, the necessary epsilon under the certificate",
          "[apps][cli][diagnose]") {
  const fs::path file = torus_sample(), map = scratch_dir() / "diagnose-map.ply";
  const Run run = run_flowcert("diagnose " + file.string() + " --surface torus:R=2,r=0.7 --map " + map.string() + " --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  const std::size_t n = line_count(file);
  REQUIRE(doc["points"] == n);
  CHECK(doc["sampling"]["verdict"] == "within-estimate");
  // printed bounds are rounded outward, so the comparison is safe as decimals
  REQUIRE(std::stod(doc["sampling"]["epsilon_necessary_lower"].get<std::string>()) <=
          std::stod(doc["certified_epsilon"]["upper"].get<std::string>()));
  CHECK(doc["separation"]["components"].get<int>() >= 2);
  CHECK(doc["oriented_poles"]["joins"].empty());
  const Run back = run_flowcert("homology " + map.string() + " --json -");
  REQUIRE(back.status == 0);
  const auto h = nlohmann::json::parse(back.out);
  CHECK(h["betti"]["Z2"][0] == n);  // a point cloud: one component per sample point, none merged
  CHECK(h["duplicate_vertices_merged"] == 0);
  // the first vertex line holds the first sample point's coordinates as written
  std::ifstream in(map), points(file);
  std::string line, first_point;
  while (std::getline(in, line) && line != "end_header") {}
  std::getline(in, line);
  while (std::getline(points, first_point) && first_point[0] == '#') {}
  std::istringstream a(line), b(first_point);
  for (int k = 0; k < 3; ++k) {
    double x = 0, y = 0;
    a >> x;
    b >> y;
    CHECK(x == y);
  }
}

TEST_CASE("reconstruct --separate oriented-poles agrees with the poset rule on a torus sample", "[apps][cli][diagnose]") {
  const fs::path file = torus_sample();
  const Run poset = run_flowcert("reconstruct " + file.string() + " --json -");
  const Run oriented = run_flowcert("reconstruct " + file.string() + " --separate oriented-poles --json -");
  REQUIRE(poset.status == 0);
  REQUIRE(oriented.status == 0);
  const auto p = nlohmann::json::parse(poset.out), o = nlohmann::json::parse(oriented.out);
  CHECK(o["separation"]["rule"]["outside_thesis_guarantees"] == true);
  CHECK(o["inner_critical_points"] == p["inner_critical_points"]);
  CHECK(o["surface"]["genus"] == 1);
  CHECK(o["surface"]["closed"] == true);
  CHECK(o["surface"]["f_vector"] == p["surface"]["f_vector"]);
}

TEST_CASE("diagnose refuses planar input and oriented-poles refuses the plane, writing nothing", "[apps][cli][diagnose]") {
  const fs::path planar = write_file("diagnose-planar.xy", "0 0\n1 0\n0 1\n1 1.5\n"), map = scratch_dir() / "planar-map.ply";
  const Run run = run_flowcert("diagnose " + planar.string() + " --map " + map.string());
  CHECK(run.status == 2);
  CHECK(run.err.find("samples in R³") != std::string::npos);
  CHECK(!fs::exists(map));
  const Run rec = run_flowcert("reconstruct " + planar.string() + " --separate oriented-poles");
  CHECK(rec.status == 2);
  CHECK(rec.err.find("--separate oriented-poles") != std::string::npos);
  const Run bad = run_flowcert("reconstruct " + planar.string() + " --separate guess");
  CHECK(bad.status == 2);
}

TEST_CASE("reconstruct stops on a noisy sample with the reason unless --force, writing nothing", "[apps][cli][diagnose]") {
  // the torus sample moved along the tube's normal by a deterministic ±0.15 (21 % of r = 0.7)
  std::ifstream in(torus_sample());
  std::ostringstream noisy;
  int k = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double x, y, z;
    s >> x >> y >> z;
    const double rho = std::hypot(x, y), nx = x - 2 * x / rho, ny = y - 2 * y / rho, nz = z;
    const double nn = std::sqrt(nx * nx + ny * ny + nz * nz), t = 0.15 * std::sin(12.9898 * ++k);
    noisy << std::setprecision(17) << x + t * nx / nn << " " << y + t * ny / nn << " " << z + t * nz / nn << "\n";
  }
  const fs::path file = write_file("diagnose-noisy.xyz", noisy.str()), out = scratch_dir() / "noisy-sigma.off";
  const Run diagnose = run_flowcert("diagnose " + file.string() + " --sampling-only --json -");
  REQUIRE(diagnose.status == 0);
  CHECK(nlohmann::json::parse(diagnose.out)["sampling"]["verdict"] == "noisy-or-unresolved");
  const Run run = run_flowcert("reconstruct " + file.string() + " -o " + out.string());
  CHECK(run.status == 2);
  CHECK(run.err.find("noisy or unresolved sample") != std::string::npos);
  CHECK(run.err.find("--force") != std::string::npos);
  CHECK(!fs::exists(out));
}
