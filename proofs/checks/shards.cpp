#include "flowcert/proofs/checks/shards.h"

#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <algorithm>
#include <numeric>

namespace flowcert::checks {

Rational sample_weight(const SuiteSample& sample) {
  const int k = surfaces::make_surface(sample.surface)->parameter_dimension();
  const Rational inverse = 1 / Rational(sample.eps);  // the double's exact value
  Rational w = 1;
  for (int i = 0; i < k; ++i) w *= inverse;
  return w;
}

std::vector<std::size_t> assign_shards(const std::vector<SuiteSample>& samples, std::size_t shards) {
  if (shards == 0) throw InputError("a run has at least one shard");
  std::vector<Rational> weight;
  for (const SuiteSample& s : samples) weight.push_back(sample_weight(s));
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weight[a] > weight[b]; });
  std::vector<Rational> load(shards, Rational(0));
  std::vector<std::size_t> shard_of(samples.size());
  for (std::size_t j : order) {
    const std::size_t lightest = std::min_element(load.begin(), load.end()) - load.begin();  // first minimum
    load[lightest] += weight[j];
    shard_of[j] = lightest + 1;
  }
  return shard_of;
}

std::vector<std::size_t> shard_jobs(const std::vector<SuiteSample>& samples, std::size_t index, std::size_t count) {
  const std::vector<std::size_t> shard_of = assign_shards(samples, count);
  std::vector<std::size_t> jobs;
  for (std::size_t j = 0; j < shard_of.size(); ++j)
    if (shard_of[j] == index) jobs.push_back(j + 1);
  return jobs;
}

namespace {

/// A decimal integer of at most 9 digits, nothing else.
bool parse_count(const std::string& text, std::size_t& value) {
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  value = std::stoul(text);
  return true;
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  ShardSpec spec;
  if (slash == std::string::npos || !parse_count(text.substr(0, slash), spec.index) ||
      !parse_count(text.substr(slash + 1), spec.count))
    throw InputError("'" + text + "' is not i/N (shard i of N, e.g. 2/4)");
  if (spec.count < 1 || spec.count > kMaxShards)
    throw InputError("'" + text + "': N must be in [1, " + std::to_string(kMaxShards) + "]");
  if (spec.index < 1 || spec.index > spec.count)
    throw InputError("'" + text + "': i must be in [1, N] (shards are numbered from 1)");
  return spec;
}

}  // namespace flowcert::checks
