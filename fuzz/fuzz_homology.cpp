// The homology front end (`flowcert homology`: parse_mesh + summarize with Z/2 and Z/3) on
// fuzzed OFF/PLY/JSON text (first byte: format). Aborts unless the input is accepted or
// rejected with flowcert::InputError, and for an accepted complex: χ = Σ(−1)^k f_k =
// Σ(−1)^k β_k over each field, 0 ≤ β_k ≤ f_k, β_0 = the number of components, and the
// Betti numbers of Z/2 and Z/3 agree unless betti_differ() says so.
#include "flowcert/algorithms/topology/topology_summary.h"
#include "fuzz/byte_reader.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/mesh_invariants.h"
#include "flowcert/io/point_io.h"

using namespace flowcert;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const topology::MeshFormat format = fuzz::mesh_format_from(in.byte());
  topology::MeshReadResult mesh;
  try {
    mesh = topology::parse_mesh(in.rest_as_text(), "fuzz", format);
  } catch (const InputError&) {
    return 0;
  }
  if (mesh.complex.size() > 20000) return 0;  // keep each run well under libFuzzer's timeout
  fuzz::check_mesh(mesh, 20000);
  const topology::TopologySummary summary = topology::summarize(mesh.complex, {2, 3});
  long long chi = 0;
  for (std::size_t k = 0; k < summary.f_vector.size(); ++k)
    chi += (k % 2 == 0 ? 1 : -1) * static_cast<long long>(summary.f_vector[k]);
  FUZZ_CHECK(summary.f_vector == mesh.complex.f_vector(), "summary f-vector is the complex's");
  FUZZ_CHECK(summary.euler_characteristic == chi, "χ = Σ(−1)^k f_k");
  FUZZ_CHECK(summary.betti.size() == 2, "Betti numbers over Z/2 and Z/3");
  for (const topology::FieldBetti& field : summary.betti) {
    long long alternating = 0;
    for (std::size_t k = 0; k < field.values.size(); ++k) {
      FUZZ_CHECK(field.values[k] >= 0, "β_k ≥ 0");
      FUZZ_CHECK(static_cast<std::size_t>(field.values[k]) <= summary.f_vector[k], "β_k ≤ f_k");
      alternating += (k % 2 == 0 ? 1 : -1) * static_cast<long long>(field.values[k]);
    }
    FUZZ_CHECK(alternating == chi, "χ = Σ(−1)^k β_k (Euler–Poincaré) over each field");
    if (mesh.complex.size() > 0)
      FUZZ_CHECK(!field.values.empty() && static_cast<std::size_t>(field.values[0]) == summary.components,
                 "β_0 = number of connected components");
  }
  FUZZ_CHECK(summary.betti_differ() == (summary.betti[0].values != summary.betti[1].values),
             "betti_differ() iff the fields' Betti numbers differ");
  return 0;
}
