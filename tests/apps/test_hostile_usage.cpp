// FlowCert used as a hostile user would (issue [hostile]): one case per class of broken promise.
// Each ran against the program before the fix and failed there; each says what the README
// promises: exit 2 with one message naming the option or file, nothing written, and outputs that
// read back (through FlowCert itself) to the numbers and the topology the command reported.
#include "support/cli_run.h"
#include "support/exact_text.h"

#include "flowcert/kernel/arithmetic.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <sstream>

using namespace flowcert;
using namespace flowcert::testing;

namespace {

Rational exact(const std::string& text) { return flowcert::testing::exact_value_of(text); }

/// The sample every case starts from: a certified ellipse sample (125 points).
fs::path ellipse_sample() {
  static const fs::path path = [] {
    const fs::path p = scratch_dir() / "hostile-ellipse.xy";
    REQUIRE(run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.1 -o " + p.string()).status == 0);
    return p;
  }();
  return path;
}

/// The Betti numbers over Z/2 that `flowcert homology FILE` prints.
std::string homology_betti(const fs::path& mesh) {
  const Run run = run_flowcert("homology " + mesh.string() + " --json -");
  INFO(run.err);
  REQUIRE(run.status == 0);
  return nlohmann::json::parse(run.out)["betti"]["Z2"].dump();
}

void require_usage_error(const std::string& arguments, const std::string& names) {
  const Run run = run_flowcert(arguments);
  INFO(arguments << "\n" << run.err);
  REQUIRE(run.status == 2);
  REQUIRE(run.err.find("flowcert: error: ") != std::string::npos);
  REQUIRE(run.err.find(names) != std::string::npos);
  REQUIRE(run.err.find("internal error") == std::string::npos);
}

}  // namespace

// ---- Output fidelity ---------------------------------------------------------------------------

TEST_CASE("hostile: every mesh written reads back with the Betti numbers the command reported", "[apps][hostile]") {
  const fs::path sample = ellipse_sample();
  for (const char* ext : {".off", ".ply", ".json"}) {
    INFO(ext);
    // the core is 1-dimensional: its edges must survive OFF and PLY
    const fs::path core = scratch_dir() / (std::string("core") + ext);
    const Run run = run_flowcert("core " + sample.string() + " -o " + core.string() + " --json -");
    REQUIRE(run.status == 0);
    const auto doc = nlohmann::json::parse(run.out);
    const std::string reported = doc["betti_by_field"]["Z/2"].dump();
    REQUIRE(homology_betti(core) == reported);
    // Σ̃ of Reconstruct: a closed curve
    const fs::path surface = scratch_dir() / (std::string("surface") + ext);
    const Run rec = run_flowcert("reconstruct " + sample.string() + " -o " + surface.string() + " --json -");
    REQUIRE(rec.status == 0);
    REQUIRE(homology_betti(surface) == nlohmann::json::parse(rec.out)["surface"]["betti_by_field"]["Z/2"].dump());
  }
  // Wrap reports the Betti numbers of the mesh it writes beside those of I
  const fs::path wrapped = scratch_dir() / "wrapped.off";
  const Run wrap = run_flowcert("wrap " + sample.string() + " -o " + wrapped.string() + " --json -");
  REQUIRE(wrap.status == 0);
  REQUIRE(homology_betti(wrapped) == nlohmann::json::parse(wrap.out)["output_mesh"]["betti"]["Z/2"].dump());
}

TEST_CASE("hostile: mesh coordinates are shortest round-trip decimals, not 6 digits", "[apps][hostile]") {
  const fs::path surface = scratch_dir() / "digits.off";
  REQUIRE(run_flowcert("reconstruct " + ellipse_sample().string() + " -o " + surface.string()).status == 0);
  std::istringstream lines(slurp(surface));
  std::string line;
  std::getline(lines, line);  // OFF
  std::getline(lines, line);  // counts
  std::size_t vertices = std::stoul(line), most_digits = 0;
  for (std::size_t v = 0; v < vertices && std::getline(lines, line); ++v) {
    std::istringstream fields(line);
    for (std::string x; fields >> x;) {
      // read back: the very double (its exact value) the decimal denotes
      REQUIRE(std::strtod(x.c_str(), nullptr) == nearest_double(exact(x)));
      std::size_t digits = 0;
      bool leading = true;
      for (char c : x.substr(0, x.find_first_of("eE"))) {
        if (c < '0' || c > '9') continue;
        if (c != '0') leading = false;
        if (!leading) ++digits;
      }
      most_digits = std::max(most_digits, digits);
    }
  }
  // the old writer printed 6 significant digits (%g); the vertices are not 6-digit decimals
  REQUIRE(most_digits >= 10);
}

TEST_CASE("hostile: printed certified bounds are rounded outward", "[apps][hostile]") {
  const fs::path points = scratch_dir() / "bounds.xy", certificate = scratch_dir() / "bounds.json";
  const Run run = run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.1 -o " + points.string() + " --certificate " +
                               certificate.string());
  REQUIRE(run.status == 0);
  std::smatch m;
  REQUIRE(std::regex_search(run.out, m, std::regex(R"(epsilon in \[([^,]+), ([^\]]+)\])")));
  const auto doc = nlohmann::json::parse(slurp(certificate));
  const Rational lower(doc["epsilon_lower"].get<double>()), upper(doc["epsilon_upper"].get<double>());
  INFO(m[0].str() << " against [" << doc["epsilon_lower"] << ", " << doc["epsilon_upper"] << "]");
  REQUIRE(exact(m[1].str()) <= lower);
  REQUIRE(exact(m[2].str()) >= upper);

