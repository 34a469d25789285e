// Betti numbers of a simplicial complex over the prime fields Z/p, computed with GUDHI
// (Simplex_tree + Persistent_cohomology on a constant filtration: every class is essential).
//
// Over a field, dim H_k = dim H^k, so cohomology gives the Betti numbers. Over Z/p they differ
// from the rational ones exactly when H_k(K; Z) or H_{k-1}(K; Z) has p-torsion (universal
// coefficient theorem): RP² has β(Z/2) = (1, 1, 1) but β(Z/3) = (1, 0, 0).
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <vector>

namespace flowcert::topology {

/// Betti numbers over one prime field.
struct FieldBetti {
  int prime = 2;            ///< the field is Z/prime
  std::vector<int> values;  ///< β_0 .. β_dim (empty for the empty complex)
};

/// β_k(complex; Z/p) for k = 0..dimension, for each prime in `primes` (each a prime < 46337,
/// GUDHI's limit; std::invalid_argument otherwise). The complex is converted to a GUDHI
/// Simplex_tree once and the cohomology computed once per field.
std::vector<FieldBetti> betti_numbers(const SimplicialComplex& complex, const std::vector<int>& primes);

}  // namespace flowcert::topology
