#include "proofs/checks/separate.h"

#include <stdexcept>

namespace flowcert::checks {

std::vector<bool> Separation::inner() const {
  std::vector<bool> out;
  for (MedialSide s : side) out.push_back(s == MedialSide::Inner);
  return out;
}

Separation separate(SampleContext& sample) {
  if (sample.points().weighted())
    throw std::invalid_argument("Separate: unweighted samples only (the pole classifier reads Voronoi poles of P)");
  Separation out;
  out.poles = classify_by_poles(sample);
  const FlowComplex& fc = sample.flow_complex();
  std::vector<bool> surface(fc.cells.size(), false);
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    surface[i] = out.poles.labels[i] == PoleLabel::Surface;
    if (out.poles.labels[i] == PoleLabel::Undecided) ++out.undecided;
  }
  const MedialSeparation medial = separate_medial_critical_points(fc, surface);
  out.side = medial.side;
  out.components = medial.components;
  return out;
}

}  // namespace flowcert::checks
