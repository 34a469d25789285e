// flowcert reconstruct / flowcert core on a certified ellipse sample: Σ̃ a closed curve with the
// Betti numbers of a circle, S̃ and the core those of a disk (the ellipse's, not the code's), the
// exact JSON re-read by `flowcert homology`; on a torus sample in R³ Σ̃ a closed orientable genus-1
// surface and the core a circle; exit 2 with a clear message for SVG output of 3D input, a bad
// --extend and a bad output extension, writing nothing.
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace flowcert::testing;

namespace {

fs::path ellipse_sample() {
  const fs::path file = scratch_dir() / "reconstruct-ellipse.xy";
  if (!fs::exists(file)) REQUIRE(run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.1 -o " + file.string()).status == 0);
  return file;
}

}  // namespace

TEST_CASE("reconstruct: Σ̃ of an ellipse sample is one closed curve, S̃ a disk", "[apps][cli][reconstruct]") {
  const fs::path file = ellipse_sample(), svg = scratch_dir() / "rec.svg", mesh = scratch_dir() / "rec.json",
                 volume = scratch_dir() / "rec-volume.off";
  const Run run = run_flowcert("reconstruct " + file.string() + " -o " + mesh.string() + " --volume " + volume.string() +
                               " --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["surface"]["closed_curve"] == true);
  CHECK(doc["surface"]["betti"] == nlohmann::json::array({1, 1}));
  CHECK(doc["volume"]["betti"] == nlohmann::json::array({1, 0, 0}));
  CHECK(doc["inconsistencies"].empty());
  CHECK(doc["separation"]["inner_medial"].size() > 0);
  // the exact output is a complex `flowcert homology` reads on its own
  const Run homology = run_flowcert("homology " + mesh.string() + " --json -");
  REQUIRE(homology.status == 0);
  CHECK(nlohmann::json::parse(homology.out)["betti"]["Z2"] == nlohmann::json::array({1, 1}));
  CHECK(slurp(volume).rfind("OFF\n", 0) == 0);
  REQUIRE(run_flowcert("reconstruct " + file.string() + " -o " + svg.string()).status == 0);
  CHECK(slurp(svg).find("<line class=\"edge\"") != std::string::npos);
}

TEST_CASE("core: the inner medial-axis core of an ellipse sample is contractible, extended or not", "[apps][cli][core]") {
  const fs::path file = ellipse_sample();
  for (const std::string extend : {"", " --extend angle=120", " --extend ratio=1/4,angle=100"}) {
    const Run run = run_flowcert("core " + file.string() + extend + " --json -");
    INFO("core" << extend << ": " << run.err);
    REQUIRE(run.status == 0);
    const auto doc = nlohmann::json::parse(run.out);
    CHECK(doc["betti"] == nlohmann::json::array({1, 0}));
    CHECK(doc["euler_characteristic"] == 1);
    if (!extend.empty()) CHECK(doc["extension"]["edges"].get<int>() > 0);
  }
}

TEST_CASE("reconstruct / core in R³: a torus sample gives a closed orientable genus-1 Σ̃ and a core circle",
          "[apps][cli][reconstruct][3d]") {
  // torus R = 2, r = 0.7 at certified ε ≈ 0.27: Σ is a torus (genus 1, Betti 1 2 1) and the
  // solid it bounds has Betti 1 1 0 — the surface's numbers, not the code's.
  const fs::path file = scratch_dir() / "reconstruct-torus.xyz", mesh = scratch_dir() / "rec-torus.off";
  if (!fs::exists(file)) REQUIRE(run_flowcert("sample --surface torus:R=2,r=0.7 --eps 0.3 -o " + file.string()).status == 0);
  const Run run = run_flowcert("reconstruct " + file.string() + " -o " + mesh.string() + " --json -");
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["surface"]["betti"] == nlohmann::json::array({1, 2, 1}));
  CHECK(doc["surface"]["manifold"] == true);
  CHECK(doc["surface"]["closed"] == true);
  CHECK(doc["surface"]["orientable"] == true);
  CHECK(doc["surface"]["genus"] == 1);
  CHECK(doc["inconsistencies"].empty());
  CHECK(slurp(mesh).rfind("OFF\n", 0) == 0);
  CHECK(doc["general_position"]["holds"] == true);
  // five cospherical sites (a cube's corners and the opposite one): reported, not tie-broken
  const fs::path cospherical = write_file("reconstruct-cospherical.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n");
  const Run degenerate = run_flowcert("reconstruct " + cospherical.string() + " --json -");
  REQUIRE(degenerate.status == 0);
  const auto d = nlohmann::json::parse(degenerate.out);
  CHECK(d["general_position"]["holds"] == false);
  CHECK(d["general_position"]["events"][0].get<std::string>().find("Assumption 1.3") != std::string::npos);
  const Run core = run_flowcert("core " + file.string() + " --json -");
  INFO(core.err);
  REQUIRE(core.status == 0);
  const auto c = nlohmann::json::parse(core.out);
  std::vector<int> betti = c["betti"].get<std::vector<int>>();
  betti.resize(3, 0);  // a 1-complex lists two numbers; inner 1-saddles add triangles
  CHECK(betti == std::vector<int>{1, 1, 0});
  CHECK(c["inner_maxima"].get<int>() > 0);
  // --extend in R³: ratio ≥ 2 selects no facet (‖p − q‖ ≤ 2‖v − p‖ at every Voronoi vertex v of
  // V(pq)), so the extended core is the core
  const Run extended = run_flowcert("core " + file.string() + " --extend ratio=2 --json -");
  INFO(extended.err);
  REQUIRE(extended.status == 0);
  const auto x = nlohmann::json::parse(extended.out);
  CHECK(x["betti"] == c["betti"]);
  CHECK(x["euler_characteristic"] == c["euler_characteristic"]);
  CHECK(x["extension"]["facets"] == 0);
  CHECK(x["extension"]["facets_bounded"].get<int>() > 0);
  CHECK(x["extension"]["ratio"] == "2");
  const Run bad = run_flowcert("core " + file.string() + " --extend ratio=0");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("ratio must be positive") != std::string::npos);
}

