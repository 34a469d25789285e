// Critical points of h_P / h_Q in 3D (unweighted or weighted, chosen by the input) on small
// degenerate site sets; invariants in critical_invariants.h.
#include "fuzz/critical_invariants.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flowcert::fuzz::ByteReader in(data, size);
  const flowcert::PointSet sites = flowcert::fuzz::decode_sites(in, 3, 12);
  flowcert::fuzz::check_critical_points(sites, 6);
  return 0;
}
