// The shard partition of a suite (proofs/checks/shards.h; `flowcert check --shard i/N`): every
// sample in exactly one shard, the same partition on every call, the loads balanced as the
// longest-processing-time rule guarantees, and i/N parsed strictly.
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/shards.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>
#include <random>

using namespace flowcert;
using namespace flowcert::checks;

namespace {

/// A random list of suite samples: curves and surfaces, ε from a small set so that equal weights
/// (the tie-breaks) occur.
std::vector<SuiteSample> random_samples(std::mt19937_64& rng, std::size_t n) {
  const char* surfaces[] = {"ellipse:a=2,b=1", "circle:r=1", "torus:R=2,r=0.7", "ellipsoid:a=2,b=1.5,c=1"};
  const double eps[] = {0.3, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03};
  std::vector<SuiteSample> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back({surfaces[rng() % 4], eps[rng() % 7], 1 + rng() % 3, 0});
  return out;
}

/// Each position 1..M in exactly one of the N shards' job lists, each list ascending.
void require_partition(const std::vector<SuiteSample>& samples, std::size_t shards) {
  INFO(samples.size() << " samples, " << shards << " shards");
  std::vector<int> seen(samples.size() + 1, 0);
  for (std::size_t i = 1; i <= shards; ++i) {
    const std::vector<std::size_t> jobs = shard_jobs(samples, i, shards);
    REQUIRE(std::is_sorted(jobs.begin(), jobs.end()));
    for (std::size_t j : jobs) {
      REQUIRE(j >= 1);
      REQUIRE(j <= samples.size());
      seen[j] += 1;
    }
  }
  for (std::size_t j = 1; j <= samples.size(); ++j) REQUIRE(seen[j] == 1);
}

}  // namespace

TEST_CASE("every sample of a suite is in exactly one shard", "[shards]") {
  for (const char* name : {"smoke", "quick", "full"}) {
    const SuiteDefinition suite = suite_by_name(name);
    for (std::size_t n = 1; n <= 2 * suite.samples.size() + 1; ++n) require_partition(suite.samples, n);
  }
  const std::uint64_t seed = std::random_device{}();
  std::cout << "shard partition: random seed " << seed << "\n";
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  for (int round = 0; round < 40; ++round) {
    const std::vector<SuiteSample> samples = random_samples(rng, rng() % 30);
    require_partition(samples, 1 + rng() % 12);
  }
}

TEST_CASE("the shard partition is deterministic and balanced by the longest-first rule", "[shards]") {
  const std::uint64_t seed = std::random_device{}();
  std::cout << "shard balance: random seed " << seed << "\n";
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  for (int round = 0; round < 40; ++round) {
    const std::vector<SuiteSample> samples = random_samples(rng, 1 + rng() % 30);
    const std::size_t n = 1 + rng() % 8;
    const std::vector<std::size_t> a = assign_shards(samples, n);
    REQUIRE(assign_shards(samples, n) == a);            // same answer on every call
    REQUIRE(assign_shards(std::vector<SuiteSample>(samples), n) == a);  // and on a copy
    // Greedy least-loaded: when a shard last received a sample it was the lightest, so the
    // heaviest shard exceeds the lightest by at most the heaviest single weight.
    std::vector<Rational> load(n, Rational(0));
    Rational heaviest = 0;
    for (std::size_t j = 0; j < samples.size(); ++j) {
      REQUIRE(a[j] >= 1);
      REQUIRE(a[j] <= n);
      load[a[j] - 1] += sample_weight(samples[j]);
      heaviest = std::max(heaviest, sample_weight(samples[j]));
    }
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    INFO("round " << round << ": " << samples.size() << " samples on " << n << " shards");
    REQUIRE(*hi - *lo <= heaviest);
    // with at least as many samples as shards, no shard is idle
    if (samples.size() >= n) REQUIRE(*lo > 0);
  }
}

