#include "flowcert/algorithms/reconstruct/medial_separation.h"

#include <limits>
#include <stdexcept>

namespace flowcert {

MedialSeparation separate_medial_critical_points(const FlowComplex2& fc, const std::vector<bool>& surface) {
  const std::size_t n = fc.cells.size();
  if (surface.size() != n) throw std::invalid_argument("separate_medial_critical_points: one label per cell");
  if (surface[fc.infinity().value()]) throw std::invalid_argument("separate_medial_critical_points: ∞ is no surface critical point");
  std::vector<std::vector<std::size_t>> adjacent(n);
  for (const Incidence& i : fc.incidences) {
    const std::size_t a = i.face.value(), b = i.coface.value();
    if (surface[a] || surface[b]) continue;
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  MedialSeparation out;
  out.side.assign(n, MedialSide::Surface);
  out.component.assign(n, none);
  // Label components by depth-first search, ∞'s first so that it gets number 0.
  std::vector<std::size_t> order{fc.infinity().value()};
  for (std::size_t i = 0; i < n; ++i)
    if (i != fc.infinity().value()) order.push_back(i);
  for (std::size_t root : order) {
    if (surface[root] || out.component[root] != none) continue;
    const std::size_t label = out.components++;
    std::vector<std::size_t> stack{root};
    out.component[root] = label;
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      out.side[v] = label == 0 ? MedialSide::Outer : MedialSide::Inner;
      for (std::size_t w : adjacent[v])
        if (out.component[w] == none) {
          out.component[w] = label;
          stack.push_back(w);
        }
    }
  }
  return out;
}

}  // namespace flowcert
