// flowcert wrap: outputs (OFF/PLY/SVG, JSON with betti and euler_characteristic), bad input → exit 2
// naming the file, nothing half-written.
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

using namespace flowcert::testing;

TEST_CASE("flowcert wrap --original on a planar flower: SVG and JSON", "[wrap][cli]") {
  std::ostringstream points;
  points.precision(17);
  for (int k = 0; k < 120; ++k) {
    const double t = 2 * M_PI * (k + 0.3) / 120, r = 1 + 0.3 * std::cos(5 * t);
    points << r * std::cos(t) << " " << r * std::sin(t) << "\n";
  }
  const fs::path in = write_file("flower.xy", points.str());
  const fs::path svg = scratch_dir() / "flower-wrap.svg", json = scratch_dir() / "flower-wrap.json";
  const Run r = run_flowcert("wrap " + in.string() + " --original -o " + svg.string() + " --json " + json.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["variant"] == "original");
  REQUIRE(doc["betti"]["Z/2"] == std::vector<int>{1, 0, 0});
  REQUIRE(doc["euler_characteristic"] == 1);
  REQUIRE(doc["removed_per_dimension"][2].get<int>() > 0);
  const std::string picture = slurp(svg);
  REQUIRE(picture.find("class=\"removed\"") != std::string::npos);
  REQUIRE(picture.find("class=\"kept\"") != std::string::npos);
}

TEST_CASE("flowcert wrap: bad input exits 2 and names the file", "[wrap][cli]") {
  const fs::path nan = write_file("wrap-nan.xy", "0 0\n1 0\nnan 1\n");
  const fs::path out = scratch_dir() / "never.off";
  Run r = run_flowcert("wrap " + nan.string() + " --original -o " + out.string());
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("wrap-nan.xy") != std::string::npos);
  const fs::path ok = write_file("wrap-ok.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n");
  r = run_flowcert("wrap " + ok.string() + " -o " + out.string() + ".svg");  // SVG of 3D sites, before any work
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("SVG output is for planar sites") != std::string::npos);
  r = run_flowcert("wrap " + ok.string() + " --original -o " + (scratch_dir() / "x.svg").string());
  REQUIRE(r.status == 2);
  r = run_flowcert("wrap " + (scratch_dir() / "missing.xyz").string() + " --original -o " + out.string());
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("missing.xyz") != std::string::npos);
  REQUIRE_FALSE(fs::exists(out));
}

TEST_CASE("flowcert wrap: modified Wrap from Separate alone agrees with the oracle classes on a torus sample",
          "[wrap][cli][3d]") {
  // Fig. 6.5 as the thesis runs it: the outer medial-axis critical simplices from Separate (pole
  // classifier + saddle poset), no --surface; the same run with the certified ground truth keeps
  // the same simplices, and I has the solid torus's Betti numbers (1 1 0 0, from the surface).
  const fs::path in = scratch_dir() / "wrap-torus.xyz";
  if (!fs::exists(in)) REQUIRE(run_flowcert("sample --surface torus:R=2,r=0.7 --eps 0.3 -o " + in.string()).status == 0);
  const fs::path separate_json = scratch_dir() / "wrap-separate.json", truth_json = scratch_dir() / "wrap-truth.json";
  Run r = run_flowcert("wrap " + in.string() + " -o " + (scratch_dir() / "ws.off").string() + " --json " + separate_json.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  r = run_flowcert("wrap " + in.string() + " --surface torus:R=2,r=0.7 -o " + (scratch_dir() / "wt.off").string() +
                   " --json " + truth_json.string());
  REQUIRE(r.status == 0);
  const auto by_separate = nlohmann::json::parse(slurp(separate_json)), by_truth = nlohmann::json::parse(slurp(truth_json));
  CHECK(by_separate["classification"].get<std::string>().rfind("Separate", 0) == 0);
  CHECK(by_truth["classification"].get<std::string>().rfind("certified ground truth", 0) == 0);
  CHECK(by_separate["outer_medial_critical_simplices"] == by_truth["outer_medial_critical_simplices"]);
  CHECK(by_separate["kept_per_dimension"] == by_truth["kept_per_dimension"]);
  CHECK(by_separate["betti"]["Z/2"] == nlohmann::json::array({1, 1, 0, 0}));
}
