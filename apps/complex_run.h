// The computations of `flowcert reconstruct`, `flowcert core` and `flowcert wrap` on a loaded
// sample, apart from where their results go: the commands write them to files and stdout, the
// Python module (python/) returns them. One code path, so both give the same answers.
#pragma once

#include "flowcert/algorithms/reconstruct/medial_core.h"
#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/proofs/checks/sample_context.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace flowcert::app {

/// What one of the complex-building commands computed.
struct ComplexRun {
  nlohmann::json summary;               ///< the command's --json document (keys in docs/cli.md)
  topology::SimplicialComplex complex;  ///< reconstruct: Σ̃; core: the core; wrap: its -o mesh
  topology::SimplicialComplex volume;   ///< reconstruct in R²: cl S̃; empty otherwise
  std::string human;                    ///< the summary lines the command prints
  std::string svg;                      ///< wrap with WrapRunOptions::svg: the drawing
};

/// How Separate tells inner from outer, and whether a noisy sample is refused (docs/scans.md).
struct SeparateOptions {
  std::string rule = "poset";  ///< poset (thesis Sec. 3.4) | oriented-poles (R³; OUTSIDE the thesis's guarantees)
  bool force = false;          ///< R³: run even on a sample the sampling diagnosis calls noisy or unresolved
};

/// Algorithm Reconstruct (thesis Fig. 4.1) on `sample` (reported as `name`). InputError when
/// Separate is inconclusive, or (R³, without `force`) when the sample is noisy or unresolved.
ComplexRun reconstruct_sample(checks::SampleContext& sample, const std::string& name,
                              const SeparateOptions& separate = {});

/// The medial-axis core (thesis Ch. 5), with the Voronoi extension when given.
ComplexRun core_sample(checks::SampleContext& sample, const std::string& name,
                       const std::optional<CoreExtension>& extension, const SeparateOptions& separate = {});
/// --extend ratio=R,angle=DEGREES (InputError on anything else).
CoreExtension parse_extension(const std::string& text);

struct WrapRunOptions {
  bool original = false;          ///< Fig. 6.2; false: modified Wrap (Fig. 6.5)
  bool simulate_infinity = false;  ///< add a sampled enclosing sphere (Sec. 6.2)
  std::size_t sphere_points = 0;   ///< 0: 128 in R², 600 in R³
  std::string output_name;        ///< the mesh's file, named in the summary (empty: none)
  bool svg = false;               ///< draw I (R² only) instead of summarising the mesh
};

/// Wrap (thesis Ch. 6) on `sample`: `complex` is I in R², the boundary triangles of I in R³.
ComplexRun wrap_sample(checks::SampleContext& sample, const std::string& name, const WrapRunOptions& options);

}  // namespace flowcert::app
