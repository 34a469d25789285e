// Surface tests for 2-complexes: manifoldness, boundary, orientability, genus.
//
// Classification of compact surfaces: a connected compact surface is determined up to
// homeomorphism by orientability, the number b of boundary circles and χ; orientable ones have
// χ = 2 − 2g − b (g the genus), non-orientable ones χ = 2 − k − b (k the crosscap number,
// "non-orientable genus": RP² has k = 1, the Klein bottle k = 2, the Möbius strip k = 1, b = 1).
// Everything here is combinatorial: no coordinates are looked at.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <optional>
#include <string>
#include <vector>

namespace flowcert::topology {

/// One connected component of a 2-manifold (with or without boundary).
struct SurfaceComponent {
  std::size_t vertices = 0, edges = 0, triangles = 0;
  long long euler_characteristic = 0;  ///< V − E + F of the component
  bool orientable = false;
  std::size_t boundary_components = 0;  ///< number of boundary circles b
  /// Orientable: the genus g, χ = 2 − 2g − b. Non-orientable: the crosscap number k, χ = 2 − k − b.
  long long genus = 0;
};

/// Why a 2-complex is not a 2-manifold: the first offending simplex found.
struct NonManifoldWitness {
  std::string reason;             ///< e.g. "edge in 3 triangles", "vertex link has 2 components"
  std::vector<VertexId> simplex;  ///< the offending edge or vertex
};

struct SurfaceTopology {
  /// A 2-manifold, possibly with boundary: every edge lies in one or two triangles and the
  /// link of every vertex is a single cycle (interior vertex) or a single path (boundary
  /// vertex). In particular there are no isolated vertices and no edges outside triangles.
  bool is_manifold = false;
  /// A manifold without boundary: every edge in exactly two triangles, every link a cycle.
  bool is_closed = false;
  /// Edges in exactly one triangle (counted whether or not the complex is a manifold).
  std::size_t boundary_edges = 0;
  /// Manifold only: number of boundary circles.
  std::size_t boundary_components = 0;
  /// Manifold only: whether every component admits a coherent orientation of its triangles.
  std::optional<bool> orientable;
  /// Connected orientable manifold only: the genus g (closed: g = (2 − χ)/2).
  std::optional<long long> genus;
  /// Connected non-orientable manifold only: the crosscap number k (closed: k = 2 − χ).
  std::optional<long long> crosscaps;
  /// Manifold only: each connected component, in order of its smallest vertex.
  std::vector<SurfaceComponent> components;
  /// Not a manifold: the first violation found.
  std::optional<NonManifoldWitness> witness;
};

/// The surface tests of a complex of dimension exactly 2 (std::invalid_argument otherwise).
SurfaceTopology surface_topology(const SimplicialComplex& complex);

}  // namespace flowcert::topology
