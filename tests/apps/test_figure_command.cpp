// `flowcert figure` and `flowcert export` end to end: the SVG is well-formed (libxml2, strict)
// and holds one marker per critical point, with counts, classes and stable-manifold triangles
// compared against the independent commands `critical`, `classify` and `stable` on the same
// sample file; PLY and VTK exports parsed back; exit 2 for bad usage and unimplemented kinds.
#include "support/cli_run.h"
#include "support/xml.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

using namespace flowcert::testing;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const char* kEllipse = "ellipse:a=2,b=1";

/// A certified ellipse sample (the same sampler and seed as `figure --surface --eps`).
fs::path ellipse_sample(double eps, const std::string& name) {
  const fs::path points = scratch_dir() / name;
  std::ostringstream args;
  args << "sample --surface " << kEllipse << " --eps " << eps << " --quiet -o " << points.string();
  REQUIRE(run_flowcert(args.str()).status == 0);
  return points;
}

json critical_json(const fs::path& points) {
  const fs::path out = scratch_dir() / "critical.json";
  REQUIRE(run_flowcert("critical " + points.string() + " --json " + out.string()).status == 0);
  return json::parse(slurp(out));
}

std::string figure(const std::string& arguments, const std::string& name) {
  const fs::path svg = scratch_dir() / name;
  const Run r = run_flowcert("figure " + arguments + " -o " + svg.string());
  INFO("figure " << arguments << ": " << r.err);
  REQUIRE(r.status == 0);
  return slurp(svg);
}

std::map<std::string, std::size_t> tally(const std::vector<std::string>& values) {
  std::map<std::string, std::size_t> out;
  for (const std::string& v : values) out[v] += 1;
  return out;
}

}  // namespace

TEST_CASE("figure critical: one marker per critical point, classes from the ground truth", "[report][figure]") {
  const fs::path points = ellipse_sample(0.15, "e15.xy");
  const json critical = critical_json(points);
  const std::string svg = figure("critical --points " + points.string() + " --surface " + kEllipse, "c.svg");
  const XmlDocument doc(svg);
  INFO(doc.error());
  REQUIRE(doc.ok());
  REQUIRE(doc.root_name() == "svg");
  REQUIRE(doc.count("/*[local-name()='svg']/*[local-name()='title']") == 1);
  REQUIRE(doc.count(with_class("g", "legend")) == 1);
  REQUIRE(doc.count(with_class("g", "legend-entry")) >= 6);
  REQUIRE(doc.count(with_class("path", "true-curve")) == 1);
  // one marker per critical point, per index as `flowcert critical` counts them
  const auto indices = tally(doc.values(with_class("*", "critical") + "/@data-index"));
  std::size_t total = 0;
  for (std::size_t k = 0; k < critical["critical_counts"].size(); ++k) {
    const std::size_t expected = critical["critical_counts"][k].get<std::size_t>();
    INFO("index " << k);
    REQUIRE(indices.count(std::to_string(k)) == (expected > 0 ? 1u : 0u));
    if (expected > 0) REQUIRE(indices.at(std::to_string(k)) == expected);
    total += expected;
  }
  REQUIRE(doc.count(with_class("*", "critical")) == total);
  REQUIRE(critical["critical_counts"][0].get<std::size_t>() == doc.count(with_class("circle", "critical")));
  // classes: the ground truth of `flowcert classify --surface`, point by point in aggregate
  const fs::path classified = scratch_dir() / "classify.json";
  REQUIRE(run_flowcert("classify " + points.string() + " --surface " + kEllipse + " --json " + classified.string())
              .status == 0);
  std::map<std::string, std::size_t> truth;
  const json labels = json::parse(slurp(classified));
  for (const auto& c : labels["critical_points"]) truth[c["truth"].get<std::string>()] += 1;
  REQUIRE(tally(doc.values(with_class("*", "critical") + "/@data-class")) == truth);
  REQUIRE(truth["inner-medial"] > 0);
  // every sample point is an index-0 surface critical point
  for (const std::string& c : doc.values(with_class("circle", "critical") + "/@data-class")) REQUIRE(c == "surface");
  // drawn from --surface --eps directly, the same sample gives the same markers
  const XmlDocument direct(figure(std::string("critical --surface ") + kEllipse + " --eps 0.15 --seed 1", "d.svg"));
  REQUIRE(direct.ok());
  REQUIRE(direct.count(with_class("*", "critical")) == total);
}

