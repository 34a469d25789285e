// Reading a verdict back from the JSON `to_json` writes (an entry of the "verdicts" of a
// `flowcert check --json` document), for tools that render a document without re-running it
// (`flowcert report --document`). Defined in verdict.cpp, beside to_json, which it inverts.
#pragma once

#include "flowcert/proofs/checks/verdict.h"

#include <string>

namespace flowcert::checks {

/// Statuses and relations by their printed names; `margin` is not read but recomputed from
/// `worst` and `bound` (Verdict::margin); a hypothesis's kind is not in the JSON and reads as a
/// premise. Throws InputError naming `where` on a missing or mistyped field, an unknown status
/// or relation.
Verdict verdict_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace flowcert::checks
