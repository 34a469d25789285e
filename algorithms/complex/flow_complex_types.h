// The cells and the incidence poset of a stable flow complex, shared by the planar and the
// spatial constructions (algorithms/complex/flow_complex_2.h, algorithms/complex/flow_complex_3.h) and by what
// runs on posets (algorithms/reconstruct/medial_separation.h, thesis Sec. 3.4).
//
// Sfc_Q = {Sm(c) : c ∈ C_Q}, C_Q including the maximum at infinity (thesis Sec. 2.4.2);
// Sm(c) < Sm(c′) iff c ≠ c′ and c ∈ cl Sm(c′) (Prop. 2.20 (1)).
#pragma once

#include "flowcert/kernel/ids.h"
#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/simplex.h"

#include <algorithm>
#include <string>
#include <vector>

namespace flowcert {

struct CriticalTag {};
/// Index of a critical point in a flow complex (its cells; ∞ is the last).
using CriticalId = StrongId<CriticalTag>;

/// A critical point of h_Q: z(σ) of index dim σ, or the maximum at infinity (index n).
struct FlowCell {
  Simplex simplex;      ///< empty for infinity
  int index = 0;
  ExactPoint location;  ///< empty for infinity
  bool at_infinity = false;
};

/// Sm(face) < Sm(coface): Sm(face) is a proper face of cl Sm(coface).
struct Incidence {
  CriticalId face, coface;
  friend bool operator<(const Incidence& a, const Incidence& b) {
    return a.face < b.face || (a.face == b.face && a.coface < b.coface);
  }
  friend bool operator==(const Incidence& a, const Incidence& b) { return a.face == b.face && a.coface == b.coface; }
};

/// The stable flow complex of planar or spatial sites: cells and their incidence poset.
struct FlowComplex {
  int dimension = 2;
  std::vector<FlowCell> cells;            ///< the critical points in the order given, then ∞ last
  std::vector<Incidence> incidences;      ///< sorted, each once
  std::vector<std::string> degeneracies;  ///< Assumption 2.2/2.17/1.3 events met
  /// 3D: (critical driver c met by Inflow of c′ on ∂Sm(c′), c′) pairs (Lemma 2.15's proof), sorted.
  std::vector<Incidence> driver_incidences;
  CriticalId infinity() const { return CriticalId(static_cast<std::uint32_t>(cells.size() - 1)); }
  bool less(CriticalId face, CriticalId coface) const {
    return std::binary_search(incidences.begin(), incidences.end(), Incidence{face, coface});
  }
};

}  // namespace flowcert
