// Output fidelity of the complexes FlowCert's commands write (Reconstruct's Σ̃, the core, Wrap's
// mesh): the fuzz targets that build one write it as the commands do and read it back.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <cstdint>
#include <iostream>
#include <string>

namespace flowcert::fuzz {

/// Writes `complex` through app::write_complex as .json, .off or .ply (chosen by `format_byte`)
/// into this process's scratch directory, reads it back through read_mesh, and aborts unless:
///  - an empty complex is refused with InputError (FlowCert's readers refuse an empty mesh);
///  - .json reads back to the same simplices on the same exact vertex positions;
///  - .off/.ply either refuses the write with InputError (two vertices with the same nearest
///    doubles would merge, or a coordinate is beyond the double range) or reads back to the same simplices on vertices with the same nearest
///    doubles (the shortest decimals written read back as the rationals they denote);
///  - in both cases the f-vector and the Betti numbers (Z/2, Z/3) read back unchanged.
/// `what` names the complex in messages; `input` (describe(sites)) is printed on a failure.
void check_round_trip(const topology::SimplicialComplex& complex, std::uint8_t format_byte, const std::string& what,
                      const std::string& input);

/// Silences std::cerr while alive: the commands' notes (a sparse sample, ...) would otherwise be
/// printed on every execution. Restored before any invariant message.
class QuietErrors {
 public:
  QuietErrors() : saved_(std::cerr.rdbuf(nullptr)) {}
  ~QuietErrors() {
    std::cerr.rdbuf(saved_);
    std::cerr.clear();
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  std::streambuf* saved_;
};

}  // namespace flowcert::fuzz
