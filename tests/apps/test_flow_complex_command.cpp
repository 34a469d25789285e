// flowcert complex / flowcert unstable: exact JSON for a hand-checked triangle, a well-formed
// SVG, weighted planar sites by Outflow, and exit 2 (with a clear message) for bad usage.
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace flowcert::testing;

TEST_CASE("unstable --index 0: each site's exact Voronoi cell and the flow of its vertices", "[apps][cli][poset][unstable]") {
  const fs::path file = write_file("unstable-square.xy", "0 0\n4 0\n0 4\n4 4\n2 1\n");
  const Run run = run_flowcert("unstable " + file.string() + " --exact-input --index 0 -o -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["unstable_manifolds"].size() == 5);
  for (const auto& um : doc["unstable_manifolds"]) {
    REQUIRE(um["index"] == 0);
    REQUIRE(um["flow_lines"].size() == um["voronoi_cell"].size());
    if (um["critical_simplex"][0] == 4) REQUIRE(um["rays"].empty());  // the inner site: a bounded cell
    else REQUIRE(um["rays"].size() == 2);
  }
  const fs::path svg = scratch_dir() / "unstable-sites.svg";
  REQUIRE(run_flowcert("unstable " + file.string() + " --index 0 -o " + svg.string()).status == 0);
  REQUIRE(slurp(svg).find("<polygon") != std::string::npos);
}

TEST_CASE("complex: cells with infinity and the incidences of an acute triangle", "[apps][cli][poset]") {
  const fs::path file = write_file("poset-acute.xy", "0 0\n4 0\n2 3\n");
  const Run run = run_flowcert("complex " + file.string() + " --exact-input --json -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["cells"].size() == 8);  // 3 sites, 3 saddles, 1 maximum, ∞
  const std::size_t infinity = doc["infinity"];
  REQUIRE(doc["cells"][infinity]["at_infinity"] == true);
  REQUIRE(doc["incidences"].size() == 18);
  std::size_t maximum = 0;
  for (const auto& c : doc["cells"])
    if (c["index"] == 2 && !c.contains("at_infinity")) {
      maximum = c["id"];
      REQUIRE(c["location"] == nlohmann::json::array({"2", "5/6"}));
    }
  std::size_t below_max = 0, below_infinity = 0;
  for (const auto& i : doc["incidences"]) {
    below_max += i[1] == maximum;
    below_infinity += i[1] == infinity;
  }
  REQUIRE(below_max == 6);
  REQUIRE(below_infinity == 6);
}

TEST_CASE("unstable: the saddles' exact polylines, SVG, weighted planar Outflow, and exit 2 for weighted 3D input", "[apps][cli][poset][unstable]") {
  const fs::path file = write_file("unstable-acute.xy", "0 0\n4 0\n2 3\n");
  Run run = run_flowcert("unstable " + file.string() + " --exact-input -o -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["unstable_manifolds"].size() == 3);
  bool seen = false;
  for (const auto& um : doc["unstable_manifolds"]) {
    REQUIRE(um["branches"].size() == 2);
    std::size_t to_max = 0, to_infinity = 0;
    for (const auto& b : um["branches"]) {
      REQUIRE(b["polyline"][0] == um["location"]);
      if (b["ends_at"] == "infinity") {
        ++to_infinity;
        REQUIRE(b.contains("ray_direction"));
      } else {
        ++to_max;
        REQUIRE(b["ends_at"] == nlohmann::json::array({0, 1, 2}));
        REQUIRE(b["polyline"].back() == nlohmann::json::array({"2", "5/6"}));
      }
    }
    REQUIRE(to_max == 1);
    REQUIRE(to_infinity == 1);
    if (um["location"] == nlohmann::json::array({"2", "0"})) seen = true;
  }
  REQUIRE(seen);
  const fs::path svg = scratch_dir() / "unstable.svg";
  run = run_flowcert("unstable " + file.string() + " -o " + svg.string());
  REQUIRE(run.status == 0);
  const std::string text = slurp(svg);
  REQUIRE(text.rfind("<?xml", 0) == 0);
  REQUIRE(std::count(text.begin(), text.end(), '<') == std::count(text.begin(), text.end(), '>'));
  REQUIRE(text.find("<polyline") != std::string::npos);

  const fs::path cube = write_file("unstable-tetra.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  run = run_flowcert("unstable " + cube.string() + " -o out.svg");  // 3D: json, ply or off
  REQUIRE(run.status == 2);
  run = run_flowcert("complex " + cube.string() + " --exact-input --json -");  // 3D: implemented
  REQUIRE(run.status == 0);
  {
    const nlohmann::json doc = nlohmann::json::parse(run.out);
    REQUIRE(doc["dimension"] == 3);
    REQUIRE(doc["cells"].size() == doc["infinity"].get<std::size_t>() + 1);
  }
  // weighted planar sites: the stable complex, and Um by the planar Outflow (exact JSON, SVG);
  // p = (0,0) with weight 3/2 and q = (1,0): the edge V(pq) is transversal into V(q), swept
  const fs::path weighted = write_file("unstable-weighted.xyw", "0 0 3/2\n1 0 0\n1/2 3 0\n1/2 -3 0\n");
  run = run_flowcert("complex " + weighted.string() + " --weighted --exact-input --json -");
  REQUIRE(run.status == 0);
  REQUIRE(nlohmann::json::parse(run.out)["weighted"] == true);
  run = run_flowcert("unstable " + weighted.string() + " --weighted --exact-input --index 0 -o -");
  REQUIRE(run.status == 0);
  {
    const nlohmann::json doc = nlohmann::json::parse(run.out);
    REQUIRE(doc["weighted"] == true);
    bool swept = false;
    for (const auto& um : doc["unstable_manifolds"]) {
      REQUIRE(um["index"] == 0);
      REQUIRE(!um["regions"].empty());
      swept |= um["transversal_sweeps"].get<int>() > 0;
    }
    REQUIRE(swept);
  }
  const fs::path weighted_svg = scratch_dir() / "unstable-weighted.svg";
  REQUIRE(run_flowcert("unstable " + weighted.string() + " --weighted --exact-input --index 0 -o " + weighted_svg.string()).status == 0);
  const std::string drawn = slurp(weighted_svg);
  REQUIRE(drawn.find("<polygon") != std::string::npos);
  REQUIRE(std::count(drawn.begin(), drawn.end(), '<') == std::count(drawn.begin(), drawn.end(), '>'));
  const fs::path weighted_3d = write_file("unstable-weighted-3d.xyzw", "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0.1\n");
  run = run_flowcert("unstable " + weighted_3d.string() + " --weighted --exact-input --index 1 -o -");
  REQUIRE(run.status == 0);  // weighted Outflow in R³ (algorithms/manifolds/unstable_weighted_3.h)
  {
    const nlohmann::json doc = nlohmann::json::parse(run.out);
    REQUIRE(doc["weighted"] == true);
    REQUIRE(!doc["unstable_manifolds"].empty());
    for (const auto& um : doc["unstable_manifolds"]) {
      REQUIRE(um["index"] == 1);
      REQUIRE(!um["pieces"].empty());
      for (const auto& piece : um["pieces"])
        for (const auto& x : piece["convex_hull_of"]) REQUIRE(x.size() == 3);
    }
  }
  const fs::path weighted_ply = scratch_dir() / "unstable-weighted-3d.ply";
  REQUIRE(run_flowcert("unstable " + weighted_3d.string() + " --weighted --exact-input --index 0 -o " + weighted_ply.string()).status == 0);
  REQUIRE(slurp(weighted_ply).rfind("ply\n", 0) == 0);
  REQUIRE(run_flowcert("unstable " + file.string() + " -o out.txt").status == 2);
  REQUIRE(run_flowcert("unstable " + file.string() + " --index 3 -o -").status == 2);
  REQUIRE(run_flowcert("unstable " + file.string() + " --critical 99 -o -").status == 2);
}

TEST_CASE("unstable on a 3D file: exact JSON, PLY with per-face manifold ids, exit 2 on bad usage", "[apps][cli][unstable][unstable3]") {
  // An acute tetrahedron: 4 sites, 6 saddles of index 1 (the Gabriel edges), 4 of index 2, 1 maximum.
  const fs::path file = write_file("unstable-acute.xyz", "0 0 0\n4 0 0\n2 4 0\n2 1 3\n");
  Run run = run_flowcert("unstable " + file.string() + " --exact-input --index 1 -o -");
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["unstable_manifolds"].size() == 6);
  for (const auto& um : doc["unstable_manifolds"]) {
    REQUIRE(um["index"] == 1);
    REQUIRE(!um["polygons"].empty());
    REQUIRE(um["contains_infinity"] == true);
    // the maximum z = (2, 3/2, 1/2) (circumcenter of the four sites, by hand) is in every saddle's Um
    REQUIRE(std::find(um["contains_critical"].begin(), um["contains_critical"].end(), nlohmann::json::array({0, 1, 2, 3})) !=
            um["contains_critical"].end());
    bool direction = false;
    for (const auto& p : um["polygons"])
      for (const auto& v : p["vertices"]) direction |= v.contains("direction");
    REQUIRE(direction);  // the facets of hull edges are unbounded
  }
  run = run_flowcert("unstable " + file.string() + " --exact-input --index 3 -o -");
  REQUIRE(run.status == 0);
  REQUIRE(nlohmann::json::parse(run.out)["unstable_manifolds"][0]["location"] == nlohmann::json::array({"2", "3/2", "1/2"}));
  const fs::path ply = scratch_dir() / "unstable3.ply";
  REQUIRE(run_flowcert("unstable " + file.string() + " --index 0 -o " + ply.string()).status == 0);
  const std::string text = slurp(ply);
  REQUIRE(text.rfind("ply\n", 0) == 0);
  REQUIRE(text.find("property int manifold") != std::string::npos);
  const fs::path off = scratch_dir() / "unstable3.off";
  REQUIRE(run_flowcert("unstable " + file.string() + " -o " + off.string()).status == 0);
  REQUIRE(slurp(off).rfind("OFF\n", 0) == 0);
  const fs::path bad = scratch_dir() / "never-written.ply";
  REQUIRE(run_flowcert("unstable " + file.string() + " --index 4 -o " + bad.string()).status == 2);
  REQUIRE(run_flowcert("unstable " + file.string() + " --critical 999 -o " + bad.string()).status == 2);
  REQUIRE_FALSE(fs::exists(bad));
  const fs::path flat = write_file("unstable-flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  REQUIRE(run_flowcert("unstable " + flat.string() + " -o -").status == 2);
}