TEST_CASE("figure critical without a surface labels by the pole classifier", "[report][figure]") {
  const fs::path points = ellipse_sample(0.15, "p15.xy");
  const XmlDocument doc(figure("critical --points " + points.string(), "p.svg"));
  REQUIRE(doc.ok());
  REQUIRE(doc.values(with_class("g", "critical-points") + "/@data-labels") == std::vector<std::string>{"pole classifier"});
  REQUIRE(doc.count(with_class("path", "true-curve")) == 0);  // no surface, no curve
  const fs::path classified = scratch_dir() / "classify-poles.json";
  REQUIRE(run_flowcert("classify " + points.string() + " --json " + classified.string()).status == 0);
  const json counts = json::parse(slurp(classified)).at("counts");
  const auto classes = tally(doc.values(with_class("*", "critical") + "/@data-class"));
  for (const auto& [label, n] : counts.items()) REQUIRE(classes.at(label) == n.get<std::size_t>());
  REQUIRE(classes.count("inner-medial") == 0);
}

TEST_CASE("figure flow traces one exact flow line per start point", "[report][figure]") {
  const fs::path points = ellipse_sample(0.2, "f20.xy");
  const XmlDocument grid(figure("flow --points " + points.string() + " --surface " + kEllipse + " --grid 4", "g.svg"));
  REQUIRE(grid.ok());
  REQUIRE(grid.count(with_class("polyline", "flow-line")) == 16);
  REQUIRE(grid.count(with_class("*", "flow-start")) == 16);
  auto ends = tally(grid.values(with_class("polyline", "flow-line") + "/@data-end"));
  REQUIRE(ends["piece-limit"] == 0);
  REQUIRE(ends["critical-point"] > 0);  // grid points inside the curve flow to inner maxima
  REQUIRE(ends["critical-point"] + ends["infinity"] == 16);
  for (const std::string& n : grid.values(with_class("polyline", "flow-line") + "/@data-pieces")) REQUIRE(std::stoul(n) >= 1);
  const XmlDocument random(figure("flow --points " + points.string() + " --random 7 --seed 3", "r.svg"));
  REQUIRE(random.ok());
  REQUIRE(random.count(with_class("polyline", "flow-line")) == 7);
}

TEST_CASE("figure stable draws the Inflow triangles of every maximum", "[report][figure]") {
  const fs::path points = ellipse_sample(0.2, "s20.xy");
  const json critical = critical_json(points);
  const XmlDocument doc(figure("stable --points " + points.string() + " --surface " + kEllipse, "s.svg"));
  REQUIRE(doc.ok());
  REQUIRE(doc.count(with_class("g", "stable-manifold")) == critical["critical_counts"][2].get<std::size_t>());
  // the same triangles as `flowcert stable` computes on its own
  const fs::path exact = scratch_dir() / "sm.json";
  REQUIRE(run_flowcert("stable " + points.string() + " -o " + exact.string()).status == 0);
  std::size_t triangles = 0;
  const json manifolds = json::parse(slurp(exact));
  for (const auto& m : manifolds["stable_manifolds"]) triangles += m["triangles"].size();
  REQUIRE(triangles > 0);
  std::size_t drawn = 0;
  for (const std::string& n : doc.values(with_class("g", "stable-manifold") + "/@data-triangles")) drawn += std::stoul(n);
  REQUIRE(drawn == triangles);
  REQUIRE(doc.count(with_class("g", "stable-manifold") + "/*[local-name()='polygon']") == triangles);
}

