#include "flowcert/algorithms/topology/topology_summary.h"

#include "flowcert/algorithms/topology/connected_components.h"

#include <stdexcept>
#include <string>

namespace flowcert::topology {

const std::vector<int>& TopologySummary::betti_over(int prime) const {
  for (const FieldBetti& field : betti)
    if (field.prime == prime) return field.values;
  throw std::out_of_range("Betti numbers over Z/" + std::to_string(prime) + " were not computed");
}

bool TopologySummary::betti_differ() const {
  for (const FieldBetti& field : betti)
    if (field.values != betti.front().values) return true;
  return false;
}

long long euler_characteristic(const SimplicialComplex& complex) {
  long long chi = 0;
  for (int d = 0; d <= complex.dimension(); ++d)
    chi += (d % 2 == 0 ? 1 : -1) * static_cast<long long>(complex.count(d));
  return chi;
}

TopologySummary summarize(const SimplicialComplex& complex, const std::vector<int>& primes) {
  TopologySummary summary;
  summary.dimension = complex.dimension();
  summary.f_vector = complex.f_vector();
  summary.euler_characteristic = euler_characteristic(complex);
  summary.components = connected_components(complex).count;
  summary.betti = betti_numbers(complex, primes);
  if (complex.dimension() == 2) summary.surface = surface_topology(complex);
  return summary;
}

}  // namespace flowcert::topology
