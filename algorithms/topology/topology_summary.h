// The topological invariants of a simplicial complex in one call: what later algorithms
// (Reconstruct, Wrap, unions of stable/unstable manifolds) call on their outputs to check the
// thesis's homeomorphism and homotopy-equivalence claims (Thms 4.19, 4.23, 5.3, 5.4, 6.15).
#pragma once

#include "flowcert/algorithms/topology/betti_numbers.h"
#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/algorithms/topology/surface_topology.h"

#include <optional>
#include <vector>

namespace flowcert::topology {

struct TopologySummary {
  int dimension = -1;
  std::vector<std::size_t> f_vector;  ///< simplices per dimension
  long long euler_characteristic = 0;  ///< Σ (−1)^k f_k, exact
  std::size_t components = 0;          ///< connected components (union-find, independent of GUDHI)
  std::vector<FieldBetti> betti;       ///< one entry per field, in the order asked for
  std::optional<SurfaceTopology> surface;  ///< 2-complexes only

  /// The Betti numbers over Z/prime (std::out_of_range if that field was not computed).
  const std::vector<int>& betti_over(int prime) const;
  /// Whether the fields' Betti numbers differ (then the integral homology has torsion).
  bool betti_differ() const;
};

/// All invariants of `complex`; Betti numbers over each of `primes` (default Z/2 and Z/3).
TopologySummary summarize(const SimplicialComplex& complex, const std::vector<int>& primes = {2, 3});

/// Σ (−1)^k f_k.
long long euler_characteristic(const SimplicialComplex& complex);

}  // namespace flowcert::topology
