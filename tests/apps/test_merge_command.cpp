// `flowcert check --shard i/N` and `flowcert merge` end to end (docs/sweeps.md): the merge of the
// shards is the single run — the same document once the timing fields are removed, the same text
// table, the same report page once its environment's host, date, elapsed time and shard rows are
// removed — and anything that is not the N shards of one run is refused with exit 2, nothing
// written. The last case runs the shards through GNU parallel, as the recipes do.
#include "flowcert/proofs/checks/check.h"
#include "support/cli_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

using namespace flowcert::testing;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Three ellipse samples, two statements, few probes: one sample per shard of 3.
const std::string kRun = "check --surface ellipse:a=2,b=1 --eps 0.3,0.25,0.2 --theorem lem-3.7,thm-3.3 --probes 50 --quiet";

/// The timing fields docs/sweeps.md lists: the document's "seconds", and every key of a verdict's
/// "measured" ending in "seconds", plus "inflow_threads" (the machine's worker count).
json without_timings(json doc) {
  doc.erase("seconds");
  for (json& v : doc.at("verdicts")) {
    json kept = json::object();
    for (auto& [key, value] : v.at("measured").items()) {
      const bool timing = key.size() >= 7 && key.compare(key.size() - 7, 7, "seconds") == 0;
      if (!timing && key != "inflow_threads") kept[key] = value;
    }
    v["measured"] = kept;
  }
  return doc;
}

/// The page without what docs/sweeps.md says differs: the same timing fields in the measured
/// blocks, and the environment's host, date, elapsed and shards rows.
std::string page_without_timings(const std::string& html) {
  std::string out = std::regex_replace(
      html, std::regex("&quot;([a-z_]*seconds|inflow_threads)&quot;: [-0-9.eE+]+,?\\n"), "");
  return std::regex_replace(out, std::regex("<tr><th>(host|date \\(UTC\\)|elapsed|shards)</th><td>[^<]*</td></tr>\\n"), "");
}

/// The verdict table of `check` / `merge` stdout: the lines before the "N verdicts in S s" line.
std::string table_of(const std::string& out) {
  const std::size_t end = out.find(" verdicts in ");
  REQUIRE(end != std::string::npos);
  return out.substr(0, out.rfind('\n', end));
}

fs::path shard(const std::string& run, std::size_t i, std::size_t n, const std::string& name) {
  const fs::path file = scratch_dir() / name;
  const Run r = run_flowcert(run + " --shard " + std::to_string(i) + "/" + std::to_string(n) + " --json " + file.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  return file;
}

/// Runs `merge` on `files` with --json OUT: the run, and whether OUT exists afterwards.
std::pair<Run, bool> merge(const std::vector<fs::path>& files) {
  const fs::path out = scratch_dir() / "merged.json";
  fs::remove(out);
  std::string args = "merge";
  for (const fs::path& f : files) args += " " + f.string();
  const Run r = run_flowcert(args + " --json " + out.string());
  return {r, fs::exists(out)};
}

void require_refused(const std::vector<fs::path>& files, const std::string& message) {
  const auto [r, written] = merge(files);
  INFO(r.err);
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("flowcert: error: merge: ") == 0);
  REQUIRE(r.err.find(message) != std::string::npos);
  REQUIRE(!written);
}

json read_json(const fs::path& file) { return json::parse(slurp(file)); }
void write_json(const fs::path& file, const json& doc) { std::ofstream(file) << doc.dump(2) << "\n"; }

}  // namespace