  // the verdict table: worst rounded outward, margin rounded down, against the JSON's doubles
  const fs::path verdicts = scratch_dir() / "bounds-verdicts.json";
  const Run check = run_flowcert("check --surface ellipse:a=2,b=1 --eps 0.1 --theorem cor-3.4,cor-3.9,thm-3.3 --quiet --json " +
                                 verdicts.string());
  REQUIRE(check.status == 0);
  const auto vdoc = nlohmann::json::parse(slurp(verdicts));
  std::size_t compared = 0;
  for (const auto& v : vdoc["verdicts"]) {
    if (v["worst"].is_null() || v["bound"].is_null()) continue;
    const std::regex row(v["id"].get<std::string>() + R"(\s+.*?\s+(yes|no)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+)");
    std::smatch r;
    REQUIRE(std::regex_search(check.out, r, row));
    const Rational worst(v["worst"].get<double>()), bound(v["bound"].get<double>());
    const std::string relation = r[3].str();
    const bool upper_bound = relation == "<=" || relation == "<";
    INFO(r[0].str());
    if (upper_bound) {
      REQUIRE(exact(r[2].str()) >= worst);
      REQUIRE(exact(r[5].str()) <= bound - worst);
    } else {
      REQUIRE(exact(r[2].str()) <= worst);
      REQUIRE(exact(r[5].str()) <= worst - bound);
    }
    ++compared;
  }
  REQUIRE(compared >= 3);
}

// ---- Where outputs go --------------------------------------------------------------------------

TEST_CASE("hostile: non-regular output targets are refused, never replaced", "[apps][hostile]") {
  const std::string sample = ellipse_sample().string();
  const fs::path fifo = scratch_dir() / "out.fifo", link = scratch_dir() / "out.link", target = scratch_dir() / "target.txt";
  fs::remove(fifo);
  fs::remove(link);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::ofstream(target) << "keep me\n";
  fs::create_symlink(target, link);
  require_usage_error("critical " + sample + " --json " + fifo.string(), "--json");
  require_usage_error("critical " + sample + " --json " + link.string(), "symbolic link");
  require_usage_error("critical " + sample + " --json " + scratch_dir().string(), "directory");
  struct stat info;
  REQUIRE(::lstat(fifo.c_str(), &info) == 0);
  REQUIRE(S_ISFIFO(info.st_mode));
  REQUIRE(fs::is_symlink(link));
  REQUIRE(slurp(target) == "keep me\n");
}

TEST_CASE("hostile: an unwritable output path is a usage error before any work", "[apps][hostile]") {
  const std::string sample = ellipse_sample().string();
  require_usage_error("critical " + sample + " --json /nonexistent-flowcert-dir/out.json", "--json");
  // a regular file used as a directory
  require_usage_error("critical " + sample + " --json " + sample + "/out.json", "not a directory");
}

TEST_CASE("hostile: two outputs to one place are refused, and with two outputs a bad one writes neither",
          "[apps][hostile]") {
  const std::string sample = ellipse_sample().string();
  require_usage_error("critical " + sample + " --json - --list -", "--list");
  const fs::path one = scratch_dir() / "one.json";
  require_usage_error("critical " + sample + " --json " + one.string() + " --list " +
                          (scratch_dir() / "." / "one.json").string(),
                      "both write to");
  fs::remove(one);
  const Run run = run_flowcert("critical " + sample + " --json " + one.string() + " --list /nonexistent-flowcert-dir/list.txt");
  REQUIRE(run.status == 2);
  REQUIRE_FALSE(fs::exists(one));
  // and no temporary is left behind
  for (const auto& entry : fs::directory_iterator(scratch_dir()))
    REQUIRE(entry.path().filename().string().find(".one.json.") == std::string::npos);
}

// ---- Options -------------------------------------------------------------------------------------

TEST_CASE("hostile: negative or huge counts are usage errors naming the option", "[apps][hostile]") {
  const std::string sample = ellipse_sample().string();
  require_usage_error("check --surface ellipse:a=2,b=1 --eps 0.1 --probes -1", "--probes");
  require_usage_error("check --surface ellipse:a=2,b=1 --eps 0.1 --seeds -1", "--seeds");
  require_usage_error("check --surface ellipse:a=2,b=1 --eps 0.1 --probes 99999999999", "--probes");
  require_usage_error("sample --surface ellipse:a=2,b=1 --n -5 -o " + (scratch_dir() / "n.xy").string(), "--n");
  require_usage_error("wrap " + sample + " --sphere-points -1 -o " + (scratch_dir() / "w.off").string(), "--sphere-points");
  require_usage_error("stable " + sample + " --critical -1 -o " + (scratch_dir() / "s.json").string(), "--critical");
  require_usage_error("check --surface ellipse:a=2,b=1 --eps 0.1,1.5", "--eps");
  // the range is in --help
  const Run help = run_flowcert("check --help");
  REQUIRE(help.out.find("--probes") != std::string::npos);
  REQUIRE(help.out.find("[0 - 10000000]") != std::string::npos);
}

// ---- Readers -------------------------------------------------------------------------------------

TEST_CASE("hostile: deeply nested JSON is refused, not a crash", "[apps][hostile]") {
  const fs::path deep = write_file("deep.json", std::string(200000, '[') + std::string(200000, ']'));
  require_usage_error("homology " + deep.string(), "nested deeper");
}

TEST_CASE("hostile: every reader validates an OFF file's face section", "[apps][hostile]") {
  const fs::path bad = write_file("bad-faces.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 9\n");
  require_usage_error("homology " + bad.string(), "out of range");
  require_usage_error("critical " + bad.string(), "out of range");
}
