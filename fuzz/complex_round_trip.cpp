#include "fuzz/complex_round_trip.h"

#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/complex_output.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/mesh_io.h"
#include "flowcert/io/point_io.h"
#include "fuzz/fuzz_check.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace flowcert::fuzz {

namespace {

// One scratch directory per process (libFuzzer's -jobs run several), removed at exit.
const std::string& scratch_directory() {
  static const std::string directory = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "flowcert-fuzz-XXXXXX").string();
    FUZZ_CHECK(mkdtemp(pattern.data()) != nullptr, "a scratch directory for written meshes");
    std::atexit([] { std::filesystem::remove_all(scratch_directory()); });
    return pattern;
  }();
  return directory;
}

// Every simplex as the sorted list of its vertices' positions (exact, or their nearest doubles),
// sorted: equal iff the two complexes are the same geometric complex (up to that rounding).
std::vector<std::vector<ExactPoint>> by_position(const topology::SimplicialComplex& k, bool rounded) {
  std::vector<std::vector<ExactPoint>> out;
  for (int d = 0; d <= k.dimension(); ++d)
    for (std::size_t i = 0; i < k.count(d); ++i) {
      std::vector<ExactPoint> simplex;
      for (topology::VertexId v : k.simplex(d, i)) {
        ExactPoint p = k.position(v);
        if (rounded)
          for (Rational& x : p) x = Rational(nearest_double(x));
        if (p.size() == 2) p.push_back(Rational(0));  // OFF and PLY write the plane at z = 0
        simplex.push_back(p);
      }
      std::sort(simplex.begin(), simplex.end());
      out.push_back(simplex);
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void check_round_trip(const topology::SimplicialComplex& complex, std::uint8_t format_byte, const std::string& what,
                      const std::string& input) {
  const auto check = [&](bool ok, const char* invariant) {
    if (!ok) std::cerr << "fuzz: the input:\n" << input;
    FUZZ_CHECK(ok, invariant);
  };
  static const char* const extensions[] = {".json", ".off", ".ply"};
  const char* extension = extensions[format_byte % 3];
  const bool exact = format_byte % 3 == 0;
  const std::string path = scratch_directory() + "/complex" + extension;
  try {
    app::write_complex(path, complex, what);  // staged, then moved into place as main does
    app::commit_outputs();
  } catch (const InputError& error) {
    app::discard_outputs();
    const bool merged = std::string(error.what()).find("same nearest doubles") != std::string::npos ||
                        std::string(error.what()).find("beyond the range of doubles") != std::string::npos;
    const bool empty = std::string(error.what()).find("the complex is empty") != std::string::npos;
    const bool expected = complex.vertex_count() == 0 ? empty : !exact && merged;
    if (!expected) std::cerr << "fuzz: writing " << what << " as " << extension << ": " << error.what() << "\n";
    check(expected, "a complex is refused only when empty, or (OFF/PLY) for vertices that doubles cannot hold");
    return;
  }
  check(complex.vertex_count() > 0, "an empty complex is refused (no reader accepts an empty mesh)");
  topology::MeshReadResult back;
  try {
    back = topology::read_mesh(path);
  } catch (const InputError& error) {
    std::cerr << "fuzz: " << what << " written as " << extension << " does not read back: " << error.what() << "\n";
    check(false, "every mesh FlowCert writes reads back");
  }
  // OFF and PLY hold shortest decimals, which read back as the rationals they denote: the same
  // nearest doubles, not the same numbers (1e300 is no double).
  const bool same_complex = by_position(back.complex, !exact) == by_position(complex, !exact);
  if (!same_complex) std::cerr << "fuzz: " << what << " read back from " << extension << " is another complex\n";
  check(same_complex, "a written complex reads back to the same simplices on the same (nearest-double) vertices");
  const topology::TopologySummary before = topology::summarize(complex, {2, 3}), after = topology::summarize(back.complex, {2, 3});
  check(before.f_vector == after.f_vector, "a written complex reads back with its f-vector");
  check(before.betti_over(2) == after.betti_over(2) && before.betti_over(3) == after.betti_over(3),
             "a written complex reads back with its Betti numbers");
}

}  // namespace flowcert::fuzz
