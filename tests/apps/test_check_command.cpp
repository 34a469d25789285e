// `flowcert check`, `classify` and `bounds` end to end: the registry listing, verdict JSON,
// running on a point file, the classifier against ground truth, the bound table, exit codes.
#include "flowcert/proofs/checks/check.h"
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

using namespace flowcert;
using namespace flowcert::testing;
namespace fs = std::filesystem;

TEST_CASE("check --list prints every registered check", "[apps][checks]") {
  const Run r = run_flowcert("check --list");
  REQUIRE(r.status == 0);
  for (const checks::Check& c : checks::registry()) REQUIRE(r.out.find(c.id + "  " + c.reference) != std::string::npos);
}

TEST_CASE("check writes every verdict with its hypotheses and witness to JSON", "[apps][checks]") {
  const fs::path json = scratch_dir() / "verdicts.json";
  const Run r = run_flowcert("check --surface ellipse:a=2,b=1 --eps 0.1,0.2 --theorem thm-3.3,thm-3.12 --probes 200 "
                             "--quiet --json " + json.string());
  REQUIRE(r.status == 0);
  REQUIRE(r.out.find("statement") != std::string::npos);  // the table header
  const auto doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["verdicts"].size() == 4);
  for (const auto& v : doc["verdicts"]) {
    for (const char* key : {"id", "reference", "statement", "hypotheses", "measured", "bound", "margin", "status", "witness"})
      REQUIRE(v.contains(key));
    REQUIRE(v["hypotheses"].size() >= 3);
    if (v["id"] == "thm-3.3") REQUIRE(v["status"] == "holds");
    if (v["id"] == "thm-3.12") {
      REQUIRE(v["status"] == "violated");
      REQUIRE(v["witness"].contains("location"));
    }
  }
}

TEST_CASE("check --points runs on an existing sample, with and without ground truth", "[apps][checks]") {
  const fs::path points = scratch_dir() / "e.xyz", json = scratch_dir() / "p.json";
  REQUIRE(run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.1 -o " + points.string()).status == 0);
  Run r = run_flowcert("check --points " + points.string() + " --surface ellipse:a=2,b=1 --theorem cor-3.4 --quiet --json " +
                       json.string());
  REQUIRE(r.status == 0);
  REQUIRE(nlohmann::json::parse(slurp(json))["verdicts"][0]["status"] == "holds");
  r = run_flowcert("check --points " + points.string() + " --theorem lem-3.7,cor-3.4 --quiet --json " + json.string());
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["verdicts"][0]["status"] == "holds");             // lem-3.7 needs no surface
  REQUIRE(doc["verdicts"][1]["status"] == "hypothesis-unmet");  // cor-3.4 needs ground truth
}

TEST_CASE("check --points --weighted runs the Chapter 2 statements on weighted sites", "[apps][checks]") {
  std::string text;
  for (int i = 0; i < 60; ++i)
    text += std::to_string((i * 37) % 101 / 10.0) + " " + std::to_string((i * 53) % 97 / 10.0) + " " +
            std::to_string((i % 7) / 20.0) + "\n";
  const fs::path points = write_file("weighted.xyw", text), json = scratch_dir() / "w.json";
  Run r = run_flowcert("check --points " + points.string() + " --weighted --theorem lem-2.7,cor-2.10,lem-3.7 --quiet --json " +
                       json.string());
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["verdicts"][0]["status"] == "holds");
  REQUIRE(doc["verdicts"][1]["status"] == "holds");
  REQUIRE(doc["verdicts"][2]["status"] == "hypothesis-unmet");
  r = run_flowcert("check --points " + points.string() + " --weighted --surface ellipse:a=2,b=1");
  REQUIRE(r.status == 2);
  r = run_flowcert("check --suite quick --weighted");
  REQUIRE(r.status == 2);
}

TEST_CASE("classify labels critical points and agrees with the ground truth", "[apps][checks]") {
  const fs::path points = scratch_dir() / "c.xyz", json = scratch_dir() / "c.json";
  REQUIRE(run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.1 -o " + points.string()).status == 0);
  const Run r = run_flowcert("classify " + points.string() + " --surface ellipse:a=2,b=1 --json " + json.string());
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["agreement"]["compared"].get<int>() > 0);
  REQUIRE(doc["agreement"]["agree"] == doc["agreement"]["compared"]);
  REQUIRE(doc["counts"]["medial-axis"].get<int>() > 0);
  REQUIRE(doc["critical_points"].size() == doc["counts"]["surface"].get<std::size_t>() +
                                               doc["counts"]["medial-axis"].get<std::size_t>());
}

TEST_CASE("bounds reproduces the separation bound over a range of ε", "[apps][checks]") {
  const fs::path csv = scratch_dir() / "b.csv";
  const Run r = run_flowcert("bounds --theorem cor-3.4 --surface ellipse:a=2,b=1 --eps-range 0.05:0.25:3 --quiet --csv " +
                             csv.string());
  REQUIRE(r.status == 0);
  std::stringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("eps_target,epsilon_upper", 0) == 0);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    REQUIRE(line.find(",holds") != std::string::npos);
  }
  REQUIRE(rows == 3);
}

TEST_CASE("check, classify and bounds reject bad usage with exit 2", "[apps][checks]") {
  for (const char* args : {"check --theorem thm-9.9 --suite quick", "check --surface torus:R=1,r=2 --eps 0.1",
                           "check --surface ellipse:a=2,b=1 --eps 1.5", "check --surface ellipse:a=2,b=1",
                           "check --points /nonexistent/p.xyz", "check", "classify /nonexistent/p.xyz",
                           "bounds --theorem thm-3.3 --surface ellipse:a=2,b=1 --eps-range 0.3:0.1:3",
                           "bounds --theorem thm-3.3 --surface ellipse:a=2,b=1 --eps-range abc",
                           "bounds --theorem nope --surface ellipse:a=2,b=1 --eps-range 0.1:0.2:2",
                           // --exact: samples of --surface/--eps only, and only on rational families
                           "check --suite smoke --exact", "check --points /nonexistent/p.xyz --exact",
                           "check --surface stadium:a=1,r=1 --eps 0.3 --exact --theorem prop-2.1"}) {
    const Run r = run_flowcert(args);
    INFO(args << " -> " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(r.err.find("error") != std::string::npos);
  }
}
