// The invariants the critical-point targets assert on one site set (fuzz_critical_2d/3d).
#pragma once

#include "flowcert/kernel/point_set.h"

#include <cstddef>

namespace flowcert::fuzz {

/// Runs find_critical_points on `sites` (skipped unless they span R^n, as `flowcert critical`
/// rejects such input) with filtered and with exact-only evaluation and aborts unless:
///  - both evaluations give identical results (counts, simplices, degeneracies, hidden sites);
///  - Σ(−1)^k c_k = 1 whenever general_position() holds (the Morse relation);
///  - every reported critical simplex passes brute_force_is_critical (exact, all sites), and for
///    ≤ `complete_up_to` sites the reported set equals the brute-force set of all subsets;
///  - each 2.2 witness lies exactly on its simplex's orthogonal sphere, and each hidden site is
///    beaten at its own centre by some other site.
void check_critical_points(const PointSet& sites, std::size_t complete_up_to);

}  // namespace flowcert::fuzz