TEST_CASE("merge of the shards in any order is the single run: document and table", "[apps][shards]") {
  const fs::path single = scratch_dir() / "single.json";
  const Run one = run_flowcert(kRun + " --json " + single.string());
  REQUIRE(one.status == 0);
  const fs::path p1 = shard(kRun, 1, 3, "p1.json"), p2 = shard(kRun, 2, 3, "p2.json"), p3 = shard(kRun, 3, 3, "p3.json");
  // one sample per shard, every shard a different one
  std::set<std::size_t> jobs;
  for (const fs::path& p : {p1, p2, p3}) {
    const json h = read_json(p).at("shard");
    REQUIRE(h.at("jobs").size() == 1);
    jobs.insert(h.at("jobs")[0].get<std::size_t>());
    REQUIRE(read_json(p).at("verdicts").size() == 2);
  }
  REQUIRE(jobs == std::set<std::size_t>{1, 2, 3});
  const auto [r, written] = merge({p3, p1, p2});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(written);
  const json merged = read_json(scratch_dir() / "merged.json"), expected = read_json(single);
  REQUIRE(merged.at("verdicts").size() == 6);
  REQUIRE(!merged.contains("shard"));
  REQUIRE(without_timings(merged) == without_timings(expected));
  REQUIRE(without_timings(merged).dump(2) == without_timings(expected).dump(2));
  REQUIRE(table_of(r.out) == table_of(one.out));
  REQUIRE(r.out.find("merged 3 shards of run " + read_json(p1)["shard"]["fingerprint"].get<std::string>()) !=
          std::string::npos);
}

TEST_CASE("merge refuses missing, duplicate and foreign shards with exit 2, writing nothing", "[apps][shards]") {
  const fs::path p1 = shard(kRun, 1, 3, "p1.json"), p2 = shard(kRun, 2, 3, "p2.json"), p3 = shard(kRun, 3, 3, "p3.json");
  SECTION("a missing shard") {
    require_refused({p1, p2}, "missing shard 3/3 of run");
    require_refused({p2}, "missing shards 1/3, 3/3");
  }
  SECTION("a duplicate shard, the same file twice or a copy") {
    require_refused({p1, p2, p2, p3}, "shard 2/3 is given twice: " + p2.string() + " and " + p2.string());
    const fs::path copy = scratch_dir() / "p2-copy.json";
    fs::copy_file(p2, copy, fs::copy_options::overwrite_existing);
    require_refused({p1, p2, copy, p3}, "shard 2/3 is given twice");
  }
  SECTION("a shard of a different run: other options, other checks, other N") {
    const fs::path q2 = shard("check --surface ellipse:a=2,b=1 --eps 0.3,0.25,0.2 --theorem lem-3.7,thm-3.3 --probes 60 --quiet",
                              2, 3, "q2.json");
    require_refused({p1, q2, p3}, "is a shard of a different run than " + p1.string() + " (its options differ");
    const fs::path t2 = shard("check --surface ellipse:a=2,b=1 --eps 0.3,0.25,0.2 --theorem lem-3.7 --probes 50 --quiet", 2, 3,
                              "t2.json");
    require_refused({p1, t2, p3}, "(its checks differ");
    const fs::path s2 = shard("check --suite smoke --theorem lem-3.7,thm-3.3 --probes 50 --quiet", 2, 3, "s2.json");
    require_refused({p1, s2, p3}, "(suite smoke vs custom, its options differ, its samples differ; fingerprint");
    const fs::path n2 = shard(kRun, 2, 2, "n2.json");
    require_refused({p1, n2, p3}, "shards of one run have the same N");
  }
  SECTION("documents that are not untouched shards") {
    const fs::path single = scratch_dir() / "single.json";
    REQUIRE(run_flowcert(kRun + " --json " + single.string()).status == 0);
    require_refused({p1, single, p3}, single.string() + " has no \"shard\" header");
    json doc = read_json(p2);
    doc["shard"]["run"]["suite"] = "quick";  // edited without its fingerprint
    const fs::path edited = scratch_dir() / "edited.json";
    write_json(edited, doc);
    require_refused({p1, edited, p3}, "does not match its fingerprint");
    doc = read_json(p2);
    doc["verdicts"].erase(doc["verdicts"].begin());
    write_json(edited, doc);
    require_refused({p1, edited, p3}, "1 verdicts, expected 2 (1 samples x 2 checks)");
    doc = read_json(p2);
    doc["shard"]["jobs"] = {1};
    write_json(edited, doc);
    require_refused({p1, edited, p3}, "ran samples 1, but the rule gives 2");
    require_refused({p1, write_file("not.json", "{\"shard\": "), p3}, "is not JSON");
    require_refused({p1, scratch_dir() / "absent.json", p3}, "cannot read");
  }
}

