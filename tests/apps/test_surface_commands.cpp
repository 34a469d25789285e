// `flowcert sample`, `certify` and `surface` end to end: certificate keys, certify agreeing with
// sample on the same file, a query's ground truth against the torus's closed form, exit codes.
#include "flowcert/kernel/certified/interval.h"
#include "flowcert/proofs/surfaces/surface.h"
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace flowcert;
namespace fs = std::filesystem;

using namespace flowcert::testing;

namespace {
fs::path scratch() { return scratch_dir(); }
Run run(const std::string& arguments) { return run_flowcert(arguments); }
}  // namespace

TEST_CASE("sample writes points and a certificate, and certify agrees on the same file", "[apps][surfaces]") {
  const fs::path points = scratch() / "t.xyz", cert = scratch() / "c.json", again = scratch() / "a.json";
  const Run s = run("sample --surface torus:R=2,r=0.7 --eps 0.3 --seed 9 -o " + points.string() +
                    " --certificate " + cert.string());
  REQUIRE(s.status == 0);
  const auto c = nlohmann::json::parse(slurp(cert));
  for (const char* key : {"surface", "points", "epsilon_upper", "epsilon_lower", "seed"})
    REQUIRE(c.contains(key));
  REQUIRE(c["surface"] == "torus:R=2,r=7/10");
  REQUIRE(c["seed"] == 9);
  REQUIRE(c["epsilon_upper"].get<double>() <= 0.3);
  REQUIRE(c["epsilon_lower"].get<double>() <= c["epsilon_upper"].get<double>());
  const std::string text = slurp(points);
  REQUIRE(text.find("IEEE double") != std::string::npos);
  const Run v = run("certify " + points.string() + " --surface torus:R=2,r=0.7 --json " + again.string());
  REQUIRE(v.status == 0);
  const auto a = nlohmann::json::parse(slurp(again));
  REQUIRE(a["points"] == c["points"]);
  // Both are certified: the intervals must intersect, and certify proves ≤ the target too.
  REQUIRE(a["epsilon_lower"].get<double>() <= c["epsilon_upper"].get<double>());
  REQUIRE(c["epsilon_lower"].get<double>() <= a["epsilon_upper"].get<double>());
  REQUIRE(a["epsilon_upper"].get<double>() <= 0.3 * 1.02);
  // The file is readable by `flowcert critical`.
  REQUIRE(run("critical " + points.string() + " --quiet").status == 0);
}

TEST_CASE("tight and exact samples", "[apps][surfaces]") {
  const fs::path points = scratch() / "e.xyz", cert = scratch() / "e.json";
  const Run s = run("sample --surface ellipse:a=2,b=1 --eps 0.1 --delta-ratio 0.5 -o " + points.string() +
                    " --certificate " + cert.string());
  REQUIRE(s.status == 0);
  const auto c = nlohmann::json::parse(slurp(cert));
  REQUIRE(c.contains("delta_lower"));
  REQUIRE(c["delta_ratio_met"] == true);
  const fs::path exact = scratch() / "s.xyz";
  REQUIRE(run("sample --surface sphere:r=1 --n 30 --exact -o " + exact.string()).status == 0);
  // Cospherical exact points: critical --exact-input reports the degeneracy, not an error.
  REQUIRE(run("critical " + exact.string() + " --exact-input --quiet").status == 0);
}

