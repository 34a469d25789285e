// The thesis's numeric claims, each encoded as the text states it (docs/claims.md lists them).
#pragma once

#include "flowcert/proofs/claims/claim.h"

#include <vector>

namespace flowcert::claims {

/// Every encoded claim, in thesis order: each statement as printed, followed by the corrected
/// statements that repair it (`Claim::corrects`).
const std::vector<Claim>& thesis_claims();
/// The corrected statements alone (proofs/claims/corrected_claims.cpp), each naming the printed
/// claim it repairs.
std::vector<Claim> corrected_claims();
/// The claim with this id, or nullptr.
const Claim* find_claim(const std::string& id);

/// β(λ) of Lemma 4.9 (lines 4848-4866) as the claims read it, for the checks (lem-6.9).
Ival lemma_4_9_beta(const Ival& lambda);

}  // namespace flowcert::claims
