// The mesh readers of the topology front end: OFF/COFF/NOFF, ASCII PLY and JSON complexes
// (format chosen by the first byte, the rest is the file). Aborts unless parse_mesh returns or
// throws flowcert::InputError, and an accepted mesh satisfies check_mesh.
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
  } catch (const InputError& error) {
    FUZZ_CHECK(std::string(error.what()).rfind("fuzz", 0) == 0, "InputError names the input");
    return 0;
  }
  FUZZ_CHECK(mesh.format == format, "the format asked for");
  fuzz::check_mesh(mesh, 200000);
  return 0;
}
