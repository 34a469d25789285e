#include "tests/algorithms/topology/integer_homology.h"

#include <algorithm>
#include <utility>

namespace flowcert::topology::test {

std::vector<mpz_class> smith_invariant_factors(std::vector<std::vector<mpz_class>> a) {
  std::vector<mpz_class> factors;
  const std::size_t rows = a.size(), cols = rows == 0 ? 0 : a[0].size();
  for (std::size_t t = 0; t < std::min(rows, cols); ++t) {
    // Pivot: a nonzero entry of least absolute value in the remaining block.
    for (;;) {
      std::size_t pr = rows, pc = cols;
      for (std::size_t i = t; i < rows; ++i)
        for (std::size_t j = t; j < cols; ++j)
          if (a[i][j] != 0 && (pr == rows || abs(a[i][j]) < abs(a[pr][pc]))) {
            pr = i;
            pc = j;
          }
      if (pr == rows) return factors;  // the rest is zero
      std::swap(a[t], a[pr]);
      for (auto& row : a) std::swap(row[t], row[pc]);
      // Reduce row t and column t by the pivot; a nonzero remainder becomes a smaller pivot.
      bool clean = true;
      for (std::size_t i = t + 1; i < rows; ++i) {
        const mpz_class q = a[i][t] / a[t][t];  // truncating division: |remainder| < |pivot|
        if (q != 0)
          for (std::size_t j = t; j < cols; ++j) a[i][j] -= q * a[t][j];
        if (a[i][t] != 0) clean = false;
      }
      for (std::size_t j = t + 1; j < cols; ++j) {
        const mpz_class q = a[t][j] / a[t][t];
        if (q != 0)
          for (std::size_t i = t; i < rows; ++i) a[i][j] -= q * a[i][t];
        if (a[t][j] != 0) clean = false;
      }
      if (!clean) continue;
      // The pivot must divide every remaining entry; if one is not divisible, add its row to
      // row t (the next reduction then yields a smaller pivot, their gcd).
      std::size_t bad = rows;
      for (std::size_t i = t + 1; i < rows && bad == rows; ++i)
        for (std::size_t j = t + 1; j < cols; ++j)
          if (a[i][j] % a[t][t] != 0) {
            bad = i;
            break;
          }
      if (bad == rows) break;
      for (std::size_t j = t; j < cols; ++j) a[t][j] += a[bad][j];
    }
    factors.push_back(abs(a[t][t]));
  }
  return factors;
}

IntegerHomology integer_homology(const SimplicialComplex& complex) {
  IntegerHomology h;
  const int dim = complex.dimension();
  h.f = complex.f_vector();
  h.boundary_factors.resize(static_cast<std::size_t>(std::max(dim + 2, 0)));
  for (int k = 1; k <= dim; ++k) {
    // ∂_k: rows = (k−1)-simplices, columns = k-simplices; ∂[v0..vk] = Σ (−1)^i [.. v̂i ..].
    std::vector<std::vector<mpz_class>> m(complex.count(k - 1), std::vector<mpz_class>(complex.count(k), 0));
    for (std::size_t c = 0; c < complex.count(k); ++c) {
      const std::vector<VertexId> s = complex.simplex(k, c).vertices();
      for (std::size_t i = 0; i < s.size(); ++i) {
        std::vector<VertexId> face = s;
        face.erase(face.begin() + static_cast<std::ptrdiff_t>(i));
        m[complex.index_of(face.data(), face.size())][c] = i % 2 == 0 ? 1 : -1;
      }
    }
    h.boundary_factors[static_cast<std::size_t>(k)] = smith_invariant_factors(std::move(m));
  }
  for (int k = 0; k <= dim; ++k) {
    const auto& in = h.boundary_factors[static_cast<std::size_t>(k)];
    const auto& out = h.boundary_factors[static_cast<std::size_t>(k + 1)];
    h.free_rank.push_back(static_cast<int>(h.f[static_cast<std::size_t>(k)] - in.size() - out.size()));
    std::vector<mpz_class> torsion;
    for (const mpz_class& d : out)
      if (d > 1) torsion.push_back(d);
    h.torsion.push_back(torsion);
  }
  return h;
}

std::vector<int> IntegerHomology::betti_mod(int p) const {
  auto rank_mod = [&](const std::vector<mpz_class>& factors) {
    return static_cast<std::size_t>(
        std::count_if(factors.begin(), factors.end(), [&](const mpz_class& d) { return d % p != 0; }));
  };
  std::vector<int> betti;
  for (std::size_t k = 0; k < f.size(); ++k)
    betti.push_back(static_cast<int>(f[k] - rank_mod(boundary_factors[k]) - rank_mod(boundary_factors[k + 1])));
  return betti;
}

}  // namespace flowcert::topology::test
