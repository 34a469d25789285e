// The only translation unit that includes GUDHI (its headers are heavy to compile).
#include "flowcert/algorithms/topology/betti_numbers.h"

#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#include <stdexcept>
#include <string>

namespace flowcert::topology {

namespace {

// Vertices are 0..n−1 and inserted in that order first, which `contiguous_vertices` requires.
using Tree = Gudhi::Simplex_tree<Gudhi::Simplex_tree_options_fast_persistence>;
using Field = Gudhi::persistent_cohomology::Field_Zp;
using Cohomology = Gudhi::persistent_cohomology::Persistent_cohomology<Tree, Field>;

bool is_prime(int p) {
  if (p < 2) return false;
  for (int q = 2; q * q <= p; ++q)
    if (p % q == 0) return false;
  return true;
}

}  // namespace

std::vector<FieldBetti> betti_numbers(const SimplicialComplex& complex, const std::vector<int>& primes) {
  for (int p : primes)
    if (!is_prime(p) || p >= 46337)
      throw std::invalid_argument("Betti numbers: " + std::to_string(p) + " is not a prime below 46337");
  std::vector<FieldBetti> result;
  for (int p : primes) result.push_back({p, {}});
  if (complex.dimension() < 0) return result;

  // Constant filtration 0: GUDHI orders ties faces-first, so every prefix is a subcomplex and
  // every essential class of the filtration is a cohomology class of the complex.
  Tree tree;
  std::vector<int> vertices;
  for (int d = 0; d <= complex.dimension(); ++d)
    for (std::size_t i = 0; i < complex.count(d); ++i) {
      const SimplexView s = complex.simplex(d, i);
      vertices.clear();
      for (VertexId v : s) vertices.push_back(static_cast<int>(v.value()));
      tree.insert_simplex(vertices, 0.0f);  // faces are already present: lower dimensions first
    }

  for (FieldBetti& field : result) {
    // persistence_dim_max = true: otherwise GUDHI 3.7.1 skips the top dimension (GUDHI #878).
    Cohomology cohomology(tree, /*persistence_dim_max=*/true);
    cohomology.init_coefficients(field.prime);
    cohomology.compute_persistent_cohomology(/*min_interval_length=*/0);
    // betti_number(k) per dimension rather than betti_numbers(): the latter sizes its vector
    // from the complex dimension and overruns it on complexes of isolated vertices (GUDHI #1118).
    for (int k = 0; k <= complex.dimension(); ++k) field.values.push_back(cohomology.betti_number(k));
  }
  return result;
}

}  // namespace flowcert::topology
