// Integral simplicial homology by Smith normal form: an independent cross-check of the GUDHI
// Betti numbers on small complexes (dense matrices; only for a few hundred simplices).
//
// H_k(K; Z) ≅ Z^{β_k} ⊕ ⊕_i Z/d_i, with β_k = f_k − rank ∂_k − rank ∂_{k+1} and d_i the invariant
// factors > 1 of ∂_{k+1}. Over Z/p (universal coefficients): β_k(Z/p) = f_k − rank_p ∂_k −
// rank_p ∂_{k+1}, where rank_p ∂ counts the invariant factors of ∂ not divisible by p.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <gmpxx.h>

#include <vector>

namespace flowcert::topology::test {

struct IntegerHomology {
  std::vector<int> free_rank;                  ///< β_k over Z (= over Q)
  std::vector<std::vector<mpz_class>> torsion;  ///< invariant factors > 1 of H_k
  /// β_k over Z/p, from the invariant factors of the boundary matrices.
  std::vector<int> betti_mod(int p) const;
  // Invariant factors of ∂_k (k = 0..dim+1; ∂_0 and ∂_{dim+1} are zero maps), and f_k.
  std::vector<std::vector<mpz_class>> boundary_factors;
  std::vector<std::size_t> f;
};

/// Nonzero diagonal of the Smith normal form of an integer matrix (rows × columns, row-major),
/// each factor dividing the next.
std::vector<mpz_class> smith_invariant_factors(std::vector<std::vector<mpz_class>> matrix);

IntegerHomology integer_homology(const SimplicialComplex& complex);

}  // namespace flowcert::topology::test
