// Running checks: on one sample, or as a suite of surface samples (`flowcert check --suite`).
#pragma once

#include "flowcert/proofs/checks/check.h"

#include <functional>
#include <iosfwd>

namespace flowcert::checks {

struct SuiteSample {
  std::string surface;  ///< "torus:R=2,r=0.7"
  double eps = 0.1;     ///< sampler target; the checks use the certified bound
  std::uint64_t seed = 1;
  double delta_ratio = 0;  ///< > 0: a tight (ε, δ)-sample with δ/ε ≥ this (certified δ reported)
  bool exact = false;      ///< every point a rational exactly on Σ (surfaces::sample_epsilon_exact)
};

struct SuiteDefinition {
  std::string name;
  std::vector<SuiteSample> samples;
  SampleOptions options;
};

/// quick: an ellipse, a torus and an ellipsoid at several ε (about a minute on one core);
/// full: more ε, a two-component surface (a torus inside a sphere), three seeds each; smoke: two small ellipse samples, few probes (seconds).
SuiteDefinition suite_by_name(const std::string& name);

/// Called before each step: what is being done, steps done, total steps.
using Progress = std::function<void(const std::string& what, std::size_t done, std::size_t total)>;

std::vector<Verdict> run_checks(SampleContext& sample, const std::vector<const Check*>& checks,
                                const Progress& progress = {});
/// The suite's samples, each with every check, on `sample_workers` threads (0: the hardware's
/// count; 1: in turn). Samples are dealt heaviest first (sample_weight, proofs/checks/shards.h) to
/// the next free worker; the verdicts come back in suite order whatever the count, and are the
/// same (a sample's checks run in order on one thread, with its own seed). `progress` and the
/// options' `activity` are called from one thread at a time.
std::vector<Verdict> run_suite(const SuiteDefinition& suite, const std::vector<const Check*>& checks,
                               const Progress& progress = {}, unsigned sample_workers = 1);

/// The human table: statement, sample, hypotheses met, worst, bound, margin, status.
void print_verdict_table(std::ostream& out, const std::vector<Verdict>& verdicts);
/// Counts per status.
std::map<std::string, std::size_t> status_counts(const std::vector<Verdict>& verdicts);

}  // namespace flowcert::checks