TEST_CASE("the quick suite on 4 shards: the torus at eps 0.12 alone, the rest dealt around it", "[shards]") {
  // weights (1/eps)^k: ellipse 5, 10, 20 (k = 1); torus 25, 69.4; ellipsoid 25 (k = 2). Longest
  // first: torus 0.12 -> 1, torus 0.2 -> 2, ellipsoid -> 3, ellipse 0.05 -> 4, ellipse 0.1 -> 4
  // (load 20 < 25), ellipse 0.2 -> 2 (first of the loads 25, 25).
  const SuiteDefinition quick = suite_by_name("quick");
  REQUIRE(quick.samples[4].surface.rfind("torus", 0) == 0);
  REQUIRE(quick.samples[4].eps == 0.12);
  REQUIRE(shard_jobs(quick.samples, 1, 4) == std::vector<std::size_t>{5});
  REQUIRE(shard_jobs(quick.samples, 2, 4) == std::vector<std::size_t>{1, 4});
  REQUIRE(shard_jobs(quick.samples, 3, 4) == std::vector<std::size_t>{6});
  REQUIRE(shard_jobs(quick.samples, 4, 4) == std::vector<std::size_t>{2, 3});
  // more shards than samples: the extra shards are empty
  REQUIRE(shard_jobs(quick.samples, 7, 7).empty());
  REQUIRE(sample_weight(quick.samples[0]) == 1 / Rational(0.2));
}

TEST_CASE("shard specs i/N are parsed strictly, shards numbered from 1", "[shards]") {
  REQUIRE(parse_shard("1/1").index == 1);
  REQUIRE(parse_shard("3/4").index == 3);
  REQUIRE(parse_shard("3/4").count == 4);
  REQUIRE(parse_shard("100000/100000").count == kMaxShards);
  for (const char* bad : {"0/4", "5/4", "1/0", "0/0", "a/b", "1/", "/4", "-1/4", "1/4/2", " 1/4", "1.0/4", "", "4",
                          "1/100001", "+1/4", "1/4 "}) {
    INFO("'" << bad << "'");
    REQUIRE_THROWS_AS(parse_shard(bad), InputError);
  }
  REQUIRE_THROWS_AS(assign_shards(suite_by_name("smoke").samples, 0), InputError);
}

TEST_CASE("the suite on two workers gives the verdicts of one, in suite order", "[suite][shards]") {
  // samples of unequal weight, so that the heaviest-first dealing runs them out of suite order
  SuiteDefinition suite = suite_by_name("smoke");
  suite.samples = {{"ellipse:a=2,b=1", 0.2, 1}, {"ellipse:a=2,b=1", 0.12, 2}, {"circle:r=1", 0.15, 1}};
  std::vector<const Check*> checks;
  for (const char* id : {"prop-2.1", "lem-3.1", "thm-3.3", "cor-3.4", "cor-3.9"}) checks.push_back(find_check(id));
  auto document = [&](unsigned workers) {
    std::vector<std::size_t> calls;  // progress: steps done, from one thread at a time
    const std::vector<Verdict> verdicts =
        run_suite(suite, checks, [&](const std::string&, std::size_t done, std::size_t) { calls.push_back(done); }, workers);
    REQUIRE(calls.back() == suite.samples.size() * (checks.size() + 1));
    nlohmann::json out = nlohmann::json::array();
    for (const Verdict& v : verdicts) {
      nlohmann::json j = to_json(v);
      j["measured"].erase("seconds");  // wall time of the check: differs run to run
      out.push_back(j);
    }
    return out;
  };
  const nlohmann::json one = document(1), two = document(2);
  REQUIRE(one.size() == suite.samples.size() * checks.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    INFO("verdict " << k << ": " << one[k]["id"] << " on " << one[k]["sample"]);
    REQUIRE(one[k] == two[k]);
    REQUIRE(one[k]["sample"].get<std::string>().find(k < 5 ? "eps<=0.2 seed 1" : k < 10 ? "seed 2" : "circle") !=
            std::string::npos);
  }
}