TEST_CASE("export critical writes PLY and VTK point sets with index and class", "[report][export]") {
  const fs::path points = ellipse_sample(0.2, "x20.xy");
  const json critical = critical_json(points);
  std::size_t total = 0;
  for (const auto& c : critical["critical_counts"]) total += c.get<std::size_t>();
  const fs::path ply = scratch_dir() / "c.ply", vtk = scratch_dir() / "c.vtk";
  REQUIRE(run_flowcert("export critical --points " + points.string() + " --surface " + kEllipse + " -o " + ply.string())
              .status == 0);
  REQUIRE(run_flowcert("export critical --points " + points.string() + " --surface " + kEllipse + " -o " + vtk.string())
              .status == 0);
  {  // PLY: header, then one "x y z index class" line per critical point
    std::istringstream in(slurp(ply));
    std::string line;
    std::getline(in, line);
    REQUIRE(line == "ply");
    std::size_t vertices = 0;
    std::vector<std::string> properties;
    while (std::getline(in, line) && line != "end_header") {
      std::istringstream words(line);
      std::string w, type, name;
      words >> w;
      if (w == "element") words >> type >> vertices;
      if (w == "property") words >> type >> name, properties.push_back(name);
    }
    REQUIRE(line == "end_header");
    REQUIRE(vertices == total);
    REQUIRE(properties == std::vector<std::string>{"x", "y", "z", "index", "class"});
    std::map<int, std::size_t> per_index;
    std::size_t rows = 0;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      double x, y, z;
      int index, klass;
      REQUIRE(static_cast<bool>(words >> x >> y >> z >> index >> klass));
      REQUIRE(z == 0);  // a planar sample
      REQUIRE((klass >= 0 && klass <= 5));
      if (index == 0) REQUIRE(klass == 0);  // sample points are surface critical points
      per_index[index] += 1, ++rows;
    }
    REQUIRE(rows == total);
    for (std::size_t k = 0; k < critical["critical_counts"].size(); ++k)
      REQUIRE(per_index[static_cast<int>(k)] == critical["critical_counts"][k].get<std::size_t>());
  }
  {  // legacy VTK: POINTS, VERTICES, POINT_DATA with two integer scalars
    const std::string text = slurp(vtk);
    REQUIRE(text.rfind("# vtk DataFile Version 3.0\n", 0) == 0);
    REQUIRE(text.find("\nASCII\nDATASET POLYDATA\nPOINTS " + std::to_string(total) + " double\n") != std::string::npos);
    REQUIRE(text.find("\nVERTICES " + std::to_string(total) + " " + std::to_string(2 * total) + "\n") != std::string::npos);
    REQUIRE(text.find("\nPOINT_DATA " + std::to_string(total) + "\nSCALARS index int 1\nLOOKUP_TABLE default\n") !=
            std::string::npos);
    REQUIRE(text.find("\nSCALARS class int 1\nLOOKUP_TABLE default\n") != std::string::npos);
  }
}

TEST_CASE("export critical of a spatial sample carries inner medial critical points", "[report][export]") {
  const fs::path ply = scratch_dir() / "t.ply";
  const Run r = run_flowcert("export critical --surface torus:R=2,r=0.7 --eps 0.3 -o " + ply.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string text = slurp(ply);
  std::istringstream in(text.substr(text.find("end_header\n") + 11));
  std::map<int, std::size_t> per_class;
  double x, y, z;
  int index, klass;
  bool off_plane = false;
  while (in >> x >> y >> z >> index >> klass) per_class[klass] += 1, off_plane |= z != 0;
  REQUIRE(off_plane);
  REQUIRE(per_class[0] > 0);  // surface
  REQUIRE(per_class[1] > 0);  // inner medial axis (the core circle)
}

TEST_CASE("figure and export reject bad usage and unimplemented kinds with exit 2", "[report][figure]") {
  const fs::path out = scratch_dir() / "bad.svg";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"figure reconstruct --surface ellipse:a=2,b=1 --eps 0.2", "not implemented yet (issue 9)"},
           {"figure core --surface ellipse:a=2,b=1 --eps 0.2", "not implemented yet (issue 9)"},
           {"figure wrap --surface ellipse:a=2,b=1 --eps 0.2", "not implemented yet (issue 10)"},
           {"figure voronoi --surface ellipse:a=2,b=1 --eps 0.2", "unknown figure"},
           {"figure critical --surface ellipse:a=2,b=1", "needs --eps"},
           {"figure critical --surface ellipse:a=2,b=1 --eps 1.5", "(0, 1)"},
           {"figure critical --surface torus:R=2,r=0.7 --eps 0.3", "planar"},
           {"figure critical --points /nonexistent/p.xy", "/nonexistent/p.xy"},
           {"figure critical --surface ellipse:a=2,b=1 --eps 0.2 --grid 3", "--grid"}}) {
    const Run r = run_flowcert(args + " -o " + out.string());
    INFO(args << " -> " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(r.err.find(message) != std::string::npos);
    REQUIRE(!fs::exists(out));
  }
  REQUIRE(run_flowcert("figure critical --surface ellipse:a=2,b=1 --eps 0.2 -o " + (scratch_dir() / "x.png").string())
              .status == 2);
  REQUIRE(run_flowcert("export critical --surface ellipse:a=2,b=1 --eps 0.2 -o " + (scratch_dir() / "x.obj").string())
              .status == 2);
  REQUIRE(run_flowcert("export stable --surface ellipse:a=2,b=1 --eps 0.2 -o " + (scratch_dir() / "x.ply").string())
              .status == 2);
}
