#include "flowcert/proofs/checks/separate.h"

#include "flowcert/algorithms/complex/saddle_poset_3.h"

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
  const std::size_t finite = out.poles.labels.size();
  if (sample.points().dimension() == 3) {
    std::vector<Simplex> critical;
    std::vector<bool> one_saddle_cofaces;
    for (std::size_t i = 0; i < finite; ++i) {
      critical.push_back(sample.critical_points()[i].simplex);
      one_saddle_cofaces.push_back(out.poles.labels[i] != PoleLabel::Surface);
    }
    SaddlePoset3 poset = saddle_poset_3(sample.kernel(), sample.complex(), critical, one_saddle_cofaces,
                                        [&](const Simplex& c) -> const UnstableManifold3& { return sample.unstable_manifold(c); });
    out.incomplete = poset.incomplete.size();
    out.poset = std::move(poset.complex);
  } else {
    out.poset = sample.flow_complex();
  }
  const FlowComplex& fc = out.poset;
  std::vector<bool> surface(fc.cells.size(), false);
  for (std::size_t i = 0; i < finite; ++i) {
    surface[i] = out.poles.labels[i] == PoleLabel::Surface;
    if (out.poles.labels[i] == PoleLabel::Undecided) ++out.undecided;
  }
  const MedialSeparation medial = separate_medial_critical_points(fc, surface);
  out.side = medial.side;
  out.components = medial.components;
  return out;
}

}  // namespace flowcert::checks
