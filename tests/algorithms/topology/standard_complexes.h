// Triangulations of standard spaces, built combinatorially for the tests. Their topology is known
// from mathematics (not from running the code under test): see each function's comment.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"

#include <cstdint>
#include <vector>

namespace flowcert::topology::test {

/// A list of facets on vertices 0..vertex_count−1.
struct Facets {
  std::size_t vertex_count = 0;
  std::vector<std::vector<VertexId>> facets;
  SimplicialComplex complex() const { return SimplicialComplex::from_facets(vertex_count, facets); }
};

/// Boundary of the tetrahedron: S², 4 vertices, 6 edges, 4 triangles.
Facets tetrahedron_boundary();
/// Boundary of the octahedron: S², 6 vertices, 12 edges, 8 triangles.
Facets octahedron_boundary();
/// The n×m grid on the square with both pairs of sides identified (a, b, a⁻¹, b⁻¹): the torus
/// T². Each square is split by a diagonal; n, m ≥ 3 makes it a simplicial complex.
/// V = nm, E = 3nm, F = 2nm.
Facets torus(int n, int m);
/// The same grid with the vertical sides identified with a flip (a, b, a⁻¹, b): the Klein bottle.
Facets klein_bottle(int n, int m);
/// The 6-vertex real projective plane RP² (antipodal quotient of the icosahedron): V = 6,
/// E = 15, F = 10, χ = 1.
Facets projective_plane();
/// A Möbius strip: an n×2 grid of squares (3 rows of vertices) whose ends are glued with a
/// flip; n ≥ 3. Its boundary is one circle of 2n edges.
Facets mobius_strip(int n);
/// An annulus S¹×[0,1]: an n×1 grid of squares with the ends glued straight; two boundary
/// circles of n edges each.
Facets annulus(int n);
/// Connected sum: remove a triangle from each closed surface and glue along the boundaries.
/// χ(A#B) = χ(A) + χ(B) − 2.
Facets connected_sum(const Facets& a, const Facets& b);
/// Disjoint union (b's vertices shifted after a's).
Facets disjoint_union(const Facets& a, const Facets& b);
/// A solid torus D²×S¹: n ≥ 3 unit cubes in a ring, each cut into the 6 tetrahedra of
/// Freudenthal's (Kuhn's) triangulation; V = 4n, 6n tetrahedra.
Facets solid_torus(int n);
/// Random facets of dimension 0..max_dimension on `vertices` vertices (seeded).
Facets random_complex(std::uint32_t seed, int vertices, int facets, int max_dimension);

}  // namespace flowcert::topology::test