TEST_CASE("check --shard rejects a bad i/N and --points with exit 2 naming the option", "[apps][shards]") {
  for (const char* spec : {"0/3", "4/3", "1/0", "x", "1/", "2/3/4", "-1/3"}) {
    const Run r = run_flowcert(kRun + " --shard " + spec);
    INFO(spec << " -> " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(r.err.find("--shard") != std::string::npos);
    REQUIRE(r.out.empty());
  }
  const fs::path points = scratch_dir() / "e.xy";
  REQUIRE(run_flowcert("sample --surface ellipse:a=2,b=1 --eps 0.3 -o " + points.string()).status == 0);
  const Run r = run_flowcert("check --points " + points.string() + " --theorem lem-3.7 --shard 1/2 --quiet");
  INFO(r.err);
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("--shard splits a list of samples") != std::string::npos);
  // merge's report options need --report
  const Run m = run_flowcert("merge " + points.string() + " --bounds none");
  REQUIRE(m.status == 2);
  REQUIRE(m.err.find("belong to --report DIR") != std::string::npos);
}

TEST_CASE("4 shards through GNU parallel merge to the single run's document, table and report", "[apps][shards][parallel]") {
  // five ellipse samples, every check: on 4 shards shard 4 holds samples 1 and 5, the others one each
  const std::string run = "--surface ellipse:a=2,b=1 --eps 0.3,0.2,0.25,0.15,0.35 --probes 100";
  const std::string report = " --bound-range 0.2:0.3:2 --figure-eps 0.2";
  const fs::path dir = scratch_dir() / "parallel";
  fs::create_directories(dir);
  // GNU parallel (scripts/install-deps.sh installs it), not moreutils' parallel of the same name
  REQUIRE(std::system("parallel --will-cite --version 2>/dev/null | grep -q 'GNU parallel'") == 0);
  const std::string jobs = "parallel --will-cite --halt now,fail=1 -j2 " + std::string(FLOWCERT_BINARY) + " check " + run +
                           " --quiet --shard {}/4 --json " + (dir / "part-{}.json").string() + " '>' " +
                           (dir / "part-{}.txt").string() + " ::: 1 2 3 4";
  INFO(jobs);
  REQUIRE(std::system(jobs.c_str()) == 0);
  std::vector<std::size_t> sizes;
  for (int i = 1; i <= 4; ++i) sizes.push_back(read_json(dir / ("part-" + std::to_string(i) + ".json"))["shard"]["jobs"].size());
  REQUIRE(sizes == std::vector<std::size_t>{1, 1, 1, 2});
  REQUIRE(read_json(dir / "part-4.json")["shard"]["jobs"] == json::array({1, 5}));
  const Run merged = run_flowcert("merge " + (dir / "part-*.json").string() + " --json " + (dir / "merged.json").string() +
                                  " --report " + (dir / "merged-report").string() + report + " --quiet");
  INFO(merged.err);
  REQUIRE(merged.status == 0);
  const Run single = run_flowcert("check " + run + " --quiet --json " + (dir / "single.json").string());
  REQUIRE(single.status == 0);
  const Run page = run_flowcert("report " + run + report + " --quiet -o " + (dir / "single-report").string());
  INFO(page.err);
  REQUIRE(page.status == 0);

  const json a = read_json(dir / "merged.json"), b = read_json(dir / "single.json");
  REQUIRE(a.at("verdicts").size() == 5 * flowcert::checks::registry().size());
  REQUIRE(without_timings(a) == without_timings(b));
  REQUIRE(table_of(merged.out.substr(merged.out.find("statement"))) == table_of(single.out));
  // the page: the same text but for the listed environment rows and timings; its verdicts.json
  // is the merged document
  const std::string ha = slurp(dir / "merged-report" / "index.html"), hb = slurp(dir / "single-report" / "index.html");
  REQUIRE(ha.find("<th>shards</th><td>4 (") != std::string::npos);
  REQUIRE(ha != hb);
  REQUIRE(page_without_timings(ha) == page_without_timings(hb));
  REQUIRE(without_timings(read_json(dir / "merged-report" / "verdicts.json")) ==
          without_timings(read_json(dir / "single-report" / "verdicts.json")));
}
