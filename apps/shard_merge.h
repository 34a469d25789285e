// Shard documents and their merge (`flowcert check --shard i/N --json`, `flowcert merge`;
// docs/sweeps.md). A shard document is the document of `check --json` on the shard's samples plus
// a "shard" header: {index, count, jobs (1-based positions in run.samples), fingerprint, run}.
// "run" says what the whole run is — flowcert version, suite, the options that change verdicts,
// the check ids in order, every sample in order — and the fingerprint is FNV-1a 64 of its compact
// dump. The merge refuses (InputError, exit 2) anything that is not the N shards of one run.
#pragma once

#include "flowcert/proofs/checks/shards.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace flowcert::app {

/// The run as shards must agree on it. `--threads` is not part of it: verdicts are the same for
/// every worker count.
nlohmann::json run_description(const checks::SuiteDefinition& suite, const std::vector<const checks::Check*>& checks);
/// 16 hex digits: FNV-1a 64 of run.dump().
std::string run_fingerprint(const nlohmann::json& run);
/// The samples of a run description, in order.
std::vector<checks::SuiteSample> run_samples(const nlohmann::json& run);

/// The "shard" header of shard `spec` of `run`.
nlohmann::json shard_header(const nlohmann::json& run, const checks::ShardSpec& spec);

struct ShardPart {
  std::string file;
  nlohmann::json document;
};

struct MergedRun {
  nlohmann::json document;  ///< what `check --json` writes for the whole run in one process
  nlohmann::json run;       ///< the shards' run description
  std::size_t count = 0;    ///< N
  std::vector<std::size_t> samples_per_shard;
};

/// Reads one shard document (nesting bounded); InputError naming the file if it cannot be read.
ShardPart read_shard_part(const std::string& file);

/// Checks that `parts` are the N shards of one run, each exactly once, untouched (fingerprint,
/// jobs by the rule, one verdict per check and job), and concatenates their verdicts in the order
/// of the single run: sample by sample in suite order, checks in run order. "seconds" and
/// "triangulations_built" are the shards' sums, "status_counts" recounted. InputError otherwise.
MergedRun merge_shards(const std::vector<ShardPart>& parts);

}  // namespace flowcert::app
