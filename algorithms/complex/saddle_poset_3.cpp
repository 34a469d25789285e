#include "flowcert/algorithms/complex/saddle_poset_3.h"

#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

std::string describe_degeneracy(const Degeneracy& d) {
  std::string t = "Assumption " + to_string(d.assumption) + ": " + d.detail + " (sites";
  for (SiteId s : d.simplex) t += " " + std::to_string(s.value());
  return t + ")";
}

SaddlePoset3 saddle_poset_3(const Kernel& kernel, const DelaunayComplex& complex, const std::vector<Simplex>& critical,
                            const std::vector<bool>& one_saddle_cofaces, const UnstableManifold3Source& unstable) {
  if (kernel.sites().dimension() != 3 || kernel.sites().weighted())
    throw std::invalid_argument("saddle_poset_3: unweighted sites in R³ only");
  if (one_saddle_cofaces.size() != critical.size())
    throw std::invalid_argument("saddle_poset_3: one flag per critical simplex expected");
  SaddlePoset3 out;
  out.complex.dimension = 3;
  out.complex.cells = flow_cells_3(kernel, critical);
  const std::vector<Incidence> saddle_ends = traced_saddle_ends_3(kernel, complex, out.complex.cells, out.complex.degeneracies);
  std::set<Incidence> incidences(saddle_ends.begin(), saddle_ends.end());
  std::map<Simplex, std::size_t> id;
  for (std::size_t i = 0; i < critical.size(); ++i) id.emplace(critical[i], i);
  const CriticalId infinity = out.complex.infinity();
  for (std::size_t i = 0; i < critical.size(); ++i) {
    if (!one_saddle_cofaces[i] || critical[i].dimension() != 1) continue;
    const UnstableManifold3& um = unstable(critical[i]);
    if (um.piece_limit) out.incomplete.push_back(i);
    const CriticalId face(static_cast<std::uint32_t>(i));
    for (const Simplex& c : um.contains) {
      if (c == critical[i]) continue;
      const auto it = id.find(c);
      if (it == id.end()) {
        out.complex.degeneracies.push_back("Outflow met a critical point not in the list");
        continue;
      }
      incidences.insert({face, CriticalId(static_cast<std::uint32_t>(it->second))});
    }
    if (um.contains_infinity) incidences.insert({face, infinity});
    for (const Degeneracy& d : um.events) out.complex.degeneracies.push_back(describe_degeneracy(d));
  }
  out.complex.incidences.assign(incidences.begin(), incidences.end());
  return out;
}

}  // namespace flowcert