TEST_CASE("sample --exact --eps writes rationals on Σ that certify --exact-input reads back to the same bounds",
          "[apps][surfaces][exact]") {
  const fs::path points = scratch() / "exact-torus.txt", cert = scratch() / "exact-torus.json",
                 again = scratch() / "exact-torus-again.json";
  const Run s = run("sample --surface torus:R=2,r=0.7 --eps 0.3 --exact --seed 4 --quiet -o " + points.string() +
                    " --certificate " + cert.string());
  REQUIRE(s.status == 0);
  REQUIRE(s.out.find("every point exactly on the surface") != std::string::npos);
  const auto c = nlohmann::json::parse(slurp(cert));
  REQUIRE(c["coordinates"] == "exact rational");
  REQUIRE(c["epsilon_upper"].get<double>() <= 0.3);
  // the file holds p/q rationals, each point exactly on the torus (F decided here, independently)
  const auto torus = surfaces::make_surface("torus:R=2,r=7/10");
  std::istringstream lines(slurp(points));
  std::string line;
  std::size_t count = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<Rational> p;
    for (std::string field; fields >> field;) p.emplace_back(field);
    for (Rational& v : p) v.canonicalize();
    REQUIRE(p.size() == 3);
    REQUIRE(torus->implicit(p) == 0);
    ++count;
  }
  REQUIRE(count == c["points"].get<std::size_t>());
  const Run r = run("certify " + points.string() + " --surface torus:R=2,r=0.7 --exact-input --quiet --json " +
                    again.string());
  REQUIRE(r.status == 0);
  const auto d = nlohmann::json::parse(slurp(again));
  REQUIRE(d["on_surface"] == true);
  REQUIRE(d["offset_upper"].get<double>() == 0);
  REQUIRE(d["points"] == c["points"]);
  // certify computes ε afresh (no sampler promise), so its upper bound is at least the sampler's
  REQUIRE(d["epsilon_upper"].get<double>() >= c["epsilon_upper"].get<double>() * (1 - 1e-12));
  REQUIRE(d["delta_lower"].get<double>() == c["delta_lower"].get<double>());
  // without a rational parametrisation, and with noise, --exact is refused
  REQUIRE(run("sample --surface stadium:a=1,r=1 --eps 0.3 --exact -o " + (scratch() / "no.txt").string()).status == 2);
  REQUIRE(run("sample --surface torus:R=2,r=0.7 --eps 0.3 --exact --noise 0.1 -o " + (scratch() / "no.txt").string())
              .status == 2);
  REQUIRE_FALSE(fs::exists(scratch() / "no.txt"));
}

TEST_CASE("surface --query matches the torus closed form", "[apps][surfaces]") {
  using certified::Ival;
  const Run r = run("surface torus:R=2,r=0.7 --query 1,0.5,0.3 --json -");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  // ρ = √1.25, d = √((ρ − 2)² + 0.3²), s = d − 0.7 (outside), x̌ = (0, 0, 2·0.3/(2 − ρ)).
  const Ival rho = sqrt(Ival(Rational(5, 4)));
  const Ival d = sqrt(sqr(rho - Ival(2)) + Ival(Rational(9, 100)));
  const Ival s = d - Ival(Rational(7, 10));
  const Ival z = Ival(Rational(6, 10)) / (Ival(2) - rho);
  auto inside = [](const nlohmann::json& pair, const Ival& v) {
    return Rational(pair[0].get<double>()) <= v.upper() && v.lower() <= Rational(pair[1].get<double>());
  };
  REQUIRE(j["side"] == "outside");
  REQUIRE(inside(j["distance"], s));
  REQUIRE(j["centre_at_infinity"] == false);
  REQUIRE(inside(j["centre"][2], z));
  REQUIRE(inside(j["feature_size"], Ival(Rational(7, 10))));
  REQUIRE(j["betti_surface"] == nlohmann::json::array({1, 2, 1}));
  // Outer equator side: x̌ at infinity.
  const auto far = nlohmann::json::parse(run("surface torus:R=2,r=0.7 --query 3,0,0.1 --json -").out);
  REQUIRE(far["centre_at_infinity"] == true);
}

