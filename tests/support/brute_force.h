// Independent reference computations for tests: no triangulation, exact rationals only.
#pragma once

#include "flowcert/kernel/power_kernel.h"

#include <set>
#include <vector>

namespace flowcert::testing {

/// True iff z(σ) is a critical point in general position, decided from the definition alone:
/// z(σ) ∈ rel int σ and π_p(z) > π_σ(z) for every other site p (exact, over all sites).
inline bool brute_force_is_critical(const Kernel& kernel, const Simplex& sigma) {
  const PointSet& sites = kernel.sites();
  if (sigma.dimension() > 0) {
    if (kernel.is_flat(sigma)) return false;
    const ExactPoint z = kernel.weighted_circumcenter(sigma);
    const BarycentricSigns signs = kernel.barycentric_signs(sigma, z);
    if (!signs.all_positive()) return false;
  }
  const ExactPoint z = sigma.dimension() == 0 ? sites.exact_point(sigma[0]) : kernel.weighted_circumcenter(sigma);
  const Rational h = kernel.power(sigma[0], z);
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    if (!sigma.contains(SiteId(i)) && kernel.power(SiteId(i), z) <= h) return false;
  return true;
}

/// Every critical simplex of a small site set, by trying all subsets of ≤ n+1 sites.
inline std::vector<Simplex> brute_force_critical_simplices(const Kernel& kernel) {
  const PointSet& sites = kernel.sites();
  const std::uint32_t m = static_cast<std::uint32_t>(sites.size());
  std::vector<Simplex> found;
  for (std::uint32_t mask = 1; mask < (1u << m); ++mask) {
    if (__builtin_popcount(mask) > sites.dimension() + 1) continue;
    std::vector<SiteId> members;
    for (std::uint32_t i = 0; i < m; ++i)
      if (mask & (1u << i)) members.emplace_back(i);
    const Simplex sigma(members);
    if (brute_force_is_critical(kernel, sigma)) found.push_back(sigma);
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace flowcert::testing
