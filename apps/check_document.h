// The document of `flowcert check --json` (docs/cli.md) and its text summary, shared by `check`,
// `report` (DIR/verdicts.json) and `merge`, which must reproduce them from shards.
#pragma once

#include "flowcert/proofs/checks/verdict.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace flowcert::app {

/// {"suite", "seconds", "verdicts", "status_counts", "triangulations_built"}.
nlohmann::json check_document(const std::string& suite, double seconds, const std::vector<checks::Verdict>& verdicts,
                              std::size_t triangulations_built);

/// The verdict table, "N verdicts in S s: counts", then every violated, inconclusive or degenerate
/// verdict with its reason.
void print_check_summary(std::ostream& out, const std::vector<checks::Verdict>& verdicts, double seconds);

}  // namespace flowcert::app