TEST_CASE("reconstruct / core: an empty result is refused as a mesh, not written unreadable", "[apps][cli][reconstruct][hostile]") {
  // Three exact, almost collinear points (fuzz regression reconstruct/empty_complex_written): Σ̃
  // and the core are empty, and an empty OFF/PLY/JSON mesh is one FlowCert's readers refuse.
  const fs::path file = write_file("empty-core.xyz", "-2 3\n-1 -3\n-2251799813685249/1125899906842624 3377699720527871/1125899906842624\n");
  for (const char* command : {"core", "reconstruct"})
    for (const char* extension : {".ply", ".off", ".json"}) {
      INFO(command << " " << extension);
      const fs::path out = scratch_dir() / (std::string("empty-") + command + extension);
      const Run run = run_flowcert(std::string(command) + " " + file.string() + " --exact-input -o " + out.string());
      CHECK(run.status == 2);
      CHECK(run.err.find("the complex is empty") != std::string::npos);
      CHECK_FALSE(fs::exists(out));
    }
  const Run summary = run_flowcert("core " + file.string() + " --exact-input --json -");
  CHECK(summary.status == 0);
  CHECK(nlohmann::json::parse(summary.out)["betti"].empty());
}

TEST_CASE("reconstruct / core: bad input exits 2 with one clear message and writes nothing", "[apps][cli][reconstruct]") {
  const fs::path cube = write_file("reconstruct-3d.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n");
  const fs::path out = scratch_dir() / "never-written.svg";
  Run run = run_flowcert("core " + cube.string() + " -o " + out.string());
  CHECK(run.status == 2);
  CHECK(run.err.find("planar") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  run = run_flowcert("reconstruct " + cube.string() + " -o " + out.string());  // Σ̃ in R³: no SVG
  CHECK(run.status == 2);
  CHECK(run.err.find("planar complexes") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  run = run_flowcert("reconstruct " + cube.string() + " --volume v.off");
  CHECK(run.status == 2);
  CHECK(run.err.find("not triangulated") != std::string::npos);
  const fs::path file = ellipse_sample();
  run = run_flowcert("core " + file.string() + " --extend angle=200");
  CHECK(run.status == 2);
  CHECK(run.err.find("(0, 180)") != std::string::npos);
  run = run_flowcert("core " + file.string() + " --extend speed=3");
  CHECK(run.status == 2);
  CHECK(run.err.find("unknown condition") != std::string::npos);
  run = run_flowcert("reconstruct " + file.string() + " -o out.png");
  CHECK(run.status == 2);
  CHECK(run.err.find(".json, .off, .ply or .svg") != std::string::npos);
}