TEST_CASE("surface --query on the stadium, capsule and torus-in-sphere matches their closed forms",
          "[apps][surfaces]") {
  using certified::Ival;
  auto inside = [](const nlohmann::json& pair, const Ival& v) {
    return Rational(pair[0].get<double>()) <= v.upper() && v.lower() <= Rational(pair[1].get<double>());
  };
  // Stadium a = 3/2, r = 7/10 at (2, 0.3): nearest core point (3/2, 0), d = √0.34 < r.
  const auto st = nlohmann::json::parse(run("surface stadium:a=1.5,r=0.7 --query 2,0.3 --json -").out);
  REQUIRE(st["side"] == "inside");
  REQUIRE(inside(st["distance"], Ival(Rational(7, 10)) - sqrt(Ival(Rational(34, 100)))));
  REQUIRE(inside(st["centre"][0], Ival(Rational(3, 2))));
  REQUIRE(inside(st["centre"][1], Ival(0)));
  REQUIRE(inside(st["mu"], Ival(Rational(7, 10))));
  REQUIRE(inside(st["feature_size"], Ival(Rational(7, 10))));
  REQUIRE(st["betti_surface"] == nlohmann::json::array({1, 1, 0}));
  // Capsule: a point of the core segment is on the medial axis, s = r.
  const auto ca = nlohmann::json::parse(run("surface capsule:a=1,r=0.6 --query 0.5,0,0 --json -").out);
  REQUIRE(ca["on_medial_axis"] == true);
  REQUIRE(inside(ca["distance"], Ival(Rational(3, 5))));
  REQUIRE(ca["betti_surface"] == nlohmann::json::array({1, 0, 1}));
  // Torus (2, 0.7) in the sphere 4, on the axis above the pole z* = 1809/940: between the two
  // components (the inner shape S), the sphere is closest and x̌ is the pole.
  const auto ts = nlohmann::json::parse(run("surface torus-in-sphere:R=2,r=0.7,Rs=4 --query 0,0,3 --json -").out);
  REQUIRE(ts["side"] == "inside");
  REQUIRE(inside(ts["closest"][2], Ival(4)));
  REQUIRE(inside(ts["distance"], Ival(1)));
  REQUIRE(inside(ts["centre"][2], Ival(Rational(1809, 940))));
  REQUIRE(inside(ts["mu"], Ival(4) - Ival(Rational(1809, 940))));
  REQUIRE(ts["betti_surface"] == nlohmann::json::array({2, 2, 2}));
  REQUIRE(ts["betti_inner_shape"] == nlohmann::json::array({1, 1, 1}));
  // Inside the solid torus is outside S; x̌ is the core point, µ = r.
  const auto tube = nlohmann::json::parse(run("surface torus-in-sphere:R=2,r=0.7,Rs=4 --query 2,0,0.1 --json -").out);
  REQUIRE(tube["side"] == "outside");
  REQUIRE(inside(tube["centre"][0], Ival(2)));
  REQUIRE(inside(tube["mu"], Ival(Rational(7, 10))));
}

TEST_CASE("bad surfaces and arguments exit 2 with a message, writing nothing", "[apps][surfaces]") {
  const fs::path out = scratch() / "never.xyz";
  for (const std::string& args : {"sample --surface torus:R=1,r=2 --eps 0.1 -o " + out.string(),
                                 "sample --surface klein:a=1 --eps 0.1 -o " + out.string(),
                                 "sample --surface ellipse:a=1,b=2 --n 10 -o " + out.string(),
                                 "sample --surface sphere:r=1 --eps 0.1 --n 5 -o " + out.string(),
                                 "sample --surface sphere:r=1 --eps 2 -o " + out.string(),
                                 "sample --surface torus:R=2,r=1 --n 10 --exact -o " + out.string(),
                                 std::string("surface torus:R=2,r=0.7 --query 1,2"),
                                 std::string("surface ellipsoid:a=1,b=1,c=1 --query 1,2,3"),
                                 std::string("surface stadium:a=0,r=1 --query 1,2"),
                                 std::string("surface capsule:a=1,r=1 --query 1,2"),
                                 "sample --surface torus-in-sphere:R=2,r=0.7,Rs=2.7 --eps 0.2 -o " + out.string(),
                                 "sample --surface capsule:a=1 --n 10 -o " + out.string(),
                                 std::string("certify /nonexistent --surface sphere:r=1")}) {
    INFO(args);
    const Run r = run(args);
    REQUIRE(r.status == 2);
    REQUIRE(r.err.find("error") != std::string::npos);
  }
  REQUIRE(!fs::exists(out));
}
