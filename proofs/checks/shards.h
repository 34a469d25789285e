// Shards of a suite run (`flowcert check --shard i/N`, merged by `flowcert merge`; docs/sweeps.md).
//
// The unit of work is a sample (surface, ε, seed, δ-ratio) with every selected statement on it:
// building a sample — sampling, its ε certificate, the Delaunay complex, the critical points,
// their ground truth, the poles — is the expensive part, and its statements share it, so a sample
// is never split across shards.
//
// The rule (deterministic on every machine: exact rational weights, no clocks, no floating
// point): each sample weighs (1/ε)^k, k the dimension of its surface (1 for a curve in R², 2 for
// a surface in R³), the growth of an adapted ε-sample's size — an a-priori estimate, never a
// measurement. Samples are dealt heaviest first (equal weights: suite order) to the least loaded
// shard (equal loads: the lowest number) — the longest-processing-time rule. Each shard then runs
// its samples in suite order. Shards are numbered 1..N; a shard may be empty when N exceeds the
// number of samples.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/proofs/checks/suite.h"

#include <cstddef>
#include <string>
#include <vector>

namespace flowcert::checks {

/// (1/ε)^k for the sample's target ε and k = its surface's dimension (exact).
Rational sample_weight(const SuiteSample& sample);

/// shard_of[j] ∈ [1, shards]: the shard that runs samples[j]. Throws InputError if shards == 0.
std::vector<std::size_t> assign_shards(const std::vector<SuiteSample>& samples, std::size_t shards);

/// The 1-based positions in `samples` that shard `index` of `count` runs, ascending.
std::vector<std::size_t> shard_jobs(const std::vector<SuiteSample>& samples, std::size_t index, std::size_t count);

struct ShardSpec {
  std::size_t index = 1, count = 1;  ///< shard `index` of `count`, 1 ≤ index ≤ count
};

/// Parses "i/N" (decimal integers, 1 ≤ i ≤ N ≤ kMaxShards); the message of the InputError it
/// throws says what is wrong, without the option's name.
ShardSpec parse_shard(const std::string& text);
inline constexpr std::size_t kMaxShards = 100'000;

}  // namespace flowcert::checks
